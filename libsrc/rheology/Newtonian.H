#pragma once
// Newtonian fluid: constant kinematic viscosity nu.

#include "rheology/Rheology.H"

namespace gsph
{

//- eta = rho nu.
class Newtonian : public Rheology
{
public:
    //- Read nu from the newtonianCoeffs block.
    explicit Newtonian(const Dictionary& coeffs);

    //- Model name.
    std::string name() const override { return "newtonian"; }

    //- rho nu, whatever the strain rate.
    scalar viscosity(scalar /*gammaDot*/, scalar /*p*/, scalar rho) const override { return rho*nu_; }

    //- Kinematic viscosity.
    scalar nu() const { return nu_; }

private:
    //- Kinematic viscosity (m^2/s).
    scalar nu_;
};

} // namespace gsph
