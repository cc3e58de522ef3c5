#include "core/DimensionDispatch.H"

#include "core/Dimension.H"
#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace gsph
{

namespace
{

//- Set in the environment of a run handed over to the other build, so that it cannot hand it back.
constexpr const char* handedOver = "GSPH_DIMENSION_HANDED_OVER";

//- The dictionary that states the dimension.
std::filesystem::path controlDict(const std::filesystem::path& caseDir)
{
    return caseDir/"system/controlDict";
}

} // namespace

int DimensionDispatch::caseDimension(const std::filesystem::path& caseDir)
{
    if (!dictionaryText::present(controlDict(caseDir))) return 2;
    return Dictionary::readFile(controlDict(caseDir)).getOrDefaultBounded<int>("dimension", 2, 2, 3);
}

void DimensionDispatch::runMatchingBuild(const std::filesystem::path& caseDir, char** argv)
{
    const bool wasHandedOver = std::getenv(handedOver) != nullptr;
    ::unsetenv(handedOver);
    const int wanted = caseDimension(caseDir);
    if (wanted == dim) return;

    const std::string where = Dictionary::readFile(controlDict(caseDir)).where("dimension");
    const std::string mismatch = "the case is " + std::to_string(wanted) + "-D but this is the "
        + std::to_string(dim) + "-D build";
    if (wasHandedOver)
    {
        throw FatalError(mismatch + ", and it was handed over by the " + std::to_string(wanted) + "-D build", where);
    }
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec)
    {
        throw FatalError(mismatch + ", and this executable cannot find itself: " + ec.message(), where);
    }
    const std::filesystem::path other =
        (self.parent_path()/GSPH_OTHER_DIMENSION_DIR/self.filename()).lexically_normal();
    if (!std::filesystem::exists(other))
    {
        throw FatalError(mismatch + ", and the " + std::to_string(wanted) + "-D build '" + other.string()
            + "' is not there (./Allwmake builds both)", where);
    }
    ::setenv(handedOver, "1", 1);
    ::execv(other.c_str(), argv);
    ::unsetenv(handedOver);
    throw FatalError(mismatch + ", and the " + std::to_string(wanted) + "-D build '" + other.string()
        + "' cannot be run: " + std::strerror(errno), where);
}

} // namespace gsph
