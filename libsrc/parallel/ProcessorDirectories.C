#include "parallel/ProcessorDirectories.H"

#include <string>

namespace gsph
{

std::filesystem::path processorDirectory(const std::filesystem::path& caseDir, int rank)
{
    return caseDir/("processor" + std::to_string(rank));
}

std::vector<std::filesystem::path> processorDirectories(const std::filesystem::path& caseDir)
{
    std::vector<std::filesystem::path> found;
    while (std::filesystem::is_directory(processorDirectory(caseDir, static_cast<int>(found.size()))))
    {
        found.push_back(processorDirectory(caseDir, static_cast<int>(found.size())));
    }
    return found;
}

} // namespace gsph
