#include "stressTreatment/StressTreatment.H"

#include "io/Dictionary.H"
#include "rheology/Rheology.H"

#include <cmath>

namespace gsph
{

std::unique_ptr<StressTreatment> StressTreatment::create
(
    const Dictionary& dict,
    const Rheology& rheology,
    scalar rho0,
    scalar c0
)
{
    if (!dict.found("stressTreatment"))
    {
        if (rheology.frictional())
        {
            throw FatalError
            (
                "the frictional rheology '" + rheology.name() + "' needs an explicit "
                "'stressTreatment' (valid choices: " + Selector::joinedNames() + ")",
                dict.fileName()
            );
        }
        return Selector::create
        (
            "stressTreatment", "viscosityCap", dict.fileName(), Dictionary::empty(dict.fileName()), rheology, rho0, c0
        );
    }
    const std::string name = dict.getChoice("stressTreatment", Selector::names());
    auto treatment = Selector::create
    (
        "stressTreatment", name, dict.where("stressTreatment"), dict.modelCoeffs("stressTreatment", name), rheology, rho0, c0
    );
    if (!treatment->boundsViscosity() && !std::isfinite(rheology.viscosity(0, 1, 1)))
    {
        throw FatalError
        (
            "rheology '" + rheology.name() + "' has an unbounded viscosity at rest; "
            "set etaMax in " + name + "Coeffs or choose stressTreatment stressRelaxation",
            dict.where("stressTreatment")
        );
    }
    if (treatment->needsFrictionalRheology() && !rheology.frictional())
    {
        throw FatalError
        (
            "stressTreatment '" + name + "' limits the stress by the yield stress mu p, "
            "which rheology '" + rheology.name() + "' does not have (choose a frictional "
            "rheology, or stressRelaxation)",
            dict.where("stressTreatment")
        );
    }
    return treatment;
}

scalar StressTreatment::compactViscosityFraction(const Dictionary& coeffs)
{
    return coeffs.getOrDefaultBounded<double>("compactViscosityFraction", 0.02, 0.0, 0.2);
}

Tensor StressTreatment::deviatoricStrainRate(const Tensor& L)
{
    Tensor D = L + L.transpose();
    D.diagonal().array() -= D.trace()/dim;
    return D;
}

} // namespace gsph
