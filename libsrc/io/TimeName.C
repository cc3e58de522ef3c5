#include "io/TimeName.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"
#include "io/TimeDirectory.H"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>
#include <system_error>

namespace gsph
{

namespace
{

//- Parse the whole of name as a finite scalar.
bool parseTime(const std::string& name, scalar& t)
{
    const char* first = name.data();
    const char* last = first + name.size();
    const auto [ptr, ec] = std::from_chars(first, last, t);
    return !name.empty() && ec == std::errc() && ptr == last && std::isfinite(t);
}

} // namespace


std::string timeName(scalar t, int precision)
{
    if (!std::isfinite(t))
    {
        throw FatalError("time " + std::to_string(t) + " is not finite", "timeName");
    }
    std::ostringstream name;
    name.imbue(std::locale::classic());
    // Adding 0 turns -0 into 0, so that time zero is always "0".
    name << std::setprecision(precision) << t + 0.0;
    return name.str();
}


bool isTimeName(const std::string& name)
{
    scalar t = 0;
    return parseTime(name, t);
}


std::vector<std::pair<scalar, std::string>> listTimes(const std::filesystem::path& caseDir)
{
    std::error_code ec;
    std::filesystem::directory_iterator entries(caseDir, ec);
    if (ec)
    {
        throw FatalError
        (
            "cannot list the time directories: " + ec.message(),
            "directory '" + caseDir.string() + "'"
        );
    }
    std::vector<std::pair<scalar, std::string>> times;
    for (const std::filesystem::directory_entry& entry : entries)
    {
        const std::string name = entry.path().filename().string();
        scalar t = 0;
        std::error_code typeError;
        if (name[0] != '.' && parseTime(name, t) && entry.is_directory(typeError))
        {
            times.emplace_back(t, name);
        }
    }
    std::sort(times.begin(), times.end());
    return times;
}

bool reachedTime
(
    const std::filesystem::path& dir,
    const std::vector<std::pair<scalar, std::string>>& times,
    scalar t
)
{
    if (times.empty()) return false;
    const scalar last = times.back().first;
    const scalar lastInterval = times.size() > 1 ? last - times[times.size() - 2].first : 0;
    if (t <= last + 0.5*lastInterval || sameTime(t, last)) return true;
    const std::filesystem::path state = dir/times.back().second/"uniform"/"time";
    return dictionaryText::present(state) && Dictionary::readFile(state).getOrDefault<double>(TimeDirectory::restSinceKey, -1) >= 0;
}

bool namesTime(const std::string& name, scalar t)
{
    // The significant digits of the mantissa: those after its leading zeros.
    const std::string mantissa = name.substr(0, name.find_first_of("eE"));
    int digits = 0;
    bool leading = true;
    for (const char c : mantissa)
    {
        if (c < '0' || c > '9') continue;
        leading = leading && c == '0';
        if (!leading) ++digits;
    }
    if (digits == 0) return t == 0;
    // Both rounded to those digits: "0.10" names 0.1 as "0.1" does.
    return std::isfinite(t) && timeName(t, digits) == timeName(std::stod(name), digits);
}

bool sameTime(scalar a, scalar b)
{
    return std::abs(a - b) <= 1e-9*std::max({scalar(1), std::abs(a), std::abs(b)});
}

std::string findTime(const std::vector<std::pair<scalar, std::string>>& times, scalar t)
{
    for (const auto& [time, name] : times)
    {
        if (sameTime(time, t)) return name;
    }
    return "";
}

std::pair<scalar, std::string> nearestTime(const std::vector<std::pair<scalar, std::string>>& times, scalar t)
{
    return *std::min_element
    (
        times.begin(), times.end(),
        [t](const auto& a, const auto& b) { return std::abs(a.first - t) < std::abs(b.first - t); }
    );
}

} // namespace gsph
