#pragma once
// The blocks of the symmetric pair loop: the slices of the cell sort, each one
// cell wide across the sort's slowest axis, so that a particle's later
// partners lie in its own slice or the next. The even slices run in parallel,
// then the odd ones; within a phase no two slices touch one particle, so the
// order in which a phase runs them changes nothing that any particle receives.
// Each phase runs its slices heaviest first (by the pairs listed from them),
// so that the threads end the phase together.

#include <array>
#include <vector>

namespace gsph
{

class NeighbourList;

//- The slices of the pair loop and the order each phase runs them.
class SliceSchedule
{
public:
    //- Slices from where each starts in the sort (last entry: the real particle count), weighed by the lists.
    void build(std::vector<int> starts, const NeighbourList& list);

    //- Where each slice starts, with one more entry: the number of real particles.
    const std::vector<int>& starts() const { return starts_; }

    //- The slices of a phase (0: the even ones, 1: the odd ones), heaviest first.
    const std::vector<int>& order(int phase) const { return order_[phase]; }

private:
    //- Where each slice starts.
    std::vector<int> starts_;
    //- Each phase's slices, heaviest first (ties in slice order).
    std::array<std::vector<int>, 2> order_;
};

} // namespace gsph
