#include "preProcessing/LatticeSites.H"

#include <algorithm>
#include <cmath>

namespace gsph
{

namespace latticeSites
{

int sites(scalar lo, scalar hi, scalar dx)
{
    return static_cast<int>(std::floor((hi - lo)/dx + 1e-9));
}

Vector fittedCounts(const AxisBox& box, scalar dx)
{
    Vector counts;
    for (int d = 0; d < dim; ++d) counts[d] = std::max(1.0, std::round((box.max[d] - box.min[d])/dx));
    return counts;
}

void forEachSite
(
    const Vector& lo,
    const Vector& hi,
    scalar dx,
    const std::function<void(const Vector&, const std::array<int, dim>&)>& visit
)
{
    forEachSite(lo, hi, Vector::Constant(dx), visit);
}

void forEachSite
(
    const Vector& lo,
    const Vector& hi,
    const Vector& spacing,
    const std::function<void(const Vector&, const std::array<int, dim>&)>& visit
)
{
    std::array<int, dim> n{}, index{};
    for (int d = 0; d < dim; ++d)
    {
        n[d] = sites(lo[d], hi[d], spacing[d]);
        if (n[d] <= 0) return;
    }
    while (true)
    {
        Vector x;
        for (int d = 0; d < dim; ++d) x[d] = lo[d] + (index[d] + 0.5)*spacing[d];
        visit(x, index);
        int d = 0;
        while (d < dim && ++index[d] == n[d]) index[d++] = 0;
        if (d == dim) return;
    }
}

} // namespace latticeSites

} // namespace gsph
