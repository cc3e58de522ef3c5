#pragma once
// Verlet neighbour lists: for every real particle i, the particles j > i
// within the kernel support plus a skin (halo copies included), found once
// through the cell list and reused by every pass of every step until some
// particle has moved half the skin. Each pair of real particles is listed
// once, from its lower index.

#include "core/Dimension.H"
#include "neighbours/CellList.H"

#include <vector>

namespace gsph
{

//- Compressed lists of the later candidate neighbours of the real particles.
class NeighbourList
{
public:
    //- List, for each of the first nReal positions, every later particle within radius (halo included).
    void build
    (
        const CellList& cells,
        const std::vector<Vector>& positions,
        size_t nReal,
        scalar radius
    );

    //- First entry of particle i's list.
    const int* begin(size_t i) const { return indices_.data() + offsets_[i]; }

    //- One past the last entry of particle i's list.
    const int* end(size_t i) const { return indices_.data() + offsets_[i + 1]; }

    //- Total number of listed pairs.
    size_t size() const { return indices_.size(); }

private:
    //- Start of each particle's list in indices_ (one extra entry at the end).
    std::vector<size_t> offsets_;
    //- The neighbour indices, particle by particle, in cell order.
    std::vector<int> indices_;
    //- Each thread's share of the lists while they are built.
    std::vector<std::vector<int>> threadBuffers_;
};

} // namespace gsph
