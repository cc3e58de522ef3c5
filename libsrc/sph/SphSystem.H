#pragma once
// The SPH system of one case: particles, neighbours and models, and the rates
// of change of density and velocity (method.md eqs 5-6) that an integrator
// advances. Models are chosen once; the pair loop is compiled for the chosen
// terms only, so a term that is off costs nothing.

#include "boundaries/BoundaryConditions.H"
#include "core/Profiler.H"
#include "equationOfState/TaitEquationOfState.H"
#include "kernels/Kernel.H"
#include "kernels/KernelTable.H"
#include "neighbours/CellList.H"
#include "neighbours/NeighbourList.H"
#include "neighbours/WallNeighbourList.H"
#include "particles/ParticleSet.H"
#include "rheology/Rheology.H"
#include "sph/SphSchemes.H"
#include "sph/TimeStepLimits.H"
#include "stressTreatment/StressTreatment.H"

#include <memory>
#include <vector>

namespace gsph
{

//- Particles, models and rates of one SPH case.
class SphSystem
{
public:
    //- Assemble from the particles, the scheme and the models (rheology may be null).
    SphSystem
    (
        ParticleSet particles,
        const SphSchemes& schemes,
        scalar spacing,
        const TaitEquationOfState& eos,
        const Vector& gravity,
        std::unique_ptr<Rheology> rheology,
        std::unique_ptr<StressTreatment> treatment,
        BoundaryConditions boundaries
    );

    //- The particles.
    ParticleSet& particles() { return particles_; }

    //- The particles (read only).
    const ParticleSet& particles() const { return particles_; }

    //- Apply boundary motion and removal at time t; wrap, reorder and rebuild the
    //- neighbour lists if forced, if particles were removed, or if one moved half the skin.
    void prepare(scalar t, bool forceRebuild = false);

    //- Number of neighbour-list rebuilds so far.
    long rebuilds() const { return rebuilds_; }

    //- Refresh halo copies after the real particles moved within a step.
    void refreshHalo() { particles_.updateHalo(); }

    //- Compute the rates at the current state.
    void computeRates();

    //- Density rates of the real particles.
    const std::vector<scalar>& densityRate() const { return densityRate_; }

    //- Accelerations of the real particles (gravity included).
    const std::vector<Vector>& acceleration() const { return acceleration_; }

    //- Step limits at the state of the last computeRates().
    TimeStepLimits limits() const;

    //- Advance the stress treatment's state from its start-of-step value over dt.
    void advanceStress(const std::vector<std::vector<scalar>>& extraAtStart, scalar dt);

    //- Clamp boundary densities from below at rho0 (if the scheme asks for it).
    void clampBoundaryDensity();

    //- Smoothing length.
    scalar h() const { return h_; }

    //- The equation of state.
    const TaitEquationOfState& eos() const { return eos_; }

    //- The boundary conditions.
    const BoundaryConditions& boundaries() const { return boundaries_; }

    //- The rheology (null when there is no viscous term).
    const Rheology* rheology() const { return rheology_.get(); }

    //- The stress treatment (null when there is no stress tensor).
    const StressTreatment* treatment() const { return treatment_.get(); }

    //- Gravity.
    const Vector& gravity() const { return gravity_; }

    //- The derived per-particle fields for output (pressure, speed, strain rate, I, mu, eta).
    FieldData derivedFields() const;

    //- Time spent in each part, for the log's summary.
    Profiler& profiler() { return profiler_; }

    //- Number of listed neighbour pairs (kernel support plus skin).
    size_t pairCount() const { return neighbours_.size(); }

private:
    //- Per-particle pressure, sound speed, P/rho^2 and volume of every particle (halo
    //- included), from its density or, for extrapolated walls, from the material.
    void computePressure();

    //- Wall pressure p_w = sum_f W (p_f + rho_f g.(x_w - x_f)) / sum_f W over the
    //- material neighbours f (Adami et al. 2012; walls move at constant speed),
    //- clipped at 0, with the wall density, sound speed and volume from it.
    void extrapolateWallPressure();

    //- The gradient and Laplacian corrections of each
    //- neighbourhood and the extrapolated wall velocities (halo included).
    void computeViscousGeometry();

    //- True when the geometry pass also sums the velocity gradient (no extrapolated walls).
    bool gradientInGeometryPass() const;

    //- The stress tensor: velocity gradient (its own pass with extrapolated
    //- walls), then viscosity and stress.
    void computeStress();

    //- The stress of the treatment at this stage, divided by rho^2, halo included.
    void computeStressOverRho2();

    //- How the viscous term enters the force pass.
    enum class ViscousPass
    {
        none,           //!< no viscous term
        laminar,        //!< Morris laminar viscosity
        stress          //!< stress tensor from a first pass (computeStress)
    };

    //- Wrap, reorder, rebuild the halo, the cells and the neighbour lists.
    void rebuildNeighbours();

    //- Strain rate, granular pressure and viscosity from the velocity gradient.
    void computeViscosity();

    //- Copy the stress and compact viscosity to the halo.
    void finishStressHalo();

    //- The force pass, compiled for one combination of terms.
    template<bool ArtificialViscosity, SphSchemes::Diffusion Diffusion, ViscousPass Viscous>
    void computeForces();

    //- The inputs of the stress treatment for the real particles.
    StressInputs stressInputs() const;

    //- The particles.
    ParticleSet particles_;
    //- The scheme.
    SphSchemes schemes_;
    //- Smoothing length.
    scalar h_;
    //- The kernel chosen by name.
    std::unique_ptr<Kernel> kernel_;
    //- Its tabulated gradient.
    KernelTable table_;
    //- Width of the neighbour cells (support plus a margin for motion within a step).
    scalar cellSize_;
    //- Equation of state.
    TaitEquationOfState eos_;
    //- Gravity.
    Vector gravity_;
    //- Rheology (null if no viscous term).
    std::unique_ptr<Rheology> rheology_;
    //- Stress treatment (null unless the stress tensor is used).
    std::unique_ptr<StressTreatment> treatment_;
    //- Boundary conditions.
    BoundaryConditions boundaries_;
    //- The cells of the real particles that sort them (kept for their storage).
    CellList sorter_;
    //- The neighbour cells.
    CellList cells_;
    //- The neighbour lists.
    NeighbourList neighbours_;
    //- Material partners of each wall particle (with wallPressure extrapolated).
    WallNeighbourList wallNeighbours_;
    //- Where each slice of the neighbour sort starts (the blocks of the symmetric pair loop).
    std::vector<int> slices_;
    //- Positions of the real particles when the lists were built.
    std::vector<Vector> positionAtBuild_;
    //- Skin of the lists beyond the kernel support.
    scalar skin_;
    //- Number of rebuilds.
    long rebuilds_ = 0;
    //- Time per part of the step.
    Profiler profiler_;

    //- Density rates.
    std::vector<scalar> densityRate_;
    //- Accelerations.
    std::vector<Vector> acceleration_;
    //- Pressure (halo included).
    std::vector<scalar> pressure_;
    //- Sound speed (halo included).
    std::vector<scalar> soundSpeed_;
    //- P / rho^2 (halo included).
    std::vector<scalar> pOverRho2_;
    //- Volume m / rho (halo included).
    std::vector<scalar> volume_;
    //- Largest |h v_ij . r_ij / r_ij^2| of each particle (eq 22).
    std::vector<scalar> muMax_;
    //- Velocity seen by the viscous terms (halo included).
    std::vector<Vector> wallVelocity_;
    //- Moment matrix M of each neighbourhood (real particles; summed pair by pair).
    std::vector<Tensor> momentMatrix_;
    //- Laplacian sum S of each neighbourhood (real particles).
    std::vector<scalar> laplacianSum_;
    //- Kernel-weighted sum of the material velocities next to each wall particle.
    std::vector<Vector> wallSum_;
    //- Sum of those kernel weights.
    std::vector<scalar> wallWeight_;
    //- Kernel-gradient correction M^-1 of each neighbourhood (halo included).
    std::vector<Tensor> gradientCorrection_;
    //- Laplacian normalisation -d/S of each neighbourhood (halo included).
    std::vector<scalar> laplacianCorrection_;
    //- Velocity gradient.
    std::vector<Tensor> velocityGradient_;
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
    //- Stress scratch for the treatment.
    std::vector<Tensor> tau_;
};

} // namespace gsph
