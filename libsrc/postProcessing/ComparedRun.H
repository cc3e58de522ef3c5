#pragma once
// One run that rsmCompare holds against the reference: a row of its table,
// with the run's particle counts, its surface at each time of the comparison
// and their RSM (eq. 24).

#include "postProcessing/ComparisonTime.H"
#include "postProcessing/SampledSurface.H"

#include <filesystem>
#include <string>
#include <vector>

namespace gsph
{

//- One run compared with the reference: a row of the table.
struct ComparedRun
{
    //- The run in the case folder runDir (relative to caseDir) at each of times, against the
    //- reference surface of each; error at where (the dictionary's runs entry) if the folder is absent.
    static ComparedRun read
    (
        const std::filesystem::path& caseDir,
        const std::string& runDir,
        const std::vector<ComparisonTime>& times,
        const std::vector<SampledSurface>& references,
        const std::string& where
    );

    //- Label in the table.
    std::string label;
    //- Case folder.
    std::filesystem::path caseDir;
    //- Material particles.
    long nMaterial = 0;
    //- Boundary particles.
    long nBoundary = 0;
    //- Surface at each time.
    std::vector<SampledSurface> surfaces;
    //- RSM at each time.
    std::vector<scalar> rsm;
};

} // namespace gsph
