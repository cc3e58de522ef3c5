#include "neighbours/SliceSchedule.H"

#include "neighbours/NeighbourList.H"

#include <algorithm>

namespace gsph
{

void SliceSchedule::build(std::vector<int> starts, const NeighbourList& list)
{
    starts_ = std::move(starts);
    const int nSlices = static_cast<int>(starts_.size()) - 1;
    // A slice's work: its listed pairs and one unit for each of its particles.
    std::vector<long> work(std::max(nSlices, 0));
    for (int s = 0; s < nSlices; ++s)
    {
        work[s] = (list.begin(starts_[s + 1]) - list.begin(starts_[s])) + (starts_[s + 1] - starts_[s]);
    }
    for (int phase = 0; phase < 2; ++phase)
    {
        std::vector<int>& order = order_[phase];
        order.clear();
        for (int s = phase; s < nSlices; s += 2) order.push_back(s);
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return work[a] > work[b]; });
    }
}

} // namespace gsph
