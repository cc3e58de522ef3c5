#pragma once
// Time and write control of a run (system/controlDict), as OpenFOAM reads it.

#include "core/Dimension.H"
#include "io/WriteFormat.H"

#include <string>

namespace gsph
{

class Dictionary;

//- Start, end, step and write settings of a run.
class TimeControl
{
public:
    //- When results are written.
    enum class WriteControl { timeStep, runTime, adjustableRunTime };

    //- Read system/controlDict.
    explicit TimeControl(const Dictionary& dict);

    //- True to start from the latest time directory, false for startTime.
    bool startFromLatest() const { return startFromLatest_; }

    //- Start time (used when startFrom is startTime).
    scalar startTime() const { return startTime_; }

    //- Courant number C_r of eq 23.
    scalar courant() const { return courant_; }

    //- Largest step.
    scalar maxDeltaT() const { return maxDeltaT_; }

    //- Smallest step: a step below it stops the run.
    scalar minDeltaT() const { return minDeltaT_; }

    //- Write format of the fields.
    WriteFormat format() const { return format_; }

    //- Significant digits of ASCII fields and of time names.
    int precision() const { return precision_; }

    //- Number of written times to keep (0: all).
    int purgeWrite() const { return purgeWrite_; }

    //- True to write VTK files for ParaView at each written time.
    bool writeVtk() const { return writeVtk_; }

    //- Limit dt so that an adjustableRunTime write time, or the end time, is hit exactly.
    scalar clipStep(scalar t, scalar dt) const;

    //- True if a write is due after a step that ended at t (step index k).
    bool writeDue(scalar t, long k) const;

    //- Schedule the next write after time t (after a write, on start or on restart).
    void scheduleAfter(scalar t);

    //- True once t has reached the end time.
    bool finished(scalar t) const;

private:
    //- Start from the latest time directory.
    bool startFromLatest_;
    //- Start time.
    scalar startTime_;
    //- End time.
    scalar endTime_;
    //- Write control.
    WriteControl writeControl_;
    //- Write interval (time or steps).
    scalar writeInterval_;
    //- Next time at which a write is due.
    scalar nextWrite_ = 0;
    //- Courant number.
    scalar courant_;
    //- Largest step.
    scalar maxDeltaT_;
    //- Smallest step.
    scalar minDeltaT_;
    //- Field format.
    WriteFormat format_;
    //- ASCII precision.
    int precision_;
    //- Times to keep.
    int purgeWrite_;
    //- VTK output.
    bool writeVtk_;
};

} // namespace gsph
