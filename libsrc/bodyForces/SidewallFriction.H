#pragma once
// The friction of the two side walls of a narrow channel on the plane flow
// between them (constant/sidewallProperties: `sidewallFriction name;` with
// its `<name>Coeffs` block; absent, or `none`, for plane strain): the
// Coulomb friction of the walls, W apart, on the material between them,
// averaged over the width (Jop, Forterre & Pouliquen 2005, J. Fluid Mech.
// 541; in 2D mu(I) models by Zhou et al. 2017, J. Fluid Mech. 815): per
// unit mass 2 mu_w p_w / (rho W) against the velocity, where p_w is the
// normal stress on the walls. The integrators apply it as a friction that
// stops a particle and never reverses it (CoulombFriction). Walls that grip
// harder than the material shears can be bounded by the material's own
// friction mu(I) (limitedByMaterial).

#include "core/Dimension.H"
#include "core/RunTimeSelectionTable.H"

#include <memory>
#include <string>

namespace gsph
{

class Dictionary;

//- Width-averaged friction of a channel's side walls.
class SidewallFriction
{
public:
    //- The selection table, built from the model's coefficient block.
    using Selector = RunTimeSelectionTable<SidewallFriction, const Dictionary&>;

    //- Destroyed through a pointer to the base.
    virtual ~SidewallFriction() = default;

    //- The model named by 'sidewallFriction' in dict (null for none).
    static std::unique_ptr<SidewallFriction> create(const Dictionary& dict);

    //- Name of the model.
    virtual std::string name() const = 0;

    //- Deceleration bound 2 mu p_w / (rho W) of a particle at granular pressure p
    //- (clipped at zero), density rho and material friction muMaterial = mu(I):
    //- mu is the walls' mu_w, or the smaller of mu_w and muMaterial where limitedByMaterial().
    virtual scalar deceleration(scalar p, scalar rho, scalar muMaterial) const = 0;

    //- True if the bound is the material's friction mu(I) where that is below mu_w
    //- (the caller must then pass each particle's mu(I)).
    virtual bool limitedByMaterial() const = 0;

    //- Distance W between the side walls.
    virtual scalar width() const = 0;
};

} // namespace gsph
