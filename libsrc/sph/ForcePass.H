#pragma once
// The force pass of a step (method.md eqs 5-6): one visit of every listed pair
// gives each real particle its density rate (continuity and density diffusion)
// and its acceleration (pressure, the stress tensor and its compact part or the
// laminar viscosity, artificial viscosity, gravity), and its largest
// h |v_ij . r_ij| / r_ij^2 (eq 22) for the step; with the walls' contact, a wall
// particle closer to a material particle than wallContactFraction of a spacing
// pushes it out (where the pressure is too low to hold it, at a free surface);
// with coulomb walls it also sums what FrictionBounds needs. The pair loop is
// compiled once per combination of the terms the scheme switches on: a term that
// is off costs nothing (the contact, off, one distance test per material-wall pair).

#include "core/Dimension.H"
#include "equationOfState/TaitEquationOfState.H"
#include "sph/SphSchemes.H"

#include <vector>

namespace gsph
{

class FrictionBounds;
class KernelTable;
class NeighbourSearch;
class NeighbourhoodGeometry;
class ParticleSet;
class PressurePass;
class StressPass;

//- Density rates, accelerations and eq 22's velocity term of the real particles.
class ForcePass
{
public:
    //- The pass of a scheme at smoothing length h; laminarEta is the dynamic
    //- viscosity of viscousTerm laminar (unused otherwise).
    ForcePass
    (
        const SphSchemes& schemes,
        const TaitEquationOfState& eos,
        const Vector& gravity,
        scalar h,
        scalar laminarEta
    );

    //- What the pass reads: the state of the step's earlier passes.
    struct Inputs
    {
        //- The particles (halo included).
        const ParticleSet& particles;
        //- The neighbour lists and their slices.
        const NeighbourSearch& search;
        //- The kernel's tabulated gradient.
        const KernelTable& table;
        //- Pressure, sound speed, P/rho^2 and volume.
        const PressurePass& pressures;
        //- The velocity each particle presents to the viscous terms (halo included).
        const std::vector<Vector>& wallVelocity;
        //- The neighbourhoods' corrections.
        const NeighbourhoodGeometry& geometry;
        //- The stress pass (null unless the scheme uses the stress tensor).
        const StressPass* stress;
    };

    //- Density rates, accelerations (gravity included, zero for walls) and eq
    //- 22's term of the real particles; with coulombWalls, the walls' sums and bounds in friction.
    void compute(const Inputs& in, FrictionBounds& friction, bool coulombWalls);

    //- Density rates of the real particles.
    const std::vector<scalar>& densityRate() const { return densityRate_; }

    //- Accelerations of the real particles (gravity included).
    const std::vector<Vector>& acceleration() const { return acceleration_; }

    //- Largest |h v_ij . r_ij / r_ij^2| of each real particle (eq 22).
    const std::vector<scalar>& muMax() const { return muMax_; }

    //- Distance, in spacings, below which a wall particle pushes a material particle out:
    //- below the closest approach of the material to a wall at rest (about a spacing),
    //- above the dx/sqrt(2) from two wall particles of a particle in the gap between
    //- them on the wall's surface in 2D (in 3D the hollow between four is sqrt(3)/2 dx
    //- from them, so the push starts 0.25 dx inside the surface).
    static constexpr scalar wallContactFraction = 0.75;

private:
    //- How the viscous term enters the pair loop.
    enum class ViscousPass
    {
        none,           //!< no viscous term
        laminar,        //!< Morris laminar viscosity
        stress          //!< stress tensor from the stress pass, with its compact part
    };

    //- The pair loop, compiled for one combination of terms.
    template<bool ArtificialViscosity, SphSchemes::Diffusion Diffusion, ViscousPass Viscous, bool CoulombWalls>
    void run(const Inputs& in, FrictionBounds& friction);

    //- The scheme.
    SphSchemes schemes_;
    //- Equation of state.
    TaitEquationOfState eos_;
    //- Gravity.
    Vector gravity_;
    //- Smoothing length.
    scalar h_;
    //- Dynamic viscosity of viscousTerm laminar.
    scalar laminarEta_;
    //- Density rates.
    std::vector<scalar> densityRate_;
    //- Accelerations.
    std::vector<Vector> acceleration_;
    //- Largest |h v_ij . r_ij / r_ij^2| of each particle (eq 22).
    std::vector<scalar> muMax_;
};

} // namespace gsph
