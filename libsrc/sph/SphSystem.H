#pragma once
// The SPH system of one case: particles, neighbours and models, and the rates
// of change of density and velocity (method.md eqs 5-6) that an integrator
// advances, from its passes run in order (pressure, wall velocity,
// neighbourhood geometry, stress, forces, friction bounds). Models are chosen
// once; the force pass is compiled for the chosen terms only, so a term that
// is off costs nothing.

#include "bodyForces/SidewallFriction.H"
#include "boundaries/BoundaryConditions.H"
#include "boundaries/WallBoundary.H"
#include "boundaries/WallLeakCheck.H"
#include "core/Profiler.H"
#include "equationOfState/TaitEquationOfState.H"
#include "kernels/Kernel.H"
#include "kernels/KernelTable.H"
#include "neighbours/NeighbourSearch.H"
#include "parallel/ProcessorDomain.H"
#include "particles/ParticleSet.H"
#include "rheology/Rheology.H"
#include "sph/ForcePass.H"
#include "sph/FrictionBounds.H"
#include "sph/NeighbourhoodGeometry.H"
#include "sph/PressurePass.H"
#include "sph/SphSchemes.H"
#include "sph/StressPass.H"
#include "sph/TimeStepLimits.H"
#include "sph/WallVelocityPass.H"
#include "stressTreatment/StressTreatment.H"

#include <memory>
#include <vector>

namespace gsph
{

//- Particles, models and rates of one SPH case.
class SphSystem
{
public:
    //- Assemble from the particles, the scheme and the models (rheology and the
    //- side walls' friction may be null).
    SphSystem
    (
        ParticleSet particles,
        const SphSchemes& schemes,
        scalar spacing,
        const TaitEquationOfState& eos,
        const Vector& gravity,
        std::unique_ptr<Rheology> rheology,
        std::unique_ptr<StressTreatment> treatment,
        BoundaryConditions boundaries,
        std::unique_ptr<SidewallFriction> sidewalls = nullptr
    );

    //- The particles.
    ParticleSet& particles() { return particles_; }

    //- The particles (read only).
    const ParticleSet& particles() const { return particles_; }

    //- Apply boundary motion and removal at time t; wrap, reorder and rebuild the
    //- neighbour lists if forced, if particles were removed, or if one moved half
    //- the skin (on any rank: collective), first draining the outlets.
    void prepare(scalar t, bool forceRebuild = false);

    //- Run on this rank's subdomain of a decomposed case from now on.
    void decompose(std::unique_ptr<ProcessorDomain> domain) { domain_ = std::move(domain); }

    //- This rank's subdomain (null in a serial run).
    const ProcessorDomain* domain() const { return domain_.get(); }

    //- Number of neighbour-list rebuilds so far.
    long rebuilds() const { return search_.rebuilds(); }

    //- Refresh halo copies after the real particles moved within a step.
    void refreshHalo() { particles_.updateHalo(); }

    //- Compute the rates at the current state.
    void computeRates();

    //- Density rates of the real particles.
    const std::vector<scalar>& densityRate() const { return forces_.densityRate(); }

    //- The material particle of lowest identity that has gone through a wall now
    //- (WallLeakCheck), and the wall's group.
    WallLeakCheck::Through throughWall() const;

    //- The interior wall particles that the through-wall test looks for.
    const WallLeakCheck& leakCheck() const { return leakCheck_; }

    //- Accelerations of the real particles (gravity included).
    const std::vector<Vector>& acceleration() const { return forces_.acceleration(); }

    //- Step limits at the state of the last computeRates(), over all ranks (collective).
    TimeStepLimits limits() const;

    //- Advance the stress treatment's state from its start-of-step value over dt.
    void advanceStress(const std::vector<std::vector<scalar>>& extraAtStart, scalar dt);

    //- The side walls' and coulomb walls' friction bounds at the state of the last computeRates().
    const FrictionBounds& friction() const { return friction_; }

    //- Clamp boundary densities from below at rho0 (if the scheme asks for it).
    void clampBoundaryDensity();

    //- Smoothing length.
    scalar h() const { return h_; }

    //- The kernel's support radius.
    scalar kernelRadius() const { return kernel_->support()*h_; }

    //- The equation of state.
    const TaitEquationOfState& eos() const { return eos_; }

    //- The scheme.
    const SphSchemes& schemes() const { return schemes_; }

    //- The boundary conditions.
    const BoundaryConditions& boundaries() const { return boundaries_; }

    //- The boundary conditions, to restore the outlets' state on a restart.
    BoundaryConditions& boundaries() { return boundaries_; }

    //- The derived per-particle fields for output (pressure, speed, strain rate, I, mu, eta).
    FieldData derivedFields() const;

    //- Time spent in each part, for the log's summary.
    Profiler& profiler() { return profiler_; }

    //- Number of listed neighbour pairs (kernel support plus skin).
    size_t pairCount() const { return search_.list().size(); }

private:
    //- True if a pass gathers into wall particles from their material partners.
    bool needsWallPartners() const;

    //- The gradient and Laplacian corrections of each neighbourhood (halo
    //- included) and, for the stress tensor, the velocity gradient (NeighbourhoodGeometry).
    void computeViscousGeometry();

    //- Wrap, reorder, rebuild the halo, the cells and the neighbour lists.
    void rebuildNeighbours();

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
    //- Equation of state.
    TaitEquationOfState eos_;
    //- Gravity.
    Vector gravity_;
    //- Rheology (null if no viscous term).
    std::unique_ptr<Rheology> rheology_;
    //- Boundary conditions.
    BoundaryConditions boundaries_;
    //- The neighbour search: cells, Verlet lists, halo copies.
    NeighbourSearch search_;
    //- What the wall particles present to the material.
    WallBoundary walls_;
    //- The wall particles behind the walls' surface layers.
    WallLeakCheck leakCheck_;
    //- The wall-velocity pass: the velocity each particle presents to the viscous terms.
    WallVelocityPass wallVelocity_;
    //- The friction pass: the side walls' and coulomb walls' bounds, and the walls' sums.
    FrictionBounds friction_;
    //- The pressure pass: pressure, sound speed, P/rho^2 and volume of every particle.
    PressurePass pressures_;
    //- The stress pass (null unless the stress tensor is used).
    std::unique_ptr<StressPass> stress_;
    //- The force pass: density rates, accelerations and eq 22's term.
    ForcePass forces_;
    //- This rank's subdomain (null in a serial run).
    std::unique_ptr<ProcessorDomain> domain_;
    //- Time per part of the step.
    Profiler profiler_;

    //- The corrections and the velocity gradient of each neighbourhood.
    NeighbourhoodGeometry geometry_;
};

} // namespace gsph
