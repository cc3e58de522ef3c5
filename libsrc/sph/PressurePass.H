#pragma once
// The pressure pass of a step: each particle's pressure, sound speed, P/rho^2
// and volume m/rho (halo included) from its density by the equation of state
// (method.md eq 7) or, for walls whose pressure is extrapolated, from the
// material next to them (WallBoundary::pressure), the wall's density then
// following from that pressure.

#include "core/Dimension.H"
#include "equationOfState/TaitEquationOfState.H"

#include <vector>

namespace gsph
{

class ParticleSet;
class WallBoundary;

//- Pressure, sound speed, P/rho^2 and volume of every particle.
class PressurePass
{
public:
    //- The pass of an equation of state; walls extrapolated from the material if asked.
    PressurePass(const TaitEquationOfState& eos, bool extrapolateWalls);

    //- The four fields of every particle (halo included) at the particles' densities; extrapolated
    //- walls also get their density from the material (halo included).
    void compute(ParticleSet& particles, const WallBoundary& walls);

    //- Pressure (halo included).
    const std::vector<scalar>& pressure() const { return pressure_; }

    //- Sound speed (halo included).
    const std::vector<scalar>& soundSpeed() const { return soundSpeed_; }

    //- P / rho^2 (halo included).
    const std::vector<scalar>& pOverRho2() const { return pOverRho2_; }

    //- Volume m / rho (halo included).
    const std::vector<scalar>& volume() const { return volume_; }

private:
    //- The walls' pressure from the material, with the wall density, sound speed and volume from it.
    void extrapolateWalls(ParticleSet& particles, const WallBoundary& walls);

    //- The equation of state.
    TaitEquationOfState eos_;
    //- True if the walls' pressure is extrapolated from the material.
    bool extrapolateWalls_;
    //- Pressure (halo included).
    std::vector<scalar> pressure_;
    //- Sound speed (halo included).
    std::vector<scalar> soundSpeed_;
    //- P / rho^2 (halo included).
    std::vector<scalar> pOverRho2_;
    //- Volume m / rho (halo included).
    std::vector<scalar> volume_;
};

} // namespace gsph
