// Unit tests of the Verlet scheme (Monaghan 1989, as in DualSPHysics) on the
// moving block of MovingBlock.H. References are properties of the scheme:
//  - without periodic Euler steps it is second order: the first step is an
//    Euler step with an O(dt^2) local error, the leapfrog v^{n+1} = v^{n-1} +
//    2 dt F^n after it is second order, so the error at a fixed time falls by
//    ~4 when dt halves;
//  - every Euler step adds an O(dt^2) local error, and with a fixed interval
//    in steps their number grows as 1/dt: the scheme of DualSPHysics
//    (eulerInterval 40) tends to first order, and is never worse than that;
//  - level n-1 is carried in extra particle fields that follow the particles
//    through reordering: after a step, velocity0 and density0 of a particle
//    are its velocity and density before the step, exactly;
//  - state() and restore() carry the Euler cycle to a resumed run, which then
//    follows the uninterrupted run bit for bit; a history written after step
//    0 without its place in the cycle, or a place that is not a whole number
//    of steps, is refused;
//  - a treatment's carried stress leaps with the velocity: a step's stress is
//    the treatment's advance from level n-1 over 2 dt (from n over dt on an
//    Euler step), and its level n-1 follows the particles like the others.

#include "timeControl/Verlet.H"

#include "core/FatalError.H"
#include "io/TimeDirectory.H"
#include "rheology/Rheology.H"
#include "stressTreatment/StressRelaxation.H"
#include "stressTreatment/StressTreatment.H"

#include "MovingBlock.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace verletTest
{

namespace
{

using namespace gsph::test;
using gsph::FatalError;
using gsph::ParticleSet;
using gsph::scalar;
using gsph::TimeDirectory;
using gsph::Vector;

//- Index of the extra field called name.
size_t extraIndex(const ParticleSet& p, const std::string& name)
{
    return std::find(p.extraNames.begin(), p.extraNames.end(), name) - p.extraNames.begin();
}

//- Largest velocity difference between two states of the same particles.
scalar maxVelocityDifference(const State& a, const State& b)
{
    scalar worst = 0;
    for (const auto& [id, v] : a.v) worst = std::max(worst, (v - b.v.at(id)).norm());
    return worst;
}

//- Observed orders of the position and velocity errors at T = 0.12 s (reference: dt/8).
std::pair<scalar, scalar> observedOrders(const std::string& coeffs)
{
    const scalar T = 0.12;
    const int coarse = 60;   // dt = 2e-3
    const State reference = runTo(*integrator("verlet", coeffs), T, 8*coarse);
    const State a = runTo(*integrator("verlet", coeffs), T, coarse);
    const State b = runTo(*integrator("verlet", coeffs), T, 2*coarse);
    const scalar xa = maxPositionDifference(a, reference);
    const scalar xb = maxPositionDifference(b, reference);
    const scalar va = maxVelocityDifference(a, reference);
    const scalar vb = maxVelocityDifference(b, reference);
    EXPECT_GT(xb, 0);
    EXPECT_GT(vb, 0);
    std::cout << "verlet " << coeffs << ": position errors " << xa << ", " << xb
              << " (order " << std::log2(xa/xb) << "), velocity errors " << va << ", " << vb
              << " (order " << std::log2(va/vb) << ")\n";
    return {std::log2(xa/xb), std::log2(va/vb)};
}

// With the reference at dt/8, order p shows as log2((1 - 8^-p)/(2^-p - 8^-p)):
// 2.07 for p = 2, 1.22 for p = 1.
TEST(Verlet, SecondOrderWithoutEulerSteps)
{
    const auto [position, velocity] = observedOrders("eulerInterval 100000;");
    EXPECT_GE(position, 1.7);
    EXPECT_LE(position, 2.5);
    EXPECT_GE(velocity, 1.7);
    EXPECT_LE(velocity, 2.5);
}

TEST(Verlet, PeriodicEulerStepsTendToFirstOrder)
{
    // Every 40 steps: two Euler steps in 60, three in 120; not yet first order.
    const auto [position, velocity] = observedOrders("eulerInterval 40;");
    EXPECT_GE(position, 1.0);
    EXPECT_GE(velocity, 1.0);
}

TEST(Verlet, HistoryFollowsTheParticles)
{
    auto system = makeSystem(block());
    auto scheme = integrator("verlet", "eulerInterval 7;");
    ParticleSet& p = system->particles();
    scheme->initialise(p);
    const size_t vx0 = extraIndex(p, "velocity0X");
    const size_t rho0Field = extraIndex(p, "density0");
    ASSERT_LT(rho0Field, p.extra.size());
    scalar t = 0;
    system->prepare(t);
    system->computeRates();
    long rebuildsBefore = system->rebuilds();
    for (int k = 0; k < 40; ++k)
    {
        const State before = stateOf(p);
        advance(*system, *scheme, t, stableDt, 1);
        for (size_t i = 0; i < p.nReal(); ++i)
        {
            ASSERT_EQ(p.extra[vx0][i], before.v.at(p.id[i])[0]) << "step " << k << ", particle " << p.id[i];
            ASSERT_EQ(p.extra[rho0Field][i], before.rho.at(p.id[i])) << "step " << k << ", particle " << p.id[i];
        }
    }
    // The block deforms enough that the lists were rebuilt (and the particles reordered).
    EXPECT_GT(system->rebuilds(), rebuildsBefore);
    EXPECT_EQ(scheme->state().at("verletStepsSinceEuler"), 40 % 7);
}

//- The block as granular material under pressure (1 % compressed, p ~ 1 kPa):
//- the regularised mu(I) law with an elastoPlastic stress.
std::unique_ptr<gsph::SphSystem> granularBlock()
{
    gsph::SphSchemes schemes;
    schemes.viscous = gsph::SphSchemes::Viscous::stressTensor;
    const gsph::Dictionary dict = gsph::Dictionary::readString
    (
        "rheology muIRegularised;\n"
        "muIRegularisedCoeffs { d 1.15e-3; rhoS 2500; phi 0.62; I0 0.279; thetaS 20.9;"
        " theta2 32.76; alphaR 1e-6; inertialNumberDensity grain; }\n"
        "stressTreatment elastoPlastic;\nelastoPlasticCoeffs { shearModulusFraction 0.5; }\n",
        "rheologyProperties"
    );
    auto rheology = gsph::Rheology::create(dict);
    auto treatment = gsph::StressTreatment::create(dict, *rheology, rho0, c0);
    ParticleSet particles = block();
    for (auto& rho : particles.density) rho *= 1.01;
    gsph::BoundaryConditions boundaries(gsph::Dictionary::empty("none"), particles);
    return std::make_unique<gsph::SphSystem>
    (
        particles, schemes, dx, gsph::TaitEquationOfState(rho0, c0, 7), Vector::Zero(),
        std::move(rheology), std::move(treatment), std::move(boundaries)
    );
}

TEST(Verlet, CarriedStressLeapsAndFollowsTheParticles)
{
    auto system = granularBlock();
    auto scheme = integrator("verlet", "eulerInterval 7;");
    ParticleSet& p = system->particles();
    scheme->initialise(p);
    const size_t fields = p.extra.size();
    scheme->initialise(p);
    EXPECT_EQ(p.extra.size(), fields) << "a second initialise registers nothing new";
    std::vector<size_t> stress, history;
    for (const auto& name : gsph::StressRelaxation::componentNames())
    {
        stress.push_back(extraIndex(p, name));
        history.push_back(extraIndex(p, gsph::Verlet::historyName(name)));
        ASSERT_LT(history.back(), p.extra.size()) << name;
    }
    const scalar dt = 1e-3;
    scalar t = 0;
    system->prepare(t);
    system->computeRates();
    const long rebuildsBefore = system->rebuilds();
    int leaps = 0;
    scalar largest = 0;
    for (int k = 0; k < 40; ++k)
    {
        std::map<int, scalar> levelN;
        for (size_t i = 0; i < p.nReal(); ++i) levelN[p.id[i]] = p.extra[stress[1]][i];
        const bool leap = scheme->state().at("verletStepsSinceEuler") != 0;
        const auto before = p.extra;
        scheme->step(*system, t, dt);
        // The step's stress is the treatment's advance from the level it leaps
        // from, with the rates at n (not yet recomputed, the stress back at
        // level n for its rotation): redo it and compare.
        const auto stepped = p.extra;
        auto start = before;
        for (size_t c = 0; c < stress.size(); ++c)
        {
            start[stress[c]] = leap ? before[history[c]] : before[stress[c]];
            p.extra[stress[c]] = before[stress[c]];
        }
        system->advanceStress(start, leap ? 2*dt : dt);
        for (size_t c = 0; c < stress.size(); ++c)
        {
            ASSERT_EQ(p.extra[stress[c]], stepped[stress[c]]) << "step " << k << (leap ? " (leap)" : " (Euler)");
        }
        leaps += leap;
        t += dt;
        system->prepare(t);
        system->computeRates();
        for (size_t i = 0; i < p.nReal(); ++i)
        {
            ASSERT_EQ(p.extra[history[1]][i], levelN.at(p.id[i])) << "step " << k << ", particle " << p.id[i];
            largest = std::max(largest, std::abs(p.extra[stress[1]][i]));
        }
    }
    EXPECT_GT(leaps, 30);
    EXPECT_GT(largest, 1.0) << "the block carries a shear stress (Pa)";
    EXPECT_GT(system->rebuilds(), rebuildsBefore) << "the particles were reordered";
}

TEST(Verlet, ResumedRunFollowsTheUninterruptedOne)
{
    auto system = makeSystem(block());
    auto scheme = integrator("verlet", "eulerInterval 40;");
    scheme->initialise(system->particles());
    scalar t = 0;
    system->prepare(t);
    system->computeRates();
    advance(*system, *scheme, t, stableDt, 25);
    // A write: lists rebuilt, the particles and the scheme's state copied.
    system->prepare(t, true);
    system->computeRates();
    auto resumedSystem = makeSystem(system->particles());
    auto resumed = integrator("verlet", "eulerInterval 40;");
    // As SphCase: register the history, then read the written fields back.
    resumed->initialise(resumedSystem->particles());
    resumedSystem->particles().extra = system->particles().extra;
    TimeDirectory written;
    written.state = scheme->state();
    resumed->restore(written, true);
    scalar tResumed = t;
    resumedSystem->prepare(tResumed, true);
    resumedSystem->computeRates();
    advance(*system, *scheme, t, stableDt, 30);
    advance(*resumedSystem, *resumed, tResumed, stableDt, 30);
    const State a = stateOf(system->particles());
    const State b = stateOf(resumedSystem->particles());
    EXPECT_EQ(maxPositionDifference(a, b), 0);
    for (const auto& [id, v] : a.v) EXPECT_EQ((v - b.v.at(id)).norm(), 0) << "particle " << id;
    // Without its history a resumed run would start with an Euler step and differ.
    auto fresh = integrator("verlet", "eulerInterval 40;");
    fresh->restore(written, false);
    EXPECT_EQ(fresh->state().at("verletStepsSinceEuler"), 0);
}

// A written history without its place in the Euler cycle, or a place no run
// writes, is refused: resumed from it, the run would not follow its writer.
TEST(Verlet, AHistoryWithoutItsCycleIsAnError)
{
    for (const auto& state : std::vector<std::map<std::string, scalar>>{
             {{"verletSteps", 3}}, {{"verletStepsSinceEuler", -1}}, {{"verletStepsSinceEuler", 2.5}}})
    {
        TimeDirectory written;
        written.timeIndex = 10;
        written.state = state;
        auto resumed = integrator("verlet", "eulerInterval 40;");
        EXPECT_THROW(resumed->restore(written, true), FatalError);
        EXPECT_NO_THROW(resumed->restore(written, false));
    }
    // Initial conditions (step 0) that give a history start a cycle without a counter.
    TimeDirectory initial;
    auto fresh = integrator("verlet", "eulerInterval 40;");
    EXPECT_NO_THROW(fresh->restore(initial, true));
    EXPECT_EQ(fresh->state().at("verletStepsSinceEuler"), 0);
    TimeDirectory written;
    written.timeIndex = 10;
    written.state = {{"verletStepsSinceEuler", 45}};
    auto resumed = integrator("verlet", "eulerInterval 40;");
    resumed->restore(written, true);
    EXPECT_EQ(resumed->state().at("verletStepsSinceEuler"), 5);
}

} // namespace

} // namespace verletTest
