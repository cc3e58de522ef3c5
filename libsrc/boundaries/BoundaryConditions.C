#include "boundaries/BoundaryConditions.H"

#include "io/Dictionary.H"
#include "parallel/Communicator.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

#include <algorithm>
#include <limits>

namespace gsph
{

BoundaryConditions::BoundaryConditions(const Dictionary& dict, const ParticleSet& initial)
{
    dict.checkKeys({"boundaries", "periodic", "symmetryPlane", "outlets", "domain"});
    if (dict.found("boundaries"))
    {
        const Dictionary& groups = dict.subDict("boundaries");
        for (const auto& name : groups.keys())
        {
            const Dictionary& group = groups.subDict(name);
            motions_.emplace_back(group);
            for (size_t k = 0; k + 1 < motions_.size(); ++k)
            {
                if (motions_[k].group() == motions_.back().group())
                {
                    throw FatalError
                    (
                        "each boundary needs a group of its own: group " + std::to_string(motions_.back().group())
                      + " is also the group of boundary '" + names_[k] + "'",
                        group.where("group")
                    );
                }
            }
            names_.push_back(name);
            frictions_.emplace_back(group);
            if (frictions_.back().kind() == WallFriction::Kind::coulomb
             && motions_.back().kind() == BoundaryMotion::Kind::translating)
            {
                throw FatalError
                (
                    "a coulomb wall must be at rest (motion fixed or removed), not translating",
                    group.where("wall")
                );
            }
        }
    }
    if (dict.found("periodic"))
    {
        const Dictionary& periodic = dict.subDict("periodic");
        const std::vector<std::string> axes{"x", "y", "z"};
        periodic.checkKeys(std::vector<std::string>(axes.begin(), axes.begin() + dim));
        for (int d = 0; d < dim; ++d)
        {
            if (!periodic.found(axes[d])) continue;
            const auto range = periodic.get<std::vector<double>>(axes[d]);
            if (range.size() != 2)
            {
                throw FatalError
                (
                    "expected (min max), found " + std::to_string(range.size()) + " values",
                    periodic.where(axes[d])
                );
            }
            if (!(range[1] > range[0]))
            {
                throw FatalError("expected (min max) with max > min, found " + periodic.get<std::string>(axes[d]),
                                 periodic.where(axes[d]));
            }
            halo_.setPeriodic(d, range[0], range[1], periodic.where(axes[d]));
        }
    }
    if (dict.found("symmetryPlane")) readSymmetryPlanes(dict.subDict("symmetryPlane"), initial);
    if (dict.found("outlets"))
    {
        outlets_ = Outlets(dict.subDict("outlets"));
        if (!outlets_.any()) throw FatalError("no outlet box (name { min (...); max (...); })", dict.where("outlets"));
    }
    defaultDomain(initial);
    if (dict.found("domain"))
    {
        const Dictionary& domain = dict.subDict("domain");
        domain.checkKeys({"min", "max"});
        domainMin_ = domain.get<Vector>("min");
        domainMax_ = domain.get<Vector>("max");
        if (!(domainMax_.array() > domainMin_.array()).all())
        {
            throw FatalError("domain max must exceed min in every direction", domain.where("max"));
        }
        // Over every rank of a decomposed run: the start's particles must be inside it.
        if (Communicator::world().sum(escaped(initial) >= 0 ? 1L : 0L) > 0)
        {
            throw FatalError
            (
                "the domain leaves out particles of the start time: expected a box around every particle"
                " (material and walls)",
                domain.where("min")
            );
        }
    }
    // The domain bounds no periodic axis.
    Vector lo = domainMin_, hi = domainMax_;
    for (int d = 0; d < dim; ++d)
    {
        if (!halo_.periodic(d)) continue;
        lo[d] = std::numeric_limits<scalar>::lowest();
        hi[d] = std::numeric_limits<scalar>::max();
    }
    outlets_.checkOverlaps(lo, hi);
}

void BoundaryConditions::checkGroups(const ParticleSet& particles, scalar startTime, const Dictionary& dict) const
{
    const Communicator& comm = Communicator::world();
    for (size_t k = 0; k < motions_.size(); ++k)
    {
        // A group removed by a later start time is gone; at time 0 every group is still there.
        if (startTime > 0 && motions_[k].removedAt(startTime)) continue;
        long count = 0;
        for (size_t i = 0; i < particles.nReal(); ++i)
        {
            if (particles.type[i] == boundary && particles.group[i] == motions_[k].group()) ++count;
        }
        // Over every rank of a decomposed run.
        if (comm.sum(count) == 0)
        {
            throw FatalError
            (
                "no boundary particle of the start time has group " + std::to_string(motions_[k].group())
              + " (field 'group'), so boundary '" + names_[k] + "' would act on nothing",
                dict.subDict("boundaries").subDict(names_[k]).where("group")
            );
        }
    }
}

void BoundaryConditions::checkPeriodicSpan(const ParticleSet& particles, scalar spacing) const
{
    const std::vector<std::string> axes{"x", "y", "z"};
    for (int d = 0; d < dim; ++d)
    {
        if (!halo_.periodic(d)) continue;
        std::vector<double> lo{std::numeric_limits<double>::max()}, hi{std::numeric_limits<double>::lowest()};
        for (size_t i = 0; i < particles.nReal(); ++i)
        {
            lo[0] = std::min(lo[0], particles.position[i][d]);
            hi[0] = std::max(hi[0], particles.position[i][d]);
        }
        // Over every rank of a decomposed run.
        const Communicator& comm = Communicator::world();
        comm.min(lo);
        comm.max(hi);
        const scalar periodMin = halo_.periodicMin(d), periodMax = halo_.periodicMax(d);
        const scalar period = periodMax - periodMin;
        // A lattice of the spacing spans the period less one spacing.
        const bool outside = lo[0] < periodMin - 0.5*spacing || hi[0] > periodMax + 0.5*spacing;
        const bool gap = hi[0] - lo[0] < period - 2*spacing;
        if (outside || gap)
        {
            throw FatalError
            (
                "the particles span " + axes[d] + " = " + std::to_string(lo[0]) + " to " + std::to_string(hi[0])
              + (outside ? ", beyond the periodic range" : ", leaving a gap of more than a spacing in the periodic range")
              + " (" + std::to_string(periodMin) + " " + std::to_string(periodMax) + "): expected the range the"
                " particles fill",
                halo_.periodicWhere(d)
            );
        }
    }
}

void BoundaryConditions::checkSymmetryPlaneWalls(const ParticleSet& particles, scalar spacing) const
{
    const std::vector<std::string> axes{"x", "y", "z"};
    for (int d = 0; d < dim; ++d)
    {
        if (halo_.symmetrySide(d) == 0) continue;
        const scalar plane = halo_.symmetryPlane(d);
        // The fixed walls' particle nearest the plane, over every rank of a decomposed run.
        std::vector<double> nearest{std::numeric_limits<double>::max()};
        for (size_t i = 0; i < particles.nReal(); ++i)
        {
            if (particles.type[i] != boundary || !isWall(particles.group[i])) continue;
            nearest[0] = std::min(nearest[0], std::abs(particles.position[i][d] - plane));
        }
        Communicator::world().min(nearest);
        // Beyond 1.5 spacings the walls leave an opening at the plane (a silo's orifice), the case's to choose.
        if (2*nearest[0] <= 1.25*spacing || nearest[0] > 1.5*spacing) continue;
        throw FatalError
        (
            "the walls' particles nearest the symmetry plane " + axes[d] + " = " + std::to_string(plane) + " lie "
          + std::to_string(nearest[0]) + " m from it, so with their mirror images the walls have a gap of "
          + std::to_string(2*nearest[0]) + " m there (more than 1.25 spacings of " + std::to_string(spacing)
          + " m), through which the material leaks; make the tank end at the plane with a whole number of"
            " spacings (particleGen's fitBoxes fits the walls to the tank)",
            symmetryWhere_[d]
        );
    }
}

void BoundaryConditions::readSymmetryPlanes(const Dictionary& planes, const ParticleSet& initial)
{
    const std::vector<std::string> axes{"x", "y", "z"};
    planes.checkKeys(std::vector<std::string>(axes.begin(), axes.begin() + dim));
    for (int d = 0; d < dim; ++d)
    {
        if (!planes.found(axes[d])) continue;
        if (halo_.periodic(d))
        {
            throw FatalError("direction " + axes[d] + " is periodic; it cannot have a symmetry plane too",
                             planes.where(axes[d]));
        }
        const scalar plane = planes.get<double>(axes[d]);
        // A particle on the plane (its mirror image coincides with it) belongs to either side.
        size_t above = 0;
        size_t below = 0;
        for (size_t i = 0; i < initial.nReal(); ++i)
        {
            if (initial.position[i][d] > plane) ++above;
            else if (initial.position[i][d] < plane) ++below;
        }
        // Over every rank of a decomposed run.
        const Communicator& comm = Communicator::world();
        above = static_cast<size_t>(comm.sum(static_cast<long>(above)));
        below = static_cast<size_t>(comm.sum(static_cast<long>(below)));
        if (above == 0 && below == 0)
        {
            throw FatalError("every particle lies on the symmetry plane " + axes[d] + " = " + std::to_string(plane),
                             planes.where(axes[d]));
        }
        if (above > 0 && below > 0)
        {
            throw FatalError
            (
                "particles lie on both sides of the symmetry plane " + axes[d] + " = " + std::to_string(plane)
              + " (" + std::to_string(below) + " below, " + std::to_string(above)
              + " above); the plane bounds the domain, with the particles on one side",
                planes.where(axes[d])
            );
        }
        halo_.setSymmetryPlane(d, plane, above > 0 ? 1 : -1);
        symmetryWhere_[d] = planes.where(axes[d]);
    }
}

void BoundaryConditions::defaultDomain(const ParticleSet& initial)
{
    Vector lo = Vector::Constant(std::numeric_limits<scalar>::max());
    Vector hi = Vector::Constant(std::numeric_limits<scalar>::lowest());
    for (size_t i = 0; i < initial.nReal(); ++i)
    {
        lo = lo.cwiseMin(initial.position[i]);
        hi = hi.cwiseMax(initial.position[i]);
    }
    // The whole domain's bounds in a decomposed run: each rank holds a part of it.
    std::vector<double> lows(lo.data(), lo.data() + dim), highs(hi.data(), hi.data() + dim);
    const Communicator& comm = Communicator::world();
    comm.min(lows);
    comm.max(highs);
    for (int d = 0; d < dim; ++d)
    {
        lo[d] = lows[d];
        hi[d] = highs[d];
    }
    const Vector size = (hi - lo).cwiseMax(Vector::Constant(1e-3));
    domainMin_ = lo - 0.5*size;
    domainMax_ = hi + 0.5*size;
}

void BoundaryConditions::applyVelocity(ParticleSet& particles, scalar t) const
{
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        if (particles.type[i] == boundary)
        {
            particles.velocity[i] = groupVelocity(particles.group[i], t);
        }
    }
}

bool BoundaryConditions::isWall(int g) const
{
    for (const auto& m : motions_)
    {
        if (m.group() == g) return m.kind() == BoundaryMotion::Kind::fixed;
    }
    return true;
}

bool BoundaryConditions::listsGroup(int g) const
{
    return std::any_of(motions_.begin(), motions_.end(), [g](const BoundaryMotion& m) { return m.group() == g; });
}

Vector BoundaryConditions::groupVelocity(int g, scalar t) const
{
    for (const auto& m : motions_)
    {
        if (m.group() == g) return m.velocity(t);
    }
    return Vector::Zero();
}

const WallFriction& BoundaryConditions::wallFriction(int g) const
{
    static const WallFriction noSlip;
    for (size_t k = 0; k < motions_.size(); ++k)
    {
        if (motions_[k].group() == g) return frictions_[k];
    }
    return noSlip;
}

bool BoundaryConditions::anyCoulombWall() const
{
    for (const auto& f : frictions_)
    {
        if (f.kind() == WallFriction::Kind::coulomb) return true;
    }
    return false;
}

bool BoundaryConditions::removeGroups(ParticleSet& particles, scalar t) const
{
    std::vector<char> keep(particles.nReal(), 1);
    bool any = false;
    for (const auto& m : motions_)
    {
        if (!m.removedAt(t)) continue;
        for (size_t i = 0; i < particles.nReal(); ++i)
        {
            if (particles.type[i] == boundary && particles.group[i] == m.group())
            {
                keep[i] = 0;
                any = true;
            }
        }
    }
    if (any) particles.filter(keep);
    return any;
}

long BoundaryConditions::escaped(const ParticleSet& particles) const
{
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        const Vector& x = particles.position[i];
        for (int d = 0; d < dim; ++d)
        {
            if (halo_.periodic(d)) continue;
            if (!(x[d] >= domainMin_[d] && x[d] <= domainMax_[d])) return static_cast<long>(i);
        }
    }
    return -1;
}

} // namespace gsph
