#include "parallel/ProcessorHalo.H"

namespace gsph
{

ProcessorHalo::ProcessorHalo(std::vector<std::vector<Copy>> outgoing, const Communicator& comm)
:
    comm_(&comm)
{
    std::vector<int> counts(static_cast<size_t>(comm.size()), 0);
    for (size_t r = 0; r < outgoing.size(); ++r) counts[r] = static_cast<int>(outgoing[r].size());
    const std::vector<int> incoming = comm.exchangeCounts(counts);
    // A neighbour is a rank that sends or receives: both sides list each other.
    for (int r = 0; r < comm.size(); ++r)
    {
        if (r == comm.rank() || (counts[r] == 0 && incoming[r] == 0)) continue;
        ranks_.push_back(r);
        outgoing_.push_back(std::move(outgoing[r]));
        incoming_.push_back(static_cast<size_t>(incoming[r]));
        received_ += static_cast<size_t>(incoming[r]);
    }
    send_.resize(ranks_.size());
    receive_.resize(ranks_.size());
}

} // namespace gsph
