#pragma once
// The particles of one written time in surfaceSample's section: their
// positions in the section's plane, their types and, for the snapshots, their
// static flags and speeds.

#include "core/Dimension.H"

#include <filesystem>
#include <vector>

namespace gsph
{

struct SurfaceSampleSettings;
struct TimeDirectory;

//- The particles of a time directory in the section: positions, types and, if asked for, static flags and speeds.
struct SectionParticles
{
    //- Map the particles of time (read from dir) to the section of settings; with motion,
    //- their static flags and speeds too. Error naming dir for missing, unequal or
    //- non-finite fields, and naming the settings' file for a section holding no material.
    static SectionParticles read
    (
        const TimeDirectory& time,
        const std::filesystem::path& dir,
        const SurfaceSampleSettings& settings,
        bool motion
    );

    //- Positions in the section plane.
    std::vector<Vector> position;
    //- Particle types.
    std::vector<int> type;
    //- Static flags (empty unless asked for).
    std::vector<int> isStatic;
    //- Speeds (empty unless asked for).
    std::vector<scalar> speed;
};

} // namespace gsph
