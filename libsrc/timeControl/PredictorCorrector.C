#include "timeControl/PredictorCorrector.H"

#include "io/Dictionary.H"
#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleType.H"
#include "sph/SphSystem.H"

namespace gsph
{

namespace
{
const TimeIntegrator::Selector::Add<PredictorCorrector> addPredictorCorrector("predictorCorrector");
}

PredictorCorrector::PredictorCorrector(const Dictionary& coeffs)
{
    coeffs.checkKeys({});
}

void PredictorCorrector::step(SphSystem& system, scalar t, scalar dt)
{
    ParticleSet& p = system.particles();
    const size_t n = p.nReal();
    const BoundaryConditions& bc = system.boundaries();
    {
        Profiler::Scope timer(system.profiler(), Profiler::integration);
        x0_.assign(p.position.begin(), p.position.begin() + n);
        v0_.assign(p.velocity.begin(), p.velocity.begin() + n);
        rho0_.assign(p.density.begin(), p.density.begin() + n);
        extra0_.resize(p.extra.size());
        for (size_t k = 0; k < p.extra.size(); ++k) extra0_[k].assign(p.extra[k].begin(), p.extra[k].end());

        // Predictor (eq 17): half a step with the rates at t^n.
        const auto& G = system.densityRate();
        const auto& F = system.acceleration();
        const scalar half = 0.5*dt;
        const bool friction = system.friction().any();
        forEachParticle(n, [&](size_t i)
        {
            p.density[i] = rho0_[i] + half*G[i];
            p.position[i] = x0_[i] + half*v0_[i];
            p.velocity[i] = p.type[i] == material
                ? Vector(v0_[i] + half*F[i]) : bc.groupVelocity(p.group[i], t + half);
            if (friction && p.type[i] == material) system.friction().apply(p.velocity[i], i, half);
        });
        system.advanceStress(extra0_, half);
        system.clampBoundaryDensity();
        system.refreshHalo();
    }

    // Rates at the half step (eq 18).
    system.computeRates();

    {
        Profiler::Scope timer(system.profiler(), Profiler::integration);
        const auto& G = system.densityRate();
        const auto& F = system.acceleration();
        // Corrector and final step (eqs 18-19): phi^{n+1} = phi^n + dt * rate^{n+1/2}.
        const bool friction = system.friction().any();
        forEachParticle(n, [&](size_t i)
        {
            p.density[i] = rho0_[i] + dt*G[i];
            p.position[i] = x0_[i] + dt*p.velocity[i];
            p.velocity[i] = p.type[i] == material
                ? Vector(v0_[i] + dt*F[i]) : bc.groupVelocity(p.group[i], t + dt);
            if (friction && p.type[i] == material) system.friction().apply(p.velocity[i], i, dt);
        });
        system.advanceStress(extra0_, dt);
        system.clampBoundaryDensity();
    }
}

} // namespace gsph
