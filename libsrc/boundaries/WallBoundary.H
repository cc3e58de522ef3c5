#pragma once
// What the wall particles present to the material: each wall particle takes
// its pressure, the velocity the viscous terms see and its stress from the
// material next to it (Adami, Hu & Adams 2012), gathered over its list of
// material partners. Wall particles carry no stress of their own: one
// integrated from their one-sided velocity gradient drifts under sustained
// shear (the README's chute table), so the stress they present is the
// Shepard average of the material's.

#include "core/Dimension.H"
#include "kernels/KernelTable.H"
#include "neighbours/WallNeighbourList.H"

#include <vector>

namespace gsph
{

//- The wall particles' pressure, velocity and stress gathered from the material.
class WallBoundary
{
public:
    //- The walls of a system with this kernel and gravity.
    WallBoundary(const KernelTable& table, const Vector& gravity);

    //- Collect each wall particle's material partners from the Verlet lists.
    void build(const NeighbourList& list, const int* type, size_t nReal);

    //- Each real wall particle's material partners (halo copies included).
    const WallNeighbourList& partners() const { return partners_; }

    //- For every real wall particle w: p_w = sum_f W (p_f + rho_f g.(x_w - x_f)) / sum_f W
    //- (walls at rest or moving at constant speed), clipped at 0; 0 out of the material's reach.
    void pressure
    (
        const Vector* x,
        const int* type,
        const scalar* rho,
        const scalar* p,
        size_t nReal,
        scalar* wallPressure
    ) const;

    //- How a wall particle's velocity appears to the viscous terms.
    enum class Seen : char
    {
        own,        //!< its own (prescribed) velocity
        mirrored,   //!< 2 v_w - <v>: the no-slip plane on the wall surface
        mean        //!< <v>: the wall shears nothing (free slip)
    };

    //- For every real wall particle w the velocity the viscous terms see, as seenAs[w]
    //- says, with <v> the Shepard average of its material partners' velocities; its
    //- own velocity out of the material's reach. Other particles see their own.
    void velocity
    (
        const Vector* x,
        const Vector* v,
        const int* type,
        const Seen* seenAs,
        size_t nReal,
        Vector* seen
    ) const;

    //- For every real wall particle w the Shepard averages over its material partners f
    //- of the material's stress tau_f, of the part (tau - eta_c L)_f / rho_f^2 that the
    //- pair loop's stress term carries (taken back to a stress with rho_f^2 and divided
    //- by rho_w^2), and of the compact viscosity eta_c; each stress with the weight of
    //- the material tangential to the wall, rho_f ((x_f - x_w).n) (g_t n^T + n g_t^T)
    //- (n the normal into the material, g_t gravity along the wall), as the pressure
    //- has its hydrostatic term; zero out of the material's reach. Reads the
    //- material's entries of tau, tauOverRho2 and compactViscosity (halo included)
    //- and writes the walls' entries.
    void stress
    (
        const Vector* x,
        const int* type,
        const scalar* rho,
        size_t nReal,
        Tensor* tau,
        Tensor* tauOverRho2,
        scalar* compactViscosity
    ) const;

private:
    //- The kernel.
    const KernelTable& table_;
    //- Gravity.
    Vector gravity_;
    //- Material partners of each wall particle.
    WallNeighbourList partners_;
};

} // namespace gsph
