#pragma once
// The mu(I) friction law shared by the muI models (method.md eqs 11-12;
// Jop, Forterre & Pouliquen 2006; GDR MiDi 2004).

#include "core/Dimension.H"

#include <string>
#include <vector>

namespace gsph
{

class Dictionary;

//- mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I), I = d |gammaDot| / sqrt(p/rho_I).
class FrictionLaw
{
public:
    //- Read d, rhoS, phi, I0, muS|thetaS, mu2|theta2 and inertialNumberDensity.
    explicit FrictionLaw(const Dictionary& coeffs);

    //- The keys this law reads (for misspelling checks of the block).
    static std::vector<std::string> keys();

    //- A friction coefficient given in dict as valueKey (a coefficient) or as angleKey
    //- (an angle in degrees, its tangent), exactly one of the two.
    static scalar readCoefficient(const Dictionary& dict, const std::string& valueKey, const std::string& angleKey);

    //- Inertial number at strain-rate magnitude gammaDot and pressure p (clipped at 0).
    scalar inertialNumber(scalar gammaDot, scalar p) const;

    //- Friction coefficient mu(I) at (gammaDot, p), written so that I = 0 and p = 0 are safe.
    scalar friction(scalar gammaDot, scalar p) const;

    //- Static friction coefficient.
    scalar muS() const { return muS_; }

    //- Limiting friction coefficient.
    scalar mu2() const { return mu2_; }

    //- I_0.
    scalar I0() const { return I0_; }

    //- Grain diameter.
    scalar d() const { return d_; }

    //- Density in the inertial number (rho_s, or phi rho_s for the bulk reading).
    scalar inertialDensity() const { return rhoI_; }

private:
    //- Grain diameter (m).
    scalar d_;
    //- I_0.
    scalar I0_;
    //- Static friction coefficient.
    scalar muS_;
    //- Limiting friction coefficient.
    scalar mu2_;
    //- Density in the inertial number.
    scalar rhoI_;
};

} // namespace gsph
