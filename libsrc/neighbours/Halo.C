#include "neighbours/PeriodicHalo.H"

#include "core/FatalError.H"

#include <cmath>
#include <string>
#include <vector>

namespace gsph
{

void PeriodicHalo::setPeriodic(int d, scalar lo, scalar hi)
{
    if (!(hi > lo))
    {
        throw FatalError
        (
            "periodic direction " + std::to_string(d) + " needs max > min, found ["
          + std::to_string(lo) + ", " + std::to_string(hi) + "]"
        );
    }
    periodic_[d] = true;
    lo_[d] = lo;
    hi_[d] = hi;
}

bool PeriodicHalo::any() const
{
    for (int d = 0; d < dim; ++d)
    {
        if (periodic_[d]) return true;
    }
    return false;
}

void PeriodicHalo::wrap(ParticleSet& particles) const
{
    for (int d = 0; d < dim; ++d)
    {
        if (!periodic_[d]) continue;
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
}

void PeriodicHalo::build(ParticleSet& particles, scalar width) const
{
    for (int d = 0; d < dim; ++d)
    {
        if (periodic_[d] && hi_[d] - lo_[d] < 2*width)
        {
            throw FatalError
            (
                "periodic direction " + std::to_string(d) + " is " + std::to_string(hi_[d] - lo_[d])
              + " long, less than twice the neighbour search width " + std::to_string(width)
              + "; make the periodic box longer"
            );
        }
    }
    particles.clearHalo();
    const size_t n = particles.nReal();
    for (size_t i = 0; i < n; ++i)
    {
        // Every combination of shifts (-L, 0, +L) in the periodic directions
        // that puts a copy within width of the box: faces, edges and corners.
        std::vector<Vector> shifts{Vector::Zero()};
        for (int d = 0; d < dim; ++d)
        {
            if (!periodic_[d]) continue;
            const scalar length = hi_[d] - lo_[d];
            const scalar x = particles.position[i][d];
            scalar shift = 0;
            if (x < lo_[d] + width) shift = length;
            else if (x >= hi_[d] - width) shift = -length;
            if (shift == 0) continue;
            const size_t existing = shifts.size();
            for (size_t k = 0; k < existing; ++k)
            {
                Vector s = shifts[k];
                s[d] = shift;
                shifts.push_back(s);
            }
        }
        for (size_t k = 1; k < shifts.size(); ++k)
        {
            particles.appendHalo(static_cast<int>(i), shifts[k]);
        }
    }
}

} // namespace gsph
