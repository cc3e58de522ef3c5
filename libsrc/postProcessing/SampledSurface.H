#pragma once
// One free surface that rsmCompare compares: a time's surface.dat written by
// surfaceSample, or a measured "x h" profile, with the time it stands for.

#include "postProcessing/SurfaceProfile.H"

#include <filesystem>
#include <string>
#include <utility>

namespace gsph
{

//- A surface file with the time it was sampled at.
struct SampledSurface
{
    //- The surface.dat of time (time, name) in the surfaceSample folder sampleDir; error naming the file if it is absent.
    static SampledSurface read(const std::filesystem::path& sampleDir, const std::pair<scalar, std::string>& time);

    //- A measured profile ("x h" lines) of file.
    static SampledSurface measured(const std::filesystem::path& file);

    //- The RSM of computed against this surface as the reference (eq. 24); errors name this file.
    scalar rsmOf(const SurfaceProfile& computed) const;

    //- The surface.dat (or measured profile) file.
    std::filesystem::path file;
    //- Its time in seconds (negative for a measured profile).
    scalar time = -1;
    //- Its time directory name (empty for a measured profile).
    std::string name;
    //- The profile.
    SurfaceProfile profile;
};

} // namespace gsph
