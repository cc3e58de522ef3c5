// The rates of gsph::SphSystem (method.md eqs 5-9 with Monaghan artificial
// viscosity and Fourtakas et al. 2019 density diffusion) and the strain rate
// of the stress pass (eqs 13-14 with the Bonet & Lok correction, plain or
// extrapolated wall velocities) against a direct evaluation written here
// from the equations: every pair i != j within the support, by brute force
// over all particles, with the analytic kernel. The library visits each pair
// once through the cell slices; the sums must agree to the kernel table's
// interpolation error, on a disordered mixture of material and wall
// particles, on 1 and 2 threads (bit for bit between them). So must the
// coulomb walls' friction bounds, summed per wall group (floor and left wall
// each their own), with the walls' pressure push along each group's normal,
// and the walls' contact, which pushes out material particles moved closer
// than 0.75 dx to a wall particle.

#include "boundaries/BoundaryConditions.H"
#include "equationOfState/TaitEquationOfState.H"
#include "io/Dictionary.H"
#include "kernels/Kernel.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "rheology/Rheology.H"
#include "sph/FrictionBounds.H"
#include "sph/SphSchemes.H"
#include "sph/SphSystem.H"
#include "stressTreatment/StressTreatment.H"

#include <Eigen/LU>

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <tuple>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace sphRatesTest
{

namespace
{

using gsph::dim;
using gsph::ParticleSet;
using gsph::scalar;
using gsph::Vector;

constexpr scalar dx = 0.01;
constexpr scalar rho0 = 1000;
constexpr scalar c0 = 20;
constexpr scalar hFactor = 1.3;
constexpr scalar alpha = 0.1;
constexpr scalar delta = 0.1;

//- A 30 x 20 lattice, jittered by 0.2 dx, with random velocities and
//  densities; the bottom three rows and the left three columns are walls.
ParticleSet mixture()
{
    std::mt19937 random(7);
    std::uniform_real_distribution<scalar> jitter(-0.2*dx, 0.2*dx), speed(-0.5, 0.5), density(-5, 5);
    ParticleSet p;
    const int nx = 30, ny = 20;
    p.resize(nx*ny);
    for (int k = 0; k < nx*ny; ++k)
    {
        const int a = k % nx, b = k / nx;
        Vector x = Vector::Zero();
        x[0] = a*dx + jitter(random);
        x[dim - 1] = b*dx + jitter(random);
        const bool wall = a < 3 || b < 3;
        p.position[k] = x;
        p.velocity[k] = Vector::Zero();
        if (!wall) for (int d = 0; d < dim; ++d) p.velocity[k][d] = speed(random);
        p.density[k] = rho0 + density(random);
        p.mass[k] = rho0*std::pow(dx, dim);
        p.type[k] = wall ? gsph::boundary : gsph::material;
        p.group[k] = wall ? 1 : 0;
        p.id[k] = k;
    }
    return p;
}

//- The mixture with three material particles next to the walls moved 0.45 dx
//  towards them, head-on at the wall particle in line with each (the walls'
//  contact test): about 0.55 dx from it.
ParticleSet intruded()
{
    ParticleSet p = mixture();
    const int nx = 30;
    for (const auto& [a, b, axis] : {std::tuple{3, 5, 0}, std::tuple{3, 12, 0}, std::tuple{10, 3, dim - 1}})
    {
        p.position[b*nx + a][axis] -= 0.45*dx;
    }
    return p;
}

//- Density rate and acceleration of each particle by id.
struct Rates
{
    //- drho/dt.
    std::map<int, scalar> densityRate;
    //- dv/dt (zero for walls).
    std::map<int, Vector> acceleration;
    //- |dv/dt| of the walls' contact alone (the direct sums only).
    std::map<int, scalar> contact;
};

//- The library's rates on the given number of threads, with or without the walls' contact.
Rates library(int threads, bool contact)
{
    omp_set_num_threads(threads);
    gsph::SphSchemes schemes;
    schemes.hFactor = hFactor;
    schemes.gradientCorrection = false;
    schemes.artificialViscosity = true;
    schemes.alpha = alpha;
    schemes.diffusion = gsph::SphSchemes::Diffusion::fourtakas;
    schemes.delta = delta;
    schemes.wallContact = contact;
    // Dynamic walls: the direct sums take the walls' pressure from their density.
    schemes.extrapolateWallPressure = false;
    const ParticleSet particles = contact ? intruded() : mixture();
    gsph::BoundaryConditions boundaries(gsph::Dictionary::empty("none"), particles);
    gsph::SphSystem system
    (
        particles, schemes, dx, gsph::TaitEquationOfState(rho0, c0, 7), Vector(0, -9.81),
        nullptr, nullptr, std::move(boundaries)
    );
    system.prepare(0, true);
    system.computeRates();
    Rates r;
    const auto& p = system.particles();
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        r.densityRate[p.id[i]] = system.densityRate()[i];
        r.acceleration[p.id[i]] = system.acceleration()[i];
    }
    omp_set_num_threads(2);
    return r;
}

//- The same rates summed directly from the equations; with contact, each wall
//  particle j closer than r0 = 0.75 dx to material particle i adds
//  (c0/r0)^2 (r0 - r) r_ij/r to its acceleration. contactPairs counts those pairs.
Rates direct(bool contact, int& contactPairs)
{
    const scalar r0 = 0.75*dx;
    contactPairs = 0;
    const ParticleSet p = contact ? intruded() : mixture();
    const auto kernel = gsph::Kernel::create("wendlandC2", "test");
    const gsph::TaitEquationOfState eos(rho0, c0, 7);
    const scalar h = hFactor*dx;
    const scalar eta2 = 0.01*h*h;
    const Vector g(0, -9.81);
    Rates r;
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        const bool materialI = p.type[i] == gsph::material;
        scalar drho = 0;
        Vector acc = Vector::Zero();
        Vector push = Vector::Zero();
        const scalar Pi = eos.pressure(p.density[i]);
        for (size_t j = 0; j < p.nReal(); ++j)
        {
            const Vector rij = p.position[i] - p.position[j];
            const scalar r2 = rij.squaredNorm();
            if (j == i || r2 >= std::pow(kernel->support()*h, 2)) continue;
            const Vector gradW = kernel->gradient(rij, h);
            const Vector vij = p.velocity[i] - p.velocity[j];
            const scalar mj = p.mass[j];
            const scalar rhoj = p.density[j];
            // Eq 5.
            drho += mj*vij.dot(gradW);
            // Fourtakas et al. (2019): psi = rho_j - rho_i - rho0 g.r_ji/c0^2 ... between material particles.
            if (materialI && p.type[j] == gsph::material)
            {
                const scalar hydrostatic = rho0*g.dot(-rij)/(c0*c0);
                const scalar psi = (rhoj - p.density[i]) - hydrostatic;
                drho += 2*delta*h*c0*psi*(-rij).dot(gradW)/(r2 + eta2)*mj/rhoj;
            }
            if (!materialI) continue;
            if (contact && p.type[j] != gsph::material && r2 < r0*r0)
            {
                push += c0*c0/(r0*r0)*(r0 - std::sqrt(r2))/std::sqrt(r2)*rij;
                ++contactPairs;
            }
            // Eq 6, pressure part, and Monaghan's artificial viscosity.
            const scalar Pj = eos.pressure(rhoj);
            acc -= mj*(Pi/(p.density[i]*p.density[i]) + Pj/(rhoj*rhoj))*gradW;
            const scalar vr = vij.dot(rij);
            if (vr < 0)
            {
                const scalar mu = h*vr/(r2 + eta2);
                const scalar c = 0.5*(eos.soundSpeed(p.density[i]) + eos.soundSpeed(rhoj));
                acc -= mj*(-alpha*c*mu/(0.5*(p.density[i] + rhoj)))*gradW;
            }
        }
        r.densityRate[p.id[i]] = drho;
        r.acceleration[p.id[i]] = materialI ? Vector(acc + push + g) : Vector::Zero();
        r.contact[p.id[i]] = materialI ? push.norm() : 0;
    }
    return r;
}

//- The library's rates against the direct sums, and 1 against 2 threads bit for bit.
void expectDirectSums(bool contact)
{
    int contactPairs = 0;
    const Rates expected = direct(contact, contactPairs);
    if (contact)
    {
        ASSERT_GT(contactPairs, 0) << "no material particle within the contact distance of a wall";
    }
    const Rates one = library(1, contact);
    const Rates two = library(2, contact);
    scalar rhoScale = 0, accScale = 0;
    for (const auto& [id, d] : expected.densityRate) rhoScale = std::max(rhoScale, std::abs(d));
    // The scale of the SPH terms, without the contact's pushes, which are far larger:
    // each particle is held to it, plus its own push.
    for (const auto& [id, a] : expected.acceleration)
    {
        accScale = std::max(accScale, a.norm() - expected.contact.at(id));
    }
    ASSERT_GT(rhoScale, 0);
    ASSERT_GT(accScale, 9.81);
    int walls = 0;
    for (const auto& [id, d] : expected.densityRate)
    {
        EXPECT_NEAR(one.densityRate.at(id), d, 1e-5*rhoScale) << "particle " << id;
        EXPECT_NEAR((one.acceleration.at(id) - expected.acceleration.at(id)).norm(), 0,
                    1e-5*(accScale + expected.contact.at(id)))
            << "particle " << id;
        EXPECT_EQ(one.densityRate.at(id), two.densityRate.at(id)) << "particle " << id;
        EXPECT_EQ(one.acceleration.at(id), two.acceleration.at(id)) << "particle " << id;
        walls += one.acceleration.at(id).isZero();
    }
    EXPECT_EQ(walls, 30*3 + 3*17);
}

TEST(SphRates, SymmetricPairLoopMatchesDirectSums)
{
    expectDirectSums(false);
}

TEST(SphRates, WallContactMatchesDirectSums)
{
    expectDirectSums(true);
}

//- The given particles as a system with the Newtonian stress tensor (nu 1e-3),
//  the schemes (hFactor, the stress tensor and dynamic walls set here: the
//  direct sums take the walls' pressure and volume from their density) and the
//  boundary conditions, prepared and with its rates computed.
std::unique_ptr<gsph::SphSystem> newtonianRates
(
    gsph::SphSchemes schemes,
    const ParticleSet& particles,
    const gsph::Dictionary& boundaryDict
)
{
    schemes.hFactor = hFactor;
    schemes.viscous = gsph::SphSchemes::Viscous::stressTensor;
    schemes.extrapolateWallPressure = false;
    const gsph::Dictionary dict = gsph::Dictionary::readString
    (
        "rheology newtonian;\nnewtonianCoeffs { nu 1e-3; }\n", "rheologyProperties"
    );
    auto rheology = gsph::Rheology::create(dict);
    auto treatment = gsph::StressTreatment::create(dict, *rheology, rho0, c0);
    gsph::BoundaryConditions boundaries(boundaryDict, particles);
    auto system = std::make_unique<gsph::SphSystem>
    (
        particles, schemes, dx, gsph::TaitEquationOfState(rho0, c0, 7), Vector(0, -9.81),
        std::move(rheology), std::move(treatment), std::move(boundaries)
    );
    system->prepare(0, true);
    system->computeRates();
    return system;
}

//- The strain-rate magnitude |gammaDot| of each particle by id from the
//  library (Newtonian stress tensor), on the given number of threads.
std::map<int, scalar> libraryStrainRate(int threads, bool extrapolated)
{
    omp_set_num_threads(threads);
    gsph::SphSchemes schemes;
    schemes.extrapolateWallVelocity = extrapolated;
    const auto system = newtonianRates(schemes, mixture(), gsph::Dictionary::empty("none"));
    const auto fields = system->derivedFields();
    const auto& rate = fields.scalars.at("strainRate");
    std::map<int, scalar> r;
    for (size_t i = 0; i < system->particles().nReal(); ++i) r[system->particles().id[i]] = rate[i];
    omp_set_num_threads(2);
    return r;
}

//- The same strain rates of the material particles summed directly: M_i = sum_j V_j (x_j - x_i) (x) gradW
//  (corrected with M^-1 where det M > 0.5), walls seen with 2 v_w - <v> when
//  extrapolated (Shepard average over material neighbours), L_i = sum_j V_j
//  (v_j - v_i) (x) gradW M_i^-1, |gammaDot| = sqrt(D:D/2), D = L + L^T - tr/d I.
std::map<int, scalar> directStrainRate(bool extrapolated)
{
    const ParticleSet p = mixture();
    const auto kernel = gsph::Kernel::create("wendlandC2", "test");
    const scalar h = hFactor*dx;
    const scalar radius2 = std::pow(kernel->support()*h, 2);
    const size_t n = p.nReal();
    std::vector<Vector> seen(p.velocity.begin(), p.velocity.begin() + n);
    if (extrapolated)
    {
        for (size_t i = 0; i < n; ++i)
        {
            if (p.type[i] != gsph::boundary) continue;
            Vector sum = Vector::Zero();
            scalar weight = 0;
            for (size_t j = 0; j < n; ++j)
            {
                const scalar r2 = (p.position[i] - p.position[j]).squaredNorm();
                if (j == i || r2 >= radius2 || p.type[j] != gsph::material) continue;
                const scalar w = kernel->value(std::sqrt(r2), h);
                sum += w*p.velocity[j];
                weight += w;
            }
            if (weight > 0) seen[i] = 2*p.velocity[i] - sum/weight;
        }
    }
    std::map<int, scalar> r;
    for (size_t i = 0; i < n; ++i)
    {
        // Wall particles have no strain rate of their own (they present the material's stress).
        if (p.type[i] != gsph::material) continue;
        gsph::Tensor M = gsph::Tensor::Zero();
        gsph::Tensor L = gsph::Tensor::Zero();
        for (size_t j = 0; j < n; ++j)
        {
            const Vector rij = p.position[i] - p.position[j];
            if (j == i || rij.squaredNorm() >= radius2) continue;
            const Vector gradW = kernel->gradient(rij, h);
            const scalar volume = p.mass[j]/p.density[j];
            M += volume*(-rij)*gradW.transpose();
            L += volume*(seen[j] - seen[i])*gradW.transpose();
        }
        if (M.determinant() > 0.5) L = L*M.inverse();
        gsph::Tensor D = L + L.transpose();
        D.diagonal().array() -= D.trace()/dim;
        r[p.id[i]] = std::sqrt(0.5*D.squaredNorm());
    }
    return r;
}

TEST(SphRates, StrainRateMatchesDirectSums)
{
    for (const bool extrapolated : {false, true})
    {
        const auto expected = directStrainRate(extrapolated);
        const auto one = libraryStrainRate(1, extrapolated);
        const auto two = libraryStrainRate(2, extrapolated);
        scalar scale = 0;
        for (const auto& [id, g] : expected) scale = std::max(scale, g);
        ASSERT_GT(scale, 1);
        for (const auto& [id, g] : expected)
        {
            EXPECT_NEAR(one.at(id), g, 1e-5*scale) << "particle " << id << (extrapolated ? ", extrapolated walls" : "");
            EXPECT_EQ(one.at(id), two.at(id)) << "particle " << id;
        }
    }
}

//- The coulomb walls' friction bound of each material particle by id, per slot,
//  from the library on the given number of threads: the mixture's floor (the
//  bottom three rows, group 1, mu 0.3) and left wall (the left three columns
//  above it, group 2, mu 0.5) are coulomb walls of their own groups.
std::map<int, std::vector<scalar>> libraryWallBounds(int threads)
{
    omp_set_num_threads(threads);
    gsph::SphSchemes schemes;
    schemes.gradientCorrection = false;
    ParticleSet particles = mixture();
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        if (particles.type[i] == gsph::boundary && i/30 >= 3) particles.group[i] = 2;
    }
    const auto system = newtonianRates
    (
        schemes, particles,
        gsph::Dictionary::readString
        (
            "boundaries { floor { group 1; motion fixed; wall coulomb; muW 0.3; }\n"
            "             left { group 2; motion fixed; wall coulomb; muW 0.5; } }\n",
            "boundaryProperties"
        )
    );
    const gsph::FrictionBounds& friction = system->friction();
    EXPECT_EQ(friction.slots(), 2u);
    std::map<int, std::vector<scalar>> r;
    const auto& p = system->particles();
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        if (p.type[i] != gsph::material) continue;
        for (size_t k = 0; k < friction.slots(); ++k) r[p.id[i]].push_back(friction.wallFriction(k).bound(i));
    }
    omp_set_num_threads(2);
    return r;
}

//- The same bounds summed directly: per wall group g, the push F_g = sum_j m_j
//  (-(P_i/rho_i^2 + P_j/rho_j^2) gradW) and colour c_g = sum_j V_j gradW over
//  its particles j, n = -c_g/|c_g|, and the bound mu_g F_g . n where that is positive.
std::map<int, std::vector<scalar>> directWallBounds()
{
    const ParticleSet p = mixture();
    const auto kernel = gsph::Kernel::create("wendlandC2", "test");
    const gsph::TaitEquationOfState eos(rho0, c0, 7);
    const scalar h = hFactor*dx;
    const scalar radius2 = std::pow(kernel->support()*h, 2);
    const scalar mu[2] = {0.3, 0.5};
    std::map<int, std::vector<scalar>> r;
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        if (p.type[i] != gsph::material) continue;
        Vector push[2] = {Vector::Zero(), Vector::Zero()};
        Vector colour[2] = {Vector::Zero(), Vector::Zero()};
        const scalar pi = eos.pressure(p.density[i])/(p.density[i]*p.density[i]);
        for (size_t j = 0; j < p.nReal(); ++j)
        {
            const Vector rij = p.position[i] - p.position[j];
            if (p.type[j] != gsph::boundary || rij.squaredNorm() >= radius2) continue;
            const int g = j/30 >= 3 ? 1 : 0;
            const Vector gradW = kernel->gradient(rij, h);
            const scalar pj = eos.pressure(p.density[j])/(p.density[j]*p.density[j]);
            push[g] -= p.mass[j]*(pi + pj)*gradW;
            colour[g] += p.mass[j]/p.density[j]*gradW;
        }
        for (int g = 0; g < 2; ++g)
        {
            const scalar size = colour[g].norm();
            const scalar normal = size > 0 ? push[g].dot(-colour[g]/size) : 0;
            r[p.id[i]].push_back(normal > 0 ? mu[g]*normal : 0);
        }
    }
    return r;
}

TEST(SphRates, CoulombWallBoundsMatchDirectSumsPerWallGroup)
{
    const auto expected = directWallBounds();
    const auto one = libraryWallBounds(1);
    const auto two = libraryWallBounds(2);
    scalar scale = 0;
    int corner = 0;
    for (const auto& [id, b] : expected)
    {
        scale = std::max({scale, b[0], b[1]});
        corner += b[0] > 0 && b[1] > 0;
    }
    ASSERT_GT(scale, 0);
    EXPECT_GT(corner, 0) << "some particles near the corner are held by both walls";
    for (const auto& [id, b] : expected)
    {
        for (int g = 0; g < 2; ++g)
        {
            EXPECT_NEAR(one.at(id)[g], b[g], 1e-5*scale) << "particle " << id << ", wall group " << g + 1;
        }
        EXPECT_EQ(one.at(id), two.at(id)) << "particle " << id;
    }
}

} // namespace

} // namespace sphRatesTest
