#include "neighbours/NeighbourList.H"

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gsph
{

void NeighbourList::build
(
    const CellList& cells,
    const std::vector<Vector>& positions,
    size_t nReal,
    scalar radius
)
{
    const scalar radius2 = radius*radius;
    offsets_.assign(nReal + 1, 0);
    int nThreads = 1;
#ifdef _OPENMP
    nThreads = omp_get_max_threads();
#endif
    // Each thread lists a contiguous block of particles into its own buffer;
    // the buffers are joined in block order, so the lists do not depend on
    // the number of threads.
    // The buffers keep their capacity from one rebuild to the next.
    std::vector<std::vector<int>>& buffers = threadBuffers_;
    buffers.resize(nThreads);
    #pragma omp parallel num_threads(nThreads)
    {
        int thread = 0;
#ifdef _OPENMP
        thread = omp_get_thread_num();
#endif
        std::vector<int>& buffer = buffers[thread];
        buffer.clear();
        #pragma omp for schedule(static)
        for (size_t i = 0; i < nReal; ++i)
        {
            const size_t before = buffer.size();
            const Vector xi = positions[i];
            cells.forEachCandidate(xi, [&](int j)
            {
                if (static_cast<size_t>(j) > i && (xi - positions[j]).squaredNorm() < radius2)
                {
                    buffer.push_back(j);
                }
            });
            offsets_[i + 1] = buffer.size() - before;
        }
    }
    for (size_t i = 0; i < nReal; ++i) offsets_[i + 1] += offsets_[i];
    indices_.resize(offsets_[nReal]);
    size_t at = 0;
    for (const auto& buffer : buffers)
    {
        std::copy(buffer.begin(), buffer.end(), indices_.begin() + at);
        at += buffer.size();
    }
}

} // namespace gsph
