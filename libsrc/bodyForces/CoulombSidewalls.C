#include "bodyForces/CoulombSidewalls.H"

#include "io/Dictionary.H"
#include "rheology/FrictionLaw.H"

namespace gsph
{

namespace
{
const SidewallFriction::Selector::Add<CoulombSidewalls> addCoulombSidewalls("coulomb");
}

CoulombSidewalls::CoulombSidewalls(const Dictionary& coeffs)
:
    width_
    (
        (coeffs.checkKeys({"width", "muW", "thetaW", "limitByMaterialFriction"}),
         coeffs.getBounded<double>("width", 1e-9, 1e6))
    ),
    mu_(FrictionLaw::readCoefficient(coeffs, "muW", "thetaW")),
    twoMuOverW_(2*mu_/width_),
    limitedByMaterial_(coeffs.getOrDefault<bool>("limitByMaterialFriction", false))
{}

} // namespace gsph
