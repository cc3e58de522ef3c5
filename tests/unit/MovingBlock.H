#pragma once
// The test problem of the time-integrator tests: a small isolated block of
// weakly compressible fluid, no boundaries, no gravity, no viscosity, set
// moving by a smooth velocity field, advanced as gsph::SolverRun::run() does:
// prepare(t), computeRates(), then step(system, t, dt), prepare(t + dt),
// computeRates(), ...

#include "boundaries/BoundaryConditions.H"
#include "equationOfState/TaitEquationOfState.H"
#include "io/Dictionary.H"
#include "LatticeBlock.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "sph/SphSchemes.H"
#include "sph/SphSystem.H"
#include "timeControl/TimeIntegrator.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

namespace gsph
{
namespace test
{

//- Particle spacing, reference density, speed of sound of the block.
inline constexpr scalar dx = 0.05;
inline constexpr scalar rho0 = 1000;
inline constexpr scalar c0 = 10;
//- Particles per side.
inline constexpr int side = 10;
//- Velocity scale of the initial field (Mach 0.05).
inline constexpr scalar U = 0.5;

//- A side^dim block of material particles at rest density, ids 0..n-1, moving
//  with a smooth (non-solenoidal, rotational) velocity field.
inline ParticleSet block()
{
    ParticleSet p = latticeBlock(side, dx, rho0);
    const scalar L = side*dx;
    for (size_t k = 0; k < p.size(); ++k)
    {
        const Vector& x = p.position[k];
        p.velocity[k][0] = U*(0.6*std::sin(2*M_PI*x[1]/L) + 0.4*std::cos(M_PI*x[0]/L));
        p.velocity[k][1] = U*(0.5*std::cos(2*M_PI*x[0]/L) - 0.3*std::sin(M_PI*x[1]/L));
    }
    return p;
}

//- The system of the block: default scheme (wendlandC2, h = 1.3 dx, no
//  artificial viscosity, no diffusion, no viscous term), Tait gamma = 7.
inline std::unique_ptr<SphSystem> makeSystem(const ParticleSet& particles)
{
    gsph::SphSchemes schemes;
    const gsph::TaitEquationOfState eos(rho0, c0, 7);
    gsph::BoundaryConditions boundaries(gsph::Dictionary::empty("none"), particles);
    return std::make_unique<SphSystem>
    (
        particles, schemes, dx, eos, Vector::Zero(), nullptr, nullptr, std::move(boundaries)
    );
}

//- Advance nSteps of fixed dt from t as SolverRun::run() does; rates are
//  valid on entry and on return.
inline void advance(SphSystem& system, TimeIntegrator& integrator, scalar& t, scalar dt, int nSteps)
{
    for (int k = 0; k < nSteps; ++k)
    {
        integrator.step(system, t, dt);
        t += dt;
        system.prepare(t);
        system.computeRates();
    }
}

//- Position, velocity and density of each particle by id (the system reorders).
struct State
{
    //- Positions and velocities.
    std::map<int, Vector> x, v;
    //- Densities.
    std::map<int, scalar> rho;
};

//- The state of the real particles, by id.
inline State stateOf(const ParticleSet& p)
{
    State s;
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        s.x[p.id[i]] = p.position[i];
        s.v[p.id[i]] = p.velocity[i];
        s.rho[p.id[i]] = p.density[i];
    }
    return s;
}

//- Largest position difference between two states of the same particles.
inline scalar maxPositionDifference(const State& a, const State& b)
{
    scalar worst = 0;
    for (const auto& [id, x] : a.x) worst = std::max(worst, (x - b.x.at(id)).norm());
    return worst;
}

//- The scheme called name, with the coefficients coeffs (dictionary text).
inline std::unique_ptr<TimeIntegrator> integrator(const std::string& name, const std::string& coeffs = "")
{
    const Dictionary dict = Dictionary::readString
    (
        "timeScheme " + name + ";\n" + name + "Coeffs\n{\n" + coeffs + "\n}\n", "sphSchemes"
    );
    return TimeIntegrator::create(dict);
}

//- Run from the block's initial state to time T with nSteps equal steps of scheme.
inline State runTo(TimeIntegrator& scheme, scalar T, int nSteps)
{
    auto system = makeSystem(block());
    scheme.initialise(system->particles());
    scalar t = 0;
    system->prepare(t);
    system->computeRates();
    advance(*system, scheme, t, T/nSteps, nSteps);
    EXPECT_NEAR(t, T, 1e-12);
    return stateOf(system->particles());
}

//- The acoustic step limit h/c0 = 6.5e-3 s; dt = 2e-3 s is Courant 0.31.
inline constexpr scalar stableDt = 2e-3;

} // namespace test
} // namespace gsph
