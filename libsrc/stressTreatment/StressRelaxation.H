#pragma once
// The deviatoric stress as a state variable that relaxes towards the viscous
// stress eta gammaDot' with the Maxwell time eta/G (an elasto-visco-plastic
// regularisation), integrated exactly over the step, with the Jaumann rotation
// and the plastic limit |tau| <= mu(I) p. Where eta is small the stress is the
// mu(I) stress; where eta is enormous the material is an elastic solid of
// shear modulus G, without a viscous step limit. In a static zone of SPH the
// strain-rate magnitude is never zero but the particle noise's (about 0.05 1/s
// in a deposit at rest), so eta = mu p / |gammaDot| stays finite and the
// stress relaxes below the yield limit: the deposit creeps slowly (about
// 1e-3 m/s at 4 mm). elastoPlastic removes that relaxation.

#include "stressTreatment/StressTreatment.H"

#include <algorithm>

namespace gsph
{

//- dtau/dt = G gammaDot' - tau G/eta + W tau - tau W, |tau| <= mu(I) p.
class StressRelaxation : public StressTreatment
{
public:
    //- Read shearModulusFraction (G = fraction rho0 c0^2) and compactViscosityFraction.
    StressRelaxation(const Dictionary& coeffs, const Rheology& rheology, scalar rho0, scalar c0);

    //- Name of the treatment.
    std::string name() const override { return "stressRelaxation"; }

    //- Adds the stress components as particle state.
    void initialise(ParticleSet& particles) const override;

    //- The carried stress.
    void stress
    (
        const ParticleSet& particles,
        const StressInputs& in,
        std::vector<Tensor>& tau
    ) const override;

    //- Relax, rotate and limit the stress from its start-of-step value over dt.
    void advance
    (
        ParticleSet& particles,
        const std::vector<std::vector<scalar>>& extraAtStart,
        const StressInputs& in,
        const Rheology& rheology,
        scalar dt
    ) const override;

    //- Store the presented stress in the wall particle's stress fields.
    void storeWallStress(ParticleSet& particles, const std::vector<Tensor>& tau) const override;

    //- No viscous limit: the relaxation is integrated exactly.
    scalar viscousTimeStep(const ParticleSet& particles, const StressInputs& in, scalar h) const override;

    //- min(eta, fraction rho0 c0 h): the bounded part of the stress that the compact
    //- operator carries (it damps particle-scale shear noise; small, since in
    //- static zones it competes with the carried elastic stress).
    scalar compactViscosity(scalar eta, scalar rhoC0h) const override
    {
        return std::min(eta, compactFraction_*rhoC0h);
    }

    //- The stress is bounded by the plastic limit.
    bool boundsViscosity() const override { return true; }

    //- Shear waves: 4 G / (3 rho).
    scalar extraWaveSpeedSquared(scalar rho) const override { return 4*G_/(3*rho); }

    //- Names of the stored stress components (xx, xy, yy, ...).
    static std::vector<std::string> componentNames();

    //- Shear modulus.
    scalar G() const { return G_; }

protected:
    //- Maxwell relaxation rate of the stress, G/eta (infinite where eta = 0).
    virtual scalar relaxationRate(scalar eta) const;

private:
    //- Shear modulus (Pa).
    scalar G_;
    //- Bound of the compact viscosity as a fraction of rho0 c0 h.
    scalar compactFraction_;
};

} // namespace gsph
