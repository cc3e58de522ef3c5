#include "postProcessing/ParticleSnapshot.H"

#include "core/FatalError.H"
#include "io/AtomicDirectory.H"
#include "io/TimeDirectory.H"
#include "io/TimeName.H"
#include "particles/ParticleType.H"
#include "postProcessing/FailureLine.H"
#include "postProcessing/Gnuplot.H"
#include "postProcessing/SurfaceSampleSettings.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <locale>
#include <sstream>

namespace gsph
{

namespace fs = std::filesystem;

namespace
{

//- Width of the particle snapshots in pixels.
constexpr int snapshotWidth = 1400;

} // namespace

ParticleSnapshot::ParticleSnapshot(std::string name, scalar t, scalar requested, SectionParticles particles)
:
    name_(std::move(name)),
    time_(t),
    requested_(requested),
    particles_(std::move(particles))
{}

std::vector<ParticleSnapshot> ParticleSnapshot::readAll
(
    const fs::path& caseDir,
    const std::vector<std::pair<scalar, std::string>>& times,
    const SurfaceSampleSettings& s
)
{
    std::vector<ParticleSnapshot> snapshots;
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
                                       [&](const ParticleSnapshot& snap) { return snap.name_ == nearest; });
        if (known) continue;
        const TimeDirectory time = TimeDirectory::read(caseDir/nearest);
        snapshots.push_back({nearest, time.time, t, SectionParticles::read(time, caseDir/nearest, s, true)});
    }
    return snapshots;
}

void ParticleSnapshot::write
(
    const fs::path& caseDir,
    const SurfaceSampleSettings& s,
    const std::optional<Gnuplot>& gnuplot
) const
{
    const FailureLine line = FailureLine::extract
    (
        particles_.position, particles_.type, particles_.isStatic, s.spacing, s.origin, s.binWidth
    );
    std::ostringstream header;
    header.imbue(std::locale::classic());
    header << std::setprecision(9)
           << "surfaceSample: failure line, the top of the static material (field 'static' = 1) on the bed\n"
           << "below the moving material, at time " << name_ << " (" << time_/s.scales.tauC()
           << " tau_c), nearest written time to " << requested_ << " s\n"
           << s.describe() << "; " << line.segments().size()
           << " segment(s), separated by a blank line\n";
    const std::optional<scalar> angle = line.angle();
    std::ostringstream angleText;
    angleText.imbue(std::locale::classic());
    if (angle) angleText << std::setprecision(3) << *angle << " deg";
    else angleText << "none (no static wedge against the back wall)";
    header << "failure surface angle " << angleText.str()
           << " from the horizontal (least-squares slope of the wedge's flank, between 20 and 80 % of its height at the back wall)\n"
           << s.section.station() << " (m)  h (m)";
    const fs::path file = SurfaceSampleSettings::sampleDir(caseDir, name_)/"failureLine.dat";
    fs::create_directories(file.parent_path());
    AtomicDirectory::writeFileAtomic(file, line.text(header.str()));
    std::cout << "Snapshot " << requested_ << " s: time " << name_ << " (" << time_/s.scales.tauC()
              << " tau_c), failure line of " << line.segments().size() << " segment(s), failure surface angle "
              << angleText.str() << "\nWrote "
              << file.string() << "\n";
    if (gnuplot)
    {
        const auto [text, height] = script(!line.segments().empty(), s);
        std::cout << "Wrote " << gnuplot->plot("particles_" + name_, text, snapshotWidth, height).string()
                  << "\n";
    }
}

std::pair<std::string, int> ParticleSnapshot::script(bool hasLine, const SurfaceSampleSettings& s) const
{
    const auto& position = particles_.position;
    const auto& type = particles_.type;
    const auto& isStatic = particles_.isStatic;
    const auto& speed = particles_.speed;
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
    const scalar margin = s.spacing;
    lo.array() -= margin;
    hi.array() += margin;

    std::ostringstream script;
    script.imbue(std::locale::classic());
    script << std::setprecision(6)
           << "set title 't = " << name_ << " s = " << std::setprecision(3) << time_/s.scales.tauC()
           << " τ_c   (nearest written time to " << std::setprecision(6) << requested_ << " s)'\n"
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
        script << ", \\\n     '../surfaceSample/" << name_ << "/failureLine.dat' using 1:($2 + "
               << s.origin[dim - 1] << ") with lines linewidth 4 linecolor rgb 'black' title 'failure line'";
    }
    script << "\n";
    // The plot area is the width less about 280 pixels of margins and colour bar, the height less 130.
    const scalar ratio = (hi[dim - 1] - lo[dim - 1])/(hi[0] - lo[0]);
    const int height = std::clamp(static_cast<int>(std::lround((snapshotWidth - 280)*ratio)) + 130, 300, 2400);
    return {script.str(), height};
}

} // namespace gsph
