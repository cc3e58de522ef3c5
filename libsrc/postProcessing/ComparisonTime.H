#pragma once
// A column of rsmCompare's table: a time in units of tau_c, or the final
// time, and the written time of a run (or a surfaceSample folder) that stands
// for it.

#include "core/Dimension.H"

#include <filesystem>
#include <string>
#include <utility>

namespace gsph
{

//- A time of the comparison: t/tau_c, or the final time.
struct ComparisonTime
{
    //- Parse a label: a time in tau_c ("1", "2.5") or "final"; error at where otherwise.
    static ComparisonTime parse(const std::string& text, const std::string& where);

    //- Whether other is the same time (both final, or equal in tau_c within 1e-9).
    bool sameAs(const ComparisonTime& other) const;

    //- The time directory of dir (a case or a surfaceSample folder) nearest to this time, with
    //- dir's tau_c; the latest for the final time. Error naming dir if it has no time, or if
    //- this time is beyond its last one (by more than half the last write interval) and the run
    //- did not come to rest by then.
    std::pair<scalar, std::string> pick(const std::filesystem::path& dir, scalar tauC) const;

    //- Time in units of tau_c (unused for the final time).
    scalar tau = 0;
    //- Whether this is the final time.
    bool final = false;
    //- Label in the table and the file names: "1", "2.5", "final".
    std::string label;
};

} // namespace gsph
