#pragma once
// Explicit viscous stress with eta capped at etaMax, and the matching viscous
// step limit dt <= C_v h^2 rho / eta (C_v = 0.125 by default). The compact
// operator carries the whole viscosity of a Newtonian fluid (constant eta,
// where it is exact), but for a frictional rheology only up to
// compactViscosityFraction rho0 c0 h, as for the carried stresses: eta then
// varies by orders of magnitude between static and flowing zones, and the
// pair mean of the compact operator would carry a static zone's viscosity
// into the flow beside it (the capped collapse ran out 11-16 % too far) and
// drives a particle-scale mode at a chute's base (the chute ran away).

#include "stressTreatment/StressTreatment.H"

#include <algorithm>

namespace gsph
{

//- tau = min(eta, etaMax) gammaDot'.
class ViscosityCap : public StressTreatment
{
public:
    //- Read etaMax (optional for finite rheologies), viscousNumber and, for a
    //- frictional rheology, compactViscosityFraction.
    ViscosityCap(const Dictionary& coeffs, const Rheology& rheology, scalar rho0, scalar c0);

    //- Name of the treatment.
    std::string name() const override { return "viscosityCap"; }

    //- Capped viscous stress.
    void stress
    (
        const ParticleSet& particles,
        const StressInputs& in,
        std::vector<Tensor>& tau
    ) const override;

    //- C_v h^2 min(rho / eta_capped).
    scalar viscousTimeStep(const ParticleSet& particles, const StressInputs& in, scalar h) const override;

    //- min(eta, etaMax, fraction rho0 c0 h): the part of the capped viscosity that the
    //- compact operator carries (all of it for a Newtonian fluid).
    scalar compactViscosity(scalar eta, scalar rhoC0h) const override
    {
        return std::min(std::min(eta, etaMax_), compactFraction_*rhoC0h);
    }

    //- True when a finite cap is set.
    bool boundsViscosity() const override { return etaMax_ < 1e300; }

    //- The cap.
    scalar etaMax() const { return etaMax_; }

private:
    //- Largest viscosity used (Pa s); infinite when no cap is set.
    scalar etaMax_;
    //- Coefficient C_v of the viscous step limit.
    scalar viscousNumber_;
    //- Bound of the compact part in units of rho0 c0 h; infinite for a Newtonian fluid.
    scalar compactFraction_;
};

} // namespace gsph
