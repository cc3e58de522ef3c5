// Unit tests of the neighbour search's rebuild pass (NeighbourSearch): when
// it asks for a rebuild (never built, forced, a particle past half the
// skin), and what a rebuild leaves: the particles sorted into slices, each
// phase of the pair loop running its slices heaviest first, every pair within
// the cell width listed once, and with a periodic halo the copies that close
// the pairs across the boundary.

#include "neighbours/Halo.H"
#include "neighbours/NeighbourSearch.H"
#include "particles/ParticleSet.H"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace neighbourSearchTest
{

namespace
{

using gsph::dim;
using gsph::ParticleSet;
using gsph::scalar;
using gsph::Vector;

//- n particles uniform in the unit box, each with its index as id.
ParticleSet randomParticles(unsigned seed, size_t n)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<scalar> u(0, 1);
    ParticleSet p;
    p.resize(n);
    for (size_t i = 0; i < n; ++i)
    {
        for (int d = 0; d < dim; ++d) p.position[i][d] = u(random);
        p.id[i] = static_cast<int>(i);
    }
    return p;
}

//- The pairs (id, id), lower first, of real particles closer than r, by brute force.
std::set<std::pair<int, int>> bruteForcePairs(const ParticleSet& p, scalar r)
{
    std::set<std::pair<int, int>> pairs;
    for (size_t i = 0; i < p.nReal(); ++i)
        for (size_t j = i + 1; j < p.nReal(); ++j)
        {
            if ((p.position[i] - p.position[j]).norm() < r) pairs.insert(std::minmax(p.id[i], p.id[j]));
        }
    return pairs;
}

} // namespace

// Never built, forced, or a particle past half the skin: rebuild; otherwise not.
TEST(NeighbourSearch, RebuildsWhenAParticleHasMovedHalfTheSkin)
{
    const scalar radius = 0.1, skinFraction = 0.1, skin = radius*skinFraction;
    ParticleSet p = randomParticles(1, 300);
    gsph::NeighbourSearch search(radius, skinFraction);
    EXPECT_NEAR(search.cellSize(), radius + skin, 1e-15);
    EXPECT_TRUE(search.rebuildNeeded(p, false)) << "never built";
    search.rebuild(p, gsph::Halo(), nullptr);
    EXPECT_EQ(search.rebuilds(), 1);
    EXPECT_FALSE(search.rebuildNeeded(p, false));
    EXPECT_TRUE(search.rebuildNeeded(p, true)) << "forced";
    p.position[7][0] += 0.45*skin;
    EXPECT_FALSE(search.rebuildNeeded(p, false)) << "under half the skin";
    p.position[7][0] += 0.1*skin;
    EXPECT_TRUE(search.rebuildNeeded(p, false)) << "past half the skin";
    p.position[7][0] -= 0.55*skin;
    p.resize(299);
    EXPECT_TRUE(search.rebuildNeeded(p, false)) << "a particle removed";
}

// After a rebuild the particles are in slices that cover them all, and the
// lists hold every pair within the cell width once, from its lower index.
TEST(NeighbourSearch, ListsEveryPairOnce)
{
    ParticleSet p = randomParticles(2, 800);
    gsph::NeighbourSearch search(0.12, 0.1);
    search.rebuild(p, gsph::Halo(), nullptr);
    const auto& slices = search.slices().starts();
    ASSERT_GE(slices.size(), 2u);
    EXPECT_EQ(slices.front(), 0);
    EXPECT_EQ(slices.back(), int(p.nReal()));
    EXPECT_EQ(p.size(), p.nReal()) << "no halo without periodic directions";
    std::set<std::pair<int, int>> listed;
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        for (const int* k = search.list().begin(i); k != search.list().end(i); ++k)
        {
            EXPECT_GT(*k, int(i)) << "partners j > i only";
            EXPECT_TRUE(listed.insert(std::minmax(p.id[i], p.id[*k])).second) << "pair listed twice";
        }
    }
    EXPECT_EQ(listed, bruteForcePairs(p, search.cellSize()));
}

// Each phase of the pair loop runs every slice of its parity once, heaviest
// first (listed pairs and particles), in a column whose slices weigh unequally.
TEST(NeighbourSearch, EachPhaseRunsItsSlicesHeaviestFirst)
{
    ParticleSet p = randomParticles(4, 900);
    // Twice as long in x, the slices' axis (the most cells), and a third of the
    // particles squeezed into its first tenth: heavy slices there.
    for (size_t i = 0; i < p.nReal(); ++i) p.position[i][0] *= i % 3 == 0 ? 0.2 : 2;
    gsph::NeighbourSearch search(0.06, 0.1);
    search.rebuild(p, gsph::Halo(), nullptr);
    const gsph::SliceSchedule& schedule = search.slices();
    const std::vector<int>& starts = schedule.starts();
    const int nSlices = int(starts.size()) - 1;
    ASSERT_GE(nSlices, 8);
    std::vector<long> work(nSlices);
    for (int s = 0; s < nSlices; ++s)
    {
        for (int i = starts[s]; i < starts[s + 1]; ++i)
        {
            work[s] += 1 + (search.list().end(i) - search.list().begin(i));
        }
    }
    for (int phase = 0; phase < 2; ++phase)
    {
        const std::vector<int>& order = schedule.order(phase);
        std::set<int> seen(order.begin(), order.end());
        EXPECT_EQ(seen.size(), order.size()) << "phase " << phase << ": no slice twice";
        EXPECT_EQ(int(order.size()), (nSlices - phase + 1)/2) << "phase " << phase << ": every slice of its parity";
        for (size_t k = 0; k < order.size(); ++k)
        {
            EXPECT_EQ(order[k] % 2, phase) << "phase " << phase << " runs slice " << order[k];
            if (k > 0)
            {
                EXPECT_GE(work[order[k - 1]], work[order[k]]) << "phase " << phase << ", place " << k;
            }
        }
        EXPECT_GT(work[order.front()], work[order.back()]) << "phase " << phase << ": the slices weigh unequally";
    }
}

// Periodic in x: the particles wrapped back into the box, and the halo copies
// close every pair across the boundary (the minimum image).
TEST(NeighbourSearch, PeriodicHaloClosesPairsAcrossTheBoundary)
{
    ParticleSet p = randomParticles(3, 600);
    p.position[5][0] = 1.02;   // outside: wrapped at the rebuild
    gsph::Halo halo;
    halo.setPeriodic(0, 0, 1);
    gsph::NeighbourSearch search(0.1, 0.1);
    search.rebuild(p, halo, nullptr);
    EXPECT_GT(p.size(), p.nReal()) << "halo copies";
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        EXPECT_GE(p.position[i][0], 0);
        EXPECT_LT(p.position[i][0], 1);
    }
    std::set<std::pair<int, int>> listed, expected;
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        for (const int* k = search.list().begin(i); k != search.list().end(i); ++k)
        {
            if ((p.position[i] - p.position[*k]).norm() < search.cellSize()) listed.insert(std::minmax(p.id[i], p.id[*k]));
        }
        for (size_t j = i + 1; j < p.nReal(); ++j)
        {
            Vector r = p.position[i] - p.position[j];
            r[0] -= std::round(r[0]);
            if (r.norm() < search.cellSize()) expected.insert(std::minmax(p.id[i], p.id[j]));
        }
    }
    EXPECT_EQ(listed, expected);
}

} // namespace neighbourSearchTest
