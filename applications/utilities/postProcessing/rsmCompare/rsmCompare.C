// rsmCompare: the free-surface error RSM of eq. (24) (libsrc/postProcessing/
// SurfaceError.H) of one or more runs against a reference, at t = 1, 2, 3 tau_c
// and at the final time, as in Table 1 of the study.
//
// Reads system/rsmCompareDict:
//     reference   "../fine/postProcessing/surfaceSample";  // another run's samples, or
//     references                                           // measured "x h" profiles
//     {                                                    // keyed by time in tau_c
//         1       "measured/t1.dat";
//         final   "measured/final.dat";
//     }
//     runs        (. "../coarse");  // case folders; default: this case
//     times       (1 2 3 final);    // in tau_c; default (1 2 3 final) with reference,
//                                   // the keys of references otherwise
//     name        rsmCompare;       // where the results go (default rsmCompare), so that
//                                   // comparisons with other references keep their own
// Paths are relative to this case. A time picks the nearest written time of a
// run (of the reference folder), with tau_c = sqrt(h0/|g|) of that run (of this
// case) as surfaceSample has it; 'final' picks the latest. A time beyond the
// last written one (by more than half the last write interval) is an error,
// unless the run had come to rest by then. Each run must have
// been sampled by surfaceSample. Writes postProcessing/<name>/rsmTable.dat,
// the heights at the reference stations in stations_<time>.dat and, unless
// -noPlots, postProcessing/plots/<name>_<time>.png with its gnuplot script.

#include "core/Application.H"
#include "core/FatalError.H"
#include "io/AtomicDirectory.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"
#include "postProcessing/CollapseScales.H"
#include "postProcessing/ComparedRun.H"
#include "postProcessing/ComparisonTime.H"
#include "postProcessing/Gnuplot.H"
#include "postProcessing/SampledSurface.H"
#include "postProcessing/SurfaceError.H"

#include <iomanip>
#include <iostream>
#include <locale>
#include <optional>
#include <sstream>

using namespace gsph;
namespace fs = std::filesystem;

namespace
{

//- The name of the comparison (rsmCompare by default): a folder name of letters, digits, '_', '-'
//- and '.', not made of dots alone nor another tool's folder; error at the entry otherwise.
std::string readName(const Dictionary& dict)
{
    const std::string name = dict.getOrDefault<std::string>("name", "rsmCompare");
    const bool word = !name.empty() && name.find_first_not_of(
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.") == std::string::npos;
    if (!word || name.find_first_not_of('.') == std::string::npos)
    {
        throw FatalError
        (
            "expected a folder name (letters, digits, '_', '-', '.') for the comparison's results"
            " in postProcessing/, found '" + name + "'",
            dict.where("name")
        );
    }
    if (name == "surfaceSample" || name == "plots")
    {
        throw FatalError
        (
            "expected a name of the comparison's own, found '" + name + "', the folder of "
            + (name == "plots" ? "the plots" : "surfaceSample's samples") + " in postProcessing/",
            dict.where("name")
        );
    }
    return name;
}

//- The times of the table: times, or by default (1 2 3 final) with a reference folder
//- and the keys of references otherwise; error at the entry for a bad or empty list.
std::vector<ComparisonTime> readTimes(const Dictionary& dict)
{
    std::vector<std::string> labels{"1", "2", "3", "final"};
    if (dict.found("times"))
    {
        labels = dict.get<std::vector<std::string>>("times");
    }
    else if (dict.found("references"))
    {
        labels = dict.subDict("references").keys();
    }
    std::vector<ComparisonTime> times;
    for (const auto& label : labels)
    {
        times.push_back(ComparisonTime::parse(label, dict.where(dict.found("times") ? "times" : "references")));
    }
    if (times.empty())
    {
        throw FatalError("expected at least one time, found none", dict.where("times"));
    }
    return times;
}

//- The measured reference profile of each time, from the references entry; error at it for a time without one or a missing file.
std::vector<SampledSurface> readMeasured(const Dictionary& dict, const fs::path& caseDir, const std::vector<ComparisonTime>& times)
{
    const Dictionary& refs = dict.subDict("references");
    std::vector<SampledSurface> references;
    for (const ComparisonTime& time : times)
    {
        std::string key;
        for (const auto& k : refs.keys())
        {
            if (ComparisonTime::parse(k, refs.where(k)).sameAs(time)) key = k;
        }
        if (key.empty())
        {
            throw FatalError("expected a measured profile for t = " + time.label + ", found none", dict.where("references"));
        }
        const fs::path file = caseDir/refs.get<std::string>(key);
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
        {
            throw FatalError
            (
                "expected the measured profile file '" + file.string() + "', found " + dictionaryText::whatIsAt(file),
                refs.where(key)
            );
        }
        references.push_back(SampledSurface::measured(file));
    }
    return references;
}

//- The reference surface of each time from the surfaceSample folder refDir, with the case's tau_c.
std::vector<SampledSurface> readSampled(const fs::path& refDir, const std::vector<ComparisonTime>& times, scalar tauC)
{
    std::vector<SampledSurface> references;
    for (const ComparisonTime& time : times)
    {
        references.push_back(SampledSurface::read(refDir, time.pick(refDir, tauC)));
    }
    return references;
}

//- The table, as Table 1 of the study.
std::string tableText
(
    const std::string& referenceName,
    scalar tauC,
    const std::vector<ComparisonTime>& times,
    const std::vector<SampledSurface>& references,
    const std::vector<ComparedRun>& runs
)
{
    std::ostringstream table;
    table.imbue(std::locale::classic());
    table << std::setprecision(6)
          << "# rsmCompare: RSM = sum (H_ref - H)^2 / sum H_ref^2 (eq. 24) at the reference stations\n"
          << "# reference: " << referenceName << "\n"
          << "# tau_c = " << tauC << " s\n";
    for (std::size_t c = 0; c < times.size(); ++c)
    {
        table << "# t = " << times[c].label << (times[c].final ? "" : " tau_c") << ": reference "
              << references[c].file.string();
        if (references[c].time >= 0) table << " (" << references[c].time/tauC << " tau_c)";
        table << "\n";
    }
    for (const ComparedRun& run : runs)
    {
        table << "# " << run.label << ": " << run.caseDir.string() << ", times";
        for (const SampledSurface& surface : run.surfaces) table << " " << surface.name;
        table << "\n";
    }
    table << "#\n# " << std::left << std::setw(22) << "run" << std::right
          << std::setw(10) << "particles" << std::setw(10) << "material";
    for (const ComparisonTime& time : times)
    {
        table << std::setw(10) << (time.final ? time.label : "t=" + time.label);
    }
    table << "\n";
    for (const ComparedRun& run : runs)
    {
        table << "  " << std::left << std::setw(22) << run.label << std::right
              << std::setw(10) << run.nMaterial + run.nBoundary << std::setw(10) << run.nMaterial
              << std::fixed << std::setprecision(4);
        for (const scalar rsm : run.rsm) table << std::setw(10) << rsm;
        table << std::defaultfloat << std::setprecision(6) << "\n";
    }
    return table.str();
}

//- The heights the RSM of time c is made of, at the reference's stations, for every run.
std::string stationsText
(
    std::size_t c,
    const std::vector<ComparisonTime>& times,
    const std::vector<SampledSurface>& references,
    const std::vector<ComparedRun>& runs
)
{
    std::ostringstream stations;
    stations.imbue(std::locale::classic());
    stations << std::setprecision(9)
             << "# rsmCompare: heights at the reference stations, t = " << times[c].label
             << (times[c].final ? "" : " tau_c") << "\n# reference "
             << references[c].file.string() << "\n# x (m)  H_ref (m)";
    std::vector<SurfaceError> errors;
    for (const ComparedRun& run : runs)
    {
        stations << "  " << run.label << " (m)";
        errors.emplace_back(references[c].profile, run.surfaces[c].profile);
    }
    stations << "\n";
    for (std::size_t i = 0; i < errors.front().stations().size(); ++i)
    {
        stations << errors.front().stations()[i] << " " << errors.front().reference()[i];
        for (const SurfaceError& error : errors) stations << " " << error.computed()[i];
        stations << "\n";
    }
    return stations.str();
}

//- The gnuplot script of time c: every run's surface and, on top, the reference's.
std::string plotScript
(
    std::size_t c,
    const std::vector<ComparisonTime>& times,
    const std::vector<SampledSurface>& references,
    const std::vector<ComparedRun>& runs
)
{
    std::ostringstream script;
    script.imbue(std::locale::classic());
    script << std::setprecision(3)
           << "set xlabel 'x (m)'\nset ylabel 'h (m)'\nset yrange [0:*]\nset key top right\nset grid\n"
           << "set title 't = " << times[c].label << (times[c].final ? "" : " τ_c")
           << ": reference and computed free surfaces'\n"
           << "plot ";
    for (const ComparedRun& run : runs)
    {
        script << "'" << run.surfaces[c].file.string() << "' using 1:2 with lines"
               << " linewidth 2 title '" << run.label << " (" << run.nMaterial + run.nBoundary
               << " particles), RSM " << run.rsm[c] << "' noenhanced, \\\n     ";
    }
    // The reference last, on top of the computed surfaces.
    script << "'" << references[c].file.string() << "' using 1:2 with linespoints"
           << " linewidth 2 linecolor 'black' pointtype 7 pointsize 0.6 title 'reference' noenhanced\n";
    return script.str();
}

} // namespace


int main(int argc, char** argv)
{
    namespace po = boost::program_options;
    po::options_description options("rsmCompare options");
    options.add_options()
        ("noPlots", "write the table only, no gnuplot PNGs")
        ("dict", po::value<std::string>()->default_value("system/rsmCompareDict"),
         "the dictionary to read, relative to the case");
    return Application::main
    (
        argc, argv, "rsmCompare",
        "Compares the sampled free surfaces of runs with a reference by the RSM of eq. (24),"
        " from system/rsmCompareDict (or -dict FILE).",
        options,
        [](Application& app)
        {
            const fs::path caseDir = app.caseDir();
            const Dictionary dict =
                Dictionary::readFile(caseDir/app.options()["dict"].as<std::string>());
            dict.checkKeys({"reference", "references", "runs", "times", "name"});
            const std::string name = readName(dict);
            if (dict.found("reference") == dict.found("references"))
            {
                throw FatalError
                (
                    "expected exactly one of 'reference' (a surfaceSample folder) and"
                    " 'references' (measured profiles by time)",
                    dict.where(dict.found("reference") ? "reference" : "references")
                );
            }
            const scalar tauC = CollapseScales::read(caseDir).tauC();
            const std::vector<ComparisonTime> times = readTimes(dict);

            // The reference surface of each time.
            std::vector<SampledSurface> references;
            std::string referenceName;
            if (dict.found("references"))
            {
                referenceName = "measured profiles, " + dict.where("references");
                references = readMeasured(dict, caseDir, times);
            }
            else
            {
                const fs::path refDir = (caseDir/dict.get<std::string>("reference")).lexically_normal();
                std::error_code ec;
                if (!fs::is_directory(refDir, ec))
                {
                    throw FatalError
                    (
                        "expected the reference surfaceSample folder '" + refDir.string() + "', found "
                      + dictionaryText::whatIsAt(refDir),
                        dict.where("reference")
                    );
                }
                referenceName = "the surfaces sampled in " + refDir.string();
                references = readSampled(refDir, times, tauC);
            }

            // The rows: each run against the reference.
            std::vector<std::string> runDirs{"."};
            if (dict.found("runs"))
            {
                runDirs = dict.get<std::vector<std::string>>("runs");
            }
            std::vector<ComparedRun> runs;
            for (const auto& runDir : runDirs)
            {
                runs.push_back(ComparedRun::read(caseDir, runDir, times, references, dict.where("runs")));
            }

            const std::string table = tableText(referenceName, tauC, times, references, runs);
            // Found before any file is written: without gnuplot the plots fail, and the data would be left.
            const std::optional<Gnuplot> gnuplot =
                Gnuplot::ifWanted(!app.options().count("noPlots"), caseDir/"postProcessing/plots");
            const fs::path outDir = caseDir/"postProcessing"/name;
            fs::create_directories(outDir);
            AtomicDirectory::writeFileAtomic(outDir/"rsmTable.dat", table);
            std::cout << table << "\nWrote " << (outDir/"rsmTable.dat").string() << "\n";

            // The heights the RSM is made of, all written before their plots.
            for (std::size_t c = 0; c < times.size(); ++c)
            {
                AtomicDirectory::writeFileAtomic
                (
                    outDir/("stations_" + times[c].label + ".dat"), stationsText(c, times, references, runs)
                );
            }
            for (std::size_t c = 0; gnuplot && c < times.size(); ++c)
            {
                const fs::path png = gnuplot->plot(name + "_" + times[c].label, plotScript(c, times, references, runs));
                std::cout << "Wrote " << png.string() << "\n";
            }
            std::cout << "\n" << app.timesLine() << "\n\nEnd\n";
            return 0;
        }
    );
}
