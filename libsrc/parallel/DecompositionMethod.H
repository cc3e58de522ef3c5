#pragma once
// How a domain is cut into subdomains (system/decomposeParDict, key 'method',
// coefficients in '<method>Coeffs'): each method says along which axis a
// region is cut in two; Decomposition places the cut at the weighted median.
// Methods join a selection table from their own files.

#include "core/Dimension.H"
#include "core/RunTimeSelectionTable.H"

#include <memory>
#include <string>

namespace gsph
{

class Dictionary;

//- Base of the decomposition methods.
class DecompositionMethod
{
public:
    //- The selection table, built from the method's coefficient block.
    using Selector = RunTimeSelectionTable<DecompositionMethod, const Dictionary&>;

    //- Destroyed through a pointer to the base.
    virtual ~DecompositionMethod() = default;

    //- Build the method named by 'method' in decomposeParDict (whose keys it checks).
    static std::unique_ptr<DecompositionMethod> create(const Dictionary& decomposeParDict);

    //- Name of the method.
    virtual std::string name() const = 0;

    //- The axis along which to cut the region whose particles span [lo, hi],
    //- in the domain whose particles span [rootLo, rootHi].
    virtual int axis(const Vector& lo, const Vector& hi, const Vector& rootLo, const Vector& rootHi) const = 0;

    //- The axis along which [lo, hi] is longest.
    static int longestAxis(const Vector& lo, const Vector& hi);
};

} // namespace gsph
