#include "rheology/MuIRegularised.H"

#include "io/Dictionary.H"

#include <cmath>

namespace gsph
{

namespace
{
const Rheology::Selector::Add<MuIRegularised> addMuIRegularised("muIRegularised");

//- The keys of the muIRegularisedCoeffs block.
std::vector<std::string> regularisedKeys()
{
    std::vector<std::string> keys = FrictionLaw::keys();
    keys.push_back("alphaR");
    return keys;
}
}

MuIRegularised::MuIRegularised(const Dictionary& coeffs)
:
    law_((coeffs.checkKeys(regularisedKeys()), coeffs)),
    alphaR_(coeffs.getBounded<double>("alphaR", 1e-12, 1e6))
{}

scalar MuIRegularised::viscosity(scalar gammaDot, scalar p, scalar /*rho*/) const
{
    const scalar pc = std::max(p, scalar(0));
    return law_.friction(gammaDot, pc)*pc/std::sqrt(gammaDot*gammaDot + alphaR_*alphaR_);
}

} // namespace gsph
