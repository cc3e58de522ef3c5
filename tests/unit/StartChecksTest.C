// The checks of a start time's carried fields and run state (startChecks):
//  - a time scheme changed at a restart (its fields and its history of the
//    treatment's all absent) or a treatment changed (its fields absent, the
//    scheme's history of them too) starts them afresh; one field of a model
//    missing beside the others is an error naming it;
//  - the run state: outlets added for the resumed run start with nothing
//    removed, one outlets' count without the other, a rest time after the
//    start, a step that is not positive and a missing rest timer are errors
//    naming their entry; step 0 needs none of them.

#include "solver/StartChecks.H"

#include "boundaries/Outlets.H"
#include "io/Dictionary.H"
#include "io/TimeDirectory.H"
#include "timeControl/TimeIntegrator.H"

#include "ExpectError.H"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace startChecksTest
{

namespace
{

using gsph::test::expectError;
namespace startChecks = gsph::startChecks;

//- The stress treatment's fields, the Verlet scheme's own and its history of the stress.
const std::vector<std::string> treatment{"stressXX", "stressXY", "stressYY"};
const std::vector<std::string> scheme{"velocity0X", "velocity0Y", "density0"};
const std::vector<std::string> history{"stressXX0", "stressXY0", "stressYY0"};

//- Check the carried fields of a time written at step 10 from which missing are absent.
void check(const std::vector<std::string>& missing)
{
    startChecks::checkCarriedFields(treatment, scheme, history, missing, 10, "case/0.5");
}

//- The names of both lists, a then b.
std::vector<std::string> both(std::vector<std::string> a, const std::vector<std::string>& b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

//- Outlets with one box, or none.
gsph::Outlets outlets(bool any)
{
    if (!any) return gsph::Outlets();
    const std::string box = gsph::dim == 3 ? "bin { min (-1 -1 -1); max (1 1 -0.5); }" : "bin { min (-1 -1); max (1 -0.5); }";
    return gsph::Outlets(gsph::Dictionary::readString("outlets {" + box + "}", "boundaryProperties").subDict("outlets"));
}

//- A written time: at time t, step index, with the run state entries state.
gsph::TimeDirectory written(double t, long index, const std::map<std::string, double>& state)
{
    gsph::TimeDirectory d;
    d.time = t;
    d.timeIndex = index;
    d.state = state;
    return d;
}

} // namespace

TEST(StartChecks, AModelChangedAtARestartStartsAfresh)
{
    EXPECT_NO_THROW(check({}));
    // Written by the predictor-corrector, resumed with Verlet: no history at all.
    EXPECT_NO_THROW(check(both(scheme, history)));
    // Written under another treatment, resumed with this one: its fields and their history absent.
    EXPECT_NO_THROW(check(both(treatment, history)));
    EXPECT_NO_THROW(check(both(both(treatment, scheme), history)));
}

TEST(StartChecks, OneFieldOfAModelMissingIsAnError)
{
    expectError([] { check({"stressXY"}); }, {"'stressXY'", "stress treatment", "case/0.5"});
    expectError([] { check({"velocity0Y"}); }, {"'velocity0Y'", "time scheme"});
    // The scheme's history of a stress the time holds, missing beside the rest of the scheme's fields.
    expectError([] { check({"stressXY0"}); }, {"'stressXY0'", "time scheme"});
    // At step 0 (initial conditions) any of them may be given.
    EXPECT_NO_THROW(startChecks::checkCarriedFields(treatment, scheme, history, {"stressXY", "velocity0Y"}, 0, "case/0"));
}

TEST(StartChecks, TheRunStateIsOneARunWrites)
{
    const auto verlet = gsph::TimeIntegrator::create(gsph::Dictionary::readString("timeScheme verlet;", "sphSchemes"));
    const std::map<std::string, double> state{{"deltaT", 1e-5}, {"restSince", -1}, {"verletStepsSinceEuler", 3}};
    EXPECT_NO_THROW(startChecks::checkRunState(written(0.5, 10, state), *verlet, outlets(false)));
    // Outlets added for the resumed run: nothing removed yet.
    EXPECT_NO_THROW(startChecks::checkRunState(written(0.5, 10, state), *verlet, outlets(true)));
    auto oneCount = state;
    oneCount["outletMass"] = 0.1;
    expectError([&] { startChecks::checkRunState(written(0.5, 10, oneCount), *verlet, outlets(true)); },
                {"outletParticles"});
    auto late = state;
    late["restSince"] = 0.6;
    expectError([&] { startChecks::checkRunState(written(0.5, 10, late), *verlet, outlets(false)); },
                {"restSince", "found 0.6"});
    auto still = state;
    still["deltaT"] = 0;
    expectError([&] { startChecks::checkRunState(written(0.5, 10, still), *verlet, outlets(false)); }, {"deltaT"});
    auto noTimer = state;
    noTimer.erase("restSince");
    expectError([&] { startChecks::checkRunState(written(0.5, 10, noTimer), *verlet, outlets(false)); },
                {"restSince", "missing"});
    // particleGen's initial conditions: step 0, a step of 0 and no timer.
    EXPECT_NO_THROW(startChecks::checkRunState(written(0, 0, {{"deltaT", 0}}), *verlet, outlets(true)));
}

} // namespace startChecksTest
