#pragma once
// The numerical scheme of a case (system/sphSchemes): kernel, smoothing
// length, and which pair terms are switched on. A term that is off costs nothing.

#include "core/Dimension.H"

#include <string>

namespace gsph
{

class Dictionary;

//- Choices of system/sphSchemes.
struct SphSchemes
{
    //- Density diffusion (delta-SPH) variants.
    enum class Diffusion { none, molteniColagrossi, fourtakas };
    //- Viscous term: none, Morris laminar (Newtonian), or the stress tensor of eq 6.
    enum class Viscous { none, laminar, stressTensor };

    //- Kernel name.
    std::string kernel = "wendlandC2";
    //- h = hFactor * particle spacing.
    scalar hFactor = 1.3;
    //- Monaghan artificial viscosity on/off.
    bool artificialViscosity = false;
    //- Artificial viscosity alpha.
    scalar alpha = 0;
    //- Density diffusion model.
    Diffusion diffusion = Diffusion::none;
    //- Density diffusion coefficient delta.
    scalar delta = 0;
    //- Viscous term.
    Viscous viscous = Viscous::none;
    //- Viscous terms see wall particles with the extrapolated velocity 2 v_w - <v>
    //- (Adami, Hu & Adams 2012), putting the no-slip plane on the wall surface.
    bool extrapolateWallVelocity = true;
    //- Wall particles' pressure: their own, from their density (dynamic
    //- boundaries), or the material's next to them extrapolated with the
    //- hydrostatic term (Adami, Hu & Adams 2012), which closes the gap that
    //- dynamic boundaries leave between the wall and the material.
    bool extrapolateWallPressure = true;
    //- Correct the kernel gradient of the pressure and stress terms by the
    //- symmetric mean of the neighbourhoods' M^-1 (Bonet & Lok 1999), which
    //- makes them exact for linear fields and keeps momentum conserved.
    bool gradientCorrection = true;
    //- Clamp boundary-particle density at rho0 from below (no wall suction).
    bool clampBoundaryDensity = true;
    //- Wall particles push out a material particle closer than
    //- ForcePass::wallContactFraction of a spacing (README, Method: the walls' contact).
    bool wallContact = true;

    //- Read system/sphSchemes.
    static SphSchemes read(const Dictionary& dict);
};

} // namespace gsph
