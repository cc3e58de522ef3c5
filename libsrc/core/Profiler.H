#pragma once
// Wall time spent in each part of a run, for the solver log's summary.

#include "core/ScopeTimer.H"

#include <array>
#include <string>

namespace gsph
{

//- Accumulated wall time per part of the step.
class Profiler
{
public:
    //- The parts a step is split into.
    enum Part { neighbourSearch, interactions, integration, output, nParts };

    //- Times a scope and adds it to one part.
    class Scope
    {
    public:
        //- Start timing part of profiler.
        Scope(Profiler& profiler, Part part) : timer_(profiler.seconds_[part]) {}

    private:
        //- Adds the scope's time to the part's total when it ends.
        ScopeTimer timer_;
    };

    //- Seconds spent in part.
    double seconds(Part part) const { return seconds_[part]; }

    //- Name of part.
    static std::string name(Part part);

private:
    //- Seconds per part.
    std::array<double, nParts> seconds_{};
};

} // namespace gsph
