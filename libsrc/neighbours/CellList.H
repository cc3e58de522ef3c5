#pragma once
// Cell-linked list: particles binned into square cells at least as wide as the
// kernel support, so every neighbour of a particle lies in the adjacent cells.
// Cells are numbered with the axis of most cells varying slowest, so the
// slices across it are many and thin: they are the blocks of the symmetric
// pair loop.

#include "core/Dimension.H"

#include <algorithm>
#include <array>
#include <vector>

namespace gsph
{

//- Uniform grid of cells over the bounding box of the particles.
class CellList
{
public:
    //- Bin the first n positions into cells of the given width.
    void build(const std::vector<Vector>& positions, size_t n, scalar cellSize);

    //- Call visit(j) for every particle j in the cells adjacent to x (itself included).
    template<class Visitor>
    void forEachCandidate(const Vector& x, Visitor&& visit) const
    {
        const Cell c = cellOf(x);
        const int fast = axes_[0];
        const int first = std::max(c[fast] - 1, 0);
        const int last = std::min(c[fast] + 1, count_[fast] - 1);
        const int a1 = axes_[dim - 1];
        for (int k1 = std::max(c[a1] - 1, 0); k1 <= std::min(c[a1] + 1, count_[a1] - 1); ++k1)
        {
            if constexpr (dim == 2)
            {
                const int row = stride_[a1]*k1;
                visitRow(first + row, last + row, visit);
            }
            else
            {
                const int a2 = axes_[1];
                for (int k2 = std::max(c[a2] - 1, 0); k2 <= std::min(c[a2] + 1, count_[a2] - 1); ++k2)
                {
                    const int row = stride_[a1]*k1 + stride_[a2]*k2;
                    visitRow(first + row, last + row, visit);
                }
            }
        }
    }

    //- Offsets into the sorted order where each slice of cells along the
    //- slowest axis (the one with most cells) starts, one extra entry at the end.
    std::vector<int> sliceStarts() const;

    //- The particles sorted by cell (stable): the order that gives memory locality.
    const std::vector<int>& sorted() const { return sorted_; }

    //- Number of cells.
    size_t nCells() const { return cellStart_.empty() ? 0 : cellStart_.size() - 1; }

private:
    //- Integer cell coordinates.
    using Cell = std::array<int, dim>;

    //- Cell coordinates of x, clamped to the grid.
    Cell cellOf(const Vector& x) const
    {
        Cell c;
        for (int d = 0; d < dim; ++d)
        {
            const int k = static_cast<int>((x[d] - origin_[d])*inverseSize_);
            c[d] = std::min(std::max(k, 0), count_[d] - 1);
        }
        return c;
    }

    //- Visit every particle of the contiguous cells first..last.
    template<class Visitor>
    void visitRow(int first, int last, Visitor& visit) const
    {
        const int end = cellStart_[last + 1];
        for (int k = cellStart_[first]; k < end; ++k) visit(sorted_[k]);
    }

    //- Set the grid over the bounding box of the first n positions.
    void makeGrid(const std::vector<Vector>& positions, size_t n, scalar cellSize);

    //- Linear index of the cell holding x.
    int linearCell(const Vector& x) const;

    //- Lower corner of the grid.
    Vector origin_ = Vector::Zero();
    //- One over the cell width.
    scalar inverseSize_ = 1;
    //- Number of cells in each direction.
    std::array<int, dim> count_{};
    //- The axes from fastest to slowest varying in the cell index (fewest cells first).
    std::array<int, dim> axes_{};
    //- Step of the cell index along each axis.
    std::array<int, dim> stride_{};
    //- Offset of each cell's first particle in sorted_ (one extra entry at the end).
    std::vector<int> cellStart_;
    //- Particle indices sorted by cell.
    std::vector<int> sorted_;
    //- Cell of each particle (scratch of build, kept for its storage).
    std::vector<int> cellOfParticle_;
    //- Next free place of each cell in sorted_ (scratch of build).
    std::vector<int> fill_;
};

} // namespace gsph
