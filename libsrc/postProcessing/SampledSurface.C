#include "postProcessing/SampledSurface.H"

#include "core/FatalError.H"
#include "postProcessing/SurfaceError.H"

namespace gsph
{

SampledSurface SampledSurface::read(const std::filesystem::path& sampleDir, const std::pair<scalar, std::string>& time)
{
    const std::filesystem::path file = sampleDir/time.second/"surface.dat";
    if (!std::filesystem::is_regular_file(file))
    {
        throw FatalError
        (
            "expected the sampled surface of time " + time.second
          + ", found none; run surfaceSample on that case first",
            "file '" + file.string() + "'"
        );
    }
    return {file, time.first, time.second, SurfaceProfile::readFile(file)};
}

SampledSurface SampledSurface::measured(const std::filesystem::path& file)
{
    return {file, -1, "", SurfaceProfile::readFile(file)};
}

scalar SampledSurface::rsmOf(const SurfaceProfile& computed) const
{
    try
    {
        return SurfaceError(profile, computed).rsm();
    }
    catch (const FatalError& e)
    {
        throw FatalError(e.reason(), "file '" + file.string() + "'");
    }
}

} // namespace gsph
