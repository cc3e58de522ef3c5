#include "timeControl/Verlet.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/TimeDirectory.H"
#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleType.H"
#include "sph/SphSystem.H"

#include <algorithm>
#include <array>

namespace gsph
{

namespace
{

const TimeIntegrator::Selector::Add<Verlet> addVerlet("verlet");

//- Key of the Euler-cycle counter in a time directory's state.
const std::string counterKey = "verletStepsSinceEuler";

} // namespace

std::vector<std::string> Verlet::historyNames()
{
    const char axis[3] = {'X', 'Y', 'Z'};
    std::vector<std::string> names;
    for (int d = 0; d < dim; ++d) names.push_back(std::string("velocity0") + axis[d]);
    names.push_back("density0");
    return names;
}

Verlet::Verlet(const Dictionary& coeffs)
:
    eulerInterval_((coeffs.checkKeys({"eulerInterval"}), coeffs.getOrDefaultBounded<int>("eulerInterval", 40, 1, 100000)))
{}

void Verlet::initialise(ParticleSet& particles)
{
    // Level n-1 starts equal to level n (the first step is an Euler step anyway).
    history_.clear();
    carried_.clear();
    carriedHistory_.clear();
    // The fields present are the treatment's state, unless a Verlet scheme
    // registered its history on these particles before.
    const std::vector<std::string> present = particles.extraNames;
    const auto isHistory = [&](const std::string& name)
    {
        const auto& own = historyNames();
        if (std::find(own.begin(), own.end(), name) != own.end()) return true;
        return std::any_of(present.begin(), present.end(), [&](const std::string& other)
        {
            return historyName(other) == name;
        });
    };
    for (size_t k = 0; k < present.size(); ++k)
    {
        if (isHistory(present[k])) continue;
        carried_.push_back(static_cast<int>(k));
        carriedHistory_.push_back(particles.addExtra(historyName(present[k]), particles.extraAxes.at(k)));
        particles.extra[carriedHistory_.back()] = particles.extra[k];
    }
    // The velocity's level n-1 by component (axis d), then the density's.
    const auto names = historyNames();
    for (int k = 0; k < static_cast<int>(names.size()); ++k)
    {
        const std::vector<int> axes = k < dim ? std::vector<int>{k} : std::vector<int>{};
        history_.push_back(particles.addExtra(names[k], axes));
    }
    for (int d = 0; d < dim; ++d)
    {
        auto& field = particles.extra[history_[d]];
        for (size_t i = 0; i < particles.nReal(); ++i) field[i] = particles.velocity[i][d];
    }
    auto& density0 = particles.extra[history_[dim]];
    for (size_t i = 0; i < particles.nReal(); ++i) density0[i] = particles.density[i];
}

void Verlet::step(SphSystem& system, scalar t, scalar dt)
{
    Profiler::Scope timer(system.profiler(), Profiler::integration);
    ParticleSet& p = system.particles();
    const size_t n = p.nReal();
    const BoundaryConditions& bc = system.boundaries();
    if (history_.empty()) throw FatalError("verlet: step before initialise registered the history fields");
    std::array<scalar*, dim> velocity0;
    for (int d = 0; d < dim; ++d) velocity0[d] = p.extra[history_[d]].data();
    scalar* density0 = p.extra[history_[dim]].data();
    // An Euler step restarts from level n alone; the others leap from n-1.
    const bool euler = sinceEuler_ == 0;
    const scalar leap = euler ? dt : 2*dt;
    if (p.extra.size() != history_.size() + 2*carried_.size())
    {
        throw FatalError
        (
            "verlet: extra particle fields were registered after the scheme's initialise "
            "(a carried field would not leap)"
        );
    }
    leapStart_.resize(p.extra.size());
    for (size_t c = 0; c < carried_.size(); ++c)
    {
        auto& now = p.extra[carried_[c]];
        auto& old = p.extra[carriedHistory_[c]];
        if (euler) leapStart_[carried_[c]] = now;
        else std::swap(leapStart_[carried_[c]], old);
        old = now;
    }
    const auto& G = system.densityRate();
    const auto& F = system.acceleration();
    const bool friction = system.friction().any();
    forEachParticle(n, [&](size_t i)
    {
        Vector vOld;
        for (int d = 0; d < dim; ++d) vOld[d] = velocity0[d][i];
        const scalar rhoOld = density0[i];
        const Vector v = p.velocity[i];
        const scalar rho = p.density[i];
        for (int d = 0; d < dim; ++d) velocity0[d][i] = v[d];
        density0[i] = rho;
        p.density[i] = (euler ? rho : rhoOld) + leap*G[i];
        if (p.type[i] == material)
        {
            Vector next = (euler ? v : vOld) + leap*F[i];
            Vector acceleration = F[i];
            if (friction)
            {
                // The friction over the leap; the position takes the part of
                // it that acts over its own dt (a particle held at rest stays put).
                system.friction().apply(next, i, leap);
                const Vector free = v + dt*F[i];
                Vector held = free;
                system.friction().apply(held, i, dt);
                acceleration += (held - free)/dt;
            }
            p.position[i] += dt*v + 0.5*dt*dt*acceleration;
            p.velocity[i] = next;
        }
        else
        {
            // Prescribed motion: the mid-step velocity moves a wall exactly
            // for velocities that are piecewise linear in time.
            p.position[i] += dt*bc.groupVelocity(p.group[i], t + 0.5*dt);
            p.velocity[i] = bc.groupVelocity(p.group[i], t + dt);
        }
    });
    if (!carried_.empty()) system.advanceStress(leapStart_, leap);
    system.clampBoundaryDensity();
    sinceEuler_ = (sinceEuler_ + 1) % eulerInterval_;
}

std::map<std::string, scalar> Verlet::state() const
{
    return {{counterKey, static_cast<scalar>(sinceEuler_)}};
}

void Verlet::restore(const TimeDirectory& start, bool historyFound)
{
    sinceEuler_ = 0;
    if (!historyFound) return;
    const std::optional<long> steps = start.stateCount(counterKey, "the steps since the last Euler step", 1e9);
    // Initial conditions that give a history (particleGen writes none) start a cycle.
    if (!steps && start.timeIndex == 0) return;
    if (!steps)
    {
        throw FatalError
        (
            "missing: the start time holds the Verlet scheme's history fields but not where its Euler cycle"
            " stood; resumed from here, the run would not follow the one that wrote it",
            start.whereState(counterKey)
        );
    }
    // A cycle changed for the resumed run (eulerInterval) goes on from where the old one stood.
    sinceEuler_ = static_cast<int>(*steps % eulerInterval_);
}

} // namespace gsph
