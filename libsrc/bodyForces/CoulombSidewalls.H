#pragma once
// Side walls of constant friction coefficient mu_w (`muW`, or `thetaW` in
// degrees), a distance `width` apart, pressing on the material with its
// granular pressure: the normal stresses of the mu(I) material are taken
// isotropic, as Jop, Forterre & Pouliquen (2005) take them, so the wall's
// normal stress is the pressure p (a Janssen coefficient K would scale it).

#include "bodyForces/SidewallFriction.H"

namespace gsph
{

//- 2 mu_w p / (rho W), mu_w constant.
class CoulombSidewalls : public SidewallFriction
{
public:
    //- Read width and muW or thetaW.
    explicit CoulombSidewalls(const Dictionary& coeffs);

    //- Name of the model.
    std::string name() const override { return "coulomb"; }

    //- 2 mu_w max(p, 0) / (rho W).
    scalar deceleration(scalar p, scalar rho) const override
    {
        return p > 0 ? twoMuOverW_*p/rho : 0;
    }

    //- Distance between the side walls.
    scalar width() const override { return width_; }

    //- Friction coefficient of the walls.
    scalar mu() const { return mu_; }

private:
    //- Distance between the side walls (m).
    scalar width_;
    //- Friction coefficient of the walls.
    scalar mu_;
    //- 2 mu_w / W.
    scalar twoMuOverW_;
};

} // namespace gsph
