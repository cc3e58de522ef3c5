#pragma once
// The pair terms of the SPH equations, each a small inline function the
// neighbour loop calls. Notation: i the particle, j its neighbour,
// r_ij = x_i - x_j, v_ij = v_i - v_j, gradW = grad_i W_ij = F(r^2) r_ij,
// inverseR2 = 1/(r_ij^2 + 0.01 h^2).

#include "core/Dimension.H"

#include <algorithm>
#include <cmath>

namespace gsph
{
namespace pair
{

//- Continuity (eq 5): m_j v_ij . gradW.
inline scalar continuity(scalar mj, const Vector& vij, const Vector& gradW)
{
    return mj*vij.dot(gradW);
}

//- Pressure acceleration (eq 6): -m_j (P_i/rho_i^2 + P_j/rho_j^2) gradW.
inline Vector pressure(scalar mj, scalar pOverRho2i, scalar pOverRho2j, const Vector& gradW)
{
    return -mj*(pOverRho2i + pOverRho2j)*gradW;
}

//- Stress divergence (eq 6): m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . gradW.
inline Vector stress(scalar mj, const Tensor& tauOverRho2i, const Tensor& tauOverRho2j, const Vector& gradW)
{
    return mj*(tauOverRho2i + tauOverRho2j)*gradW;
}

//- The kernel gradient corrected by the mean of the pair's correction matrices: (C_i + C_j)/2 gradW.
inline Vector correctedGradient(const Tensor& Ci, const Tensor& Cj, const Vector& gradW)
{
    return 0.5*(Ci + Cj)*gradW;
}

//- The viscous signal of a pair (eq 22), which bounds the time step: |h v_ij . r_ij|/(r^2 + 0.01 h^2).
inline scalar viscousSignal(scalar h, const Vector& vij, const Vector& rij, scalar inverseR2)
{
    return std::abs(h*vij.dot(rij))*inverseR2;
}

//- The viscosity sum eta_i + eta_j of a pair taken as twice their harmonic mean,
//- 4 eta_i eta_j/(eta_i + eta_j) (0 if both are 0): the smaller viscosity governs
//- a pair across a yield surface.
inline scalar harmonicViscositySum(scalar etaI, scalar etaJ)
{
    return etaI + etaJ > 0 ? 4*etaI*etaJ/(etaI + etaJ) : 0;
}

//- Add the moment matrix contribution -(m_j/rho_j) F r_ij (x) r_ij to M (its inverse is the
//- kernel-gradient correction; Frij = F r_ij = gradW); a rank-one update, no tensor temporary.
inline void addMomentMatrix(Tensor& M, scalar volumej, const Vector& Frij, const Vector& rij)
{
    M.noalias() -= (volumej*Frij)*rij.transpose();
}

//- A pair's term of the Laplacian correction's sum, F r^4/(r^2 + eta^2) (times m_j/rho_j:
//- -dim over the sum is the correction; 1 in a full neighbourhood).
inline scalar laplacianMoment(scalar F, scalar r2, scalar eta2)
{
    return F*r2*r2/(r2 + eta2);
}

//- Add the velocity gradient contribution (m_j/rho_j) (v_j - v_i) (x) gradW to L
//- (a rank-one update column by column: no tensor temporary).
inline void addVelocityGradient(Tensor& L, scalar volumej, const Vector& vij, const Vector& gradW)
{
    L.noalias() -= (volumej*vij)*gradW.transpose();
}

//- Monaghan (1992) artificial viscosity acceleration; zero for receding pairs.
inline Vector artificialViscosity
(
    scalar mj,
    scalar alpha,
    scalar h,
    scalar cMean,
    scalar rhoMean,
    const Vector& vij,
    const Vector& rij,
    scalar inverseR2,
    const Vector& gradW
)
{
    const scalar vr = vij.dot(rij);
    if (vr >= 0) return Vector::Zero();
    const scalar muij = h*vr*inverseR2;
    return mj*alpha*cMean*muij/rhoMean*gradW;
}

//- Morris, Fox & Zhu (1997) laminar viscosity: m_j (eta_i + eta_j)/(rho_i rho_j) (r.gradW)/(r^2+eta^2) v_ij.
inline Vector laminarViscosity
(
    scalar mj,
    scalar etaSum,
    scalar rhoi,
    scalar rhoj,
    const Vector& vij,
    const Vector& rij,
    scalar inverseR2,
    const Vector& gradW
)
{
    return mj*etaSum/(rhoi*rhoj)*rij.dot(gradW)*inverseR2*vij;
}

//- Wall contact: the acceleration k (r0 - r) r_ij/r pushing i out from j while they are
//- closer than r0 (r^2 < r0^2 is the caller's test).
inline Vector wallContact(scalar stiffness, scalar radius, const Vector& rij, scalar r2)
{
    const scalar r = std::sqrt(r2);
    return stiffness*(radius - r)/std::max(r, scalar(1e-12)*radius)*rij;
}

//- Density diffusion (Molteni & Colagrossi 2009): 2 delta h c0 psi (r_ji . gradW)/(r^2+eta^2) m_j/rho_j,
//- psi = rho_j - rho_i, less the hydrostatic part for Fourtakas et al. (2019).
inline scalar densityDiffusion
(
    scalar deltaHc0,
    scalar psi,
    scalar volumej,
    const Vector& rij,
    scalar inverseR2,
    const Vector& gradW
)
{
    return -2*deltaHc0*psi*rij.dot(gradW)*inverseR2*volumej;
}

} // namespace pair
} // namespace gsph
