#include "rheology/FrictionLaw.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"

#include <cmath>
#include <limits>

namespace gsph
{

namespace
{

//- The density in the inertial number: the grains' rhoS, or the bulk's phi rhoS (inertialNumberDensity).
scalar readInertialDensity(const Dictionary& coeffs)
{
    const scalar rhoS = coeffs.getBounded<double>("rhoS", 1e-6, 1e6);
    const scalar phi = coeffs.getOrDefaultBounded<double>("phi", 1.0, 1e-3, 1.0);
    return coeffs.getChoice("inertialNumberDensity", {"grain", "bulk"}) == "grain" ? rhoS : phi*rhoS;
}

} // namespace

scalar FrictionLaw::readCoefficient
(
    const Dictionary& dict,
    const std::string& valueKey,
    const std::string& angleKey
)
{
    const bool value = dict.found(valueKey);
    const bool angle = dict.found(angleKey);
    if (value == angle)
    {
        throw FatalError
        (
            "give exactly one of '" + valueKey + "' (a coefficient) or '" + angleKey
          + "' (an angle in degrees)",
            // Both given: where the second is; neither: the block that needs one.
            dict.where(value && dict.lineOf(angleKey) > dict.lineOf(valueKey) ? angleKey : valueKey)
        );
    }
    if (value) return dict.getBounded<double>(valueKey, 0.0, 10.0);
    return std::tan(dict.getBounded<double>(angleKey, 0.0, 89.0)*M_PI/180);
}

std::vector<std::string> FrictionLaw::keys()
{
    return {"d", "rhoS", "phi", "I0", "muS", "thetaS", "mu2", "theta2", "inertialNumberDensity"};
}

FrictionLaw::FrictionLaw(const Dictionary& coeffs)
:
    d_(coeffs.getBounded<double>("d", 1e-9, 1.0)),
    I0_(coeffs.getBounded<double>("I0", 1e-9, 1e3)),
    muS_(readCoefficient(coeffs, "muS", "thetaS")),
    mu2_(readCoefficient(coeffs, "mu2", "theta2")),
    rhoI_(readInertialDensity(coeffs))
{
    if (!(mu2_ > muS_))
    {
        throw FatalError
        (
            "the mu(I) law needs mu2 > muS; found muS = " + std::to_string(muS_)
          + ", mu2 = " + std::to_string(mu2_),
            coeffs.where(coeffs.found("mu2") ? "mu2" : "theta2")
        );
    }
}

scalar FrictionLaw::inertialNumber(scalar gammaDot, scalar p) const
{
    const scalar pc = std::max(p, scalar(0));
    if (pc <= 0) return gammaDot > 0 ? std::numeric_limits<scalar>::infinity() : 0;
    return d_*gammaDot/std::sqrt(pc/rhoI_);
}

scalar FrictionLaw::friction(scalar gammaDot, scalar p) const
{
    // mu = mu_s + (mu_2 - mu_s) |gd| / (I_0 sqrt(p/rho_I)/d + |gd|), eq 16's bracket:
    // finite for I -> 0 (gd -> 0) and for I -> infinity (p -> 0).
    const scalar pc = std::max(p, scalar(0));
    const scalar denominator = I0_*std::sqrt(pc/rhoI_)/d_ + gammaDot;
    if (denominator <= 0) return muS_;
    return muS_ + (mu2_ - muS_)*gammaDot/denominator;
}

} // namespace gsph
