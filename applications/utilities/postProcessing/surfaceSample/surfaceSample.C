// surfaceSample: the free-surface height h(x) of the material at each written
// time of a case (method in libsrc/postProcessing/SurfaceProfile.H), the
// failure line at chosen times (FailureLine.H) and the final deposit against
// the scaling laws of Lube et al. (2005) (DepositLaws.H).
//
// Reads the optional system/surfaceSampleDict:
//     origin           (0 0);          // back wall x and bed y the bins and h start from
//     binWidth         0.004;          // default: spacing of constant/particleProperties
//     frontThickness   0.0115;         // the front L is where the deposit is this thick;
//                                      // default 0: the farthest particle
//     plotTimes        (1 2 3);        // times of surfaces.png, in units of tau_c
//     snapshotTimes    (0.04 0.229);   // times of the particle snapshots, in s; default none
//     referenceLength  0.1696;         // h0 of tau_c = sqrt(h0/|g|) and a = h0/l0; default:
//                                      // h0 of constant/particleProperties (g: physicalProperties,
//                                      // l0: particleProperties)
//     section          radial;         // 3D only: the section the profiles are sampled in,
//     halfWidth        0.01;           // line (default; the strip within halfWidth of y = origin y)
//                                      // or radial (h(r) about the vertical axis through origin);
//                                      // see libsrc/postProcessing/SurfaceSection.H
// In 3D (the vertical is z) the surface, the front, the failure line and the
// deposit are those of the section: for a radial section h(r), the runout
// radius R(t) and the deposit against the axisymmetric laws; and each time
// also gets heightMap.dat, the height map h(x, y) (HeightMap.H), plotted for
// the final time as postProcessing/plots/heightMap.png.
// Writes postProcessing/surfaceSample/<time>/surface.dat (x h) for every time,
// or only the one of -time, then, from every time of the case sampled so far,
// postProcessing/surfaceSample/front.dat (t, t/tau_c, L, H, the farthest particle) and, unless
// -noPlots, postProcessing/plots/surfaces.png and frontHeight.png with gnuplot,
// each next to the gnuplot script (.gp) that made it.
// At the written time nearest to each snapshot time it writes the failure line
// and the angle of the failure surface (FailureLine::angle) to
// postProcessing/surfaceSample/<time>/failureLine.dat and, unless -noPlots,
// postProcessing/plots/particles_<time>.png: the particles coloured by speed,
// the static ones marked, and the failure line.
// Once the final time of the case is sampled it writes the deposit, its runout
// L_inf and height H_inf at the back wall against the laws, to
// postProcessing/surfaceSample/deposit.dat and the log.

#include "core/Application.H"
#include "core/FatalError.H"
#include "io/AtomicDirectory.H"
#include "io/Dictionary.H"
#include "io/TimeDirectory.H"
#include "io/TimeName.H"
#include "particles/ParticleType.H"
#include "postProcessing/AxisymmetricDepositLaws.H"
#include "postProcessing/CollapseScales.H"
#include "postProcessing/DepositLaws.H"
#include "postProcessing/FailureLine.H"
#include "postProcessing/Gnuplot.H"
#include "postProcessing/HeightMap.H"
#include "postProcessing/SurfaceProfile.H"
#include "postProcessing/SurfaceSection.H"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <locale>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace gsph;
namespace fs = std::filesystem;

namespace
{

//- How the surfaces of a case are sampled and its times scaled.
struct Settings
{
    //- Settings with the scales and the section of the case, the rest to be filled in.
    Settings(const CollapseScales& caseScales, const SurfaceSection& caseSection, const Vector& caseOrigin)
    :
        scales(caseScales),
        section(caseSection),
        rawOrigin(caseOrigin),
        origin(caseSection.mappedOrigin())
    {}

    //- Column height and length, gravity and tau_c.
    CollapseScales scales;
    //- The section the profiles are sampled in (3D: a line or radial; 2D: the particles).
    SurfaceSection section;
    //- The origin as given: back wall x (or the axis x, y) and bed height.
    Vector rawOrigin;
    //- The origin in the section: station origin (back wall x, or 0 at the axis) and bed height.
    Vector origin;
    //- Particle spacing.
    scalar spacing = 0;
    //- Bin width.
    scalar binWidth = 0;
    //- Thickness of the deposit at its front L (0: the farthest particle).
    scalar frontThickness = 0;
    //- Times of surfaces.png in units of tau_c.
    std::vector<scalar> plotTimes;
    //- Times of the particle snapshots in s.
    std::vector<scalar> snapshotTimes;
    //- The file these settings were read from (system/surfaceSampleDict; it may be absent).
    fs::path dictFile;
};

//- Read system/surfaceSampleDict (optional) over the defaults of constant/.
Settings readSettings(const fs::path& caseDir)
{
    const scalar big = std::numeric_limits<scalar>::max();
    const fs::path dictFile = caseDir/"system/surfaceSampleDict";
    const Dictionary dict = fs::exists(dictFile)
        ? Dictionary::readFile(dictFile) : Dictionary::empty(dictFile.string());
    dict.checkKeys({"origin", "binWidth", "frontThickness", "plotTimes", "snapshotTimes", "referenceLength",
        "section", "halfWidth"});
    const Dictionary particles = Dictionary::readFile(caseDir/"constant/particleProperties");

    const Vector origin = dict.getOrDefault<Vector>("origin", Vector::Zero());
    Settings s(CollapseScales::read(caseDir), SurfaceSection(dict, origin), origin);
    s.dictFile = dictFile;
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

//- The folder of a time's samples.
fs::path sampleDir(const fs::path& caseDir, const std::string& timeName)
{
    return caseDir/"postProcessing/surfaceSample"/timeName;
}

//- The file a time's surface is written to.
fs::path surfaceFile(const fs::path& caseDir, const std::string& timeName)
{
    return sampleDir(caseDir, timeName)/"surface.dat";
}

//- The field called name of a time directory; error naming the directory if it is missing.
template<class Field>
const Field& requireField
(
    const std::map<std::string, Field>& fields,
    const std::string& name,
    const fs::path& dir
)
{
    const auto field = fields.find(name);
    if (field == fields.end())
    {
        throw FatalError
        (
            "expected the field '" + name + "', found none",
            "time directory '" + dir.string() + "'"
        );
    }
    return field->second;
}

//- Where the bins start and what they bin, in words.
std::string sectionText(const Settings& s)
{
    std::ostringstream text;
    text.imbue(std::locale::classic());
    text << std::setprecision(9);
    if (dim == 2)
    {
        text << "bins of " << s.binWidth << " m from x = " << s.origin[0] << " m, h above y = " << s.origin[dim - 1] << " m";
    }
    else if (s.section.kind() == SurfaceSection::Kind::radial)
    {
        text << "radial section: bins of " << s.binWidth << " m in r from the vertical axis through ("
             << s.rawOrigin[0] << ", " << s.rawOrigin[1] << "), h above z = " << s.origin[dim - 1] << " m";
    }
    else
    {
        text << "line section about y = " << s.rawOrigin[1] << " m: bins of " << s.binWidth << " m from x = "
             << s.origin[0] << " m, h above z = " << s.origin[dim - 1] << " m";
    }
    return text.str();
}

//- The particles of a time directory in the section: positions, types and, if asked for, static flags and speeds.
struct SectionParticles
{
    //- Positions in the section plane.
    std::vector<Vector> position;
    //- Particle types.
    std::vector<int> type;
    //- Static flags (empty unless asked for).
    std::vector<int> isStatic;
    //- Speeds (empty unless asked for).
    std::vector<scalar> speed;
};

//- Map the particles of time (directory dir) to the section of s; with motion, their static flags and speeds too.
SectionParticles sectionOf(const TimeDirectory& time, const fs::path& dir, const Settings& s, bool motion)
{
    const auto& position = requireField(time.fields.vectors, "position", dir);
    const auto& type = requireField(time.fields.labels, "type", dir);
    const std::vector<int>* isStatic = motion ? &requireField(time.fields.labels, "static", dir) : nullptr;
    const std::vector<scalar>* speed = motion ? &requireField(time.fields.scalars, "speed", dir) : nullptr;
    const std::size_t n = position.size();
    if (type.size() != n || (motion && (isStatic->size() != n || speed->size() != n)))
    {
        throw FatalError
        (
            motion ? "expected the fields position, type, static and speed of equal length"
                   : "expected the fields position and type of equal length",
            "time directory '" + dir.string() + "'"
        );
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!position[i].allFinite())
        {
            throw FatalError
            (
                "field 'position' of particle " + std::to_string(i) + ": expected finite components",
                "time directory '" + dir.string() + "'"
            );
        }
    }
    SectionParticles out;
    std::vector<std::size_t> index;
    s.section.project(position, out.position, index);
    for (const std::size_t i : index)
    {
        out.type.push_back(type[i]);
        if (motion)
        {
            out.isStatic.push_back((*isStatic)[i]);
            out.speed.push_back((*speed)[i]);
        }
    }
    if (std::find(out.type.begin(), out.type.end(), static_cast<int>(material)) == out.type.end())
    {
        throw FatalError
        (
            "the section (" + sectionText(s) + ") holds no material particle at time " + dir.filename().string()
          + ": expected its origin (and halfWidth) on the material",
            FatalError::inFile(s.dictFile)
        );
    }
    return out;
}

//- The file a time's height map is written to (3D).
fs::path heightMapFile(const fs::path& caseDir, const std::string& timeName)
{
    return caseDir/"postProcessing/surfaceSample"/timeName/"heightMap.dat";
}

//- Sample the surface of one time directory; its surface.dat (and, in 3D,
//- heightMap.dat) join pending, as (file, text), to be written once every
//- time has been sampled.
SurfaceProfile sampleTime
(
    const fs::path& caseDir,
    const std::string& timeName,
    const Settings& s,
    std::vector<std::pair<fs::path, std::string>>& pending
)
{
    const fs::path dir = caseDir/timeName;
    const TimeDirectory time = TimeDirectory::read(dir);
    const SectionParticles particles = sectionOf(time, dir, s, false);
    const SurfaceProfile profile = SurfaceProfile::sample
    (
        particles.position, particles.type, s.spacing, s.origin, s.binWidth
    );
    const auto& heights = profile.heights();
    if (std::any_of(heights.begin(), heights.end(), [](scalar h) { return h < 0; }))
    {
        throw FatalError
        (
            "the surface at time " + timeName + " lies below the bed height of the origin (" + sectionText(s)
          + "): expected the origin's height at or below the material's bed",
            FatalError::inFile(s.dictFile) + ", key 'origin'"
        );
    }
    std::ostringstream header;
    header.imbue(std::locale::classic());
    header << std::setprecision(9)
           << "surfaceSample: free-surface height of the material at time " << timeName
           << " (" << time.time/s.scales.tauC() << " tau_c)\n"
           << sectionText(s) << "\n"
           << "end of the profile (the farthest particle) " << profile.front() << " m, back-wall height H = "
           << profile.backHeight() << " m\n"
           << s.section.station() << " (m)  h (m)";
    pending.emplace_back(surfaceFile(caseDir, timeName), profile.text(header.str()));
    if (dim == 3)
    {
        const HeightMap map = HeightMap::sample
        (
            requireField(time.fields.vectors, "position", dir), requireField(time.fields.labels, "type", dir),
            s.spacing, s.rawOrigin, s.binWidth
        );
        std::ostringstream mapHeader;
        mapHeader.imbue(std::locale::classic());
        mapHeader << std::setprecision(9)
                  << "surfaceSample: height map of the material at time " << timeName << " ("
                  << time.time/s.scales.tauC() << " tau_c): the highest top in each bin of " << s.binWidth
                  << " m from (" << s.rawOrigin[0] << ", " << s.rawOrigin[1] << "), h above z = "
                  << s.rawOrigin[dim - 1] << " m; volume under it " << map.volume() << " m^3\n"
                  << "x (m)  y (m)  h (m)";
        pending.emplace_back(heightMapFile(caseDir, timeName), map.text(mapHeader.str()));
    }
    return profile;
}

//- The entry of times nearest to t.
std::pair<scalar, std::string> nearestTime(const std::vector<std::pair<scalar, std::string>>& times, scalar t)
{
    return *std::min_element
    (
        times.begin(), times.end(),
        [t](const auto& a, const auto& b) { return std::abs(a.first - t) < std::abs(b.first - t); }
    );
}

//- Width of the particle snapshots in pixels.
constexpr int snapshotWidth = 1400;

//- The gnuplot script of a particle snapshot (boundary grey, material coloured by speed, static marked, failure line) and its height in pixels for an equal aspect ratio.
std::pair<std::string, int> snapshotScript
(
    const TimeDirectory& time,
    const fs::path& dir,
    const std::string& timeName,
    scalar requested,
    bool hasLine,
    const Settings& s
)
{
    const SectionParticles particles = sectionOf(time, dir, s, true);
    const auto& position = particles.position;
    const auto& type = particles.type;
    const auto& isStatic = particles.isStatic;
    const auto& speed = particles.speed;
    const std::size_t n = position.size();

    // The particles as gnuplot data blocks, and the extent of the plot.
    std::ostringstream boundary, material, still;
    for (auto* block : {&boundary, &material, &still})
    {
        block->imbue(std::locale::classic());
        *block << std::setprecision(7);
    }
    Vector lo = Vector::Constant(std::numeric_limits<scalar>::max());
    Vector hi = Vector::Constant(std::numeric_limits<scalar>::lowest());
    scalar maxSpeed = 0;
    std::size_t nStatic = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!position[i].allFinite())
        {
            continue;
        }
        lo = lo.cwiseMin(position[i]);
        hi = hi.cwiseMax(position[i]);
        const scalar x = position[i][0];
        const scalar y = position[i][dim - 1];
        if (type[i] != ParticleType::material)
        {
            boundary << x << " " << y << "\n";
            continue;
        }
        material << x << " " << y << " " << speed[i] << "\n";
        maxSpeed = std::max(maxSpeed, speed[i]);
        if (isStatic[i] == 1)
        {
            still << x << " " << y << "\n";
            ++nStatic;
        }
    }
    if (!(hi[0] >= lo[0]))
    {
        throw FatalError("expected particles at finite positions, found none", "time directory '" + dir.string() + "'");
    }
    const scalar margin = s.spacing;
    lo.array() -= margin;
    hi.array() += margin;

    std::ostringstream script;
    script.imbue(std::locale::classic());
    script << std::setprecision(6)
           << "set title 't = " << timeName << " s = " << std::setprecision(3) << time.time/s.scales.tauC()
           << " τ_c   (nearest written time to " << std::setprecision(6) << requested << " s)'\n"
           << "set xlabel '" << s.section.station() << " (m)'\nset ylabel '" << (dim == 2 ? "y" : "z")
           << " (m)'\nset size ratio -1\n"
           << "set xrange [" << lo[0] << ":" << hi[0] << "]\n"
           << "set yrange [" << lo[dim - 1] << ":" << hi[dim - 1] << "]\n"
           << "set cblabel 'speed (m/s)'\nset cbrange [0:" << std::max<scalar>(maxSpeed, 1e-6) << "]\n"
           << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
           << "set style fill solid 1.0 noborder\n"
           << "set key top right opaque box\n"
           << "$boundary << EOD\n" << boundary.str() << "EOD\n"
           << "$material << EOD\n" << material.str() << "EOD\n"
           << "$static << EOD\n" << still.str() << "EOD\n"
           << "r = " << 0.5*s.spacing << "\n"
           << "plot $boundary using 1:2:(r) with circles linecolor rgb 'gray70' title 'boundary'";
    if (material.tellp() > 0)
    {
        script << ", \\\n     $material using 1:2:(r):3 with circles linecolor palette title 'material (colour: speed)'";
    }
    if (nStatic > 0)
    {
        script << ", \\\n     $static using 1:2 with points pointtype 7 pointsize 0.6"
                  " linecolor rgb '#ff1a1a' title 'static'";
    }
    if (hasLine)
    {
        script << ", \\\n     '../surfaceSample/" << timeName << "/failureLine.dat' using 1:($2 + "
               << s.origin[dim - 1] << ") with lines linewidth 4 linecolor rgb 'black' title 'failure line'";
    }
    script << "\n";
    // The plot area is the width less about 280 pixels of margins and colour bar, the height less 130.
    const scalar ratio = (hi[dim - 1] - lo[dim - 1])/(hi[0] - lo[0]);
    const int height = std::clamp(static_cast<int>(std::lround((snapshotWidth - 280)*ratio)) + 130, 300, 2400);
    return {script.str(), height};
}

//- The failure line of time, the written time timeName nearest to requested: write failureLine.dat and, with a plotter, particles_<time>.png.
void snapshot
(
    const fs::path& caseDir,
    const std::string& timeName,
    const TimeDirectory& time,
    scalar requested,
    const Settings& s,
    const std::optional<Gnuplot>& gnuplot
)
{
    const fs::path dir = caseDir/timeName;
    const SectionParticles particles = sectionOf(time, dir, s, true);
    const FailureLine line = FailureLine::extract
    (
        particles.position, particles.type, particles.isStatic, s.spacing, s.origin, s.binWidth
    );
    std::ostringstream header;
    header.imbue(std::locale::classic());
    header << std::setprecision(9)
           << "surfaceSample: failure line, the top of the static material (field 'static' = 1) on the bed\n"
           << "below the moving material, at time " << timeName << " (" << time.time/s.scales.tauC()
           << " tau_c), nearest written time to " << requested << " s\n"
           << sectionText(s) << "; " << line.segments().size()
           << " segment(s), separated by a blank line\n";
    const std::optional<scalar> angle = line.angle();
    std::ostringstream angleText;
    angleText.imbue(std::locale::classic());
    if (angle) angleText << std::setprecision(3) << *angle << " deg";
    else angleText << "none (no static wedge against the back wall)";
    header << "failure surface angle " << angleText.str()
           << " from the horizontal (least-squares slope of the wedge's flank, between 20 and 80 % of its height at the back wall)\n"
           << s.section.station() << " (m)  h (m)";
    const fs::path file = sampleDir(caseDir, timeName)/"failureLine.dat";
    fs::create_directories(file.parent_path());
    AtomicDirectory::writeFileAtomic(file, line.text(header.str()));
    std::cout << "Snapshot " << requested << " s: time " << timeName << " (" << time.time/s.scales.tauC()
              << " tau_c), failure line of " << line.segments().size() << " segment(s), failure surface angle "
              << angleText.str() << "\nWrote "
              << file.string() << "\n";
    if (gnuplot)
    {
        const auto [script, height] = snapshotScript(time, dir, timeName, requested, !line.segments().empty(), s);
        std::cout << "Wrote " << gnuplot->plot("particles_" + timeName, script, snapshotWidth, height).string()
                  << "\n";
    }
}

//- Compare the deposit of the final time with the laws (DepositLaws: 2D, a line section; AxisymmetricDepositLaws: a radial section): write deposit.dat and the log.
template<class Laws>
void deposit
(
    const fs::path& caseDir,
    const std::pair<scalar, std::string>& time,
    const SurfaceProfile& profile,
    const Settings& s
)
{
    const CollapseScales& c = s.scales;
    // A radial section's front is the runout radius R_inf of a column of radius R0 about the axis.
    const bool radial = s.section.kind() == SurfaceSection::Kind::radial;
    const std::string L = radial ? "R_inf" : "L_inf", l0 = radial ? "R0" : "l0";
    const std::string from = radial ? "the axis" : "the back wall";
    const scalar a = c.aspectRatio();
    const scalar runout = profile.frontAt(s.frontThickness) - s.origin[0];
    const scalar height = profile.backHeight();
    // A deposit nowhere frontThickness thick has no front of that thickness: say so.
    const scalar thickest = *std::max_element(profile.heights().begin(), profile.heights().end());
    const std::string thin = thickest < s.frontThickness
        ? " (the deposit is nowhere that thick: its thickest point is " + std::to_string(thickest)
          + " m, so this front is the back wall; lower frontThickness)"
        : "";
    const scalar ourRunout = (runout - c.l0())/c.l0();
    const scalar ourHeight = height/c.l0();
    const scalar lawRunout = Laws::runout(a);
    const scalar lawHeight = Laws::height(a);
    const scalar diffRunout = (ourRunout - lawRunout)/lawRunout;
    const scalar diffHeight = (ourHeight - lawHeight)/lawHeight;

    std::ostringstream out;
    out.imbue(std::locale::classic());
    out << std::setprecision(6)
        << "# surfaceSample: final deposit at time " << time.second << " (" << time.first/c.tauC()
        << " tau_c) against the scaling laws of\n# " << Laws::citation() << "\n"
        << "# a = h0/" << l0 << " = " << a << " (h0 = " << c.h0() << " m, " << l0 << " = " << c.l0() << " m)\n"
        << "# runout " << L << " = " << runout << " m (front of the deposit from " << from << ", "
        << s.section.station() << " = " << s.origin[0] << " m, where it is " << s.frontThickness
        << " m thick; the farthest particle " << profile.front() - s.origin[0] << " m)" << thin << "\n"
        << "# final height H_inf = " << height << " m (at " << from << ")\n"
        << "# runout law: (" << L << " - " << l0 << ")/" << l0 << " = " << Laws::runoutLaw(a) << "\n"
        << "# height law: H_inf/" << l0 << " = " << Laws::heightLaw(a) << "\n"
        << "# quantity: runout = (" << L << " - " << l0 << ")/" << l0 << ", height = H_inf/" << l0 << "\n"
        << "# quantity  ours  law  (ours - law)/law\n"
        << "runout " << ourRunout << " " << lawRunout << " " << diffRunout << "\n"
        << "height " << ourHeight << " " << lawHeight << " " << diffHeight << "\n";
    const fs::path file = caseDir/"postProcessing/surfaceSample/deposit.dat";
    AtomicDirectory::writeFileAtomic(file, out.str());

    std::cout << std::setprecision(4)
              << "\nDeposit at the final time " << time.second << " (" << time.first/c.tauC() << " tau_c)\n"
              << "    a = h0/" << l0 << "          : " << a << " (h0 = " << c.h0() << " m, " << l0 << " = " << c.l0() << " m)\n"
              << "    runout " << L << "       : " << runout << " m (front of the deposit from " << from << ", where it is "
              << s.frontThickness << " m thick; the farthest particle at " << profile.front() - s.origin[0]
              << " m)" << thin << "\n"
              << "    final height H_inf : " << height << " m (at " << from << ")\n"
              << "  against " << Laws::citation() << ":\n"
              << "    (" << L << " - " << l0 << ")/" << l0 << "    : " << ourRunout << ", law " << lawRunout << " = "
              << Laws::runoutLaw(a) << ", relative difference " << std::showpos << 100*diffRunout
              << std::noshowpos << " %\n"
              << "    H_inf/" << l0 << "           : " << ourHeight << ", law " << lawHeight << " = "
              << Laws::heightLaw(a) << ", relative difference " << std::showpos << 100*diffHeight
              << std::noshowpos << " %\n"
              << "Wrote " << file.string() << "\n" << std::setprecision(6);
}

} // namespace


int main(int argc, char** argv)
{
    namespace po = boost::program_options;
    po::options_description options("surfaceSample options");
    options.add_options()
        ("time", po::value<std::string>(), "sample only this time")
        ("noPlots", "write the data only, no gnuplot PNGs");
    return Application::main
    (
        argc, argv, "surfaceSample",
        "Samples the free-surface height h(x) of the material at each written time,"
        " the failure line at the snapshot times and the final deposit,"
        " writes postProcessing/surfaceSample/ and plots it.",
        options,
        [](Application& app)
        {
            const fs::path caseDir = app.caseDir();
            const Settings s = readSettings(caseDir);
            const auto times = listTimes(caseDir);
            if (times.empty())
            {
                throw FatalError("expected time directories, found none", "case '" + caseDir.string() + "'");
            }
            std::cout << std::setprecision(6)
                      << "tau_c = sqrt(h0/g) = " << s.scales.tauC() << " s (h0 = " << s.scales.h0()
                      << " m, g = " << s.scales.gravity() << " m/s^2), a = h0/l0 = "
                      << s.scales.aspectRatio() << " (l0 = " << s.scales.l0() << " m)\n"
                      << sectionText(s) << " (spacing " << s.spacing << " m)\n\n";

            auto selected = times;
            if (app.options().count("time"))
            {
                const std::string wanted = app.options()["time"].as<std::string>();
                if (!isTimeName(wanted))
                {
                    throw FatalError("expected a time, found '" + wanted + "'", "-time");
                }
                const scalar t = std::stod(wanted);
                selected.clear();
                for (const auto& entry : times)
                {
                    if (entry.second == wanted || sameTime(entry.first, t))
                    {
                        selected.push_back(entry);
                    }
                }
                if (selected.empty())
                {
                    throw FatalError
                    (
                        "no time directory " + wanted + " in the case; its times run from "
                      + times.front().second + " to " + times.back().second,
                        "-time"
                    );
                }
            }
            // Every selected time is read before any file is written: a damaged time leaves no output.
            std::vector<std::pair<fs::path, std::string>> pending;
            for (const auto& [t, name] : selected)
            {
                const SurfaceProfile profile = sampleTime(caseDir, name, s, pending);
                std::cout << "Time = " << name << "  (" << t/s.scales.tauC() << " tau_c)  L = "
                          << profile.frontAt(s.frontThickness) << " m  H = " << profile.backHeight() << " m\n";
            }
            // The snapshots' times (each written time once, read with the time asked for) and their
            // fields, checked before anything is written.
            struct Snapshot
            {
                //- The written time's name.
                std::string name;
                //- Its time directory.
                TimeDirectory time;
                //- The time asked for (s).
                scalar requested;
            };
            std::vector<Snapshot> snapshots;
            for (const scalar t : s.snapshotTimes)
            {
                if (!reachedTime(caseDir, times, t))
                {
                    throw FatalError
                    (
                        "snapshot time " + timeName(t) + " s is beyond the last time, " + times.back().second
                      + " s, and the run did not come to rest: run it longer or leave that time out",
                        FatalError::inFile(s.dictFile) + ", key 'snapshotTimes'"
                    );
                }
                const std::string nearest = nearestTime(times, t).second;
                const bool known = std::any_of(snapshots.begin(), snapshots.end(),
                                               [&](const Snapshot& snap) { return snap.name == nearest; });
                if (known) continue;
                TimeDirectory time = TimeDirectory::read(caseDir/nearest);
                sectionOf(time, caseDir/nearest, s, true);
                snapshots.push_back({nearest, std::move(time), t});
            }
            // front.dat gathers every sampled time: those not sampled now must have these settings.
            for (const auto& [t, name] : times)
            {
                const bool now = std::any_of(selected.begin(), selected.end(), [&](const auto& e) { return e.second == name; });
                if (now || !fs::exists(surfaceFile(caseDir, name))) continue;
                std::ifstream earlier(surfaceFile(caseDir, name));
                std::string title, settings;
                std::getline(earlier, title);
                std::getline(earlier, settings);
                if (settings != "# " + sectionText(s))
                {
                    throw FatalError
                    (
                        "time " + name + " was sampled with other settings (" + settings + "), not these ("
                      + sectionText(s) + "): sample every time again (surfaceSample without -time)",
                        FatalError::inFile(surfaceFile(caseDir, name))
                    );
                }
            }
            for (const auto& [file, text] : pending)
            {
                fs::create_directories(file.parent_path());
                AtomicDirectory::writeFileAtomic(file, text);
            }

            // Every time of the case sampled so far, this run or an earlier one.
            std::vector<std::pair<scalar, std::string>> sampled;
            std::ostringstream front;
            front.imbue(std::locale::classic());
            front << std::setprecision(9)
                  << "# surfaceSample: front position L (where the deposit is " << s.frontThickness
                  << " m thick), height at the back wall H, the farthest particle\n"
                  << "# tau_c = sqrt(h0/g) = " << s.scales.tauC() << " s\n"
                  << "# t (s)  t/tau_c  L (m)  H (m)  farthest (m)\n";
            for (const auto& [t, name] : times)
            {
                if (fs::exists(surfaceFile(caseDir, name)))
                {
                    const SurfaceProfile profile = SurfaceProfile::readFile(surfaceFile(caseDir, name));
                    front << t << " " << t/s.scales.tauC() << " " << profile.frontAt(s.frontThickness) << " "
                          << profile.backHeight() << " " << profile.front() << "\n";
                    sampled.emplace_back(t, name);
                }
            }
            const fs::path frontFile = caseDir/"postProcessing/surfaceSample/front.dat";
            AtomicDirectory::writeFileAtomic(frontFile, front.str());
            std::cout << "\nWrote " << frontFile.string() << " (" << sampled.size() << " times)\n";

            if (sampled.back() == times.back())
            {
                const SurfaceProfile last = SurfaceProfile::readFile(surfaceFile(caseDir, times.back().second));
                if (s.section.kind() == SurfaceSection::Kind::radial)
                {
                    deposit<AxisymmetricDepositLaws>(caseDir, times.back(), last, s);
                }
                else
                {
                    deposit<DepositLaws>(caseDir, times.back(), last, s);
                }
            }
            else
            {
                std::cout << "\nNo deposit: the final time " << times.back().second << " is not sampled yet\n";
            }

            std::optional<Gnuplot> gnuplot;
            if (!app.options().count("noPlots"))
            {
                gnuplot.emplace(caseDir/"postProcessing/plots");
            }

            for (const Snapshot& snap : snapshots)
            {
                std::cout << "\n";
                snapshot(caseDir, snap.name, snap.time, snap.requested, s, gnuplot);
            }

            if (gnuplot)
            {
                // The nearest sampled time to each plot time, then the final one, each once.
                std::vector<std::pair<std::string, std::string>> curves;
                auto addCurve = [&](const std::pair<scalar, std::string>& time, const std::string& label)
                {
                    for (const auto& curve : curves)
                    {
                        if (curve.first == time.second) return;
                    }
                    std::ostringstream title;
                    title << std::setprecision(3) << label << "t = " << time.first/s.scales.tauC()
                          << " τ_c (" << time.second << " s)";
                    curves.emplace_back(time.second, title.str());
                };
                std::cout << "\n";
                for (const scalar tau : s.plotTimes)
                {
                    const auto nearest = nearestTime(sampled, tau*s.scales.tauC());
                    std::cout << "plot time " << tau << " tau_c: nearest sampled time " << nearest.second << "\n";
                    addCurve(nearest, "");
                }
                addCurve(sampled.back(), "final, ");

                std::string surfaces =
                    "set xlabel '" + s.section.station() + " (m)'\nset ylabel 'h (m)'\n"
                    "set yrange [0:*]\nset key top right\nset grid\n"
                    "set title 'Free surface of the material'\nplot ";
                for (std::size_t k = 0; k < curves.size(); ++k)
                {
                    surfaces += std::string(k ? ", \\\n     " : "")
                        + "'../surfaceSample/" + curves[k].first + "/surface.dat' using 1:2"
                        " with lines linewidth 2 title '" + curves[k].second + "'";
                }
                std::cout << "Wrote " << gnuplot->plot("surfaces", surfaces + "\n").string() << "\n";
                const fs::path frontHeight = gnuplot->plot
                (
                    "frontHeight",
                    "set xlabel 't / τ_c'\nset ylabel 'length (m)'\nset key top left\nset grid\n"
                    "set yrange [0:*]\n"
                    "set title 'Front position L and height at the back wall H'\n"
                    "plot '../surfaceSample/front.dat' using 2:3 with linespoints linewidth 2 title 'L', \\\n"
                    "     '../surfaceSample/front.dat' using 2:4 with linespoints linewidth 2 title 'H'\n"
                );
                std::cout << "Wrote " << frontHeight.string() << "\n";
                if (dim == 3 && fs::exists(heightMapFile(caseDir, sampled.back().second)))
                {
                    std::ostringstream title;
                    title << std::setprecision(3) << sampled.back().first/s.scales.tauC();
                    const fs::path map = gnuplot->plot
                    (
                        "heightMap",
                        "set view map\nset size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
                        "set cblabel 'h (m)'\nset palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
                        "set title 'Height map of the material, t = " + title.str() + " τ_c (" + sampled.back().second + " s)'\n"
                        "splot '../surfaceSample/" + sampled.back().second + "/heightMap.dat' using 1:2:3 with pm3d notitle\n"
                    );
                    std::cout << "Wrote " << map.string() << "\n";
                }
            }
            std::cout << "\n" << app.timesLine() << "\n\nEnd\n";
            return 0;
        }
    );
}
