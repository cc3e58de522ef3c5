// The pieces particleGen builds a case from: boxes, blocks of material (and
// their fit to the tank), openings in the walls, the lattice's sites and the
// builder of the particle set.

#include "ExpectError.H"
#include "io/Dictionary.H"
#include "preProcessing/AxisBox.H"
#include "preProcessing/LatticeSettings.H"
#include "preProcessing/LatticeSites.H"
#include "preProcessing/MaterialBlock.H"
#include "preProcessing/ParticleBuilder.H"
#include "preProcessing/TankFaces.H"
#include "preProcessing/WallOpening.H"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace particleGenerationTest
{

using namespace gsph;
using gsph::test::expectError;

//- A vector entry of this dimension from its first dim components (x, then y, then z).
std::string entry(double x, double y, double z)
{
    return dim == 2 ? "(" + std::to_string(x) + " " + std::to_string(y) + ")"
                    : "(" + std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(z) + ")";
}

//- A vector of this dimension with the vertical last.
Vector point(double x, double horizontal, double vertical)
{
    Vector p;
    if constexpr (dim == 2) p << x, vertical;
    else p << x, horizontal, vertical;
    return p;
}

TEST(ParticleGeneration, boxContainsItsLowerCornerAndNotItsUpper)
{
    const Dictionary dict = Dictionary::readString
    (
        "min " + entry(0, 0, 0) + ";\nmax " + entry(1, 2, 3) + ";\n", "particleGenDict"
    );
    const AxisBox box = AxisBox::read(dict);
    EXPECT_TRUE(box.contains(Vector::Zero()));
    EXPECT_FALSE(box.contains(box.max));
    EXPECT_TRUE(box.contains(0.5*box.max));
    EXPECT_DOUBLE_EQ(box.extent()[0], 1.0);
}

TEST(ParticleGeneration, boxWithMaxNotAboveMinNamesItsKey)
{
    const Dictionary dict = Dictionary::readString
    (
        "min " + entry(0, 0, 0) + ";\nmax " + entry(1, 0, 3) + ";\n", "particleGenDict"
    );
    expectError([&] { AxisBox::read(dict); }, {"max must exceed min", "particleGenDict", "max"});
}

TEST(ParticleGeneration, blockOutsideTheTankIsRefusedAndOneInsideKept)
{
    const Dictionary tankDict = Dictionary::readString
    (
        "min " + entry(0, 0, 0) + ";\nmax " + entry(1, 1, 1) + ";\n", "particleGenDict"
    );
    const AxisBox tank = AxisBox::read(tankDict);
    const Dictionary inside = Dictionary::readString
    (
        "min " + entry(0, 0, 0) + ";\nmax " + entry(0.5, 0.5, 0.5) + ";\n", "particleGenDict"
    );
    MaterialBlock kept = MaterialBlock::read(inside, "column");
    kept.fitInto(tank, inside);
    EXPECT_DOUBLE_EQ(kept.height(), 0.5);
    EXPECT_NEAR(kept.boxVolume(), std::pow(0.5, dim), 1e-15);
    const Dictionary outside = Dictionary::readString
    (
        "min " + entry(0, 0, 0) + ";\nmax " + entry(1.5, 0.5, 0.5) + ";\n", "particleGenDict"
    );
    MaterialBlock refused = MaterialBlock::read(outside, "column");
    expectError([&] { refused.fitInto(tank, outside); }, {"block 'column' is not inside the tank", "max"});
}

TEST(ParticleGeneration, cylinderMayBeCutOnlyByTankFacesThroughItsAxis)
{
    if constexpr (dim == 3)
    {
        const Dictionary tankDict = Dictionary::readString("min (0 0 0);\nmax (1 1 1);\n", "particleGenDict");
        const AxisBox tank = AxisBox::read(tankDict);
        // A quarter column: its axis on the edge x = y = 0, cut by the faces x = 0 and y = 0.
        const Dictionary quarter = Dictionary::readString
        (
            "shape cylinder;\ncentre (0 0 0);\nradius 0.2;\nheight 0.4;\n", "particleGenDict"
        );
        MaterialBlock kept = MaterialBlock::read(quarter, "column");
        kept.fitInto(tank, quarter);
        EXPECT_TRUE(kept.box.min.isApprox(Vector::Zero()));
        EXPECT_DOUBLE_EQ(kept.box.max[0], 0.2);
        EXPECT_DOUBLE_EQ(kept.height(), 0.4);
        EXPECT_TRUE(kept.contains(Vector(0.1, 0.1, 0.1)));
        EXPECT_FALSE(kept.contains(Vector(0.15, 0.15, 0.1)));
        // Off its axis: cut by x = 0 a tenth of a radius from the axis.
        const Dictionary offAxis = Dictionary::readString
        (
            "shape cylinder;\ncentre (0.02 0.5 0);\nradius 0.2;\nheight 0.4;\n", "particleGenDict"
        );
        MaterialBlock refused = MaterialBlock::read(offAxis, "column");
        expectError([&] { refused.fitInto(tank, offAxis); }, {"only by a tank face through its axis", "centre"});
    }
    else
    {
        const Dictionary cylinder = Dictionary::readString("shape cylinder;\n", "particleGenDict");
        expectError([&] { MaterialBlock::read(cylinder, "column"); }, {"a cylinder is a 3-D block", "shape"});
    }
}

TEST(ParticleGeneration, blockCoversWhatLiesOverItWithinItsMargin)
{
    const Dictionary dict = Dictionary::readString
    (
        "min " + entry(0, 0, 0) + ";\nmax " + entry(0.5, 0.5, 0.5) + ";\n", "particleGenDict"
    );
    const MaterialBlock block = MaterialBlock::read(dict, "column");
    EXPECT_TRUE(block.covers(point(0.25, 0.25, 2.0), 0));
    EXPECT_FALSE(block.covers(point(0.6, 0.25, 0.25), 0.05));
    EXPECT_TRUE(block.covers(point(0.54, 0.25, 0.25), 0.05));
}

TEST(ParticleGeneration, latticeSettingsReadTheirDefaultsAndRefuseAnUnknownLattice)
{
    const LatticeSettings lattice = LatticeSettings::read(Dictionary::readString("spacing 0.5;\n", "particleGenDict"));
    EXPECT_DOUBLE_EQ(lattice.spacing, 0.5);
    EXPECT_FALSE(lattice.staggered);
    EXPECT_FALSE(lattice.fitBoxes);
    EXPECT_EQ(lattice.wallLayers, 3);
    EXPECT_DOUBLE_EQ(lattice.cellVolume(), std::pow(0.5, dim));
    const Dictionary hexagonal = Dictionary::readString("spacing 0.5;\nlattice hexagonal;\n", "particleGenDict");
    expectError([&] { LatticeSettings::read(hexagonal); }, {"hexagonal", "square", "staggered", "lattice"});
    const Dictionary thin = Dictionary::readString("spacing 0.5;\nwallLayers 0;\n", "particleGenDict");
    expectError([&] { LatticeSettings::read(thin); }, {"wallLayers"});
}

TEST(ParticleGeneration, latticeSitesFillABoxAtHalfASpacingFromItsFaces)
{
    int count = 0;
    Vector first = Vector::Constant(-1);
    latticeSites::forEachSite(Vector::Zero(), Vector::Constant(1.0), 0.25, [&](const Vector& x, const std::array<int, dim>&)
    {
        if (count++ == 0) first = x;
    });
    EXPECT_EQ(count, static_cast<int>(std::pow(4, dim)));
    EXPECT_TRUE(first.isApprox(Vector::Constant(0.125)));
    EXPECT_EQ(latticeSites::sites(0, 1.0, 0.3), 3);
}

TEST(ParticleGeneration, fittedCountsRoundTheBoxToWholeParticles)
{
    AxisBox box;
    box.max = Vector::Constant(0.053);
    const Vector counts = latticeSites::fittedCounts(box, 0.004);
    EXPECT_DOUBLE_EQ(counts[0], 13.0);
    box.max[0] = 0.001;
    EXPECT_DOUBLE_EQ(latticeSites::fittedCounts(box, 0.004)[0], 1.0);
}

TEST(ParticleGeneration, openingsRefuseThePlugGroupOfAWall)
{
    const std::string opening = "openings { orifice { min " + entry(0.4, 0, -0.1) + "; max " + entry(0.6, 1, 0)
        + "; plugGroup 3; } }\n";
    const Dictionary dict = Dictionary::readString(opening, "particleGenDict");
    const auto openings = WallOpening::readAll(dict, {{"left", 4}});
    ASSERT_EQ(openings.size(), 1u);
    EXPECT_EQ(openings[0].plugGroup, 3);
    EXPECT_EQ(openings[0].name, "orifice");
    expectError([&] { WallOpening::readAll(dict, {{"bottom", 3}}); },
                {"plugGroup 3 of opening 'orifice' is the group of wall 'bottom'", "plugGroup"});
}

TEST(ParticleGeneration, tankFacesNameEachAxisAndTheVerticalLast)
{
    EXPECT_EQ(TankFaces::of(0).first, "left");
    EXPECT_EQ(TankFaces::of(latticeSites::vertical).first, "bottom");
    EXPECT_EQ(TankFaces::all().size(), static_cast<size_t>(2*dim));
    EXPECT_NE(TankFaces::list().find("top"), std::string::npos);
}

TEST(ParticleGeneration, builderNumbersParticlesInOrderWithTheirVolumes)
{
    ParticleBuilder build;
    build.add(Vector::Zero(), Vector::Zero(), 0, 0, 2.0);
    build.add(Vector::Constant(1.0), Vector::Constant(0.5), 1, 3, 4.0);
    ASSERT_EQ(build.set().nReal(), 2u);
    EXPECT_EQ(build.set().id[1], 1);
    EXPECT_EQ(build.set().group[1], 3);
    EXPECT_DOUBLE_EQ(build.volume(1), 4.0);
    EXPECT_TRUE(build.set().velocity[1].isApprox(Vector::Constant(0.5)));
}

} // namespace particleGenerationTest
