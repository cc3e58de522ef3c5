#include "parallel/Slabs.H"

#include "io/Dictionary.H"

namespace gsph
{

namespace
{
const DecompositionMethod::Selector::Add<Slabs> addSlabs("slabs");
}

Slabs::Slabs(const Dictionary& coeffs)
{
    coeffs.checkKeys({"axis"});
    std::vector<std::string> names{"longest", "x", "y"};
    if (dim == 3) names.push_back("z");
    const std::string name = coeffs.getChoiceOrDefault("axis", std::string("longest"), names);
    axis_ = name == "longest" ? -1 : name[0] - 'x';
}

int Slabs::axis(const Vector&, const Vector&, const Vector& rootLo, const Vector& rootHi) const
{
    return axis_ >= 0 ? axis_ : longestAxis(rootLo, rootHi);
}

} // namespace gsph
