#include "postProcessing/ComparedRun.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"
#include "postProcessing/CollapseScales.H"

namespace gsph
{

ComparedRun ComparedRun::read
(
    const std::filesystem::path& caseDir,
    const std::string& runDir,
    const std::vector<ComparisonTime>& times,
    const std::vector<SampledSurface>& references,
    const std::string& where
)
{
    ComparedRun run;
    run.caseDir = (caseDir/runDir).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_directory(run.caseDir, ec))
    {
        throw FatalError
        (
            "expected the run's case folder '" + run.caseDir.string() + "', found " + dictionaryText::whatIsAt(run.caseDir),
            where
        );
    }
    // "." is labelled by the case folder's name (the path normalises to ".../name/").
    run.label = runDir == "." ? run.caseDir.parent_path().filename().string() : runDir;
    const Dictionary particles = Dictionary::readFile(run.caseDir/"constant/particleProperties");
    run.nMaterial = particles.get<long>("nMaterial");
    run.nBoundary = particles.get<long>("nBoundary");
    const scalar tauC = CollapseScales::read(run.caseDir).tauC();
    for (std::size_t c = 0; c < times.size(); ++c)
    {
        run.surfaces.push_back
        (
            SampledSurface::read(run.caseDir/"postProcessing/surfaceSample", times[c].pick(run.caseDir, tauC))
        );
        run.rsm.push_back(references[c].rsmOf(run.surfaces[c].profile));
    }
    return run;
}

} // namespace gsph
