// Time directory names and listing, as OpenFOAM names them.

#include "core/FatalError.H"
#include "io/TimeName.H"

#include "TemporaryDirectory.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace timeNameTest
{

using namespace gsph;
namespace fs = std::filesystem;
using namespace gsph::test;

TEST(TimeName, GeneralFormatWithoutTrailingZeros)
{
    EXPECT_EQ("0", timeName(0));
    EXPECT_EQ("0", timeName(-0.0));
    EXPECT_EQ("0.05", timeName(0.05));
    EXPECT_EQ("0.1", timeName(0.1));
    EXPECT_EQ("1e-05", timeName(1e-05));
    EXPECT_EQ("2", timeName(2));
    EXPECT_EQ("2.5", timeName(2.5));
    EXPECT_EQ("100", timeName(100));
    EXPECT_EQ("1e+06", timeName(1e6));
    EXPECT_EQ("0.3", timeName(0.1 + 0.2));
    EXPECT_EQ("0.123457", timeName(0.123456789));
    EXPECT_EQ("0.123456789", timeName(0.123456789, 12));
    EXPECT_EQ("-0.5", timeName(-0.5));
    EXPECT_THROW(timeName(std::nan("")), FatalError);
}


TEST(TimeName, IsTimeName)
{
    for (const char* name : {"0", "0.05", "0.1", "1e-05", "2", "1e+06", "-0.5"})
    {
        EXPECT_TRUE(isTimeName(name)) << name;
    }
    for (const char* name : {"", "constant", "system", "VTK", "0.orig", ".0.1.tmp.123", "0.1 ", "1,5", "nan", "inf", "0x10"})
    {
        EXPECT_FALSE(isTimeName(name)) << name;
    }
}


TEST(TimeName, ListTimesSortsAndSkipsJunk)
{
    TemporaryDirectory dir;
    for (const char* name : {"2", "0.1", "0", "1e-05", "0.05", "constant", "system", "VTK", "0.orig", ".0.2.tmp.123", ".0.3.old.9"})
    {
        fs::create_directory(dir.path/name);
    }
    std::ofstream(dir.path/"3") << "a file, not a time directory\n";

    const auto times = listTimes(dir.path);
    const std::vector<std::pair<scalar, std::string>> expected
    {
        {0, "0"}, {1e-05, "1e-05"}, {0.05, "0.05"}, {0.1, "0.1"}, {2, "2"}
    };
    EXPECT_EQ(expected, times);
}


TEST(TimeName, ListTimesOfMissingCaseThrows)
{
    TemporaryDirectory dir;
    const fs::path missing = dir.path/"noCase";
    try
    {
        listTimes(missing);
        ADD_FAILURE() << "no FatalError";
    }
    catch (const FatalError& error)
    {
        EXPECT_NE(std::string(error.what()).find(missing.string()), std::string::npos) << error.what();
    }
}


TEST(TimeName, NamesTimeAtTheDigitsTheNameShows)
{
    // Every name timeName writes, at any precision, names the time it was written from.
    for (const scalar t : {0.0, 1e-05, 0.005, 0.0125, 0.1 + 0.2, 0.6574999999, 2.0, 1234.5678901})
    {
        for (int precision = 1; precision <= 17; ++precision)
        {
            EXPECT_TRUE(namesTime(timeName(t, precision), t)) << t << " at precision " << precision;
        }
    }
    // A value that does not round to the name at its digits is another time's
    // (0.011 does round to "0.01" at one digit, and so may have written it).
    EXPECT_TRUE(namesTime("0.01", 0.011));
    // Names written by hand with trailing zeros name the same times.
    EXPECT_TRUE(namesTime("0.10", 0.1));
    EXPECT_TRUE(namesTime("1.0", 1.0));
    EXPECT_FALSE(namesTime("0.10", 0.12));
    EXPECT_FALSE(namesTime("0.01", 0.5));
    EXPECT_FALSE(namesTime("0.01", 0.016));
    EXPECT_FALSE(namesTime("0.0125", 0.0126));
    EXPECT_FALSE(namesTime("0", 1e-12));
    EXPECT_FALSE(namesTime("1e-05", 2e-05));
}

TEST(TimeName, NearestTimeTakesTheEarlierOfTwoAsNear)
{
    // Binary fractions, so that 0.5 is exactly as near to 0.25 as to 0.75.
    const std::vector<std::pair<scalar, std::string>> times{{0, "0"}, {0.25, "0.25"}, {0.75, "0.75"}};
    EXPECT_EQ(nearestTime(times, 0.6).second, "0.75");
    EXPECT_EQ(nearestTime(times, 0.1).second, "0");
    EXPECT_EQ(nearestTime(times, 0.5).second, "0.25");
    EXPECT_EQ(nearestTime(times, 5.0).second, "0.75");
}

} // namespace timeNameTest
