#pragma once
// The sites of particleGen's square lattice: lo + (index + 1/2) dx in a box
// [lo, hi) (or a spacing of its own along each axis), the whole number of particles that fills a box exactly, and the
// lattice's vertical axis.

#include "preProcessing/AxisBox.H"

#include <array>
#include <functional>

namespace gsph
{

namespace latticeSites
{

//- The vertical axis, the last (gravity acts along its negative direction in the lattice frame).
inline constexpr int vertical = dim - 1;

//- Number of lattice sites of spacing dx in [lo, hi).
int sites(scalar lo, scalar hi, scalar dx);

//- The number of particles along each axis that fits box on a lattice near
//- the spacing dx: the nearest whole number to length/dx, at least one.
Vector fittedCounts(const AxisBox& box, scalar dx);

//- Call visit(x, index) at each site lo + (index + 1/2) dx of the box [lo, hi), the first axis fastest.
void forEachSite
(
    const Vector& lo,
    const Vector& hi,
    scalar dx,
    const std::function<void(const Vector&, const std::array<int, dim>&)>& visit
);

//- Call visit(x, index) at each site lo + (index + 1/2) spacing (each axis its own) of [lo, hi).
void forEachSite
(
    const Vector& lo,
    const Vector& hi,
    const Vector& spacing,
    const std::function<void(const Vector&, const std::array<int, dim>&)>& visit
);

} // namespace latticeSites

} // namespace gsph
