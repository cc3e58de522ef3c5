// The friction pass (gsph::FrictionBounds) on a hand-made set of particles:
// without side walls or coulomb walls it sets no bound; the side walls'
// bound is 2 mu_w p / (rho W) on material particles only, none under
// tension, in every direction of the plane (bounded by the material's
// mu(I), they refuse to run without it); a coulomb wall's bound is mu_w
// times the wall's push along the normal into the material, none where the
// wall pulls, and it takes only the velocity along the wall. Two coulomb
// wall groups meeting at a corner each get a slot with their own bound
// mu_w N along their own normal (a frictionless one none), and in 3D a
// particle sliding along the corner's edge loses the sum of both. Applied,
// each bound stops a slow particle and slows a fast one along its own direction.
// The 3D build runs the coulomb-wall tests (side walls are a plane model).

#include "boundaries/BoundaryConditions.H"
#include "bodyForces/SidewallFriction.H"
#include "io/Dictionary.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "sph/FrictionBounds.H"

#include "ExpectError.H"

#include <gtest/gtest.h>

#include <cmath>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace frictionBoundsTest
{

namespace
{

using gsph::Dictionary;
using gsph::scalar;
using gsph::Vector;

constexpr scalar rho = 1550;
constexpr scalar width = 0.045;
constexpr scalar muW = 0.4;

//- Four particles: three material (pressures set by the test), one wall of group 1.
gsph::ParticleSet particles()
{
    gsph::ParticleSet p;
    p.resize(4);
    for (int k = 0; k < 4; ++k)
    {
        p.position[k] = Vector::Zero();
        p.position[k][0] = 0.01*k;
        p.velocity[k] = Vector::Zero();
        p.density[k] = rho;
        p.mass[k] = 1;
        p.type[k] = k < 3 ? gsph::material : gsph::boundary;
        p.group[k] = k < 3 ? 0 : 1;
        p.id[k] = k;
    }
    return p;
}

//- The boundary conditions with group 1 a wall of the given text ("" for no-slip).
gsph::BoundaryConditions walls(const gsph::ParticleSet& p, const std::string& wall)
{
    return gsph::BoundaryConditions
    (
        Dictionary::readString
        (
            "boundaries { floor { group 1; motion fixed; " + wall + " } }\n", "boundaryProperties"
        ),
        p
    );
}

//- Coulomb side walls W apart with friction coefficient muW (and more entries of their block).
std::unique_ptr<gsph::SidewallFriction> sidewalls(const std::string& extra = "")
{
    return gsph::SidewallFriction::create
    (
        Dictionary::readString
        (
            "sidewallFriction coulomb;\ncoulombCoeffs { width " + std::to_string(width) + "; muW "
          + std::to_string(muW) + "; " + extra + "}\n",
            "sidewallProperties"
        )
    );
}

TEST(FrictionBounds, NothingWithoutSideWallsOrCoulombWalls)
{
    const auto p = particles();
    gsph::FrictionBounds friction(nullptr);
    friction.markWalls(p, walls(p, ""));
    for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(friction.wallMu()[i], -1);
    friction.setSidewalls(p, {100, 200, 300, 400}, nullptr);
    EXPECT_FALSE(friction.any());
    EXPECT_EQ(friction.sidewalls(), nullptr);
    Vector v = Vector::Constant(0.3);
    friction.apply(v, 0, 1);
    EXPECT_EQ(v, Vector::Constant(0.3)) << "no bound, no friction";
}

TEST(FrictionBounds, SidewallBoundIsTwoMuPOverRhoWOnMaterial)
{
    if (gsph::dim != 2) GTEST_SKIP() << "side walls are a plane model: 3D refuses them (SidewallFriction3DTest)";
    const auto p = particles();
    gsph::FrictionBounds friction(sidewalls());
    friction.markWalls(p, walls(p, ""));
    friction.setSidewalls(p, {300, -50, 0, 900}, nullptr);
    ASSERT_TRUE(friction.any());
    const scalar bound = 2*muW*300/(rho*width);
    EXPECT_NEAR(friction.sidewallFriction().bound(0), bound, 1e-12);
    EXPECT_EQ(friction.sidewallFriction().bound(1), 0) << "walls under tension hold nothing";
    EXPECT_EQ(friction.sidewallFriction().bound(2), 0);
    EXPECT_EQ(friction.sidewallFriction().bound(3), 0) << "a wall particle feels no side walls";

    // Every direction of the plane lies along the side walls: a fast particle
    // loses dt b of its speed and keeps its direction, a slow one stops.
    const scalar dt = 0.01;
    Vector fast = Vector::Zero();
    fast[0] = 0.6;
    fast[1] = -0.8;
    friction.apply(fast, 0, dt);
    EXPECT_NEAR(fast.norm(), 1 - dt*bound, 1e-12);
    EXPECT_NEAR(fast[1]/fast[0], -0.8/0.6, 1e-12);
    Vector slow = Vector::Zero();
    slow[1] = 0.5*dt*bound;
    friction.apply(slow, 0, dt);
    EXPECT_EQ(slow, Vector::Zero()) << "the friction stops a particle, never reverses it";
}

TEST(FrictionBounds, SidewallsBoundedByTheMaterialNeedItsFriction)
{
    if (gsph::dim != 2) GTEST_SKIP() << "side walls are a plane model: 3D refuses them (SidewallFriction3DTest)";
    const auto p = particles();
    gsph::FrictionBounds friction(sidewalls("limitByMaterialFriction yes; "));
    friction.markWalls(p, walls(p, ""));
    gsph::test::expectError([&] { friction.setSidewalls(p, {300, -50, 0, 900}, nullptr); }, {"mu(I)", "stressTensor"});
}

TEST(FrictionBounds, CoulombWallBoundIsMuTimesThePush)
{
    const auto p = particles();
    gsph::FrictionBounds friction(nullptr);
    friction.markWalls(p, walls(p, "wall coulomb; muW 0.3;"));
    EXPECT_EQ(friction.wallMu()[0], -1);
    EXPECT_EQ(friction.wallMu()[3], 0.3);

    // A floor below particles 0 and 1: its colour gradient points down (into
    // the wall). It pushes particle 0 up with 5 m/s^2 and pulls particle 1 down.
    ASSERT_EQ(friction.slots(), 1u);
    EXPECT_EQ(friction.wallSlot()[3], 0);
    friction.resetWallSums(p.nReal());
    const Vector down = -Vector::Unit(gsph::dim - 1);
    friction.wallColour()[0] = 2*down;
    friction.wallForce()[0] = -5*down;
    friction.wallColour()[1] = 2*down;
    friction.wallForce()[1] = 5*down;
    friction.setWalls(p);
    ASSERT_TRUE(friction.any());
    EXPECT_NEAR(friction.wallFriction(0).bound(0), 1.5, 1e-12);
    EXPECT_EQ(friction.wallFriction(0).bound(1), 0) << "a wall that pulls holds nothing";
    EXPECT_EQ(friction.wallFriction(0).bound(2), 0) << "no wall in reach";

    // Along the wall the speed drops by dt mu_w N; across it nothing changes.
    const scalar dt = 0.1;
    Vector v = -0.2*down;
    v[0] = 1;
    friction.apply(v, 0, dt);
    EXPECT_NEAR(v[0], 1 - dt*1.5, 1e-12);
    EXPECT_NEAR(v.dot(-down), 0.2, 1e-12);
}

TEST(FrictionBounds, CoulombWallsMeetingAtACornerEachHoldByTheirOwnPush)
{
    // Particle 3 a floor of mu 0.3 (group 1), particle 2 a side wall of mu 0.5
    // (group 2), and a frictionless coulomb wall (group 3) that has no slot.
    auto p = particles();
    p.type[2] = gsph::boundary;
    p.group[2] = 2;
    p.resize(5);
    p.position[4] = Vector::Zero();
    p.velocity[4] = Vector::Zero();
    p.density[4] = rho;
    p.mass[4] = 1;
    p.id[4] = 4;
    p.type[4] = gsph::boundary;
    p.group[4] = 3;
    const gsph::BoundaryConditions corner
    (
        Dictionary::readString
        (
            "boundaries { floor { group 1; motion fixed; wall coulomb; muW 0.3; }\n"
            "             side { group 2; motion fixed; wall coulomb; muW 0.5; }\n"
            "             glass { group 3; motion fixed; wall coulomb; muW 0; } }\n",
            "boundaryProperties"
        ),
        p
    );
    gsph::FrictionBounds friction(nullptr);
    friction.markWalls(p, corner);
    ASSERT_EQ(friction.slots(), 2u);
    EXPECT_EQ(friction.wallSlot()[3], 0);
    EXPECT_EQ(friction.wallSlot()[2], 1);
    EXPECT_EQ(friction.wallSlot()[4], -1) << "a frictionless wall holds nothing and tilts no normal";
    EXPECT_EQ(friction.wallMu()[4], 0);

    // Particle 0 in the corner: the floor pushes it up by 4, the side wall
    // (x = 0 side) along +x by 2, each along its own normal.
    friction.resetWallSums(p.nReal());
    const Vector up = Vector::Unit(gsph::dim - 1);
    const Vector across = Vector::Unit(0);
    const size_t slots = friction.slots();
    friction.wallColour()[0*slots + 0] = -up;
    friction.wallForce()[0*slots + 0] = 4*up;
    friction.wallColour()[0*slots + 1] = -across;
    friction.wallForce()[0*slots + 1] = 2*across;
    friction.setWalls(p);
    EXPECT_NEAR(friction.wallFriction(0).bound(0), 0.3*4, 1e-12);
    EXPECT_NEAR(friction.wallFriction(1).bound(0), 0.5*2, 1e-12);

    // In 3D, sliding along the corner's edge (y), the speed drops by
    // dt (mu_1 N_1 + mu_2 N_2), the sum of both bounds.
    if (gsph::dim == 3)
    {
        const scalar dt = 0.01;
        Vector v = Vector::Unit(1);
        friction.apply(v, 0, dt);
        EXPECT_NEAR(v[1], 1 - dt*(0.3*4 + 0.5*2), 1e-12);
        EXPECT_NEAR(v[0], 0, 1e-12);
        EXPECT_NEAR(v[2], 0, 1e-12);
    }
}

} // namespace

} // namespace frictionBoundsTest
