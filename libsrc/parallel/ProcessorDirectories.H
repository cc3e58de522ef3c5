#pragma once
// The processor<N> directories of a decomposed case, as OpenFOAM names them.

#include <filesystem>
#include <vector>

namespace gsph
{

//- The folder processor<rank> of a decomposed case.
std::filesystem::path processorDirectory(const std::filesystem::path& caseDir, int rank);

//- The folders processor0, processor1, ... of caseDir, up to the first missing one.
std::vector<std::filesystem::path> processorDirectories(const std::filesystem::path& caseDir);

} // namespace gsph
