#include "neighbours/CellList.H"

#include "core/FatalError.H"

#include <cmath>
#include <limits>

namespace gsph
{

void CellList::makeGrid(const std::vector<Vector>& positions, size_t n, scalar cellSize)
{
    Vector lo = Vector::Constant(std::numeric_limits<scalar>::max());
    Vector hi = Vector::Constant(std::numeric_limits<scalar>::lowest());
    for (size_t i = 0; i < n; ++i)
    {
        lo = lo.cwiseMin(positions[i]);
        hi = hi.cwiseMax(positions[i]);
    }
    if (n == 0)
    {
        lo.setZero();
        hi.setZero();
    }
    origin_ = lo;
    inverseSize_ = 1/cellSize;
    double cells = 1;
    for (int d = 0; d < dim; ++d)
    {
        const scalar extent = (hi[d] - lo[d])*inverseSize_;
        if (!std::isfinite(extent))
        {
            throw FatalError("particle positions are not finite; cannot build the cell list");
        }
        count_[d] = static_cast<int>(extent) + 1;
        cells *= count_[d];
    }
    for (int d = 0; d < dim; ++d) axes_[d] = d;
    std::stable_sort(axes_.begin(), axes_.end(), [&](int a, int b) { return count_[a] < count_[b]; });
    int stride = 1;
    for (int d = 0; d < dim; ++d)
    {
        stride_[axes_[d]] = stride;
        stride *= count_[axes_[d]];
    }
    if (cells > 2.0e8)
    {
        throw FatalError
        (
            "the particles span " + std::to_string(cells) + " cells of width "
          + std::to_string(cellSize) + "; a particle has probably left the domain"
        );
    }
}

int CellList::linearCell(const Vector& x) const
{
    const Cell c = cellOf(x);
    int index = 0;
    for (int d = 0; d < dim; ++d) index += stride_[d]*c[d];
    return index;
}

void CellList::build(const std::vector<Vector>& positions, size_t n, scalar cellSize)
{
    makeGrid(positions, n, cellSize);
    int cells = 1;
    for (int d = 0; d < dim; ++d) cells *= count_[d];
    cellStart_.assign(cells + 1, 0);
    cellOfParticle_.resize(n);
    for (size_t i = 0; i < n; ++i)
    {
        cellOfParticle_[i] = linearCell(positions[i]);
        ++cellStart_[cellOfParticle_[i] + 1];
    }
    for (int c = 0; c < cells; ++c) cellStart_[c + 1] += cellStart_[c];
    fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
    sorted_.resize(n);
    for (size_t i = 0; i < n; ++i) sorted_[fill_[cellOfParticle_[i]]++] = static_cast<int>(i);
}

std::vector<int> CellList::sliceStarts() const
{
    const int slow = axes_[dim - 1];
    std::vector<int> starts(count_[slow] + 1);
    for (int k = 0; k <= count_[slow]; ++k) starts[k] = cellStart_[k*stride_[slow]];
    return starts;
}

} // namespace gsph
