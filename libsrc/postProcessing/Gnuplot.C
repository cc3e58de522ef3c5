#include "postProcessing/Gnuplot.H"

#include "core/FatalError.H"
#include "io/AtomicDirectory.H"

#include <cstdlib>

namespace gsph
{

namespace
{

//- A string quoted for /bin/sh.
std::string shellQuoted(const std::string& text)
{
    std::string quoted = "'";
    for (const char c : text)
    {
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return quoted + "'";
}

} // namespace


Gnuplot::Gnuplot(std::filesystem::path plotsDir)
:
    plotsDir_(std::move(plotsDir))
{
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    {
        throw FatalError
        (
            "gnuplot is needed for the plots but was not found on PATH; install it"
            " (Allwmake does, or apt-get install gnuplot-nox) or run with -noPlots",
            "plots '" + plotsDir_.string() + "'"
        );
    }
}


std::optional<Gnuplot> Gnuplot::ifWanted(bool wanted, std::filesystem::path plotsDir)
{
    return wanted ? std::optional<Gnuplot>(Gnuplot(std::move(plotsDir))) : std::nullopt;
}


std::filesystem::path Gnuplot::plot
(
    const std::string& name,
    const std::string& body,
    int width,
    int height
) const
{
    const std::filesystem::path png = plotsDir_/(name + ".png");
    std::filesystem::create_directories(plotsDir_);
    const std::filesystem::path script = plotsDir_/(name + ".gp");
    AtomicDirectory::writeFileAtomic
    (
        script,
        "set terminal pngcairo enhanced size " + std::to_string(width) + "," + std::to_string(height)
      + " font 'sans,11'\nset output '" + name + ".png'\n" + body
    );
    const std::string command =
        "cd " + shellQuoted(plotsDir_.string()) + " && gnuplot " + shellQuoted(script.filename().string());
    const int status = std::system(command.c_str());
    if (status != 0)
    {
        throw FatalError
        (
            "gnuplot failed (status " + std::to_string(status) + ")",
            "script '" + script.string() + "'"
        );
    }
    return png;
}

} // namespace gsph
