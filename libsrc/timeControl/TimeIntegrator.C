#include "timeControl/TimeIntegrator.H"

#include "io/Dictionary.H"

namespace gsph
{

std::unique_ptr<TimeIntegrator> TimeIntegrator::create(const Dictionary& sphSchemes)
{
    const std::string name = sphSchemes.getChoiceOrDefault
    (
        "timeScheme", std::string("predictorCorrector"), Selector::names()
    );
    const std::string coeffs = name + "Coeffs";
    const Dictionary& dict = sphSchemes.isDict(coeffs)
        ? sphSchemes.subDict(coeffs) : Dictionary::empty(sphSchemes.fileName());
    return Selector::create("timeScheme", name, sphSchemes.where("timeScheme"), dict);
}

} // namespace gsph
