#pragma once
// Side walls of constant friction coefficient mu_w (`muW`, or `thetaW` in
// degrees), a distance `width` apart, pressing on the material with its
// granular pressure: the normal stresses of the mu(I) material are taken
// isotropic, as Jop, Forterre & Pouliquen (2005) take them, so the wall's
// normal stress is the pressure p (a Janssen coefficient K would scale it).
// With `limitByMaterialFriction yes` the coefficient is min(mu_w, mu(I)):
// walls rougher than the material (mu_w above its mu(I)) hold the layer
// against them, and the material shears beside it instead, so they take
// the material's shear strength mu(I) p, as a fully rough wall takes the
// material's internal friction in the theory of retaining walls, silos and
// hoppers (Nedderman 1992, Statics and Kinematics of Granular Materials: on
// a wall rougher than the material the slip runs inside the material, and
// the wall friction angle is replaced by the internal one). The
// mu(I) is that of the in-plane strain rate; the shear across the width,
// which the plane model does not resolve, is not in it.

#include "bodyForces/SidewallFriction.H"

namespace gsph
{

//- 2 mu_w p / (rho W), mu_w constant (or bounded by the material's mu(I)).
class CoulombSidewalls : public SidewallFriction
{
public:
    //- Read width, muW or thetaW, and limitByMaterialFriction (default no).
    explicit CoulombSidewalls(const Dictionary& coeffs);

    //- Name of the model.
    std::string name() const override { return "coulomb"; }

    //- 2 mu max(p, 0) / (rho W), mu = mu_w, or min(mu_w, muMaterial) if limited by the material.
    scalar deceleration(scalar p, scalar rho, scalar muMaterial) const override
    {
        if (!(p > 0)) return 0;
        if (limitedByMaterial_ && muMaterial < mu_) return 2*muMaterial/width_*p/rho;
        return twoMuOverW_*p/rho;
    }

    //- True if mu is bounded by the material's mu(I).
    bool limitedByMaterial() const override { return limitedByMaterial_; }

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
    //- Whether mu is bounded by the material's mu(I).
    bool limitedByMaterial_;
};

} // namespace gsph
