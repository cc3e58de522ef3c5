#include "rheology/Rheology.H"

#include "io/Dictionary.H"

namespace gsph
{

std::unique_ptr<Rheology> Rheology::create(const Dictionary& dict)
{
    const std::vector<std::string> valid = Selector::names();
    const std::string name = dict.getChoice("rheology", valid);
    return Selector::create("rheology", name, dict.where("rheology"), dict.modelCoeffs("rheology", name));
}

} // namespace gsph
