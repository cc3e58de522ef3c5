#include "postProcessing/SurfaceProfile.H"

#include "core/FatalError.H"
#include "io/DictionaryText.H"
#include "particles/ParticleType.H"
#include "postProcessing/GrainClusters.H"
#include "postProcessing/Polyline.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <locale>
#include <map>
#include <sstream>

namespace gsph
{

SurfaceProfile::SurfaceProfile(std::vector<scalar> stations, std::vector<scalar> heights)
:
    stations_(std::move(stations)),
    heights_(std::move(heights))
{
    if (stations_.empty() || stations_.size() != heights_.size())
    {
        throw FatalError
        (
            "a surface profile needs as many heights as stations, at least one; found "
          + std::to_string(stations_.size()) + " stations and "
          + std::to_string(heights_.size()) + " heights",
            "SurfaceProfile"
        );
    }
    for (std::size_t i = 0; i < stations_.size(); ++i)
    {
        if (!std::isfinite(stations_[i]) || !std::isfinite(heights_[i]))
        {
            throw FatalError
            (
                "station " + std::to_string(i) + " of a surface profile is not finite",
                "SurfaceProfile"
            );
        }
        if (i > 0 && !(stations_[i] > stations_[i - 1]))
        {
            throw FatalError
            (
                "the stations of a surface profile must increase strictly; station "
              + std::to_string(i) + " does not",
                "SurfaceProfile"
            );
        }
    }
}


SurfaceProfile SurfaceProfile::sample
(
    const std::vector<Vector>& position,
    const std::vector<int>& type,
    scalar spacing,
    const Vector& origin,
    scalar binWidth
)
{
    if (position.size() != type.size())
    {
        throw FatalError
        (
            "position has " + std::to_string(position.size()) + " values but type has "
          + std::to_string(type.size()),
            "SurfaceProfile::sample"
        );
    }
    if (!(spacing > 0) || !(binWidth > 0))
    {
        throw FatalError("spacing and bin width must be positive", "SurfaceProfile::sample");
    }
    const scalar x0 = origin[0];
    const scalar bed = origin[dim - 1];

    std::vector<Vector> material;
    for (std::size_t i = 0; i < position.size(); ++i)
    {
        if (type[i] == ParticleType::material && position[i].allFinite() && position[i][0] >= x0)
        {
            material.push_back(position[i]);
        }
    }

    // The highest top of the deposit in each bin, bins in order along x.
    std::map<long, scalar> tops;
    for (const int i : GrainClusters(material, spacing).largest())
    {
        const long bin = static_cast<long>(std::floor((material[i][0] - x0)/binWidth));
        const scalar top = material[i][dim - 1] + 0.5*spacing - bed;
        const auto [entry, added] = tops.emplace(bin, top);
        if (!added)
        {
            entry->second = std::max(entry->second, top);
        }
    }

    std::vector<scalar> stations{x0};
    std::vector<scalar> heights{tops.count(0) ? tops.at(0) : 0};
    for (const auto& [bin, top] : tops)
    {
        stations.push_back(x0 + (static_cast<scalar>(bin) + 0.5)*binWidth);
        heights.push_back(top);
    }
    if (!tops.empty())
    {
        stations.push_back(x0 + static_cast<scalar>(tops.rbegin()->first + 1)*binWidth);
        heights.push_back(tops.rbegin()->second);
    }
    return SurfaceProfile(std::move(stations), std::move(heights));
}


SurfaceProfile SurfaceProfile::readFile(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in)
    {
        throw FatalError
        (
            "cannot open the surface profile: expected a readable two-column file, found "
          + dictionaryText::whatIsAt(file),
            "file '" + file.string() + "'"
        );
    }
    return read(in, file);
}


SurfaceProfile SurfaceProfile::read(std::istream& in, const std::filesystem::path& file, int linesRead)
{
    std::vector<scalar> stations;
    std::vector<scalar> heights;
    std::string line;
    int lineNo = linesRead;
    // The end surfaceSample's header gives (its last station), to tell a file cut short.
    const std::string endKey = "end of the profile (the farthest particle) ";
    std::string end;
    while (std::getline(in, line))
    {
        ++lineNo;
        const size_t comment = line.find('#');
        const size_t endAt = line.find(endKey);
        if (comment != std::string::npos && endAt != std::string::npos && endAt > comment)
        {
            std::istringstream(line.substr(endAt + endKey.size())) >> end;
        }
        line = line.substr(0, comment);
        std::istringstream fields(line);
        fields.imbue(std::locale::classic());
        fields >> std::ws;
        if (fields.eof())
        {
            continue;
        }
        scalar x = 0;
        scalar h = 0;
        std::string extra;
        if (!(fields >> x >> h) || (fields >> extra) || !std::isfinite(x) || !std::isfinite(h) || h < 0)
        {
            throw FatalError
            (
                "expected two finite numbers 'x h', h a height of at least 0 above the bed, found '" + line + "'",
                "file '" + file.string() + "', line " + std::to_string(lineNo)
            );
        }
        if (!stations.empty() && !(x > stations.back()))
        {
            throw FatalError
            (
                "the stations x must increase strictly down the file",
                "file '" + file.string() + "', line " + std::to_string(lineNo)
            );
        }
        stations.push_back(x);
        heights.push_back(h);
    }
    if (stations.empty())
    {
        throw FatalError
        (
            "expected lines 'x h', found none",
            "file '" + file.string() + "'"
        );
    }
    std::istringstream endText(end);
    endText.imbue(std::locale::classic());
    scalar endX = 0;
    if (!end.empty() && (!(endText >> endX) || endX != stations.back()))
    {
        std::ostringstream last;
        last.imbue(std::locale::classic());
        last << std::setprecision(9) << stations.back();
        throw FatalError
        (
            "the profile ends at x = " + last.str() + ", not at the end its header gives (" + end
          + "): the file is cut short; sample the run again (surfaceSample)",
            "file '" + file.string() + "', line " + std::to_string(lineNo)
        );
    }
    return SurfaceProfile(std::move(stations), std::move(heights));
}


std::string SurfaceProfile::text(const std::string& header) const
{
    std::ostringstream out;
    Polyline::writeHeader(out, header);
    for (std::size_t i = 0; i < stations_.size(); ++i)
    {
        out << stations_[i] << " " << heights_[i] << "\n";
    }
    return out.str();
}


scalar SurfaceProfile::at(scalar x) const
{
    if (x > stations_.back())
    {
        return 0;
    }
    if (x <= stations_.front())
    {
        return heights_.front();
    }
    return Polyline::interpolate(stations_, heights_, x);
}


scalar SurfaceProfile::frontAt(scalar thickness) const
{
    std::size_t k = heights_.size();
    while (k > 0 && heights_[k - 1] < thickness) --k;
    if (k == heights_.size()) return stations_.back();
    if (k == 0) return stations_.front();
    // Between station k - 1 (at least thickness) and k (below it).
    const scalar fraction = (heights_[k - 1] - thickness)/(heights_[k - 1] - heights_[k]);
    return stations_[k - 1] + fraction*(stations_[k] - stations_[k - 1]);
}


std::vector<scalar> SurfaceProfile::at(const std::vector<scalar>& xs) const
{
    std::vector<scalar> h;
    h.reserve(xs.size());
    for (const scalar x : xs)
    {
        h.push_back(at(x));
    }
    return h;
}

} // namespace gsph
