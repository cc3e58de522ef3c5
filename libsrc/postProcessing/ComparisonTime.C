#include "postProcessing/ComparisonTime.H"

#include "core/FatalError.H"
#include "io/TimeName.H"

#include <cmath>

namespace gsph
{

ComparisonTime ComparisonTime::parse(const std::string& text, const std::string& where)
{
    if (text == "final")
    {
        return {0, true, text};
    }
    if (!isTimeName(text) || !(std::stod(text) >= 0))
    {
        throw FatalError("expected a time in tau_c (1, 2.5) or 'final', found '" + text + "'", where);
    }
    const scalar tau = std::stod(text);
    return {tau, false, timeName(tau)};
}

bool ComparisonTime::sameAs(const ComparisonTime& other) const
{
    return final == other.final && (final || std::abs(tau - other.tau) <= 1e-9);
}

std::pair<scalar, std::string> ComparisonTime::pick(const std::filesystem::path& dir, scalar tauC) const
{
    const auto times = listTimes(dir);
    if (times.empty())
    {
        throw FatalError("expected time directories, found none", "folder '" + dir.string() + "'");
    }
    if (final)
    {
        return times.back();
    }
    const scalar wanted = tau*tauC;
    if (!reachedTime(dir, times, wanted))
    {
        throw FatalError
        (
            "time " + label + " tau_c (" + timeName(wanted) + " s) is beyond the last time, "
          + times.back().second + " s (" + timeName(times.back().first/tauC) + " tau_c), and the run did"
            " not come to rest: run it longer or leave that time out of 'times'",
            "folder '" + dir.string() + "'"
        );
    }
    return nearestTime(times, wanted);
}

} // namespace gsph
