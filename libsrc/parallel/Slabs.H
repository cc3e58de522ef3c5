#pragma once
// Slabs: every cut normal to one axis (slabsCoeffs { axis x|y|z|longest; },
// longest by default: the longest extent of the whole domain's particles).
// The least communication for a long, thin domain such as a channel.

#include "parallel/DecompositionMethod.H"

namespace gsph
{

//- Subdomains as slabs across one axis.
class Slabs : public DecompositionMethod
{
public:
    //- Read slabsCoeffs.
    explicit Slabs(const Dictionary& coeffs);

    //- "slabs".
    std::string name() const override { return "slabs"; }

    //- The chosen axis, or the domain's longest.
    int axis(const Vector& lo, const Vector& hi, const Vector& rootLo, const Vector& rootHi) const override;

private:
    //- The axis, -1 for the domain's longest.
    int axis_ = -1;
};

} // namespace gsph
