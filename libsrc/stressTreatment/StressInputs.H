#pragma once
// What a stress treatment works from: each particle's kinematics and the
// rheology's pressure and viscosity, computed by the stress pass.

#include "core/Dimension.H"

#include <vector>

namespace gsph
{

//- Per-particle kinematics and material state a treatment works from.
struct StressInputs
{
    //- Velocity gradient L_ab = d u_a / d x_b.
    const std::vector<Tensor>& velocityGradient;
    //- Magnitude of the deviatoric strain rate (eq 14).
    const std::vector<scalar>& strainRate;
    //- Granular pressure, clipped at zero.
    const std::vector<scalar>& pressure;
    //- Effective viscosity of the rheology (uncapped).
    const std::vector<scalar>& viscosity;
    //- Number of particles to treat.
    size_t n;
};

} // namespace gsph
