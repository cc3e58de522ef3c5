#include "sph/StressPass.H"

#include "boundaries/WallBoundary.H"
#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "sph/NeighbourhoodGeometry.H"

#include <algorithm>

namespace gsph
{

namespace
{
//- Largest inertial number written (it is unbounded at zero pressure).
constexpr scalar maxReportedI = 1e6;
}

StressPass::StressPass
(
    const Rheology& rheology,
    std::unique_ptr<StressTreatment> treatment,
    scalar compactLimit,
    ParticleSet& particles
)
:
    rheology_(rheology),
    treatment_(std::move(treatment)),
    compactLimit_(compactLimit)
{
    treatment_->initialise(particles);
}

StressInputs StressPass::inputs(const NeighbourhoodGeometry& geometry, size_t nReal) const
{
    return StressInputs{geometry.velocityGradient(), strainRate_, granularPressure_, viscosity_, nReal};
}

void StressPass::compute
(
    ParticleSet& particles,
    const std::vector<scalar>& pressure,
    const NeighbourhoodGeometry& geometry,
    const WallBoundary& walls
)
{
    const size_t nReal = particles.nReal();
    const size_t n = particles.size();
    strainRate_.resize(nReal);
    granularPressure_.resize(nReal);
    viscosity_.resize(nReal);
    tau_.resize(n);
    tauOverRho2_.resize(n);
    compactViscosity_.resize(n);
    computeViscosity(particles, pressure, geometry.velocityGradient().data());
    computeStressOverRho2(particles, geometry, walls);
}

void StressPass::computeViscosity(const ParticleSet& particles, const std::vector<scalar>& pressure, const Tensor* L)
{
    const scalar* rho = particles.density.data();
    const int* type = particles.type.data();
    forEachParticle(particles.nReal(), [&](size_t i)
    {
        // Walls have no rheology of their own: they present the material's stress.
        const bool materialI = type[i] == material;
        strainRate_[i] = materialI
            ? StressTreatment::magnitude(StressTreatment::deviatoricStrainRate(L[i])) : 0;
        granularPressure_[i] = std::max(pressure[i], scalar(0));
        viscosity_[i] = materialI ? rheology_.viscosity(strainRate_[i], granularPressure_[i], rho[i]) : 0;
    });
}

void StressPass::computeStressOverRho2
(
    ParticleSet& particles,
    const NeighbourhoodGeometry& geometry,
    const WallBoundary& walls
)
{
    const size_t nReal = particles.nReal();
    const scalar* rho = particles.density.data();
    const int* type = particles.type.data();
    treatment_->stress(particles, inputs(geometry, nReal), tau_);
    const Tensor* L = geometry.velocityGradient().data();
    forEachParticle(nReal, [&](size_t i)
    {
        if (type[i] != material) return;
        // div tau = div(eta_c L) + div(tau - eta_c L): the first part through
        // the compact Morris operator, which damps particle-scale velocity
        // modes that the two-pass divergence of eq 6 cannot see; the rest
        // through eq 6. eta_c is bounded so the explicit step stays acoustic.
        compactViscosity_[i] = treatment_->compactViscosity(viscosity_[i], compactLimit_);
        tauOverRho2_[i] = (tau_[i] - compactViscosity_[i]*L[i])/(rho[i]*rho[i]);
    });
    // The material's values reach the halo first: a wall's partners include halo copies.
    particles.copyToHalo(tau_);
    particles.copyToHalo(tauOverRho2_);
    particles.copyToHalo(compactViscosity_);
    walls.stress
    (
        particles.position.data(), type, rho, nReal, tau_.data(), tauOverRho2_.data(),
        compactViscosity_.data()
    );
    particles.copyToHalo(tau_, true);
    particles.copyToHalo(tauOverRho2_, true);
    particles.copyToHalo(compactViscosity_, true);
    treatment_->storeWallStress(particles, tau_);
}

void StressPass::advance
(
    ParticleSet& particles,
    const std::vector<std::vector<scalar>>& extraAtStart,
    const NeighbourhoodGeometry& geometry,
    scalar dt
) const
{
    treatment_->advance(particles, extraAtStart, inputs(geometry, particles.nReal()), rheology_, dt);
}

scalar StressPass::viscousTimeStep(const ParticleSet& particles, const NeighbourhoodGeometry& geometry, scalar h) const
{
    return treatment_->viscousTimeStep(particles, inputs(geometry, particles.nReal()), h);
}

void StressPass::addFields(FieldData& fields, size_t n) const
{
    if (strainRate_.size() != n) return;
    fields.scalars["strainRate"] = strainRate_;
    fields.scalars["viscosity"] = viscosity_;
    auto& I = fields.scalars["inertialNumber"];
    auto& mu = fields.scalars["friction"];
    I.resize(n);
    mu.resize(n);
    for (size_t i = 0; i < n; ++i)
    {
        // I -> infinity where p -> 0 (free surface): reported up to maxReportedI.
        I[i] = std::min(rheology_.inertialNumber(strainRate_[i], granularPressure_[i]), maxReportedI);
        mu[i] = rheology_.friction(strainRate_[i], granularPressure_[i]);
    }
}

} // namespace gsph
