// The times of rsmCompare's table: their labels, and the written time of a
// run that stands for each.

#include "ExpectError.H"
#include "TemporaryDirectory.H"
#include "postProcessing/ComparisonTime.H"

#include <gtest/gtest.h>

#include <filesystem>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace comparisonTimeTest
{

using namespace gsph;
using gsph::test::expectError;
using gsph::test::TemporaryDirectory;

TEST(ComparisonTime, ParsesTimesInTauCAndFinal)
{
    const ComparisonTime one = ComparisonTime::parse("2.50", "rsmCompareDict, key 'times'");
    EXPECT_FALSE(one.final);
    EXPECT_DOUBLE_EQ(one.tau, 2.5);
    EXPECT_EQ(one.label, "2.5");
    EXPECT_TRUE(ComparisonTime::parse("final", "here").final);
    EXPECT_TRUE(one.sameAs(ComparisonTime::parse("2.5", "here")));
    EXPECT_FALSE(one.sameAs(ComparisonTime::parse("final", "here")));
    expectError([] { ComparisonTime::parse("-1", "rsmCompareDict, key 'times'"); },
                {"expected a time in tau_c", "'-1'", "key 'times'"});
    expectError([] { ComparisonTime::parse("last", "here"); }, {"or 'final', found 'last'"});
}

TEST(ComparisonTime, PicksTheNearestWrittenTimeAndRefusesOneBeyondTheRun)
{
    TemporaryDirectory run;
    for (const char* name : {"0", "0.1", "0.2", "0.3"}) std::filesystem::create_directories(run.path/name);
    const scalar tauC = 0.1;
    EXPECT_EQ(ComparisonTime::parse("1.2", "here").pick(run.path, tauC).second, "0.1");
    EXPECT_EQ(ComparisonTime::parse("final", "here").pick(run.path, tauC).second, "0.3");
    // Half a write interval beyond the last time is still the last time; more is beyond the run.
    EXPECT_EQ(ComparisonTime::parse("3.4", "here").pick(run.path, tauC).second, "0.3");
    expectError([&] { ComparisonTime::parse("4", "here").pick(run.path, tauC); },
                {"time 4 tau_c", "beyond the last time, 0.3 s", "did not come to rest"});
}

TEST(ComparisonTime, FolderWithoutTimesIsNamed)
{
    TemporaryDirectory empty;
    expectError([&] { ComparisonTime::parse("1", "here").pick(empty.path, 0.1); },
                {"expected time directories, found none", empty.path.string()});
}

} // namespace comparisonTimeTest
