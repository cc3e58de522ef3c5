#pragma once
// How surfaceSample samples the surfaces of a case and scales its times: the
// optional system/surfaceSampleDict over the defaults of constant/ (the
// dictionary's entries are listed in surfaceSample.C).

#include "postProcessing/CollapseScales.H"
#include "postProcessing/SurfaceSection.H"

#include <filesystem>
#include <string>
#include <vector>

namespace gsph
{

//- The settings of surfaceSample for one case.
struct SurfaceSampleSettings
{
    //- Settings with the scales and the section of the case, the rest to be filled in.
    SurfaceSampleSettings(const CollapseScales& caseScales, const SurfaceSection& caseSection, const Vector& caseOrigin);

    //- Read system/surfaceSampleDict of caseDir (optional) over the defaults of constant/;
    //- error naming the file and key of a bad entry.
    static SurfaceSampleSettings read(const std::filesystem::path& caseDir);

    //- The folder of a time's samples: postProcessing/surfaceSample/<timeName> of caseDir.
    static std::filesystem::path sampleDir(const std::filesystem::path& caseDir, const std::string& timeName);

    //- Where the bins start and what they bin, in words (the second line of each surface.dat).
    std::string describe() const;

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
    std::filesystem::path dictFile;
    //- Where the origin was given (file, line, key), or the file and the key if it was not.
    std::string originWhere;
};

} // namespace gsph
