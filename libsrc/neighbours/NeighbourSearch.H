#pragma once
// The neighbour search of a particle system, the pass that keeps the Verlet
// lists: at each step it decides, over every rank, whether the lists still
// hold (no particle has moved half the skin since they were built); when
// they do not, it wraps the periodic particles back into the domain,
// migrates each particle to the rank that owns it, sorts the particles by
// cell, makes the halo copies (periodic, mirror and processor, one
// mechanism) and builds the cells and the lists.

#include "core/Dimension.H"
#include "neighbours/CellList.H"
#include "neighbours/Halo.H"
#include "neighbours/NeighbourList.H"
#include "neighbours/SliceSchedule.H"

#include <vector>

namespace gsph
{

class ParticleSet;
class ProcessorDomain;

//- Verlet lists of a particle set, rebuilt when a particle has moved half the skin.
class NeighbourSearch
{
public:
    //- Search within the kernel support radius, the cells and lists reaching skinFraction of it beyond.
    NeighbourSearch(scalar radius, scalar skinFraction);

    //- True if the lists must be rebuilt: forced, never built for these particles, or
    //- a particle has moved half the skin since the last build (on any rank: collective).
    bool rebuildNeeded(const ParticleSet& particles, bool force) const;

    //- Wrap, migrate (with a domain), sort by cell, copy to the halo and list the neighbours.
    void rebuild(ParticleSet& particles, const Halo& halo, ProcessorDomain* domain);

    //- The Verlet lists.
    const NeighbourList& list() const { return list_; }

    //- The slices of the cell sort (the blocks of the symmetric pair loop) and their order.
    const SliceSchedule& slices() const { return slices_; }

    //- Width of the cells: the support and the skin.
    scalar cellSize() const { return cellSize_; }

    //- Number of rebuilds so far.
    long rebuilds() const { return rebuilds_; }

private:
    //- Width of the cells.
    scalar cellSize_;
    //- Skin of the lists beyond the kernel support.
    scalar skin_;
    //- The cells of the real particles that sort them (kept for their storage).
    CellList sorter_;
    //- The cells of every particle, halo included.
    CellList cells_;
    //- The Verlet lists.
    NeighbourList list_;
    //- The slices of the sort and the order each phase runs them.
    SliceSchedule slices_;
    //- Positions of the real particles when the lists were built.
    std::vector<Vector> positionAtBuild_;
    //- Number of rebuilds.
    long rebuilds_ = 0;
};

} // namespace gsph
