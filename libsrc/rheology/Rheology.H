#pragma once
// Base of the rheology models: each gives the effective viscosity from the
// strain-rate magnitude and the (granular) pressure. Selected by name in
// constant/rheologyProperties (`rheology muIRegularised;` + `<name>Coeffs {}`).

#include "core/Dimension.H"
#include "core/RunTimeSelectionTable.H"

#include <memory>
#include <string>

namespace gsph
{

class Dictionary;

//- Effective viscosity eta(|gammaDot|, p) of a material.
class Rheology
{
public:
    //- The selection table of rheologies, built from their coefficient dictionary.
    using Selector = RunTimeSelectionTable<Rheology, const Dictionary&>;

    //- Destroyed through a pointer to the base.
    virtual ~Rheology() = default;

    //- Build the model named by key 'rheology' of dict, from its '<name>Coeffs' block.
    static std::unique_ptr<Rheology> create(const Dictionary& dict);

    //- Name of the model, as selected in the dictionary.
    virtual std::string name() const = 0;

    //- Dynamic viscosity at strain-rate magnitude gammaDot >= 0, pressure p and density rho.
    virtual scalar viscosity(scalar gammaDot, scalar p, scalar rho) const = 0;

    //- True for frictional (yield-stress) models, whose shear stress is bounded by mu p.
    virtual bool frictional() const { return false; }

    //- Friction coefficient mu(I) at (gammaDot, p); 0 for non-frictional models.
    virtual scalar friction(scalar /*gammaDot*/, scalar /*p*/) const { return 0; }

    //- Inertial number I at (gammaDot, p); 0 for non-frictional models.
    virtual scalar inertialNumber(scalar /*gammaDot*/, scalar /*p*/) const { return 0; }

    //- Static friction coefficient mu_s; 0 for non-frictional models.
    virtual scalar staticFriction() const { return 0; }
};

} // namespace gsph
