#pragma once
// A particle snapshot of surfaceSample: the written time nearest to a time
// asked for (snapshotTimes), its failure line and angle (FailureLine) in
// postProcessing/surfaceSample/<time>/failureLine.dat and, with a plotter,
// postProcessing/plots/particles_<time>.png: the particles coloured by speed,
// the static ones marked, and the failure line. Every snapshot is read and
// checked before surfaceSample writes anything.

#include "core/Dimension.H"
#include "postProcessing/SectionParticles.H"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gsph
{

class Gnuplot;
struct SurfaceSampleSettings;

//- The particles of one written time, shown and cut by their failure line.
class ParticleSnapshot
{
public:
    //- The snapshots of the settings' snapshotTimes among times (the case's, as listTimes gives them):
    //- each written time once, with the first time asked for that picks it. Error naming the
    //- settings' file for a time beyond the run (unless it came to rest), and the time's
    //- directory for fields a snapshot lacks.
    static std::vector<ParticleSnapshot> readAll
    (
        const std::filesystem::path& caseDir,
        const std::vector<std::pair<scalar, std::string>>& times,
        const SurfaceSampleSettings& settings
    );

    //- Write failureLine.dat and, with gnuplot, particles_<time>.png; print what was written.
    void write
    (
        const std::filesystem::path& caseDir,
        const SurfaceSampleSettings& settings,
        const std::optional<Gnuplot>& gnuplot
    ) const;

private:
    //- The snapshot of the written time name (time value t), asked for at requested, of these particles.
    ParticleSnapshot(std::string name, scalar t, scalar requested, SectionParticles particles);

    //- The gnuplot script of the plot (boundary grey, material coloured by speed, static
    //- marked, the failure line if hasLine) and its height in pixels for an equal aspect ratio.
    std::pair<std::string, int> script(bool hasLine, const SurfaceSampleSettings& settings) const;

    //- The written time's name.
    std::string name_;
    //- Its time (s).
    scalar time_;
    //- The time asked for (s).
    scalar requested_;
    //- Its particles in the section, with their static flags and speeds.
    SectionParticles particles_;
};

} // namespace gsph
