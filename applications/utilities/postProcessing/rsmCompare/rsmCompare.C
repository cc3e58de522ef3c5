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
// Paths are relative to this case. A time picks the nearest written time of a
// run (of the reference folder), with tau_c = sqrt(h0/|g|) of that run (of this
// case) as surfaceSample has it; 'final' picks the latest. A time beyond the
// last written one (by more than half the last write interval) is an error,
// unless the run had come to rest by then. Each run must have
// been sampled by surfaceSample. Writes postProcessing/rsmCompare/rsmTable.dat,
// the heights at the reference stations in stations_<time>.dat and, unless
// -noPlots, postProcessing/plots/rsm_<time>.png with its gnuplot script.

#include "core/Application.H"
#include "core/FatalError.H"
#include "io/AtomicDirectory.H"
#include "io/Dictionary.H"
#include "io/TimeName.H"
#include "postProcessing/CollapseScales.H"
#include "postProcessing/Gnuplot.H"
#include "postProcessing/SurfaceError.H"
#include "postProcessing/SurfaceProfile.H"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <locale>
#include <sstream>

using namespace gsph;
namespace fs = std::filesystem;

namespace
{

//- A column of the table: a time in tau_c, or the final time.
struct Column
{
    //- Time in units of tau_c (unused for the final time).
    scalar tau;
    //- Whether this is the final time.
    bool final;
    //- Label in the table and the file names: "1", "2.5", "final".
    std::string label;
};

//- One surface file with the time it was sampled at.
struct Surface
{
    //- The surface.dat (or measured profile) file.
    fs::path file;
    //- Its time in seconds (negative for a measured profile).
    scalar time;
    //- Its time directory name (empty for a measured profile).
    std::string name;
    //- The profile.
    SurfaceProfile profile;
};

//- One run compared with the reference: a row of the table.
struct Run
{
    //- Label in the table.
    std::string label;
    //- Case folder.
    fs::path caseDir;
    //- Material particles.
    long nMaterial;
    //- Boundary particles.
    long nBoundary;
    //- Surface at each column.
    std::vector<Surface> surfaces;
    //- RSM at each column.
    std::vector<scalar> rsm;
};

//- Parse a column label: a time in tau_c or "final"; error at where otherwise.
Column parseColumn(const std::string& text, const std::string& where)
{
    if (text == "final")
    {
        return {0, true, text};
    }
    if (!isTimeName(text) || !(std::stod(text) >= 0))
    {
        throw FatalError("expected a time in tau_c (1, 2.5) or 'final', found '" + text + "'", where);
    }
    const scalar tau = std::stod(text);
    return {tau, false, timeName(tau)};
}

//- The time directory of dir (a case or a surfaceSample folder) nearest to column.
std::pair<scalar, std::string> pickTime(const fs::path& dir, const Column& column, scalar tauC)
{
    const auto times = listTimes(dir);
    if (times.empty())
    {
        throw FatalError("expected time directories, found none", "folder '" + dir.string() + "'");
    }
    if (column.final)
    {
        return times.back();
    }
    const scalar wanted = column.tau*tauC;
    if (!reachedTime(dir, times, wanted))
    {
        throw FatalError
        (
            "time " + column.label + " tau_c (" + timeName(wanted) + " s) is beyond the last time, "
          + times.back().second + " s (" + timeName(times.back().first/tauC) + " tau_c), and the run did"
            " not come to rest: run it longer or leave that time out of 'times'",
            "folder '" + dir.string() + "'"
        );
    }
    auto nearest = times.front();
    for (const auto& time : times)
    {
        if (std::abs(time.first - wanted) < std::abs(nearest.first - wanted))
        {
            nearest = time;
        }
    }
    return nearest;
}

//- The RSM of computed against reference (eq. 24); SurfaceError's errors name the reference's file.
scalar rsmAgainst(const Surface& reference, const SurfaceProfile& computed)
{
    try
    {
        return SurfaceError(reference.profile, computed).rsm();
    }
    catch (const FatalError& e)
    {
        throw FatalError(e.reason(), "file '" + reference.file.string() + "'");
    }
}

//- The surface.dat of time in a surfaceSample folder; error naming the file if it is absent.
Surface sampledSurface(const fs::path& sampleDir, const std::pair<scalar, std::string>& time)
{
    const fs::path file = sampleDir/time.second/"surface.dat";
    if (!fs::is_regular_file(file))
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
            dict.checkKeys({"reference", "references", "runs", "times"});
            if (dict.found("reference") == dict.found("references"))
            {
                throw FatalError
                (
                    "expected exactly one of 'reference' (a surfaceSample folder) and"
                    " 'references' (measured profiles by time)",
                    dict.where(dict.found("reference") ? "reference" : "references")
                );
            }
            const bool measured = dict.found("references");
            const scalar tauC = CollapseScales::read(caseDir).tauC();

            // The columns of the table.
            std::vector<std::string> labels{"1", "2", "3", "final"};
            if (dict.found("times"))
            {
                labels = dict.get<std::vector<std::string>>("times");
            }
            else if (measured)
            {
                labels = dict.subDict("references").keys();
            }
            std::vector<Column> columns;
            for (const auto& label : labels)
            {
                columns.push_back(parseColumn(label, dict.where(dict.found("times") ? "times" : "references")));
            }
            if (columns.empty())
            {
                throw FatalError("expected at least one time, found none", dict.where("times"));
            }

            // The reference surface of each column.
            std::vector<Surface> references;
            std::string referenceName;
            if (measured)
            {
                const Dictionary& refs = dict.subDict("references");
                referenceName = "measured profiles, " + dict.where("references");
                for (const Column& column : columns)
                {
                    std::string key;
                    for (const auto& k : refs.keys())
                    {
                        const Column c = parseColumn(k, refs.where(k));
                        if (c.final == column.final && (c.final || std::abs(c.tau - column.tau) <= 1e-9))
                        {
                            key = k;
                        }
                    }
                    if (key.empty())
                    {
                        throw FatalError
                        (
                            "expected a measured profile for t = " + column.label + ", found none",
                            dict.where("references")
                        );
                    }
                    const fs::path file = caseDir/refs.get<std::string>(key);
                    if (!fs::is_regular_file(file))
                    {
                        throw FatalError
                        (
                            "expected the measured profile file '" + file.string() + "', found none",
                            refs.where(key)
                        );
                    }
                    references.push_back({file, -1, "", SurfaceProfile::readFile(file)});
                }
            }
            else
            {
                const fs::path refDir = (caseDir/dict.get<std::string>("reference")).lexically_normal();
                if (!fs::is_directory(refDir))
                {
                    throw FatalError
                    (
                        "expected the reference surfaceSample folder '" + refDir.string() + "', found none",
                        dict.where("reference")
                    );
                }
                referenceName = "the surfaces sampled in " + refDir.string();
                for (const Column& column : columns)
                {
                    references.push_back(sampledSurface(refDir, pickTime(refDir, column, tauC)));
                }
            }

            // The rows: each run against the reference.
            std::vector<std::string> runDirs{"."};
            if (dict.found("runs"))
            {
                runDirs = dict.get<std::vector<std::string>>("runs");
            }
            std::vector<Run> runs;
            for (const auto& runDir : runDirs)
            {
                Run run;
                run.caseDir = (caseDir/runDir).lexically_normal();
                if (!fs::is_directory(run.caseDir))
                {
                    throw FatalError
                    (
                        "expected the run's case folder '" + run.caseDir.string() + "', found none",
                        dict.where("runs")
                    );
                }
                // "." is labelled by the case folder's name (the path normalises to ".../name/").
                run.label = runDir == "." ? run.caseDir.parent_path().filename().string() : runDir;
                const Dictionary particles = Dictionary::readFile(run.caseDir/"constant/particleProperties");
                run.nMaterial = particles.get<long>("nMaterial");
                run.nBoundary = particles.get<long>("nBoundary");
                const scalar runTauC = CollapseScales::read(run.caseDir).tauC();
                for (std::size_t c = 0; c < columns.size(); ++c)
                {
                    run.surfaces.push_back
                    (
                        sampledSurface
                        (
                            run.caseDir/"postProcessing/surfaceSample",
                            pickTime(run.caseDir, columns[c], runTauC)
                        )
                    );
                    run.rsm.push_back(rsmAgainst(references[c], run.surfaces[c].profile));
                }
                runs.push_back(std::move(run));
            }

            // The table, as Table 1 of the study.
            std::ostringstream table;
            table.imbue(std::locale::classic());
            table << std::setprecision(6)
                  << "# rsmCompare: RSM = sum (H_ref - H)^2 / sum H_ref^2 (eq. 24) at the reference stations\n"
                  << "# reference: " << referenceName << "\n"
                  << "# tau_c = " << tauC << " s\n";
            for (std::size_t c = 0; c < columns.size(); ++c)
            {
                table << "# t = " << columns[c].label << (columns[c].final ? "" : " tau_c") << ": reference "
                      << references[c].file.string();
                if (references[c].time >= 0) table << " (" << references[c].time/tauC << " tau_c)";
                table << "\n";
            }
            for (const Run& run : runs)
            {
                table << "# " << run.label << ": " << run.caseDir.string() << ", times";
                for (const Surface& surface : run.surfaces) table << " " << surface.name;
                table << "\n";
            }
            table << "#\n# " << std::left << std::setw(22) << "run" << std::right
                  << std::setw(10) << "particles" << std::setw(10) << "material";
            for (const Column& column : columns)
            {
                table << std::setw(10) << (column.final ? column.label : "t=" + column.label);
            }
            table << "\n";
            for (const Run& run : runs)
            {
                table << "  " << std::left << std::setw(22) << run.label << std::right
                      << std::setw(10) << run.nMaterial + run.nBoundary << std::setw(10) << run.nMaterial
                      << std::fixed << std::setprecision(4);
                for (const scalar rsm : run.rsm) table << std::setw(10) << rsm;
                table << std::defaultfloat << std::setprecision(6) << "\n";
            }
            const fs::path outDir = caseDir/"postProcessing/rsmCompare";
            fs::create_directories(outDir);
            AtomicDirectory::writeFileAtomic(outDir/"rsmTable.dat", table.str());
            std::cout << table.str() << "\nWrote " << (outDir/"rsmTable.dat").string() << "\n";

            // The heights the RSM is made of, and their plots.
            const Gnuplot gnuplot(caseDir/"postProcessing/plots");
            for (std::size_t c = 0; c < columns.size(); ++c)
            {
                const std::string name = "stations_" + columns[c].label + ".dat";
                std::ostringstream stations;
                stations.imbue(std::locale::classic());
                stations << std::setprecision(9)
                         << "# rsmCompare: heights at the reference stations, t = " << columns[c].label
                         << (columns[c].final ? "" : " tau_c") << "\n# reference "
                         << references[c].file.string() << "\n# x (m)  H_ref (m)";
                std::vector<SurfaceError> errors;
                for (const Run& run : runs)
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
                AtomicDirectory::writeFileAtomic(outDir/name, stations.str());

                if (app.options().count("noPlots"))
                {
                    continue;
                }
                std::ostringstream script;
                script.imbue(std::locale::classic());
                script << std::setprecision(3)
                       << "set xlabel 'x (m)'\nset ylabel 'h (m)'\nset yrange [0:*]\nset key top right\nset grid\n"
                       << "set title 't = " << columns[c].label << (columns[c].final ? "" : " τ_c")
                       << ": reference and computed free surfaces'\n"
                       << "plot ";
                for (std::size_t r = 0; r < runs.size(); ++r)
                {
                    script << "'" << runs[r].surfaces[c].file.string() << "' using 1:2 with lines"
                           << " linewidth 2 title '" << runs[r].label << " (" << runs[r].nMaterial + runs[r].nBoundary
                           << " particles), RSM " << runs[r].rsm[c] << "' noenhanced, \\\n     ";
                }
                // The reference last, on top of the computed surfaces.
                script << "'" << references[c].file.string() << "' using 1:2 with linespoints"
                       << " linewidth 2 linecolor 'black' pointtype 7 pointsize 0.6 title 'reference' noenhanced\n";
                std::cout << "Wrote " << gnuplot.plot("rsm_" + columns[c].label, script.str()).string() << "\n";
            }
            std::cout << "\n" << app.timesLine() << "\n\nEnd\n";
            return 0;
        }
    );
}
