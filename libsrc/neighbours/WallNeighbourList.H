#pragma once
// For every wall particle, its material partners: the material particles
// (halo copies included) that the Verlet lists pair with it, from either
// side of the pair. Built from the Verlet lists at each rebuild, so a pass
// that only wall particles need (the extrapolated wall pressure) visits the
// wall-material pairs alone, gathering into each wall particle without
// sharing it with another thread.

#include "neighbours/NeighbourList.H"

#include <vector>

namespace gsph
{

//- Compressed lists of the material partners of each real wall particle.
class WallNeighbourList
{
public:
    //- Collect, for each real particle of type boundary, its listed material partners.
    void build(const NeighbourList& list, const int* type, size_t nReal);

    //- First partner of particle w (none unless w is a wall particle).
    const int* begin(size_t w) const { return partners_.data() + offsets_[w]; }

    //- One past the last partner of particle w.
    const int* end(size_t w) const { return partners_.data() + offsets_[w + 1]; }

    //- Total number of wall-material pairs listed.
    size_t size() const { return partners_.size(); }

private:
    //- Start of each particle's partners in partners_ (one extra entry at the end).
    std::vector<size_t> offsets_;
    //- The partner indices, wall particle by wall particle.
    std::vector<int> partners_;
    //- Fill position of each particle's partners while they are built.
    std::vector<size_t> cursor_;
};

} // namespace gsph
