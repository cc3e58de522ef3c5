#pragma once
// A cube (a square in 2D) of side^dim material particles on a lattice of
// spacing dx, the corner at the origin, at rest density rho and at rest.

#include "core/Dimension.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

#include <cmath>

namespace gsph
{
namespace test
{

//- side^dim material particles at (k + 1/2) dx along each axis, density rho, mass rho dx^dim, ids 0..n-1.
inline ParticleSet latticeBlock(int side, scalar dx, scalar rho)
{
    const int n = dim == 2 ? side*side : side*side*side;
    ParticleSet p;
    p.resize(n);
    for (int k = 0; k < n; ++k)
    {
        int rest = k;
        for (int d = 0; d < dim; ++d)
        {
            p.position[k][d] = (rest % side + 0.5)*dx;
            rest /= side;
        }
        p.velocity[k] = Vector::Zero();
        p.density[k] = rho;
        p.mass[k] = rho*std::pow(dx, dim);
        p.type[k] = material;
        p.group[k] = 0;
        p.id[k] = k;
    }
    return p;
}

} // namespace test
} // namespace gsph
