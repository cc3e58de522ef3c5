#include "sph/SphSystem.H"

#include "neighbours/NeighbourLoop.H"
#include "parallel/Communicator.H"
#include "particles/ParticleType.H"
#include "rheology/Newtonian.H"
#include "sph/PairInteractions.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gsph
{

namespace
{
//- Skin of the neighbour lists as a fraction of the kernel support.
constexpr scalar skinFraction = 0.1;
}

SphSystem::SphSystem
(
    ParticleSet particles,
    const SphSchemes& schemes,
    scalar spacing,
    const TaitEquationOfState& eos,
    const Vector& gravity,
    std::unique_ptr<Rheology> rheology,
    std::unique_ptr<StressTreatment> treatment,
    BoundaryConditions boundaries,
    std::unique_ptr<SidewallFriction> sidewalls
)
:
    particles_(std::move(particles)),
    schemes_(schemes),
    h_(schemes.hFactor*spacing),
    kernel_(Kernel::create(schemes.kernel, "system/sphSchemes")),
    table_(*kernel_, h_),
    eos_(eos),
    gravity_(gravity),
    rheology_(std::move(rheology)),
    boundaries_(std::move(boundaries)),
    search_(table_.radius(), skinFraction),
    walls_(table_, gravity_),
    friction_(std::move(sidewalls)),
    pressures_(eos_, schemes.extrapolateWallPressure)
{
    if (schemes_.viscous != SphSchemes::Viscous::none && !rheology_)
    {
        throw FatalError("a viscous term needs a rheology (constant/rheologyProperties)");
    }
    if (schemes_.viscous == SphSchemes::Viscous::laminar && !dynamic_cast<const Newtonian*>(rheology_.get()))
    {
        throw FatalError
        (
            "viscousTerm laminar needs rheology newtonian; use viscousTerm stressTensor for '"
          + rheology_->name() + "'",
            "system/sphSchemes"
        );
    }
    if (schemes_.viscous == SphSchemes::Viscous::stressTensor)
    {
        if (!treatment) throw FatalError("viscousTerm stressTensor needs a stress treatment");
        stress_ = std::make_unique<StressPass>
        (
            *rheology_, std::move(treatment), eos_.rho0()*eos_.c0()*h_, particles_
        );
    }
    if (boundaries_.anyCoulombWall() && schemes_.viscous != SphSchemes::Viscous::stressTensor)
    {
        throw FatalError
        (
            "a coulomb wall (constant/boundaryProperties) holds the material by friction against "
            "its shear stress: it needs viscousTerm stressTensor",
            "system/sphSchemes"
        );
    }
}

void SphSystem::prepare(scalar t, bool forceRebuild)
{
    Profiler::Scope timer(profiler_, Profiler::neighbourSearch);
    const bool removed = boundaries_.removeGroups(particles_, t);
    boundaries_.applyVelocity(particles_, t);
    if (search_.rebuildNeeded(particles_, forceRebuild || removed)) rebuildNeighbours();
    else particles_.updateHalo();
}

void SphSystem::rebuildNeighbours()
{
    search_.rebuild(particles_, boundaries_.halo(), domain_.get());
    if (needsWallPartners()) walls_.build(search_.list(), particles_.type.data(), particles_.nReal());
    friction_.markWalls(particles_, boundaries_);
    // Walls seen as no-slip (mirrored or their own velocity) or, for coulomb
    // walls, as slipping (the material's own velocity).
    const scalar* wallMu = friction_.wallMu();
    seenAs_.assign(particles_.nReal(), WallBoundary::Seen::own);
    for (size_t i = 0; i < particles_.nReal(); ++i)
    {
        if (particles_.type[i] != boundary) continue;
        if (wallMu[i] >= 0) seenAs_[i] = WallBoundary::Seen::mean;
        else if (schemes_.extrapolateWallVelocity) seenAs_[i] = WallBoundary::Seen::mirrored;
    }
}

bool SphSystem::needsWallPartners() const
{
    const bool viscous = schemes_.viscous != SphSchemes::Viscous::none;
    return schemes_.extrapolateWallPressure
        || (viscous && schemes_.extrapolateWallVelocity)
        || schemes_.viscous == SphSchemes::Viscous::stressTensor;
}

void SphSystem::computeWallVelocity()
{
    wallVelocity_.resize(particles_.size());
    walls_.velocity
    (
        particles_.position.data(), particles_.velocity.data(), particles_.type.data(),
        seenAs_.data(), particles_.nReal(), wallVelocity_.data()
    );
    particles_.copyToHalo(wallVelocity_);
}

void SphSystem::computeViscousGeometry()
{
    // The Laplacian serves only the viscous terms, the velocity gradient only the stress
    // tensor; the gradient sees the walls with the velocity they present (computeWallVelocity).
    const bool viscous = schemes_.viscous != SphSchemes::Viscous::none;
    const bool gradient = schemes_.viscous == SphSchemes::Viscous::stressTensor;
    const Vector* v = gradient ? wallVelocity_.data() : particles_.velocity.data();
    geometry_.compute(search_, table_, particles_, pressures_.volume().data(), v, h_, viscous, gradient);
}

template<bool ArtificialViscosity, SphSchemes::Diffusion Diffusion, SphSystem::ViscousPass Viscous, bool CoulombWalls>
void SphSystem::computeForces()
{
    constexpr bool stressTerm = Viscous == ViscousPass::stress;
    constexpr bool laminarTerm = Viscous == ViscousPass::laminar;
    constexpr bool viscous = Viscous != ViscousPass::none;
    const bool correct = schemes_.gradientCorrection;
    constexpr bool diffusionTerm = Diffusion != SphSchemes::Diffusion::none;

    const size_t nReal = particles_.nReal();
    const Vector* x = particles_.position.data();
    const Vector* v = particles_.velocity.data();
    const scalar* m = particles_.mass.data();
    const scalar* rho = particles_.density.data();
    const int* type = particles_.type.data();
    const scalar radius2 = table_.radiusSquared();
    const NeighbourList& neighbours = search_.list();
    const scalar h = h_;
    const scalar eta2 = 0.01*h*h;
    const scalar alpha = schemes_.alpha;
    const scalar deltaHc0 = schemes_.delta*h*eos_.c0();
    const Vector hydrostatic = -eos_.rho0()/(eos_.c0()*eos_.c0())*gravity_;
    const scalar eta = laminarTerm
        ? static_cast<const Newtonian*>(rheology_.get())->nu()*eos_.rho0() : 0;

    densityRate_.resize(nReal);
    acceleration_.resize(nReal);
    muMax_.resize(nReal);
    // Raw pointers: the pair loop keeps them in registers.
    const scalar* pOverRho2 = pressures_.pOverRho2().data();
    const scalar* soundSpeed = pressures_.soundSpeed().data();
    const scalar* volumeOf = pressures_.volume().data();
    const Vector* wallVelocity = wallVelocity_.data();
    const Tensor* gradientCorrection = geometry_.gradientCorrection().data();
    const scalar* laplacianCorrection = geometry_.laplacianCorrection().data();
    const Tensor* tauOverRho2 = stressTerm ? stress_->tauOverRho2() : nullptr;
    const scalar* compactViscosity = stressTerm ? stress_->compactViscosity() : nullptr;

    std::fill(densityRate_.begin(), densityRate_.end(), scalar(0));
    std::fill(acceleration_.begin(), acceleration_.end(), Vector::Zero());
    std::fill(muMax_.begin(), muMax_.end(), scalar(0));
    scalar* drhoOf = densityRate_.data();
    Vector* accOf = acceleration_.data();
    scalar* muMaxOf = muMax_.data();
    // Coulomb walls: each material particle's pressure force from them, that
    // force weighted by their mu_w, and their colour gradient (the normal).
    const scalar* coulombMu = friction_.wallMu();
    if constexpr (CoulombWalls) friction_.resetWallSums(nReal);
    Vector* wallForceOf = friction_.wallForce();
    Vector* wallFrictionOf = friction_.wallFrictionForce();
    Vector* wallColourOf = friction_.wallColour();

    // Each pair once: i gets m_j f and j gets -m_i f for the momentum terms
    // (f antisymmetric per unit mass), and the continuity and diffusion terms
    // likewise; j's share is skipped for halo copies.
    forEachParticleBySlices(search_.slices(), [&](size_t i)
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
        Vector wallAcc = Vector::Zero();
        Vector frictionAcc = Vector::Zero();
        Vector colour = Vector::Zero();
        forEachPair(neighbours, x, radius2, i,
            [=, &drho, &muMax, &acc, &wallAcc, &frictionAcc, &colour](int j, const Vector& rij, scalar r2)
        {
            const bool real = static_cast<size_t>(j) < nReal;
            const bool materialJ = type[j] == material;
            const Vector gradW = table_.gradientFactor(r2)*rij;
            const Vector vij = vi - v[j];
            const scalar mj = m[j];
            const scalar inverseR2 = 1/(r2 + eta2);
            const scalar continuity = pair::continuity(1, vij, gradW);
            // Eq 22, with the same 0.01 h^2 regularisation as the pair terms.
            const scalar mu = std::abs(h*vij.dot(rij))*inverseR2;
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
            // Viscous terms see walls through their extrapolated velocity.
            const Vector vijViscous = viscous ? Vector(vvi - wallVelocity[j]) : vij;
            const Vector corrected = correct
                ? Vector(0.5*(gradientCorrection[i] + gradientCorrection[j])*gradW) : gradW;
            Vector f = pair::pressure(1, pi, pOverRho2[j], corrected);
            if constexpr (CoulombWalls)
            {
                // A coulomb wall pushes by its pressure alone; its friction is
                // the integrator's (CoulombFriction), bounded by mu_w times this push.
                if (muI >= 0 || coulombMu[j] >= 0)
                {
                    if (materialI)
                    {
                        wallAcc += mj*f;
                        frictionAcc += (coulombMu[j]*mj)*f;
                        colour += volumeOf[j]*gradW;
                    }
                    else
                    {
                        wallForceOf[j] -= mi*f;
                        wallFrictionOf[j] -= (muI*mi)*f;
                        wallColourOf[j] -= volumeOf[i]*gradW;
                    }
                    acc += mj*f;
                    if (real) accOf[j] -= mi*f;
                    return;
                }
            }
            if constexpr (stressTerm)
            {
                f += pair::stress(1, tauOverRho2[i], tauOverRho2[j], corrected);
                const scalar etaI = compactViscosity[i];
                const scalar etaJ = compactViscosity[j];
                // Harmonic mean: the smaller viscosity governs a pair across a yield surface.
                const scalar etaSum = etaI + etaJ > 0 ? 4*etaI*etaJ/(etaI + etaJ) : 0;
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
        if constexpr (CoulombWalls)
        {
            wallForceOf[i] += wallAcc;
            wallFrictionOf[i] += frictionAcc;
            wallColourOf[i] += colour;
        }
    });
    // Extrapolated walls take their density from the material at every evaluation.
    const bool wallsExtrapolated = schemes_.extrapolateWallPressure;
    forEachParticle(nReal, [&](size_t i)
    {
        acceleration_[i] = type[i] == material ? Vector(acceleration_[i] + gravity_) : Vector::Zero();
        if (wallsExtrapolated && type[i] == boundary) densityRate_[i] = 0;
    });
    if constexpr (CoulombWalls) friction_.setWalls(particles_);
}

void SphSystem::computeRates()
{
    Profiler::Scope timer(profiler_, Profiler::interactions);
    pressures_.compute(particles_, walls_);
    if (schemes_.viscous != SphSchemes::Viscous::none) computeWallVelocity();
    if (schemes_.viscous != SphSchemes::Viscous::none || schemes_.gradientCorrection)
    {
        computeViscousGeometry();
    }
    using D = SphSchemes::Diffusion;
    using V = ViscousPass;
    V pass = V::none;
    if (schemes_.viscous == SphSchemes::Viscous::laminar) pass = V::laminar;
    if (schemes_.viscous == SphSchemes::Viscous::stressTensor)
    {
        pass = V::stress;
        stress_->compute(particles_, pressures_.pressure(), geometry_, walls_);
    }

    // Hoist every switch out of the loop: one compiled pair loop per combination.
    const bool coulombWalls = boundaries_.anyCoulombWall();
    auto dispatchViscous = [&](auto av, auto diffusion)
    {
        constexpr bool AV = decltype(av)::value;
        constexpr D Diff = decltype(diffusion)::value;
        switch (pass)
        {
            case V::none: computeForces<AV, Diff, V::none, false>(); break;
            case V::laminar: computeForces<AV, Diff, V::laminar, false>(); break;
            case V::stress:
                if (coulombWalls) computeForces<AV, Diff, V::stress, true>();
                else computeForces<AV, Diff, V::stress, false>();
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
    friction_.setSidewalls(particles_, pressures_.pressure());
}

TimeStepLimits SphSystem::limits() const
{
    const size_t nReal = particles_.nReal();
    scalar maxForce = 0;
    scalar acoustic = std::numeric_limits<scalar>::infinity();
    for (size_t i = 0; i < nReal; ++i)
    {
        maxForce = std::max(maxForce, acceleration_[i].norm());
        const scalar extra = stress_ ? stress_->extraWaveSpeedSquared(particles_.density[i]) : 0;
        const scalar ci = pressures_.soundSpeed()[i];
        const scalar c = std::sqrt(ci*ci + extra);
        acoustic = std::min(acoustic, h_/(c + muMax_[i]));
    }
    TimeStepLimits limits
    {
        maxForce > 0 ? std::sqrt(h_/maxForce) : std::numeric_limits<scalar>::infinity(),
        acoustic,
        std::numeric_limits<scalar>::infinity()
    };
    if (schemes_.viscous == SphSchemes::Viscous::stressTensor)
    {
        limits.viscous = stress_->viscousTimeStep(particles_, geometry_, h_);
    }
    else if (schemes_.viscous == SphSchemes::Viscous::laminar)
    {
        const scalar nu = static_cast<const Newtonian*>(rheology_.get())->nu();
        if (nu > 0) limits.viscous = 0.125*h_*h_/nu;
    }
    std::vector<double> all{limits.force, limits.acoustic, limits.viscous};
    Communicator::world().min(all);
    return TimeStepLimits{all[0], all[1], all[2]};
}

void SphSystem::advanceStress(const std::vector<std::vector<scalar>>& extraAtStart, scalar dt)
{
    if (stress_) stress_->advance(particles_, extraAtStart, geometry_, dt);
}

void SphSystem::clampBoundaryDensity()
{
    if (!schemes_.clampBoundaryDensity) return;
    const scalar rho0 = eos_.rho0();
    for (size_t i = 0; i < particles_.nReal(); ++i)
    {
        if (particles_.type[i] == boundary && particles_.density[i] < rho0)
        {
            particles_.density[i] = rho0;
        }
    }
}

FieldData SphSystem::derivedFields() const
{
    const size_t n = particles_.nReal();
    FieldData fields;
    auto& p = fields.scalars["pressure"];
    auto& speed = fields.scalars["speed"];
    p.resize(n);
    speed.resize(n);
    for (size_t i = 0; i < n; ++i)
    {
        p[i] = eos_.pressure(particles_.density[i]);
        speed[i] = particles_.velocity[i].norm();
    }
    if (stress_) stress_->addFields(fields, n);
    return fields;
}

} // namespace gsph
