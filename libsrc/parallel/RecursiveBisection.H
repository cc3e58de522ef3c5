#pragma once
// Recursive coordinate bisection: each region is cut across its own longest
// extent, so subdomains stay compact (least halo per particle) as the ranks
// grow; the OpenFOAM and Zoltan 'RCB' method.

#include "parallel/DecompositionMethod.H"

namespace gsph
{

//- Subdomains by recursive coordinate bisection.
class RecursiveBisection : public DecompositionMethod
{
public:
    //- Read recursiveBisectionCoeffs (no keys).
    explicit RecursiveBisection(const Dictionary& coeffs);

    //- "recursiveBisection".
    std::string name() const override { return "recursiveBisection"; }

    //- The region's longest axis.
    int axis(const Vector& lo, const Vector& hi, const Vector& rootLo, const Vector& rootHi) const override;
};

} // namespace gsph
