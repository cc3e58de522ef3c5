#include "boundaries/Outlets.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"
#include "io/TimeDirectory.H"
#include "parallel/Communicator.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

#include <algorithm>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace gsph
{

Outlets::Outlets(const Dictionary& dict)
{
    for (const auto& name : dict.keys())
    {
        const Dictionary& box = dict.subDict(name);
        box.checkKeys({"min", "max"});
        Box b{box.get<Vector>("min"), box.get<Vector>("max"), name, dict.where(name)};
        if (!(b.max.array() > b.min.array()).all())
        {
            throw FatalError("outlet '" + name + "': max must exceed min in every direction", box.where("max"));
        }
        boxes_.push_back(b);
    }
}

scalar Outlets::Box::distance(const Vector& x) const
{
    return (min - x).cwiseMax(x - max).cwiseMax(Vector::Zero()).norm();
}

void Outlets::checkOverlaps(const Vector& domainMin, const Vector& domainMax) const
{
    const char* axes = "xyz";
    for (const Box& b : boxes_)
    {
        for (int d = 0; d < dim; ++d)
        {
            if (b.max[d] > domainMin[d] && b.min[d] < domainMax[d]) continue;
            std::ostringstream text;
            text << "outlet '" << b.name << "' lies outside the domain: along " << axes[d] << " it spans "
                 << b.min[d] << " to " << b.max[d] << " m, the domain " << domainMin[d] << " to " << domainMax[d]
                 << " m, so material would leave the domain before it reached the outlet;"
                    " expected a box that overlaps the domain (or a domain that holds it)";
            throw FatalError(text.str(), b.where);
        }
    }
}

void Outlets::checkClearOf(const ParticleSet& particles, scalar reach) const
{
    // Per box: the wall particles within reach and the material inside
    // (summed over the ranks), and the nearest wall (the least over them).
    std::vector<double> counts(2*boxes_.size(), 0.0);
    std::vector<double> nearest(boxes_.size(), std::numeric_limits<double>::max());
    for (size_t b = 0; b < boxes_.size(); ++b)
    {
        for (size_t i = 0; i < particles.nReal(); ++i)
        {
            const scalar d = boxes_[b].distance(particles.position[i]);
            if (particles.type[i] == material)
            {
                if (d == 0) counts[2*b + 1] += 1;
            }
            else if (d < reach)
            {
                counts[2*b] += 1;
                nearest[b] = std::min(nearest[b], d);
            }
        }
    }
    const Communicator& comm = Communicator::world();
    comm.sum(counts);
    comm.min(nearest);
    const auto metres = [](double x)
    {
        std::ostringstream text;
        text << x << " m";
        return text.str();
    };
    const auto particlesText = [](double n)
    {
        return std::to_string(static_cast<long>(n)) + (n == 1 ? " particle" : " particles");
    };
    for (size_t b = 0; b < boxes_.size(); ++b)
    {
        const Box& box = boxes_[b];
        if (counts[2*b] > 0)
        {
            throw FatalError
            (
                "outlet '" + box.name + "' lies within the kernel's reach (" + metres(reach) + ") of "
              + particlesText(counts[2*b]) + " of a wall, gate or plug (the nearest "
              + metres(nearest[b]) + " away): it would remove material still in the flow along"
                " them; place it at least the kernel's reach away from every wall",
                box.where
            );
        }
        if (counts[2*b + 1] > 0)
        {
            throw FatalError
            (
                "outlet '" + box.name + "' holds " + particlesText(counts[2*b + 1])
              + " of material at the start: an outlet takes the material that leaves the flow,"
                " and must lie outside it",
                box.where
            );
        }
    }
}

bool Outlets::drain(ParticleSet& particles)
{
    std::vector<char> keep(particles.nReal(), 1);
    long removed = 0;
    scalar mass = 0;
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        if (particles.type[i] != material) continue;
        const Vector& x = particles.position[i];
        for (const auto& b : boxes_)
        {
            if ((x.array() >= b.min.array()).all() && (x.array() <= b.max.array()).all())
            {
                keep[i] = 0;
                ++removed;
                mass += particles.mass[i];
                break;
            }
        }
    }
    if (removed > 0) particles.filter(keep);
    // One reduction for both: the count is exact in a double.
    std::vector<double> sums{static_cast<double>(removed), mass};
    Communicator::world().sum(sums);
    count_ += static_cast<long>(sums[0]);
    mass_ += sums[1];
    return sums[0] > 0;
}

std::map<std::string, double> Outlets::state() const
{
    return {{massKey, mass_}, {countKey, static_cast<double>(count_)}};
}

void Outlets::restore(const TimeDirectory& start)
{
    const auto mass = start.state.find(massKey);
    mass_ = mass == start.state.end() ? 0 : mass->second;
    if (!(mass_ >= 0))
    {
        throw FatalError
        (
            "expected the mass removed by the outlets, zero or more, found " + dictionaryText::numberText(mass_),
            start.whereState(massKey)
        );
    }
    count_ = start.stateCount(countKey, "the number of particles removed by the outlets", 1e15)
        .value_or(0);
}

} // namespace gsph
