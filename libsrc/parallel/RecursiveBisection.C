#include "parallel/RecursiveBisection.H"

#include "io/Dictionary.H"

namespace gsph
{

namespace
{
const DecompositionMethod::Selector::Add<RecursiveBisection> addRecursiveBisection("recursiveBisection");
}

RecursiveBisection::RecursiveBisection(const Dictionary& coeffs)
{
    coeffs.checkKeys({});
}

int RecursiveBisection::axis(const Vector& lo, const Vector& hi, const Vector&, const Vector&) const
{
    return longestAxis(lo, hi);
}

} // namespace gsph
