#pragma once
// The neighbour loop, written once: for particle i, every later particle
// j > i within the kernel support, with the separation r_ij = x_i - x_j and
// r_ij^2, so each pair is met once and a pair function adds its term to i
// and the matching term to j. Physics code calls it with a small pair
// function and never touches the cells or lists; forEachParticleBySlices
// runs it over the threads without two threads adding to one particle. The
// same loop walks a wall particle's material partners (WallNeighbourList).

#include "core/Dimension.H"
#include "neighbours/SliceSchedule.H"

#include <vector>

//- Inline the pair function and everything it calls into the loop (GCC and
//- Clang): a large pair body would otherwise be called once per pair.
#if defined(__GNUC__)
#define GSPH_INLINE_PAIRS __attribute__((flatten))
#else
#define GSPH_INLINE_PAIRS
#endif

namespace gsph
{

//- Call pair(j, rij, r2) for every partner j that list gives particle i,
//- within sqrt(radius2). With the Verlet lists (NeighbourList) these are the
//- neighbours j > i: over all i, each pair of real particles once, and a halo
//- copy (j >= nReal) takes no share, since its source meets i's copy in its
//- own list. With a WallNeighbourList they are wall particle i's material
//- partners, for a gather into i alone.
template<class List, class PairFunction>
GSPH_INLINE_PAIRS inline void forEachPair
(
    const List& list,
    const Vector* position,
    scalar radius2,
    size_t i,
    PairFunction&& pair
)
{
    const Vector xi = position[i];
    for (const int* k = list.begin(i); k != list.end(i); ++k)
    {
        const int j = *k;
        const Vector rij = xi - position[j];
        const scalar r2 = rij.squaredNorm();
        if (r2 < radius2) pair(j, rij, r2);
    }
}

//- Run body(i) for every particle, slice by slice (SliceSchedule): the even
//- slices in parallel, then the odd ones, each phase heaviest slice first.
//- body(i) may add to particle i and to any later particle within a cell
//- width: those lie in the same or the next slice, which no other thread
//- touches in that phase, and every particle receives its contributions in
//- the same order whatever the number of threads.
template<class Body>
inline void forEachParticleBySlices(const SliceSchedule& schedule, Body&& body)
{
    const std::vector<int>& starts = schedule.starts();
    #pragma omp parallel
    for (int phase = 0; phase < 2; ++phase)
    {
        const std::vector<int>& order = schedule.order(phase);
        const int n = static_cast<int>(order.size());
        // The loop's closing barrier ends the phase before the next begins.
        #pragma omp for schedule(dynamic, 1)
        for (int k = 0; k < n; ++k)
        {
            const int s = order[k];
            for (int i = starts[s]; i < starts[s + 1]; ++i) body(static_cast<size_t>(i));
        }
    }
}

//- Run body(i) for i in [0, n) over the OpenMP threads; each i writes only its own results.
template<class Body>
inline void forEachParticle(size_t n, Body&& body)
{
    #pragma omp parallel for schedule(static, 64)
    for (size_t i = 0; i < n; ++i) body(i);
}

} // namespace gsph
