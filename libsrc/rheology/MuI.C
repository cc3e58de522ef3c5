#include "rheology/MuI.H"

#include "io/Dictionary.H"

#include <limits>

namespace gsph
{

namespace
{
const Rheology::Selector::Add<MuI> addMuI("muI");
}

MuI::MuI(const Dictionary& coeffs)
:
    law_((coeffs.checkKeys(FrictionLaw::keys()), coeffs))
{}

scalar MuI::viscosity(scalar gammaDot, scalar p, scalar /*rho*/) const
{
    const scalar pc = std::max(p, scalar(0));
    if (pc <= 0) return 0;
    if (gammaDot <= 0) return std::numeric_limits<scalar>::infinity();
    return law_.friction(gammaDot, pc)*pc/gammaDot;
}

} // namespace gsph
