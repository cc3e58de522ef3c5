#include "neighbours/WallNeighbourList.H"

#include "particles/ParticleType.H"

namespace gsph
{

void WallNeighbourList::build(const NeighbourList& list, const int* type, size_t nReal)
{
    // A pair (i, j > i) is a wall's partner when i is the wall, or when j is
    // a real wall; a halo wall copy's source meets i's copy in its own list.
    auto forEachWallPair = [&](auto&& add)
    {
        for (size_t i = 0; i < nReal; ++i)
        {
            const bool wallI = type[i] == boundary;
            const bool materialI = type[i] == material;
            for (const int* k = list.begin(i); k != list.end(i); ++k)
            {
                const int j = *k;
                if (wallI && type[j] == material) add(i, j);
                else if (materialI && static_cast<size_t>(j) < nReal && type[j] == boundary) add(j, i);
            }
        }
    };
    offsets_.assign(nReal + 1, 0);
    forEachWallPair([&](size_t wall, int) { ++offsets_[wall + 1]; });
    for (size_t i = 0; i < nReal; ++i) offsets_[i + 1] += offsets_[i];
    partners_.resize(offsets_[nReal]);
    cursor_.assign(offsets_.begin(), offsets_.end() - 1);
    forEachWallPair([&](size_t wall, int partner) { partners_[cursor_[wall]++] = partner; });
}

} // namespace gsph
