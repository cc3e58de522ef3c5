// The side walls' friction of a narrow channel (gsph::SidewallFriction),
// built as a case builds it from constant/sidewallProperties: the coulomb
// model's deceleration is 2 mu_w p / (rho W) (Jop, Forterre & Pouliquen
// 2005) with mu_w given as a coefficient or as an angle, none under tension,
// bounded by the material's mu(I) only where asked, and 'none' turns the
// model off; bad input names the key and the choices.

#include "bodyForces/CoulombSidewalls.H"
#include "bodyForces/SidewallFriction.H"

#include "io/Dictionary.H"

#include "ExpectError.H"

#include <gtest/gtest.h>

#include <cmath>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace sidewallFrictionTest
{

namespace
{

using gsph::Dictionary;
using gsph::scalar;

//- The model of the dictionary text.
std::unique_ptr<gsph::SidewallFriction> model(const std::string& text)
{
    return gsph::SidewallFriction::create(Dictionary::readString(text, "sidewallProperties"));
}

TEST(SidewallFriction, CoulombDecelerationIsTwoMuPOverRhoW)
{
    const auto walls = model("sidewallFriction coulomb;\ncoulombCoeffs { width 0.045; muW 0.4; }\n");
    ASSERT_TRUE(walls);
    EXPECT_EQ(walls->name(), "coulomb");
    EXPECT_DOUBLE_EQ(walls->width(), 0.045);
    EXPECT_FALSE(walls->limitedByMaterial());
    EXPECT_NEAR(walls->deceleration(300, 1550, 0.38), 2*0.4*300/(1550*0.045), 1e-12)
        << "unbounded walls take mu_w whatever the material's friction";
    EXPECT_EQ(walls->deceleration(0, 1550, 0.38), 0);
    EXPECT_EQ(walls->deceleration(-50, 1550, 0.38), 0) << "a wall under tension holds nothing";
}

TEST(SidewallFriction, LimitByMaterialFrictionTakesTheSmallerCoefficient)
{
    const auto walls = model
    (
        "sidewallFriction coulomb;\ncoulombCoeffs { width 0.045; thetaW 24.8; limitByMaterialFriction yes; }\n"
    );
    ASSERT_TRUE(walls);
    EXPECT_TRUE(walls->limitedByMaterial());
    const scalar muW = std::tan(24.8*M_PI/180);
    // Below mu_w the material shears beside the walls and they take its mu(I) p ...
    EXPECT_NEAR(walls->deceleration(300, 1550, 0.382), 2*0.382*300/(1550*0.045), 1e-12);
    // ... above it the walls slip and take mu_w p.
    EXPECT_NEAR(walls->deceleration(300, 1550, 0.6), 2*muW*300/(1550*0.045), 1e-12);
    EXPECT_EQ(walls->deceleration(-50, 1550, 0.382), 0) << "a wall under tension holds nothing";
}

TEST(SidewallFriction, AngleGivesItsTangent)
{
    const auto walls = model("sidewallFriction coulomb;\ncoulombCoeffs { width 0.045; thetaW 24.8; }\n");
    const auto* coulomb = dynamic_cast<const gsph::CoulombSidewalls*>(walls.get());
    ASSERT_NE(coulomb, nullptr);
    EXPECT_NEAR(coulomb->mu(), std::tan(24.8*M_PI/180), 1e-14);
}

TEST(SidewallFriction, NoneIsPlaneStrain)
{
    EXPECT_FALSE(model("sidewallFriction none;\n"));
}

TEST(SidewallFriction, BadInputNamesTheKey)
{
    gsph::test::expectError([] { model("sidewallFriction janssen;\n"); }, {"janssen", "coulomb", "none"});
    gsph::test::expectError([] { model("sidewallFriction coulomb;\n"); }, {"coulombCoeffs"});
    gsph::test::expectError
    (
        [] { model("sidewallFriction coulomb;\ncoulombCoeffs { width 0.045; }\n"); }, {"muW", "thetaW"}
    );
    gsph::test::expectError
    (
        [] { model("sidewallFriction coulomb;\ncoulombCoeffs { width -1; muW 0.3; }\n"); }, {"width"}
    );
    gsph::test::expectError
    (
        [] { model("sidewallFriction coulomb;\ncoulombCoeffs { widht 0.045; muW 0.3; }\n"); }, {"widht", "width"}
    );
    gsph::test::expectError
    (
        [] { model("sidewallFriction coulomb;\ncoulombCoeffs { width 0.045; muW 0.3; limitByMaterialFriction 2; }\n"); },
        {"limitByMaterialFriction"}
    );
}

} // namespace

} // namespace sidewallFrictionTest
