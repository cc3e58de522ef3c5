#pragma once
// Plots made with gnuplot: each PNG is written next to the script (.gp) that
// made it, so a figure can be restyled and remade by hand. The scripts refer
// to data files relative to the plots folder, where gnuplot is run.

#include <filesystem>
#include <optional>
#include <string>

namespace gsph
{

//- Writes gnuplot scripts into one folder and runs gnuplot on them to make PNGs.
class Gnuplot
{
public:
    //- Plots written into plotsDir (created on the first plot); error if gnuplot is not on PATH,
    //- so that an application can make one before it writes anything.
    explicit Gnuplot(std::filesystem::path plotsDir);

    //- A Gnuplot for plotsDir if plots are wanted (with its check for gnuplot), none otherwise.
    static std::optional<Gnuplot> ifWanted(bool wanted, std::filesystem::path plotsDir);

    //- Write <name>.gp (a width x height pixel pngcairo terminal, the output, then body), run gnuplot in the plots folder, return <name>.png; error if gnuplot fails.
    std::filesystem::path plot
    (
        const std::string& name,
        const std::string& body,
        int width = 1000,
        int height = 640
    ) const;

private:
    //- The folder of the scripts and PNGs.
    std::filesystem::path plotsDir_;
};

} // namespace gsph
