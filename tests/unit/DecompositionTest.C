// The cut tree of a decomposed run (serial communicator: the weighted medians
// of all particles on one process): every point has one owner; the parts hold
// equal counts (or loads) to the particle at each cut; the ranks near a point
// are every owner of the points within that distance, and no rank beyond it;
// slabs cut across one axis only; the tree survives its text; and a migration
// and halo over one subdomain change nothing.

#include "parallel/Decomposition.H"

#include "ExpectError.H"
#include "io/Dictionary.H"
#include "neighbours/Halo.H"
#include "parallel/Communicator.H"
#include "parallel/DecompositionMethod.H"
#include "parallel/ProcessorDomain.H"
#include "particles/ParticleSet.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace decompositionTest
{

using gsph::Communicator;
using gsph::Decomposition;
using gsph::DecompositionMethod;
using gsph::Dictionary;
using gsph::dim;
using gsph::scalar;
using gsph::Vector;

namespace
{

//- n points at random in a box 3 long, 1 wide (and 0.5 deep in 3D).
std::vector<Vector> randomPoints(unsigned seed, size_t n)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<scalar> u(0, 1);
    std::vector<Vector> x(n);
    for (auto& p : x)
    {
        p[0] = 3*u(rng);
        p[1] = u(rng);
        if constexpr (dim == 3) p[2] = 0.5*u(rng);
    }
    return x;
}

//- The method of a decomposeParDict text.
std::unique_ptr<DecompositionMethod> method(const std::string& text)
{
    return DecompositionMethod::create(Dictionary::readString(text, "decomposeParDict"));
}

//- The particle count of each rank.
std::vector<long> counts(const Decomposition& d, const std::vector<Vector>& x)
{
    std::vector<long> c(static_cast<size_t>(d.parts()), 0);
    for (const auto& p : x) ++c[d.owner(p)];
    return c;
}

} // namespace

TEST(Decomposition, BisectionBalancesToTheParticleAtEachCut)
{
    const auto x = randomPoints(3, 5000);
    const auto rcb = method("method recursiveBisection;");
    for (int parts = 1; parts <= 7; ++parts)
    {
        const Decomposition d = Decomposition::build(*rcb, parts, x, {}, x.size(), Communicator::world());
        ASSERT_EQ(d.parts(), parts);
        const auto c = counts(d, x);
        // Each level's cut lands within one particle of its share; the levels add up.
        const double share = static_cast<double>(x.size())/parts;
        for (int r = 0; r < parts; ++r)
        {
            EXPECT_LE(std::abs(static_cast<double>(c[r]) - share), 3.0) << parts << " parts, rank " << r;
        }
    }
}

TEST(Decomposition, WeightedBisectionBalancesTheLoad)
{
    auto x = randomPoints(5, 4000);
    // The heavy particles (weight 4) crowd into the first third of the box.
    std::vector<double> weight(x.size(), 1.0);
    for (size_t i = 0; i < x.size(); i += 2)
    {
        x[i][0] /= 3;
        weight[i] = 4;
    }
    const auto rcb = method("method recursiveBisection;");
    const Decomposition d = Decomposition::build(*rcb, 4, x, weight, x.size(), Communicator::world());
    std::vector<double> load(4, 0);
    for (size_t i = 0; i < x.size(); ++i) load[d.owner(x[i])] += weight[i];
    const double mean = (load[0] + load[1] + load[2] + load[3])/4;
    EXPECT_LT(gsph::ProcessorDomain::imbalanceOf(load), 1 + 3*4/mean);
    const auto c = counts(d, x);
    EXPECT_GT(*std::max_element(c.begin(), c.end()), 1.5**std::min_element(c.begin(), c.end()))
        << "balancing the load, not the count, gives the crowded third's ranks fewer particles";
}

TEST(Decomposition, RanksNearAPointAreTheOwnersWithinThatDistance)
{
    const auto x = randomPoints(7, 3000);
    const Decomposition d = Decomposition::build(*method("method recursiveBisection;"), 6, x, {}, x.size(), Communicator::world());
    std::mt19937 rng(11);
    std::uniform_real_distribution<scalar> u(-1, 1);
    const scalar width = 0.15;
    std::vector<int> near;
    for (int k = 0; k < 300; ++k)
    {
        const Vector p = x[static_cast<size_t>(k)*7];
        d.ranksNear(p, width, near);
        ASSERT_TRUE(std::is_sorted(near.begin(), near.end()));
        EXPECT_NE(std::find(near.begin(), near.end(), d.owner(p)), near.end());
        // Every owner of a point of the cube |y - p| <= width (a lattice of 5^dim, and random ones) is near.
        std::set<int> owners;
        for (int s = 0; s < 400; ++s)
        {
            Vector y = p;
            for (int a = 0; a < dim; ++a)
            {
                y[a] += s < std::pow(5, dim) ? width*(0.5*((s/static_cast<int>(std::pow(5, a))) % 5) - 1) : width*u(rng);
            }
            owners.insert(d.owner(y));
        }
        for (const int r : owners)
        {
            EXPECT_NE(std::find(near.begin(), near.end(), r), near.end()) << "rank " << r << " owns a point within " << width;
        }
        // And no rank beyond: the cube's corners span every rank listed
        // only if its region reaches into the cube (checked on a fine lattice).
        std::set<int> fine;
        const int m = 21;
        const int total = static_cast<int>(std::pow(m, dim));
        for (int s = 0; s < total; ++s)
        {
            Vector y = p;
            int rest = s;
            for (int a = 0; a < dim; ++a, rest /= m) y[a] += width*(2.0*(rest % m)/(m - 1) - 1);
            fine.insert(d.owner(y));
        }
        for (const int r : near) EXPECT_TRUE(fine.count(r)) << "rank " << r << " listed but owns nothing within " << width;
    }
}

TEST(Decomposition, SlabsCutAcrossOneAxis)
{
    for (const std::string axis : {"x", "y"})
    {
        auto x = randomPoints(13, 2000);
        const Decomposition d = Decomposition::build
        (
            *method("method slabs; slabsCoeffs { axis " + axis + "; }"), 5, x, {}, x.size(), Communicator::world()
        );
        const int a = axis[0] - 'x';
        std::sort(x.begin(), x.end(), [&](const Vector& p, const Vector& q) { return p[a] < q[a]; });
        for (size_t i = 1; i < x.size(); ++i) EXPECT_LE(d.owner(x[i - 1]), d.owner(x[i])) << "along " << axis;
        const auto c = counts(d, x);
        for (const long n : c) EXPECT_NEAR(static_cast<double>(n), 400.0, 3.0);
    }
    // longest: the box is longest in x.
    const auto x = randomPoints(17, 1000);
    const Decomposition d = Decomposition::build(*method("method slabs;"), 3, x, {}, x.size(), Communicator::world());
    Vector p = Vector::Constant(0.5);
    p[0] = 0.1;
    Vector q = p;
    q[1] = 0.99;
    EXPECT_EQ(d.owner(p), d.owner(q)) << "no cut across y";
}

TEST(Decomposition, TreeSurvivesItsText)
{
    const auto x = randomPoints(19, 1000);
    const Decomposition d = Decomposition::build(*method("method recursiveBisection;"), 5, x, {}, x.size(), Communicator::world());
    const Decomposition back = Decomposition::read(Dictionary::readString(d.text(), "uniform/decomposition"));
    EXPECT_TRUE(back == d);
    for (const auto& p : x) EXPECT_EQ(back.owner(p), d.owner(p));
    gsph::test::expectError
    (
        [] { Decomposition::read(Dictionary::readString("numberOfSubdomains 2; tree (0 0.5 5 6 0);", "uniform/decomposition")); },
        {"uniform/decomposition", "tree", "neither a leaf nor a cut"}
    );
    gsph::test::expectError
    (
        [] { method("method metis;"); }, {"decomposeParDict", "method", "recursiveBisection", "slabs"}
    );
    gsph::test::expectError([] { method("method slabs; slabsCoeffs { axis w; }"); }, {"axis", "longest"});
}

TEST(Decomposition, OneSubdomainMovesNothingAndCopiesAsTheSerialHalo)
{
    gsph::ParticleSet p;
    const auto x = randomPoints(23, 500);
    p.resize(x.size());
    for (size_t i = 0; i < x.size(); ++i)
    {
        p.position[i] = x[i];
        p.velocity[i] = Vector::Constant(static_cast<scalar>(i));
        p.id[i] = static_cast<int>(i);
    }
    const Decomposition one;
    EXPECT_EQ(gsph::ProcessorDomain::migrate(p, one), 0);
    EXPECT_EQ(p.nReal(), x.size());
    gsph::Halo halo;
    halo.setPeriodic(0, 0, 3);
    halo.setSymmetryPlane(1, 0, 1);
    gsph::ParticleSet serial = p;
    halo.build(serial, 0.2);
    halo.build(p, 0.2, &one);
    ASSERT_EQ(p.size(), serial.size());
    EXPECT_EQ(p.processorHalo().received(), 0u);
    for (size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.position[i], serial.position[i]);
        EXPECT_EQ(p.id[i], serial.id[i]);
    }
}

} // namespace decompositionTest
