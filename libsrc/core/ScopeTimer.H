#pragma once
// Wall time of a scope, added to a running total when the scope ends: the
// profiler's parts of a step and the communicator's time in communication.

#include <chrono>

namespace gsph
{

//- Adds the wall time of its scope to a total.
class ScopeTimer
{
public:
    //- Start timing into total.
    explicit ScopeTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}

    //- Stop and add the elapsed seconds to the total.
    ~ScopeTimer() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

    //- Not copyable: one timer times one interval.
    ScopeTimer(const ScopeTimer&) = delete;

    //- Not assignable, for the same reason.
    ScopeTimer& operator=(const ScopeTimer&) = delete;

private:
    //- The total added to.
    double& total_;
    //- When the scope started.
    std::chrono::steady_clock::time_point start_;
};

} // namespace gsph
