// decomposePar: cut a case into the subdomains of system/decomposeParDict and
// write each one's particles, every field and the run state of one time
// (the latest, or -time) to processor<N>/<time>/, with the cuts in
// processor<N>/<time>/uniform/decomposition. Then:
//     mpirun -np N granularSPHFoam -parallel
//
// system/decomposeParDict:
//     numberOfSubdomains  4;
//     method              recursiveBisection;   // or slabs
//     slabsCoeffs         { axis longest; }      // x, y, z or longest
//     maxImbalance        1.2;                   // recut when the largest rank's load is
//                                                // more than 1.2 times the mean (0: never)
//     weights { material 4; boundary 1; }        // the load of a particle, by kind

#include "core/Application.H"
#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/TimeDirectory.H"
#include "io/TimeName.H"
#include "parallel/Communicator.H"
#include "parallel/Decomposition.H"
#include "parallel/DecompositionMethod.H"
#include "parallel/ParticleWeights.H"
#include "parallel/ProcessorDirectories.H"
#include "parallel/ProcessorDomain.H"
#include "timeControl/TimeControl.H"

#include <iomanip>
#include <iostream>

using namespace gsph;
namespace fs = std::filesystem;

namespace
{

//- The elements of values at the indices members.
template<class T>
std::vector<T> part(const std::vector<T>& values, const std::vector<size_t>& members)
{
    std::vector<T> result;
    result.reserve(members.size());
    for (const size_t i : members) result.push_back(values[i]);
    return result;
}

//- The time directory to decompose: -time, or the latest.
std::string chosenTime(const fs::path& caseDir, const boost::program_options::variables_map& options)
{
    const auto times = listTimes(caseDir);
    if (times.empty()) throw FatalError("no time directory to decompose (run particleGen first)", FatalError::inDirectory(caseDir));
    if (!options.count("time")) return times.back().second;
    const double wanted = options["time"].as<double>();
    const std::string name = findTime(times, wanted);
    if (name.empty()) throw FatalError("no time directory for time " + std::to_string(wanted), "-time");
    return name;
}

} // namespace

int main(int argc, char** argv)
{
    boost::program_options::options_description extra("decomposePar");
    extra.add_options()
        ("time", boost::program_options::value<double>(), "decompose this time (default: the latest)")
        ("force", "remove existing processor* directories first");
    return Application::main
    (
        argc, argv, "decomposePar",
        "Cuts the case's latest (or -time) time directory into the subdomains of\n"
        "system/decomposeParDict and writes them to processor<N>/<time>/.",
        extra,
        [](Application& app)
        {
            const fs::path caseDir = app.caseDir();
            const Dictionary dict = Dictionary::readFile(caseDir/"system/decomposeParDict");
            const int parts = dict.getBounded<int>("numberOfSubdomains", 1, 1 << 24);
            const auto method = DecompositionMethod::create(dict);
            const ParticleWeights weights(dict);
            // Checked here, used by the solver's rebalancing.
            ProcessorDomain::readMaxImbalance(dict);
            const TimeControl control(Dictionary::readFile(caseDir/"system/controlDict"));

            std::vector<fs::path> existing;
            for (const auto& entry : fs::directory_iterator(caseDir))
            {
                const std::string name = entry.path().filename().string();
                if (entry.is_directory() && name.rfind("processor", 0) == 0) existing.push_back(entry.path());
            }
            if (!existing.empty() && !app.options().count("force"))
            {
                throw FatalError
                (
                    "the case is decomposed already; use -force to replace the processor directories",
                    FatalError::inDirectory(existing.front())
                );
            }

            const std::string timeName = chosenTime(caseDir, app.options());
            const TimeDirectory whole = TimeDirectory::read(caseDir/timeName);
            const std::string where = FatalError::inDirectory(caseDir/timeName);
            const std::vector<Vector>& x = FieldData::require(whole.fields.vectors, "position", where);
            const size_t n = whole.fields.size();
            const std::vector<int>& type = FieldData::require(whole.fields.labels, "type", where);
            if (static_cast<size_t>(parts) > n)
            {
                throw FatalError
                (
                    "expected at most one subdomain per particle, found " + std::to_string(parts)
                  + " subdomains for the " + std::to_string(n) + " particles of time " + timeName,
                    dict.where("numberOfSubdomains")
                );
            }
            const std::vector<double> weight = weights.of(type, n);
            const Decomposition decomposition = Decomposition::build(*method, parts, x, weight, n, Communicator::world());
            std::vector<std::vector<size_t>> members(static_cast<size_t>(parts));
            std::vector<double> loads(static_cast<size_t>(parts), 0);
            for (size_t i = 0; i < n; ++i)
            {
                const int owner = decomposition.owner(x[i]);
                members[owner].push_back(i);
                loads[owner] += weight[i];
            }
            // Only now that the new decomposition is made: a failure above keeps the old one.
            for (const auto& dir : existing) fs::remove_all(dir);
            std::cout << "Decomposing time " << timeName << ": " << n << " particles into " << parts
                      << " subdomains by " << method->name() << "\n";
            for (int r = 0; r < parts; ++r)
            {
                TimeDirectory sub;
                sub.time = whole.time;
                sub.timeIndex = whole.timeIndex;
                sub.state = whole.state;
                for (const auto& [name, values] : whole.fields.scalars) sub.fields.scalars[name] = part(values, members[r]);
                for (const auto& [name, values] : whole.fields.vectors) sub.fields.vectors[name] = part(values, members[r]);
                for (const auto& [name, values] : whole.fields.labels) sub.fields.labels[name] = part(values, members[r]);
                sub.uniform["decomposition"] = decomposition.text();
                const fs::path root = processorDirectory(caseDir, r);
                fs::create_directories(root);
                sub.write(root, control.format(), control.precision());
                std::cout << "    processor" << r << " : " << members[r].size() << " particles, load " << loads[r] << "\n";
            }
            std::cout << "Imbalance (largest load over mean) " << std::setprecision(4)
                      << ProcessorDomain::imbalanceOf(loads) << "\n\nEnd\n";
            return 0;
        }
    );
}
