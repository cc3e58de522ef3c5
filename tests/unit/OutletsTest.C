// The outlets (Outlets): the material particles inside a box are removed and
// their mass and number kept, wall particles in it and material outside it
// stay, what has left survives a restart through the run's state (a record
// that is negative or not a whole count refused), and a box
// within the kernel's reach of a wall, over material at the start or outside
// the domain is refused.

#include "boundaries/Outlets.H"
#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/TimeDirectory.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace outletsTest
{

namespace
{

using gsph::dim;
using gsph::ParticleSet;
using gsph::Vector;

//- A point at height y (the last axis), x along the first, 0 elsewhere.
Vector at(double x, double y)
{
    Vector p = Vector::Zero();
    p[0] = x;
    p[dim - 1] = y;
    return p;
}

//- Outlets read from the text of an outlets entry.
gsph::Outlets outlets(const std::string& text)
{
    const auto dict = gsph::Dictionary::readString("outlets {" + text + "}", "boundaryProperties");
    return gsph::Outlets(dict.subDict("outlets"));
}

//- The box entry of one outlet below y = -0.04 (and a second, to the right, if asked).
std::string boxes(bool two)
{
    const std::string far = dim == 3 ? " 1" : "";
    const std::string near = dim == 3 ? " -1" : "";
    std::string text = "bin { min (-1" + near + " -1); max (1" + far + " -0.04); }";
    if (two) text += " side { min (0.5" + near + " -1); max (1" + far + " 1); }";
    return text;
}

//- A particle set of one particle of the given type at x.
ParticleSet single(const Vector& x, int type)
{
    ParticleSet p;
    p.resize(1);
    p.position[0] = x;
    p.type[0] = type;
    p.mass[0] = 1;
    return p;
}

//- The error checkClearOf gives (empty: none).
std::string clearance(const gsph::Outlets& out, const ParticleSet& p, double reach)
{
    try
    {
        out.checkClearOf(p, reach);
    }
    catch (const gsph::FatalError& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Outlets, DrainsTheMaterialInsideAndKeepsItsMass)
{
    gsph::Outlets out = outlets(boxes(true));
    EXPECT_TRUE(out.any());
    EXPECT_EQ(out.boxCount(), 2u);
    ParticleSet p;
    p.resize(5);
    const Vector x[5] = {at(0, -0.05), at(0, 0.1), at(0, -0.06), at(0.7, 0.2), at(0.2, -0.05)};
    const int type[5] = {gsph::material, gsph::material, gsph::boundary, gsph::material, gsph::material};
    for (int i = 0; i < 5; ++i)
    {
        p.position[i] = x[i];
        p.type[i] = type[i];
        p.mass[i] = 0.5 + i;
        p.id[i] = i;
    }
    EXPECT_TRUE(out.drain(p));
    // Particle 0 and 4 fell into the bin, 3 into the side box; 1 is in the silo, 2 is a wall.
    ASSERT_EQ(p.nReal(), 2u);
    EXPECT_EQ(p.id[0], 1);
    EXPECT_EQ(p.id[1], 2);
    EXPECT_EQ(out.count(), 3);
    EXPECT_DOUBLE_EQ(out.mass(), 0.5 + 3.5 + 4.5);
    EXPECT_FALSE(out.drain(p));
    EXPECT_EQ(out.count(), 3);
}

TEST(Outlets, WhatHasLeftSurvivesARestart)
{
    gsph::Outlets out = outlets(boxes(false));
    ParticleSet p;
    p.resize(1);
    p.position[0] = at(0, -0.5);
    p.type[0] = gsph::material;
    p.mass[0] = 2.25;
    out.drain(p);
    gsph::Outlets resumed = outlets(boxes(false));
    gsph::TimeDirectory written;
    written.state = out.state();
    resumed.restore(written);
    EXPECT_EQ(resumed.count(), 1);
    EXPECT_DOUBLE_EQ(resumed.mass(), 2.25);
    gsph::Outlets fresh = outlets(boxes(false));
    gsph::TimeDirectory before;
    before.state = {{"deltaT", 1e-5}};
    fresh.restore(before);
    EXPECT_EQ(fresh.count(), 0);
    EXPECT_EQ(fresh.mass(), 0);
}

TEST(Outlets, ARecordThatNoRunWritesIsAnError)
{
    for (const auto& [key, value] : std::vector<std::pair<std::string, double>>{
             {"outletMass", -1}, {"outletParticles", -1}, {"outletParticles", 2.5}})
    {
        gsph::TimeDirectory written;
        written.state = {{"outletMass", 1}, {"outletParticles", 3}};
        written.state[key] = value;
        gsph::Outlets resumed = outlets(boxes(false));
        try
        {
            resumed.restore(written);
            ADD_FAILURE() << key << " " << value << " was accepted";
        }
        catch (const gsph::FatalError& e)
        {
            EXPECT_NE(e.where().find(key), std::string::npos) << e.where();
        }
    }
}

TEST(Outlets, ABoxWithMaxBelowMinIsAnError)
{
    const std::string bad = dim == 3 ? "bin { min (0 0 0); max (1 1 -1); }" : "bin { min (0 0); max (1 -1); }";
    try
    {
        outlets(bad);
        FAIL() << "no error";
    }
    catch (const gsph::FatalError& e)
    {
        EXPECT_NE(std::string(e.what()).find("outlet 'bin'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("boundaryProperties"), std::string::npos) << e.what();
    }
}

TEST(Outlets, ABoxWithinTheKernelsReachOfAWallIsRefused)
{
    const gsph::Outlets out = outlets(boxes(false));
    // A wall particle 0.01 below the floor, 0.03 above the bin's top.
    const ParticleSet wall = single(at(0, -0.01), gsph::boundary);
    EXPECT_EQ(clearance(out, wall, 0.029), "");
    const std::string error = clearance(out, wall, 0.031);
    EXPECT_NE(error.find("outlet 'bin'"), std::string::npos) << error;
    EXPECT_NE(error.find("kernel's reach"), std::string::npos) << error;
    EXPECT_NE(error.find("1 particle of a wall"), std::string::npos) << error;
    EXPECT_NE(error.find("boundaryProperties"), std::string::npos) << error;
    // Beyond the box's corner (0.018 across, 0.024 up): the distance is to the corner, 0.03.
    const ParticleSet corner = single(at(1.018, -0.016), gsph::boundary);
    EXPECT_EQ(clearance(out, corner, 0.029), "");
    EXPECT_NE(clearance(out, corner, 0.031), "");
}

TEST(Outlets, ABoxOverMaterialAtTheStartIsRefused)
{
    const gsph::Outlets out = outlets(boxes(false));
    // Material above the box, however near, is the flow it will take.
    EXPECT_EQ(clearance(out, single(at(0, -0.039), gsph::material), 1.0), "");
    const std::string error = clearance(out, single(at(0, -0.041), gsph::material), 0.001);
    EXPECT_NE(error.find("outlet 'bin'"), std::string::npos) << error;
    EXPECT_NE(error.find("1 particle of material"), std::string::npos) << error;
}

TEST(Outlets, ABoxOutsideTheDomainIsRefusedAndOneOverlappingItKept)
{
    // The bin spans the vertical from -1 to -0.04 (and x from -1 to 1).
    const gsph::Outlets out = outlets(boxes(false));
    EXPECT_NO_THROW(out.checkOverlaps(at(-0.5, -0.5), at(0.5, 0.5)));
    try
    {
        out.checkOverlaps(at(-0.5, 0), at(0.5, 1));
        ADD_FAILURE() << "a bin below the domain was accepted";
    }
    catch (const gsph::FatalError& e)
    {
        const std::string error = e.what();
        const std::string vertical = dim == 2 ? "y" : "z";
        EXPECT_NE(error.find("outlet 'bin' lies outside the domain: along " + vertical), std::string::npos) << error;
        EXPECT_NE(error.find("boundaryProperties"), std::string::npos) << error;
    }
    // Touching the domain's face is not overlapping it.
    EXPECT_THROW(out.checkOverlaps(at(-0.5, -0.04), at(0.5, 1)), gsph::FatalError);
    EXPECT_THROW(out.checkOverlaps(at(1, -0.5), at(2, 0.5)), gsph::FatalError);
}

} // namespace outletsTest
