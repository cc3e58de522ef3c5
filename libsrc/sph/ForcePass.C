#include "sph/ForcePass.H"

#include "kernels/KernelTable.H"
#include "neighbours/NeighbourLoop.H"
#include "neighbours/NeighbourSearch.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "sph/FrictionBounds.H"
#include "sph/NeighbourhoodGeometry.H"
#include "sph/PairInteractions.H"
#include "sph/PressurePass.H"
#include "sph/StressPass.H"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace gsph
{

ForcePass::ForcePass
(
    const SphSchemes& schemes,
    const TaitEquationOfState& eos,
    const Vector& gravity,
    scalar h,
    scalar laminarEta
)
:
    schemes_(schemes),
    eos_(eos),
    gravity_(gravity),
    h_(h),
    laminarEta_(laminarEta)
{}

void ForcePass::compute(const Inputs& in, FrictionBounds& friction, bool coulombWalls)
{
    using D = SphSchemes::Diffusion;
    using V = ViscousPass;
    V pass = V::none;
    if (schemes_.viscous == SphSchemes::Viscous::laminar) pass = V::laminar;
    if (schemes_.viscous == SphSchemes::Viscous::stressTensor) pass = V::stress;

    // Hoist every switch out of the loop: one compiled pair loop per combination.
    auto dispatchViscous = [&](auto av, auto diffusion)
    {
        constexpr bool AV = decltype(av)::value;
        constexpr D Diff = decltype(diffusion)::value;
        switch (pass)
        {
            case V::none: run<AV, Diff, V::none, false>(in, friction); break;
            case V::laminar: run<AV, Diff, V::laminar, false>(in, friction); break;
            case V::stress:
                if (coulombWalls) run<AV, Diff, V::stress, true>(in, friction);
                else run<AV, Diff, V::stress, false>(in, friction);
                break;
        }
    };
    auto dispatchDiffusion = [&](auto av)
    {
        switch (schemes_.diffusion)
        {
            case D::none:
                dispatchViscous(av, std::integral_constant<D, D::none>()); break;
            case D::molteniColagrossi:
                dispatchViscous(av, std::integral_constant<D, D::molteniColagrossi>()); break;
            case D::fourtakas:
                dispatchViscous(av, std::integral_constant<D, D::fourtakas>()); break;
        }
    };
    if (schemes_.artificialViscosity) dispatchDiffusion(std::true_type());
    else dispatchDiffusion(std::false_type());
}

template<bool ArtificialViscosity, SphSchemes::Diffusion Diffusion, ForcePass::ViscousPass Viscous, bool CoulombWalls>
void ForcePass::run(const Inputs& in, FrictionBounds& friction)
{
    constexpr bool stressTerm = Viscous == ViscousPass::stress;
    constexpr bool laminarTerm = Viscous == ViscousPass::laminar;
    constexpr bool viscous = Viscous != ViscousPass::none;
    const bool correct = schemes_.gradientCorrection;
    constexpr bool diffusionTerm = Diffusion != SphSchemes::Diffusion::none;

    const ParticleSet& particles = in.particles;
    // A pointer, so that the pair lambdas capture the table and not a copy of it.
    const KernelTable* table = &in.table;
    const size_t nReal = particles.nReal();
    const Vector* x = particles.position.data();
    const Vector* v = particles.velocity.data();
    const scalar* m = particles.mass.data();
    const scalar* rho = particles.density.data();
    const int* type = particles.type.data();
    const scalar radius2 = table->radiusSquared();
    const NeighbourList& neighbours = in.search.list();
    const scalar h = h_;
    const scalar eta2 = 0.01*h*h;
    const scalar alpha = schemes_.alpha;
    const scalar deltaHc0 = schemes_.delta*h*eos_.c0();
    const Vector hydrostatic = -eos_.rho0()/(eos_.c0()*eos_.c0())*gravity_;
    const scalar eta = laminarTerm ? laminarEta_ : 0;
    // The walls' contact (README, Method), if the scheme has it: within
    // wallContactFraction of a spacing of a wall particle, a stiffness (c0/r0)^2,
    // the acceleration the material's own equation of state would give that compression.
    const scalar contactRadius = wallContactFraction*h/schemes_.hFactor;
    const scalar contact2 = schemes_.wallContact ? contactRadius*contactRadius : 0;
    const scalar contactStiffness = eos_.c0()*eos_.c0()/(contactRadius*contactRadius);

    densityRate_.resize(nReal);
    acceleration_.resize(nReal);
    muMax_.resize(nReal);
    // Raw pointers: the pair loop keeps them in registers.
    const scalar* pOverRho2 = in.pressures.pOverRho2().data();
    const scalar* soundSpeed = in.pressures.soundSpeed().data();
    const scalar* volumeOf = in.pressures.volume().data();
    const Vector* wallVelocity = in.wallVelocity.data();
    const Tensor* gradientCorrection = in.geometry.gradientCorrection().data();
    const scalar* laplacianCorrection = in.geometry.laplacianCorrection().data();
    const Tensor* tauOverRho2 = stressTerm ? in.stress->tauOverRho2() : nullptr;
    const scalar* compactViscosity = stressTerm ? in.stress->compactViscosity() : nullptr;

    std::fill(densityRate_.begin(), densityRate_.end(), scalar(0));
    std::fill(acceleration_.begin(), acceleration_.end(), Vector::Zero());
    std::fill(muMax_.begin(), muMax_.end(), scalar(0));
    scalar* drhoOf = densityRate_.data();
    Vector* accOf = acceleration_.data();
    scalar* muMaxOf = muMax_.data();
    // Coulomb walls: each material particle's pressure force from each slot's
    // walls (each group with friction) and that slot's colour gradient, at i slots + k.
    const scalar* coulombMu = friction.wallMu();
    const int* wallSlot = friction.wallSlot();
    const size_t slots = friction.slots();
    if constexpr (CoulombWalls) friction.resetWallSums(nReal);
    Vector* wallForceOf = friction.wallForce();
    Vector* wallColourOf = friction.wallColour();

    // Each pair once: i gets m_j f and j gets -m_i f for the momentum terms
    // (f antisymmetric per unit mass), and the continuity and diffusion terms
    // likewise; j's share is skipped for halo copies.
    forEachParticleBySlices(in.search.slices(), [&](size_t i)
    {
        const Vector vi = v[i];
        const Vector vvi = viscous ? wallVelocity[i] : vi;
        const scalar rhoi = rho[i];
        const scalar mi = m[i];
        const scalar pi = pOverRho2[i];
        const scalar ci = soundSpeed[i];
        const bool materialI = type[i] == material;
        const scalar muI = coulombMu[i];
        scalar drho = 0;
        scalar muMax = 0;
        Vector acc = Vector::Zero();
        forEachPair(neighbours, x, radius2, i,
            [=, &drho, &muMax, &acc](int j, const Vector& rij, scalar r2)
        {
            const bool real = static_cast<size_t>(j) < nReal;
            const bool materialJ = type[j] == material;
            const Vector gradW = table->gradientFactor(r2)*rij;
            const Vector vij = vi - v[j];
            const scalar mj = m[j];
            const scalar inverseR2 = 1/(r2 + eta2);
            const scalar continuity = pair::continuity(1, vij, gradW);
            const scalar mu = pair::viscousSignal(h, vij, rij, inverseR2);
            drho += mj*continuity;
            muMax = std::max(muMax, mu);
            if (real)
            {
                drhoOf[j] += mi*continuity;
                muMaxOf[j] = std::max(muMaxOf[j], mu);
            }
            if constexpr (diffusionTerm)
            {
                // Between material particles only: walls keep the plain
                // continuity equation, as in DualSPHysics.
                if (materialI && materialJ)
                {
                    scalar psi = rho[j] - rhoi;
                    if constexpr (Diffusion == SphSchemes::Diffusion::fourtakas)
                    {
                        psi -= hydrostatic.dot(rij);
                    }
                    // Per unit volume of the partner; psi_ji = -psi_ij.
                    const scalar d = pair::densityDiffusion(deltaHc0, psi, 1, rij, inverseR2, gradW);
                    drho += volumeOf[j]*d;
                    if (real) drhoOf[j] -= volumeOf[i]*d;
                }
            }
            if (!materialI && !(materialJ && real)) return;
            // A wall particle within the contact radius pushes the material
            // particle out along r_ij (push: on i, or minus it on j, the real
            // material particle when i is the wall).
            Vector push = Vector::Zero();
            if (materialI != materialJ && r2 < contact2)
            {
                push = pair::wallContact(contactStiffness, contactRadius, rij, r2);
                if (materialI) acc += push;
                else accOf[j] -= push;
            }
            // Viscous terms see walls through their extrapolated velocity.
            const Vector vijViscous = viscous ? Vector(vvi - wallVelocity[j]) : vij;
            const Vector corrected = correct
                ? pair::correctedGradient(gradientCorrection[i], gradientCorrection[j], gradW) : gradW;
            Vector f = pair::pressure(1, pi, pOverRho2[j], corrected);
            if constexpr (CoulombWalls)
            {
                // A coulomb wall pushes by its pressure (and its contact) alone;
                // its friction is the integrator's (CoulombFriction), bounded by
                // mu_w times the push of its slot (rows i and j written as accOf's are).
                if (muI >= 0 || coulombMu[j] >= 0)
                {
                    if (materialI && wallSlot[j] >= 0)
                    {
                        wallForceOf[i*slots + wallSlot[j]] += mj*f + push;
                        wallColourOf[i*slots + wallSlot[j]] += volumeOf[j]*gradW;
                    }
                    else if (!materialI && wallSlot[i] >= 0)
                    {
                        wallForceOf[j*slots + wallSlot[i]] -= mi*f + push;
                        wallColourOf[j*slots + wallSlot[i]] -= volumeOf[i]*gradW;
                    }
                    acc += mj*f;
                    if (real) accOf[j] -= mi*f;
                    return;
                }
            }
            if constexpr (stressTerm)
            {
                f += pair::stress(1, tauOverRho2[i], tauOverRho2[j], corrected);
                const scalar etaSum = pair::harmonicViscositySum(compactViscosity[i], compactViscosity[j]);
                f += pair::laminarViscosity
                (
                    1, 0.5*(laplacianCorrection[i] + laplacianCorrection[j])*etaSum,
                    rhoi, rho[j], vijViscous, rij, inverseR2, gradW
                );
            }
            if constexpr (laminarTerm)
            {
                f += pair::laminarViscosity
                (
                    1, (laplacianCorrection[i] + laplacianCorrection[j])*eta,
                    rhoi, rho[j], vijViscous, rij, inverseR2, gradW
                );
            }
            if constexpr (ArtificialViscosity)
            {
                f += pair::artificialViscosity
                (
                    1, alpha, h, 0.5*(ci + soundSpeed[j]), 0.5*(rhoi + rho[j]),
                    vij, rij, inverseR2, gradW
                );
            }
            acc += mj*f;
            if (real) accOf[j] -= mi*f;
        });
        drhoOf[i] += drho;
        muMaxOf[i] = std::max(muMaxOf[i], muMax);
        accOf[i] += acc;
    });
    // Extrapolated walls take their density from the material at every evaluation.
    const bool wallsExtrapolated = schemes_.extrapolateWallPressure;
    forEachParticle(nReal, [&](size_t i)
    {
        acceleration_[i] = type[i] == material ? Vector(acceleration_[i] + gravity_) : Vector::Zero();
        if (wallsExtrapolated && type[i] == boundary) densityRate_[i] = 0;
    });
    if constexpr (CoulombWalls) friction.setWalls(particles);
}

} // namespace gsph
