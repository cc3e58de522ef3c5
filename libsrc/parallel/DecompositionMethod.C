#include "parallel/DecompositionMethod.H"

#include "io/Dictionary.H"

namespace gsph
{

std::unique_ptr<DecompositionMethod> DecompositionMethod::create(const Dictionary& dict)
{
    std::vector<std::string> keys{"numberOfSubdomains", "method", "maxImbalance", "weights"};
    for (const auto& method : Selector::names()) keys.push_back(method + "Coeffs");
    dict.checkKeys(keys);
    const std::string name = dict.getChoice("method", Selector::names());
    const std::string coeffs = name + "Coeffs";
    const Dictionary& sub = dict.isDict(coeffs) ? dict.subDict(coeffs) : Dictionary::empty(dict.fileName());
    return Selector::create("decomposition method", name, dict.where("method"), sub);
}

int DecompositionMethod::longestAxis(const Vector& lo, const Vector& hi)
{
    int best = 0;
    for (int d = 1; d < dim; ++d)
    {
        if (hi[d] - lo[d] > hi[best] - lo[best]) best = d;
    }
    return best;
}

} // namespace gsph
