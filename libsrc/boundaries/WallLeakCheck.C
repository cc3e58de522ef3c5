#include "boundaries/WallLeakCheck.H"

#include "boundaries/BoundaryConditions.H"
#include "core/FatalError.H"

#include "neighbours/NeighbourList.H"
#include "neighbours/NeighbourLoop.H"
#include "neighbours/WallNeighbourList.H"
#include "parallel/Communicator.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

#include <algorithm>
#include <string>

namespace gsph
{

void WallLeakCheck::classify
(
    const ParticleSet& particles,
    const NeighbourList& list,
    const BoundaryConditions& boundaries,
    scalar spacing
)
{
    const size_t nReal = particles.nReal();
    const int* type = particles.type.data();
    const int* group = particles.group.data();
    // Fixed walls are neighbours of each other; a moving group only of itself.
    std::vector<char> fixed(particles.size());
    for (size_t i = 0; i < particles.size(); ++i) fixed[i] = type[i] == boundary && boundaries.isWall(group[i]);
    const auto sameWall = [&](size_t i, size_t j)
    {
        return type[j] == boundary && (group[i] == group[j] || (fixed[i] && fixed[j]));
    };
    // The lattice shell of a wall particle: 3^dim - 1 partners from dx to
    // sqrt(dim) dx; none closer (a finer or irregular wall has no interior).
    int shell = 1;
    for (int d = 0; d < dim; ++d) shell *= 3;
    --shell;
    const scalar outer2 = 1.0201*dim*spacing*spacing;
    const scalar inner2 = 0.9801*spacing*spacing;
    std::vector<int> partners(nReal, 0);
    std::vector<char> tooClose(nReal, 0);
    for (size_t i = 0; i < nReal; ++i)
    {
        if (type[i] != boundary) continue;
        forEachPair(list, particles.position.data(), outer2, i, [&](int j, const Vector&, scalar r2)
        {
            if (!sameWall(i, static_cast<size_t>(j))) return;
            const bool close = r2 < inner2;
            ++partners[i];
            tooClose[i] |= close;
            if (static_cast<size_t>(j) < nReal)
            {
                ++partners[j];
                tooClose[j] |= close;
            }
        });
    }

    long largestId = 0;
    for (size_t i = 0; i < nReal; ++i)
    {
        if (particles.id[i] < 0)
        {
            throw FatalError("particle " + std::to_string(i) + " has the negative identity "
                + std::to_string(particles.id[i]) + " (field id of the start time)");
        }
        largestId = std::max(largestId, static_cast<long>(particles.id[i]));
    }
    const Communicator& comm = Communicator::world();
    largestId = comm.max(largestId);
    std::vector<double> interior(static_cast<size_t>(largestId) + 1, 0.0);
    for (size_t i = 0; i < nReal; ++i)
    {
        if (type[i] == boundary && partners[i] == shell && !tooClose[i]) interior[particles.id[i]] = 1;
    }
    comm.max(interior);

    interior_.assign(interior.size(), 0);
    count_ = 0;
    for (size_t k = 0; k < interior.size(); ++k)
    {
        interior_[k] = interior[k] > 0;
        count_ += interior_[k];
    }
    spacing_ = spacing;
    classified_ = true;
}

void WallLeakCheck::index(const ParticleSet& particles)
{
    interiorIndex_.clear();
    if (count_ == 0) return;
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        if (particles.type[i] == boundary && interior_[particles.id[i]]) interiorIndex_.push_back(static_cast<int>(i));
    }
}

WallLeakCheck::Through WallLeakCheck::find
(
    const ParticleSet& particles,
    const WallNeighbourList& partners
) const
{
    // Serial: a few partners of a tenth of the particles, cheaper than a parallel region.
    Through through;
    const scalar radius2 = radiusFraction*radiusFraction*spacing_*spacing_;
    const int* id = particles.id.data();
    for (const int w : interiorIndex_)
    {
        forEachPair(partners, particles.position.data(), radius2, w, [&](int f, const Vector&, scalar)
        {
            if (through.particle < 0 || id[f] < id[through.particle]) through = {f, particles.group[w]};
        });
    }
    return through;
}

} // namespace gsph
