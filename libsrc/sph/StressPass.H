#pragma once
// The stress pass of a step (viscousTerm stressTensor): from the corrected
// velocity gradient, each material particle's strain rate, granular pressure
// and viscosity (the rheology, eqs 13-16), the stress of the treatment, and
// what the force pass reads of it: tau/rho^2 and the viscosity of its compact
// (Morris) part, with the walls presenting the material's stress
// (WallBoundary::stress). A case without the stress tensor has no such pass.

#include "core/Dimension.H"
#include "io/FieldData.H"
#include "rheology/Rheology.H"
#include "stressTreatment/StressTreatment.H"

#include <memory>
#include <vector>

namespace gsph
{

class NeighbourhoodGeometry;
class ParticleSet;
class WallBoundary;

//- The stress tensor of each particle and what the force pass reads of it.
class StressPass
{
public:
    //- The pass of the given rheology (owned by the caller, outliving the pass)
    //- and treatment, the compact viscosity bounded by compactLimit = rho0 c0 h;
    //- registers the treatment's carried state on the particles.
    StressPass
    (
        const Rheology& rheology,
        std::unique_ptr<StressTreatment> treatment,
        scalar compactLimit,
        ParticleSet& particles
    );

    //- Strain rate, granular pressure, viscosity and stress of every particle
    //- (halo included) from the pressure and the neighbourhoods' velocity
    //- gradient.
    void compute
    (
        ParticleSet& particles,
        const std::vector<scalar>& pressure,
        const NeighbourhoodGeometry& geometry,
        const WallBoundary& walls
    );

    //- Advance the treatment's carried state from its start-of-step value over dt.
    void advance
    (
        ParticleSet& particles,
        const std::vector<std::vector<scalar>>& extraAtStart,
        const NeighbourhoodGeometry& geometry,
        scalar dt
    ) const;

    //- Largest stable step of the viscous term for smoothing length h.
    scalar viscousTimeStep(const ParticleSet& particles, const NeighbourhoodGeometry& geometry, scalar h) const;

    //- The squared wave speed the treatment adds to the sound speed at density rho.
    scalar extraWaveSpeedSquared(scalar rho) const { return treatment_->extraWaveSpeedSquared(rho); }

    //- tau / rho^2 of each particle (halo included).
    const Tensor* tauOverRho2() const { return tauOverRho2_.data(); }

    //- Viscosity of the compact part of each particle's stress (halo included).
    const scalar* compactViscosity() const { return compactViscosity_.data(); }

    //- Friction coefficient mu(I) of particle i at its strain rate and granular pressure (after compute).
    scalar friction(size_t i) const { return rheology_.friction(strainRate_[i], granularPressure_[i]); }

    //- Add strain rate, viscosity, inertial number and friction of n real particles
    //- to the output fields (nothing before the first compute).
    void addFields(FieldData& fields, size_t n) const;

private:
    //- Strain rate, granular pressure and viscosity from the velocity gradient.
    void computeViscosity(const ParticleSet& particles, const std::vector<scalar>& pressure, const Tensor* L);

    //- The treatment's stress divided by rho^2, halo included; the walls present the material's.
    void computeStressOverRho2
    (
        ParticleSet& particles,
        const NeighbourhoodGeometry& geometry,
        const WallBoundary& walls
    );

    //- The inputs of the treatment for the real particles.
    StressInputs inputs(const NeighbourhoodGeometry& geometry, size_t nReal) const;

    //- The rheology (owned by the system).
    const Rheology& rheology_;
    //- The stress treatment.
    std::unique_ptr<StressTreatment> treatment_;
    //- rho0 c0 h, the scale of the compact viscosity's bound.
    scalar compactLimit_;
    //- Deviatoric strain-rate magnitude.
    std::vector<scalar> strainRate_;
    //- Granular (clipped) pressure.
    std::vector<scalar> granularPressure_;
    //- Effective viscosity.
    std::vector<scalar> viscosity_;
    //- Viscosity of the compact (Morris) part of the stress (halo included).
    std::vector<scalar> compactViscosity_;
    //- tau / rho^2 (halo included).
    std::vector<Tensor> tauOverRho2_;
    //- Stress of the treatment, and the walls' presented stress (halo included).
    std::vector<Tensor> tau_;
};

} // namespace gsph
