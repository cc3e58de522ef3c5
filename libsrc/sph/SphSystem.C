#include "sph/SphSystem.H"

#include "parallel/Communicator.H"
#include "particles/ParticleType.H"
#include "rheology/Newtonian.H"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gsph
{

namespace
{
//- Skin of the neighbour lists as a fraction of the kernel support.
constexpr scalar skinFraction = 0.1;

//- The kinematic viscosity of viscousTerm laminar (zero for any other term or
//- rheology: the constructor rejects laminar without a newtonian rheology).
scalar laminarViscosity(const SphSchemes& schemes, const Rheology* rheology)
{
    const auto* newtonian = dynamic_cast<const Newtonian*>(rheology);
    return schemes.viscous == SphSchemes::Viscous::laminar && newtonian ? newtonian->nu() : 0;
}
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
    wallVelocity_(schemes.extrapolateWallVelocity),
    friction_(std::move(sidewalls)),
    pressures_(eos_, schemes.extrapolateWallPressure),
    forces_(schemes_, eos_, gravity_, h_, laminarViscosity(schemes, rheology_.get())*eos.rho0())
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
    if (search_.rebuildNeeded(particles_, forceRebuild || removed))
    {
        // Material in an outlet leaves as the lists are rebuilt, so it costs no extra rebuild.
        if (boundaries_.outlets().any()) boundaries_.outlets().drain(particles_);
        rebuildNeighbours();
    }
    else particles_.updateHalo();
}

void SphSystem::rebuildNeighbours()
{
    search_.rebuild(particles_, boundaries_.halo(), domain_.get());
    if (!leakCheck_.classified()) leakCheck_.classify(particles_, search_.list(), boundaries_, h_/schemes_.hFactor);
    leakCheck_.index(particles_);
    if (needsWallPartners() || leakCheck_.interiorCount() > 0)
    {
        walls_.build(search_.list(), particles_.type.data(), particles_.nReal());
    }
    friction_.markWalls(particles_, boundaries_);
    wallVelocity_.classify(particles_, friction_.wallMu());
}

bool SphSystem::needsWallPartners() const
{
    const bool viscous = schemes_.viscous != SphSchemes::Viscous::none;
    return schemes_.extrapolateWallPressure
        || (viscous && schemes_.extrapolateWallVelocity)
        || schemes_.viscous == SphSchemes::Viscous::stressTensor;
}

void SphSystem::computeViscousGeometry()
{
    // The Laplacian serves only the viscous terms, the velocity gradient only the stress
    // tensor; the gradient sees the walls with the velocity they present (WallVelocityPass).
    const bool viscous = schemes_.viscous != SphSchemes::Viscous::none;
    const bool gradient = schemes_.viscous == SphSchemes::Viscous::stressTensor;
    const Vector* v = gradient ? wallVelocity_.velocity().data() : particles_.velocity.data();
    geometry_.compute(search_, table_, particles_, pressures_.volume().data(), v, h_, viscous, gradient);
}

void SphSystem::computeRates()
{
    Profiler::Scope timer(profiler_, Profiler::interactions);
    pressures_.compute(particles_, walls_);
    if (schemes_.viscous != SphSchemes::Viscous::none) wallVelocity_.compute(particles_, walls_);
    if (schemes_.viscous != SphSchemes::Viscous::none || schemes_.gradientCorrection)
    {
        computeViscousGeometry();
    }
    if (stress_) stress_->compute(particles_, pressures_.pressure(), geometry_, walls_);
    forces_.compute
    (
        {particles_, search_, table_, pressures_, wallVelocity_.velocity(), geometry_, stress_.get()},
        friction_, boundaries_.anyCoulombWall()
    );
    friction_.setSidewalls(particles_, pressures_.pressure(), stress_.get());
}

WallLeakCheck::Through SphSystem::throughWall() const
{
    return leakCheck_.find(particles_, walls_.partners());
}

TimeStepLimits SphSystem::limits() const
{
    const size_t nReal = particles_.nReal();
    scalar maxForce = 0;
    scalar acoustic = std::numeric_limits<scalar>::infinity();
    // Largest and smallest: exact in any order, so the same whatever the threads.
    #pragma omp parallel for schedule(static, 64) reduction(max: maxForce) reduction(min: acoustic)
    for (size_t i = 0; i < nReal; ++i)
    {
        maxForce = std::max(maxForce, forces_.acceleration()[i].norm());
        const scalar extra = stress_ ? stress_->extraWaveSpeedSquared(particles_.density[i]) : 0;
        const scalar ci = pressures_.soundSpeed()[i];
        const scalar c = std::sqrt(ci*ci + extra);
        acoustic = std::min(acoustic, h_/(c + forces_.muMax()[i]));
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
        const scalar nu = laminarViscosity(schemes_, rheology_.get());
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
