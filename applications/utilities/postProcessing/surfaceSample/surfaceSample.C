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
#include "io/TimeDirectory.H"
#include "io/TimeName.H"
#include "postProcessing/AxisymmetricDepositLaws.H"
#include "postProcessing/CollapseScales.H"
#include "postProcessing/DepositLaws.H"
#include "postProcessing/Gnuplot.H"
#include "postProcessing/HeightMap.H"
#include "postProcessing/ParticleSnapshot.H"
#include "postProcessing/SectionParticles.H"
#include "postProcessing/SurfaceProfile.H"
#include "postProcessing/SurfaceSampleSettings.H"
#include "postProcessing/SurfaceSection.H"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <iostream>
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

//- The written times of a case, as (time, name).
using TimeList = std::vector<std::pair<scalar, std::string>>;

//- The file a time's surface is written to.
fs::path surfaceFile(const fs::path& caseDir, const std::string& timeName)
{
    return SurfaceSampleSettings::sampleDir(caseDir, timeName)/"surface.dat";
}

//- The file a time's height map is written to (3D).
fs::path heightMapFile(const fs::path& caseDir, const std::string& timeName)
{
    return SurfaceSampleSettings::sampleDir(caseDir, timeName)/"heightMap.dat";
}

//- Sampled surfaces by time name, as written to (and read from) their surface.dat.
using SampledProfiles = std::map<std::string, SurfaceProfile>;

//- Sample the surface of one time directory; its surface.dat (and, in 3D,
//- heightMap.dat) join pending, as (file, text), to be written once every
//- time has been sampled. Returns the profile as that text carries it (to
//- its digits), which front.dat and the deposit read as they would the file.
SurfaceProfile sampleTime
(
    const fs::path& caseDir,
    const std::string& timeName,
    const SurfaceSampleSettings& s,
    std::vector<std::pair<fs::path, std::string>>& pending
)
{
    const fs::path dir = caseDir/timeName;
    const TimeDirectory time = TimeDirectory::read(dir);
    const SectionParticles particles = SectionParticles::read(time, dir, s, false);
    const SurfaceProfile profile = SurfaceProfile::sample
    (
        particles.position, particles.type, s.spacing, s.origin, s.binWidth
    );
    if (profile.stations().size() < 2)
    {
        throw FatalError
        (
            "no material particle lies at or beyond the origin of the section (" + s.describe() + ") at time "
          + timeName + ": expected the origin at the back wall of the material, or before it",
            s.originWhere
        );
    }
    // A column collapses around its axis, so material stays on it.
    if (s.section.kind() == SurfaceSection::Kind::radial && !(profile.backHeight() > 0))
    {
        throw FatalError
        (
            "the radial section (" + s.describe() + ") holds no material on its axis at time " + timeName
          + ": expected the origin on the axis of the column",
            s.originWhere
        );
    }
    const auto& heights = profile.heights();
    if (std::any_of(heights.begin(), heights.end(), [](scalar h) { return h < 0; }))
    {
        throw FatalError
        (
            "the surface at time " + timeName + " lies below the bed height of the origin (" + s.describe()
          + "): expected the origin's height at or below the material's bed",
            s.originWhere
        );
    }
    std::ostringstream header;
    header.imbue(std::locale::classic());
    header << std::setprecision(9)
           << "surfaceSample: free-surface height of the material at time " << timeName
           << " (" << time.time/s.scales.tauC() << " tau_c)\n"
           << s.describe() << "\n"
           << "end of the profile (the farthest particle) " << profile.front() << " m, back-wall height H = "
           << profile.backHeight() << " m\n"
           << s.section.station() << " (m)  h (m)";
    pending.emplace_back(surfaceFile(caseDir, timeName), profile.text(header.str()));
    std::istringstream written(pending.back().second);
    SurfaceProfile asWritten = SurfaceProfile::read(written, pending.back().first);
    if (dim == 3)
    {
        const std::string where = "time directory '" + dir.string() + "'";
        const HeightMap map = HeightMap::sample
        (
            FieldData::require(time.fields.vectors, "position", where),
            FieldData::require(time.fields.labels, "type", where),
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
    return asWritten;
}

//- The times to sample: all of them, or the one -time names; error at -time for a bad or absent time.
TimeList selectTimes(const TimeList& times, const boost::program_options::variables_map& options)
{
    if (!options.count("time")) return times;
    const std::string wanted = options["time"].as<std::string>();
    if (!isTimeName(wanted))
    {
        throw FatalError("expected a time, found '" + wanted + "'", "-time");
    }
    const scalar t = std::stod(wanted);
    TimeList selected;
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
    return selected;
}

//- The surfaces of the times sampled earlier (not in selected), read once each: front.dat
//- gathers every sampled time, so error naming its surface.dat for one sampled with other settings than s.
SampledProfiles readEarlierSamples(const fs::path& caseDir, const TimeList& times, const TimeList& selected, const SurfaceSampleSettings& s)
{
    SampledProfiles earlier;
    for (const auto& [t, name] : times)
    {
        const bool now = std::any_of(selected.begin(), selected.end(), [&](const auto& e) { return e.second == name; });
        const fs::path file = surfaceFile(caseDir, name);
        if (now || !fs::exists(file)) continue;
        std::ifstream in(file);
        std::string title, settings;
        std::getline(in, title);
        std::getline(in, settings);
        if (settings != "# " + s.describe())
        {
            throw FatalError
            (
                "time " + name + " was sampled with other settings (" + settings + "), not these ("
              + s.describe() + "): sample every time again (surfaceSample without -time)",
                FatalError::inFile(file)
            );
        }
        earlier.emplace(name, SurfaceProfile::read(in, file, 2));
    }
    return earlier;
}

//- Write front.dat from every time of the case sampled so far (profiles: this run's and the earlier ones); returns those times.
TimeList writeFront(const fs::path& caseDir, const TimeList& times, const SampledProfiles& profiles, const SurfaceSampleSettings& s)
{
    TimeList sampled;
    std::ostringstream front;
    front.imbue(std::locale::classic());
    front << std::setprecision(9)
          << "# surfaceSample: front position L (where the deposit is " << s.frontThickness
          << " m thick), height at the back wall H, the farthest particle\n"
          << "# tau_c = sqrt(h0/g) = " << s.scales.tauC() << " s\n"
          << "# t (s)  t/tau_c  L (m)  H (m)  farthest (m)\n";
    for (const auto& [t, name] : times)
    {
        const auto found = profiles.find(name);
        if (found == profiles.end()) continue;
        const SurfaceProfile& profile = found->second;
        front << t << " " << t/s.scales.tauC() << " " << profile.frontAt(s.frontThickness) << " "
              << profile.backHeight() << " " << profile.front() << "\n";
        sampled.emplace_back(t, name);
    }
    const fs::path frontFile = caseDir/"postProcessing/surfaceSample/front.dat";
    AtomicDirectory::writeFileAtomic(frontFile, front.str());
    std::cout << "\nWrote " << frontFile.string() << " (" << sampled.size() << " times)\n";
    return sampled;
}

//- Compare the deposit of the final time with the laws (DepositLaws: 2D, a line section; AxisymmetricDepositLaws: a radial section): write deposit.dat and the log.
template<class Laws>
void deposit
(
    const fs::path& caseDir,
    const std::pair<scalar, std::string>& time,
    const SurfaceProfile& profile,
    const SurfaceSampleSettings& s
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

//- Plot the surfaces at the plot times and the final one, the front and height
//- against time and, in 3D, the final height map.
void plotSurfaces(const fs::path& caseDir, const TimeList& sampled, const SurfaceSampleSettings& s, const Gnuplot& gnuplot)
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
    std::cout << "Wrote " << gnuplot.plot("surfaces", surfaces + "\n").string() << "\n";
    const fs::path frontHeight = gnuplot.plot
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
        const fs::path map = gnuplot.plot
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
            const SurfaceSampleSettings s = SurfaceSampleSettings::read(caseDir);
            const TimeList times = listTimes(caseDir);
            if (times.empty())
            {
                throw FatalError("expected time directories, found none", "case '" + caseDir.string() + "'");
            }
            std::cout << std::setprecision(6)
                      << "tau_c = sqrt(h0/g) = " << s.scales.tauC() << " s (h0 = " << s.scales.h0()
                      << " m, g = " << s.scales.gravity() << " m/s^2), a = h0/l0 = "
                      << s.scales.aspectRatio() << " (l0 = " << s.scales.l0() << " m)\n"
                      << s.describe() << " (spacing " << s.spacing << " m)\n\n";

            const TimeList selected = selectTimes(times, app.options());
            // Every selected time and snapshot is read before any file is written: a damaged time leaves no output.
            std::vector<std::pair<fs::path, std::string>> pending;
            SampledProfiles profiles;
            for (const auto& [t, name] : selected)
            {
                const SurfaceProfile& profile = profiles.emplace(name, sampleTime(caseDir, name, s, pending)).first->second;
                std::cout << "Time = " << name << "  (" << t/s.scales.tauC() << " tau_c)  L = "
                          << profile.frontAt(s.frontThickness) << " m  H = " << profile.backHeight() << " m\n";
            }
            const std::vector<ParticleSnapshot> snapshots = ParticleSnapshot::readAll(caseDir, times, s);
            profiles.merge(readEarlierSamples(caseDir, times, selected, s));
            // Before any file is written too: without gnuplot the plots fail, and the data would be left.
            const std::optional<Gnuplot> gnuplot =
                Gnuplot::ifWanted(!app.options().count("noPlots"), caseDir/"postProcessing/plots");
            for (const auto& [file, text] : pending)
            {
                fs::create_directories(file.parent_path());
                AtomicDirectory::writeFileAtomic(file, text);
            }

            const TimeList sampled = writeFront(caseDir, times, profiles, s);
            if (sampled.back() == times.back())
            {
                const SurfaceProfile& last = profiles.at(times.back().second);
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

            for (const ParticleSnapshot& snap : snapshots)
            {
                std::cout << "\n";
                snap.write(caseDir, s, gnuplot);
            }
            if (gnuplot) plotSurfaces(caseDir, sampled, s, *gnuplot);
            std::cout << "\n" << app.timesLine() << "\n\nEnd\n";
            return 0;
        }
    );
}
