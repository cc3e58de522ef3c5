#include "neighbours/Halo.H"

#include "core/FatalError.H"

#include <cmath>
#include <string>
#include <vector>

namespace gsph
{

void Halo::setPeriodic(int d, scalar lo, scalar hi, const std::string& where)
{
    if (!(hi > lo))
    {
        throw FatalError
        (
            "periodic direction " + std::to_string(d) + " needs max > min, found ["
          + std::to_string(lo) + ", " + std::to_string(hi) + "]"
        );
    }
    if (side_[d] != 0)
    {
        throw FatalError("direction " + std::to_string(d) + " cannot be both periodic and a symmetry plane's");
    }
    periodic_[d] = true;
    lo_[d] = lo;
    hi_[d] = hi;
    where_[d] = where;
}

void Halo::setSymmetryPlane(int d, scalar plane, int side)
{
    if (side != 1 && side != -1)
    {
        throw FatalError("the side of a symmetry plane is +1 or -1, found " + std::to_string(side));
    }
    if (periodic_[d])
    {
        throw FatalError("direction " + std::to_string(d) + " cannot be both periodic and a symmetry plane's");
    }
    side_[d] = side;
    plane_[d] = plane;
}

bool Halo::any() const
{
    for (int d = 0; d < dim; ++d)
    {
        if (periodic_[d] || side_[d] != 0) return true;
    }
    return false;
}

void Halo::wrap(ParticleSet& particles) const
{
    for (int d = 0; d < dim; ++d)
    {
        if (periodic_[d])
        {
            const scalar length = hi_[d] - lo_[d];
            for (size_t i = 0; i < particles.nReal(); ++i)
            {
                scalar& x = particles.position[i][d];
                if (x < lo_[d] || x >= hi_[d])
                {
                    x -= std::floor((x - lo_[d])/length)*length;
                    if (x >= hi_[d]) x -= length;
                }
            }
        }
        if (side_[d] != 0)
        {
            // A particle across the plane is replaced by its mirror image,
            // which is where the symmetric flow has it.
            Vector signs = Vector::Ones();
            signs[d] = -1;
            Vector offset = Vector::Zero();
            offset[d] = 2*plane_[d];
            for (size_t i = 0; i < particles.nReal(); ++i)
            {
                if ((particles.position[i][d] - plane_[d])*side_[d] < 0) particles.mapReal(i, signs, offset);
            }
        }
    }
}

void Halo::build(ParticleSet& particles, scalar width, const Decomposition* decomposition) const
{
    for (int d = 0; d < dim; ++d)
    {
        if (periodic_[d] && hi_[d] - lo_[d] < 2*width)
        {
            throw FatalError
            (
                "periodic direction " + std::to_string(d) + " is " + std::to_string(hi_[d] - lo_[d])
              + " long, less than twice the neighbour search width " + std::to_string(width)
              + "; make the periodic box longer",
                where_[d]
            );
        }
    }
    particles.clearHalo();
    const size_t n = particles.nReal();
    // Each copy is (reflection signs, shift); one per combination of the
    // directions in which the particle is near a side: faces, edges, corners.
    struct Map
    {
        //- The diagonal of the reflection S (+1 or -1 per direction).
        Vector signs;
        //- The shift b.
        Vector offset;
    };
    std::vector<Map> maps;
    const Communicator& comm = Communicator::world();
    const int me = comm.rank();
    std::vector<std::vector<ProcessorHalo::Copy>> outgoing(static_cast<size_t>(decomposition ? comm.size() : 0));
    std::vector<int> near;
    for (size_t i = 0; i < n; ++i)
    {
        maps.assign(1, Map{Vector::Ones(), Vector::Zero()});
        for (int d = 0; d < dim; ++d)
        {
            const scalar x = particles.position[i][d];
            scalar sign = 1;
            scalar offset = 0;
            if (periodic_[d])
            {
                const scalar length = hi_[d] - lo_[d];
                if (x < lo_[d] + width) offset = length;
                else if (x >= hi_[d] - width) offset = -length;
                else continue;
            }
            else if (side_[d] != 0 && std::abs(x - plane_[d]) < width)
            {
                sign = -1;
                offset = 2*plane_[d];
            }
            else continue;
            const size_t existing = maps.size();
            for (size_t k = 0; k < existing; ++k)
            {
                Map m = maps[k];
                m.signs[d] = sign;
                m.offset[d] = offset;
                maps.push_back(m);
            }
        }
        if (!decomposition)
        {
            for (size_t k = 1; k < maps.size(); ++k)
            {
                particles.appendHalo(static_cast<int>(i), maps[k].signs, maps[k].offset);
            }
            continue;
        }
        // Each image goes to the ranks it comes near: this one (but for the
        // particle itself) as a local copy, the others as processor copies.
        for (size_t k = 0; k < maps.size(); ++k)
        {
            const Vector image = maps[k].signs.cwiseProduct(particles.position[i]) + maps[k].offset;
            decomposition->ranksNear(image, width, near);
            for (const int r : near)
            {
                if (r == me)
                {
                    if (k > 0) particles.appendHalo(static_cast<int>(i), maps[k].signs, maps[k].offset);
                }
                else outgoing[r].push_back({static_cast<int>(i), maps[k].signs, maps[k].offset});
            }
        }
    }
    if (decomposition) particles.setProcessorHalo(ProcessorHalo(std::move(outgoing), comm));
}

} // namespace gsph
