#pragma once
// Names of time directories, written, listed and matched as OpenFOAM does.

#include "core/Dimension.H"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gsph
{

//- Directory name of time t: general format, no trailing zeros (0, 0.05, 1e-05, 2).
std::string timeName(scalar t, int precision = 6);

//- True if name is a time directory name: a whole finite number.
bool isTimeName(const std::string& name);

//- The time directories of caseDir as (time, name), sorted by time; hidden and non-numeric entries are skipped.
std::vector<std::pair<scalar, std::string>> listTimes(const std::filesystem::path& caseDir);

//- Whether the run whose written times (ascending) are times, the time
//- directories of dir, got to time t: t is not beyond the last time by more
//- than half the last write interval, or the last time's uniform/time
//- records the run at rest (restSince), whose state then holds.
bool reachedTime
(
    const std::filesystem::path& dir,
    const std::vector<std::pair<scalar, std::string>>& times,
    scalar t
);

//- True if name is time t written to as many significant digits as name shows.
bool namesTime(const std::string& name, scalar t);

//- True if times a and b name the same time directory (equal within 1e-9 relative).
bool sameTime(scalar a, scalar b);

//- The name of the time of times (as listTimes gives them) that is t, or "" if none is.
std::string findTime(const std::vector<std::pair<scalar, std::string>>& times, scalar t);

//- The entry of times (not empty) nearest to t, the earlier of two as near.
std::pair<scalar, std::string> nearestTime(const std::vector<std::pair<scalar, std::string>>& times, scalar t);

} // namespace gsph
