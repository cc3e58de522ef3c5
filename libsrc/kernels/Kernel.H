#pragma once
// Base of the SPH smoothing kernels, selected by name from system/sphSchemes.

#include "core/Dimension.H"
#include "core/RunTimeSelectionTable.H"

#include <memory>
#include <string>

namespace gsph
{

//- A radially symmetric smoothing kernel W(r, h) = norm / h^dim * w(r/h).
class Kernel
{
public:
    //- The selection table of kernels (built without arguments).
    using Selector = RunTimeSelectionTable<Kernel>;

    //- Destroyed through a pointer to the base.
    virtual ~Kernel() = default;

    //- Build the kernel called name; where locates the choice for errors.
    static std::unique_ptr<Kernel> create(const std::string& name, const std::string& where);

    //- Support radius in units of h (W = 0 for r >= support * h).
    virtual scalar support() const = 0;

    //- Dimensionless shape w(q).
    virtual scalar shape(scalar q) const = 0;

    //- Derivative dw/dq of the shape.
    virtual scalar shapeDerivative(scalar q) const = 0;

    //- Normalisation constant of the shape in this build's dimension.
    virtual scalar normalisation() const = 0;

    //- Kernel value W(r, h).
    scalar value(scalar r, scalar h) const;

    //- Radial derivative dW/dr (r, h).
    scalar radialDerivative(scalar r, scalar h) const;

    //- Gradient of W with respect to x_i for the separation rij = x_i - x_j.
    Vector gradient(const Vector& rij, scalar h) const;
};

} // namespace gsph
