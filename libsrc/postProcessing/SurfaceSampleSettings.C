#include "postProcessing/SurfaceSampleSettings.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/TimeName.H"

#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>
#include <utility>

namespace gsph
{

namespace fs = std::filesystem;

SurfaceSampleSettings::SurfaceSampleSettings
(
    const CollapseScales& caseScales,
    const SurfaceSection& caseSection,
    const Vector& caseOrigin
)
:
    scales(caseScales),
    section(caseSection),
    rawOrigin(caseOrigin),
    origin(caseSection.mappedOrigin())
{}

SurfaceSampleSettings SurfaceSampleSettings::read(const fs::path& caseDir)
{
    const scalar big = std::numeric_limits<scalar>::max();
    const fs::path dictFile = caseDir/"system/surfaceSampleDict";
    const Dictionary dict = Dictionary::readFileIfPresent(dictFile);
    dict.checkKeys({"origin", "binWidth", "frontThickness", "plotTimes", "snapshotTimes", "referenceLength",
        "section", "halfWidth"});
    const Dictionary particles = Dictionary::readFile(caseDir/"constant/particleProperties");

    const Vector origin = dict.getOrDefault<Vector>("origin", Vector::Zero());
    SurfaceSampleSettings s(CollapseScales::read(caseDir), SurfaceSection(dict, origin), origin);
    s.dictFile = dictFile;
    s.originWhere = dict.found("origin") ? dict.where("origin") : FatalError::inFile(dictFile) + ", key 'origin'";
    s.spacing = particles.getBounded<double>("spacing", 1e-12, big);
    // Bins from a tenth of a spacing (a few particles' tops each) to ten spacings.
    s.binWidth = dict.getOrDefaultBounded<double>("binWidth", s.spacing, 0.1*s.spacing, 10*s.spacing);
    s.frontThickness = dict.getOrDefaultBounded<double>("frontThickness", 0.0, 0.0, big);
    s.plotTimes = dict.getOrDefault<std::vector<double>>("plotTimes", {1, 2, 3});
    s.snapshotTimes = dict.getOrDefault<std::vector<double>>("snapshotTimes", {});
    for (const auto& [key, values] : {std::make_pair("plotTimes", s.plotTimes), std::make_pair("snapshotTimes", s.snapshotTimes)})
    {
        for (const scalar t : values)
        {
            if (!(t >= 0) || !std::isfinite(t))
            {
                throw FatalError("expected times of at least 0, found " + timeName(t), dict.where(key));
            }
        }
    }
    return s;
}

fs::path SurfaceSampleSettings::sampleDir(const fs::path& caseDir, const std::string& timeName)
{
    return caseDir/"postProcessing/surfaceSample"/timeName;
}

std::string SurfaceSampleSettings::describe() const
{
    std::ostringstream text;
    text.imbue(std::locale::classic());
    text << std::setprecision(9);
    if (dim == 2)
    {
        text << "bins of " << binWidth << " m from x = " << origin[0] << " m, h above y = " << origin[dim - 1] << " m";
    }
    else if (section.kind() == SurfaceSection::Kind::radial)
    {
        text << "radial section: bins of " << binWidth << " m in r from the vertical axis through ("
             << rawOrigin[0] << ", " << rawOrigin[1] << "), h above z = " << origin[dim - 1] << " m";
    }
    else
    {
        text << "line section about y = " << rawOrigin[1] << " m: bins of " << binWidth << " m from x = "
             << origin[0] << " m, h above z = " << origin[dim - 1] << " m";
    }
    return text.str();
}

} // namespace gsph
