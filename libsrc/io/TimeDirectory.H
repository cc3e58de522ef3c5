#pragma once
// One written time of a case: the particle fields in <case>/<time>/ and the
// exact time, step index and solver state in <case>/<time>/uniform/time.
// Written atomically: a time directory is complete or absent.

#include "core/Dimension.H"
#include "io/FieldData.H"
#include "io/WriteFormat.H"

#include <filesystem>
#include <map>
#include <optional>
#include <string>

namespace gsph
{

//- The fields and the run state of one time directory.
struct TimeDirectory
{
    //- Exact time value.
    scalar time = 0;
    //- Step index.
    long timeIndex = 0;
    //- The run state's key of the last step's length, which the solver writes.
    static constexpr const char* deltaTKey = "deltaT";
    //- The run state's key of the time since which the material has been at rest (-1: moving).
    static constexpr const char* restSinceKey = "restSince";

    //- Named scalars of the run's state (last step size, rest timer, ...).
    std::map<std::string, scalar> state;
    //- Where each entry of state was read ("file 'F', line L, key 'K'").
    std::map<std::string, std::string> stateWhere;
    //- The file the state was read from (empty if it was not read from disk).
    std::filesystem::path stateFile;
    //- The particle fields.
    FieldData fields;
    //- Other files of uniform/ by name, as text (a decomposed run's cuts: 'decomposition').
    std::map<std::string, std::string> uniform;

    //- Write into <caseDir>/<timeName(time, precision)> atomically; returns the directory.
    std::filesystem::path write
    (
        const std::filesystem::path& caseDir,
        WriteFormat format,
        int precision
    ) const;

    //- Read every field file of dir and its uniform/time (time from the name if absent).
    static TimeDirectory read(const std::filesystem::path& dir);

    //- Where the state entry key was read, or its file and the key for one that is absent.
    std::string whereState(const std::string& key) const;

    //- The state entry key as a count (what: the message's name of it), absent if it is; error
    //- naming where it was read unless it is a whole number from zero to most.
    std::optional<long> stateCount(const std::string& key, const std::string& what, double most) const;
};

} // namespace gsph
