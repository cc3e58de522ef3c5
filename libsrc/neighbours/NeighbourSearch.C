#include "neighbours/NeighbourSearch.H"

#include "parallel/Communicator.H"
#include "parallel/ProcessorDomain.H"
#include "particles/ParticleSet.H"

namespace gsph
{

NeighbourSearch::NeighbourSearch(scalar radius, scalar skinFraction)
:
    cellSize_((1 + skinFraction)*radius),
    skin_(skinFraction*radius)
{}

bool NeighbourSearch::rebuildNeeded(const ParticleSet& particles, bool force) const
{
    bool rebuild = force || positionAtBuild_.size() != particles.nReal();
    if (!rebuild)
    {
        // Lists stay valid while no particle has moved more than half the skin.
        const scalar limit2 = 0.25*skin_*skin_;
        for (size_t i = 0; i < particles.nReal() && !rebuild; ++i)
        {
            rebuild = (particles.position[i] - positionAtBuild_[i]).squaredNorm() > limit2;
        }
    }
    return Communicator::world().any(rebuild);
}

void NeighbourSearch::rebuild(ParticleSet& particles, const Halo& halo, ProcessorDomain* domain)
{
    particles.clearHalo();
    halo.wrap(particles);
    if (domain) domain->distribute(particles);
    sorter_.build(particles.position, particles.nReal(), cellSize_);
    particles.permute(sorter_.sorted());
    if (halo.any() || domain)
    {
        halo.build(particles, cellSize_, domain ? &domain->decomposition() : nullptr);
    }
    cells_.build(particles.position, particles.size(), cellSize_);
    list_.build(cells_, particles.position, particles.nReal(), cellSize_);
    slices_.build(sorter_.sliceStarts(), list_);
    positionAtBuild_.assign(particles.position.begin(), particles.position.begin() + particles.nReal());
    ++rebuilds_;
}

} // namespace gsph
