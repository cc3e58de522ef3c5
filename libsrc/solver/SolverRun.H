#pragma once
// The time loop of granularSPHFoam: step, check, write, log, stop at the end
// time, at rest or on a signal; a run that goes wrong stops with a clear
// message and the last good time directory stays on disk.

#include "solver/SphCase.H"

#include <memory>
#include <string>

namespace gsph
{

class Application;
class OutletHistory;
class VtkWriter;

//- Runs one case from its start time to its end.
class SolverRun
{
public:
    //- Read the case of app.
    explicit SolverRun(const Application& app);

    //- Destructor (out of line: VtkWriter and OutletHistory are incomplete here).
    ~SolverRun();

    //- Run to the end; returns the exit code.
    int run();

private:
    //- Write the current state as a time directory (unless timeDirectory is
    //- false) and as a VTK frame; returns the time directory's name.
    std::string write(bool timeDirectory = true);

    //- Remove written times beyond purgeWrite (the start time is kept).
    void purge();

    //- Throw with what, where and why if a field is not finite or a particle escaped.
    void checkState() const;

    //- Stop (collectively) if a material particle went through a wall at the state
    //- of the last computeRates(), naming it, the wall's group and the time.
    void checkWalls();

    //- Print the per-write log block.
    void logWrite(const std::string& name) const;

    //- Print the summary of the run.
    void logSummary() const;

    //- The application (for times and banner data).
    const Application& app_;
    //- The case.
    SphCase case_;
    //- ParaView output.
    std::unique_ptr<VtkWriter> vtk_;
    //- The outlets' history (null without outlets).
    std::unique_ptr<OutletHistory> outletHistory_;
    //- Current time.
    scalar t_ = 0;
    //- Step index.
    long step_ = 0;
    //- Steps taken by this run.
    long stepsThisRun_ = 0;
    //- Sum of particles over this run's steps.
    double particleSteps_ = 0;
    //- Last step size.
    scalar deltaT_ = 0;
    //- The limit that set it.
    std::string binding_ = "none";
    //- The largest distance material and walls have closed since the last through-wall test.
    scalar travelledSinceWallCheck_ = 0;
    //- Whether the log has warned that the viscous limit binds under a scheme unstable for it.
    bool warnedViscousLimit_ = false;
    //- Written time names, oldest first (for purgeWrite).
    std::vector<std::string> written_;
};

} // namespace gsph
