#pragma once
// The processes of a run and what they agree on: Boost.MPI's world
// communicator once a -parallel run has started MPI, a lone process
// otherwise. Every reduction here is collective in a parallel run: all ranks
// call it, in the same order; in a serial run each returns its argument.

#include "core/FatalError.H"

#include <memory>
#include <string>
#include <vector>

namespace boost { namespace mpi { class communicator; class environment; } }

namespace gsph
{

//- The ranks of a run: their number, this one's index, reductions and collective errors.
class Communicator
{
public:
    //- The run's communicator (serial until start()).
    static Communicator& world();

    //- Start MPI (Boost.MPI environment, funnelled threads) for a -parallel run.
    static void start();

    //- End MPI (at the end of main).
    static void stop();

    //- Abort every rank with exit code (a failure one rank cannot report collectively).
    [[noreturn]] static void abort(int code);

    //- True once MPI has started.
    bool parallel() const { return static_cast<bool>(comm_); }

    //- This rank's index (0 in a serial run).
    int rank() const { return rank_; }

    //- Number of ranks (1 in a serial run).
    int size() const { return size_; }

    //- True on the rank that writes logs.
    bool master() const { return rank_ == 0; }

    //- Sum over the ranks.
    double sum(double value) const;

    //- Sum over the ranks.
    long sum(long value) const;

    //- Element-wise sum over the ranks, in place.
    void sum(std::vector<double>& values) const;

    //- Largest over the ranks.
    double max(double value) const;

    //- Largest over the ranks.
    long max(long value) const;

    //- Smallest over the ranks.
    double min(double value) const;

    //- Element-wise smallest over the ranks, in place.
    void min(std::vector<double>& values) const;

    //- Element-wise largest over the ranks, in place.
    void max(std::vector<double>& values) const;

    //- True if any rank passes true.
    bool any(bool value) const;

    //- Every rank's value, by rank.
    std::vector<double> gather(double value) const;

    //- Collective error check: every rank passes the reason of its failure
    //- (empty if none) and where it happened; if any rank failed, every rank
    //- throws the lowest failing rank's error (a CollectiveError).
    void throwIfAnyFailed(const std::string& reason, const std::string& where) const;

    //- Run check on every rank together: if it throws a FatalError on any, every
    //- rank throws that error, so no rank is left waiting in a collective call.
    template<class Check>
    void onEveryRank(const Check& check) const
    {
        std::string reason;
        std::string where;
        try
        {
            check();
        }
        catch (const FatalError& e)
        {
            reason = e.reason();
            where = e.where();
        }
        throwIfAnyFailed(reason, where);
    }

    //- Exchange counts: counts[r] values go to rank r; returns how many come from each rank.
    std::vector<int> exchangeCounts(const std::vector<int>& counts) const;

    //- All-to-all of doubles: send[displacement of r ...] to rank r, the receipts in rank order.
    std::vector<double> allToAll(const std::vector<double>& send, const std::vector<int>& sendCounts,
                                 const std::vector<int>& receiveCounts) const;

    //- Point-to-point exchange with the given neighbour ranks: send[k] goes to
    //- ranks[k] and receive[k] (sized by the caller) comes from it.
    void exchange(const std::vector<int>& ranks, const std::vector<std::vector<double>>& send,
                  std::vector<std::vector<double>>& receive) const;

    //- Doubles this rank has sent by exchange() so far.
    long doublesExchanged() const { return doublesExchanged_; }

    //- Wall seconds this rank has spent in communication (waits included) so far.
    double seconds() const { return seconds_; }

    //- Broadcast a string from rank root.
    std::string broadcast(const std::string& text, int root) const;

private:
    //- Serial.
    Communicator() = default;

    //- The MPI environment (null in a serial run).
    static std::unique_ptr<boost::mpi::environment> environment_;
    //- The world communicator (null in a serial run).
    std::shared_ptr<boost::mpi::communicator> comm_;
    //- This rank.
    int rank_ = 0;
    //- Number of ranks.
    int size_ = 1;
    //- Doubles sent by exchange() so far.
    mutable long doublesExchanged_ = 0;
    //- Seconds spent in communication so far.
    mutable double seconds_ = 0;
};

} // namespace gsph
