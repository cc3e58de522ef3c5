#include "parallel/Communicator.H"

#include "core/ScopeTimer.H"
#include "parallel/CollectiveError.H"

#include <boost/mpi/collectives.hpp>
#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#include <mpi.h>

#include <functional>
#include <limits>

namespace gsph
{

namespace mpi = boost::mpi;

namespace
{

//- Reduce values element-wise in place with op over the ranks of comm, timed into seconds.
void allReduce(const mpi::communicator& comm, std::vector<double>& values, MPI_Op op, double& seconds)
{
    if (values.empty()) return;
    ScopeTimer timer(seconds);
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, op, comm);
}

} // namespace

std::unique_ptr<mpi::environment> Communicator::environment_;

Communicator& Communicator::world()
{
    static Communicator instance;
    return instance;
}

void Communicator::start()
{
    if (environment_) return;
    // OpenMP threads never call MPI: the master thread alone communicates.
    environment_ = std::make_unique<mpi::environment>(mpi::threading::funneled, true);
    Communicator& w = world();
    w.comm_ = std::make_shared<mpi::communicator>();
    w.rank_ = w.comm_->rank();
    w.size_ = w.comm_->size();
}

void Communicator::stop()
{
    Communicator& w = world();
    w.comm_.reset();
    environment_.reset();
}

void Communicator::abort(int code)
{
    if (environment_) mpi::environment::abort(code);
    std::exit(code);
}

double Communicator::sum(double value) const
{
    if (!comm_) return value;
    ScopeTimer timer(seconds_);
    return comm_ ? mpi::all_reduce(*comm_, value, std::plus<double>()) : value;
}

long Communicator::sum(long value) const
{
    if (!comm_) return value;
    ScopeTimer timer(seconds_);
    return comm_ ? mpi::all_reduce(*comm_, value, std::plus<long>()) : value;
}

void Communicator::sum(std::vector<double>& values) const
{
    if (comm_) allReduce(*comm_, values, MPI_SUM, seconds_);
}

double Communicator::max(double value) const
{
    if (!comm_) return value;
    ScopeTimer timer(seconds_);
    return comm_ ? mpi::all_reduce(*comm_, value, mpi::maximum<double>()) : value;
}

long Communicator::max(long value) const
{
    if (!comm_) return value;
    ScopeTimer timer(seconds_);
    return comm_ ? mpi::all_reduce(*comm_, value, mpi::maximum<long>()) : value;
}

double Communicator::min(double value) const
{
    if (!comm_) return value;
    ScopeTimer timer(seconds_);
    return comm_ ? mpi::all_reduce(*comm_, value, mpi::minimum<double>()) : value;
}

void Communicator::min(std::vector<double>& values) const
{
    if (comm_) allReduce(*comm_, values, MPI_MIN, seconds_);
}

void Communicator::max(std::vector<double>& values) const
{
    if (comm_) allReduce(*comm_, values, MPI_MAX, seconds_);
}

bool Communicator::any(bool value) const
{
    if (!comm_) return value;
    ScopeTimer timer(seconds_);
    return comm_ ? mpi::all_reduce(*comm_, value, std::logical_or<bool>()) : value;
}

std::vector<double> Communicator::gather(double value) const
{
    if (!comm_) return {value};
    ScopeTimer timer(seconds_);
    std::vector<double> values;
    mpi::all_gather(*comm_, value, values);
    return values;
}

void Communicator::throwIfAnyFailed(const std::string& reason, const std::string& where) const
{
    if (!comm_)
    {
        if (!reason.empty()) throw FatalError(reason, where);
        return;
    }
    const int failed = reason.empty() ? std::numeric_limits<int>::max() : rank_;
    const int first = mpi::all_reduce(*comm_, failed, mpi::minimum<int>());
    if (first == std::numeric_limits<int>::max()) return;
    const std::string text = broadcast(reason, first);
    const std::string location = broadcast(where, first);
    throw CollectiveError("processor " + std::to_string(first) + ": " + text, location);
}

std::vector<int> Communicator::exchangeCounts(const std::vector<int>& counts) const
{
    if (!comm_) return counts;
    ScopeTimer timer(seconds_);
    std::vector<int> received(static_cast<size_t>(size_));
    MPI_Alltoall(counts.data(), 1, MPI_INT, received.data(), 1, MPI_INT, *comm_);
    return received;
}

std::vector<double> Communicator::allToAll
(
    const std::vector<double>& send,
    const std::vector<int>& sendCounts,
    const std::vector<int>& receiveCounts
) const
{
    if (!comm_) return send;
    ScopeTimer timer(seconds_);
    std::vector<int> sendAt(static_cast<size_t>(size_), 0);
    std::vector<int> receiveAt(static_cast<size_t>(size_), 0);
    int total = 0;
    for (int r = 0; r < size_; ++r)
    {
        if (r > 0) sendAt[r] = sendAt[r - 1] + sendCounts[r - 1];
        receiveAt[r] = total;
        total += receiveCounts[r];
    }
    std::vector<double> received(static_cast<size_t>(total));
    MPI_Alltoallv
    (
        send.data(), sendCounts.data(), sendAt.data(), MPI_DOUBLE,
        received.data(), receiveCounts.data(), receiveAt.data(), MPI_DOUBLE, *comm_
    );
    return received;
}

void Communicator::exchange
(
    const std::vector<int>& ranks,
    const std::vector<std::vector<double>>& send,
    std::vector<std::vector<double>>& receive
) const
{
    if (!comm_ || ranks.empty()) return;
    ScopeTimer timer(seconds_);
    std::vector<MPI_Request> requests(2*ranks.size());
    for (size_t k = 0; k < ranks.size(); ++k)
    {
        MPI_Irecv
        (
            receive[k].data(), static_cast<int>(receive[k].size()), MPI_DOUBLE, ranks[k], 17,
            *comm_, &requests[2*k]
        );
    }
    for (size_t k = 0; k < ranks.size(); ++k)
    {
        doublesExchanged_ += static_cast<long>(send[k].size());
        MPI_Isend
        (
            const_cast<double*>(send[k].data()), static_cast<int>(send[k].size()), MPI_DOUBLE, ranks[k], 17,
            *comm_, &requests[2*k + 1]
        );
    }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

std::string Communicator::broadcast(const std::string& text, int root) const
{
    if (!comm_) return text;
    std::string value = text;
    mpi::broadcast(*comm_, value, root);
    return value;
}

} // namespace gsph
