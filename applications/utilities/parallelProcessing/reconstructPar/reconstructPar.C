// reconstructPar: merge the processor<N>/<time>/ directories of a decomposed
// run back into <time>/ of the case, particle by particle, ordered by id:
// every field and the run state, so the case continues serially or is
// post-processed as any other. All times by default; -latestTime or -time
// picks one. A time missing on some processor is reported and skipped
// (a run stopped while writing).

#include "core/Application.H"
#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/TimeDirectory.H"
#include "io/TimeName.H"
#include "parallel/Decomposition.H"
#include "parallel/ProcessorDirectories.H"
#include "timeControl/TimeControl.H"

#include <algorithm>
#include <iostream>
#include <numeric>

using namespace gsph;
namespace fs = std::filesystem;

namespace
{

//- Error unless the decomposition stored with part (its uniform/decomposition,
//- when it has one) has as many subdomains as there are processor directories.
void checkSubdomains(const TimeDirectory& part, size_t processors, const fs::path& where)
{
    const auto cuts = part.uniform.find("decomposition");
    if (cuts == part.uniform.end()) return;
    const fs::path file = where/"uniform"/"decomposition";
    const Decomposition decomposition = Decomposition::read(Dictionary::readString(cuts->second, file.string()));
    if (static_cast<size_t>(decomposition.parts()) != processors)
    {
        throw FatalError
        (
            "the run was decomposed into " + std::to_string(decomposition.parts()) + " subdomains, but "
          + std::to_string(processors) + " processor directories were found (processor0 to processor"
          + std::to_string(processors - 1) + "); a missing one would lose its particles",
            FatalError::inFile(file)
        );
    }
}

//- Append the fields of part to whole, checking that both have the same fields.
void append(FieldData& whole, const FieldData& part, bool first, const fs::path& where)
{
    const auto merge = [&](auto& into, const auto& from)
    {
        if (!first && into.size() != from.size())
        {
            throw FatalError("the processors' time directories hold different fields", FatalError::inDirectory(where));
        }
        for (const auto& [name, values] : from)
        {
            if (!first && !into.count(name))
            {
                throw FatalError("field '" + name + "' is not on processor0", FatalError::inDirectory(where));
            }
            auto& target = into[name];
            target.insert(target.end(), values.begin(), values.end());
        }
    };
    merge(whole.scalars, part.scalars);
    merge(whole.vectors, part.vectors);
    merge(whole.labels, part.labels);
}

//- Reorder every field of data by order.
void reorder(FieldData& data, const std::vector<size_t>& order)
{
    const auto apply = [&](auto& fields)
    {
        for (auto& [name, values] : fields)
        {
            auto sorted = values;
            for (size_t k = 0; k < order.size(); ++k) sorted[k] = values[order[k]];
            values.swap(sorted);
        }
    };
    apply(data.scalars);
    apply(data.vectors);
    apply(data.labels);
}

} // namespace

int main(int argc, char** argv)
{
    boost::program_options::options_description extra("reconstructPar");
    extra.add_options()
        ("latestTime", "reconstruct the latest time only")
        ("time", boost::program_options::value<double>(), "reconstruct this time only");
    return Application::main
    (
        argc, argv, "reconstructPar",
        "Merges the processor<N>/<time>/ directories of a decomposed run into <time>/.",
        extra,
        [](Application& app)
        {
            const fs::path caseDir = app.caseDir();
            const TimeControl control(Dictionary::readFile(caseDir/"system/controlDict"));
            const std::vector<fs::path> roots = processorDirectories(caseDir);
            if (roots.empty()) throw FatalError("no processor0 directory (run decomposePar first)", FatalError::inDirectory(caseDir));
            auto times = listTimes(roots.front());
            if (app.options().count("time"))
            {
                const double wanted = app.options()["time"].as<double>();
                const std::string name = findTime(times, wanted);
                if (name.empty()) throw FatalError("no time directory for time " + std::to_string(wanted), "-time");
                times = {{wanted, name}};
            }
            else if (app.options().count("latestTime") && !times.empty()) times.erase(times.begin(), times.end() - 1);
            std::cout << "Reconstructing " << times.size() << " times from " << roots.size() << " processors\n";
            long written = 0;
            for (const auto& [t, name] : times)
            {
                const auto missing = std::find_if(roots.begin(), roots.end(), [&](const fs::path& r) { return !fs::is_directory(r/name); });
                if (missing != roots.end())
                {
                    std::cout << "    time " << name << ": not on " << missing->filename().string() << ", skipped\n";
                    continue;
                }
                TimeDirectory whole;
                for (size_t r = 0; r < roots.size(); ++r)
                {
                    const TimeDirectory part = TimeDirectory::read(roots[r]/name);
                    if (r == 0)
                    {
                        whole.time = part.time;
                        whole.timeIndex = part.timeIndex;
                        whole.state = part.state;
                        checkSubdomains(part, roots.size(), roots[r]/name);
                    }
                    else if (part.time != whole.time || part.timeIndex != whole.timeIndex)
                    {
                        throw FatalError
                        (
                            "the processors disagree on the time: " + roots[r].filename().string() + " holds time "
                          + timeName(part.time, 17) + " (step " + std::to_string(part.timeIndex) + "), processor0 "
                          + timeName(whole.time, 17) + " (step " + std::to_string(whole.timeIndex) + ")",
                            FatalError::inFile(roots[r]/name/"uniform"/"time")
                        );
                    }
                    append(whole.fields, part.fields, r == 0, roots[r]/name);
                }
                const std::vector<int>& id = FieldData::require(whole.fields.labels, "id", FatalError::inDirectory(roots.front()/name));
                const size_t n = whole.fields.size();
                std::vector<size_t> order(n);
                std::iota(order.begin(), order.end(), size_t(0));
                std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return id[a] < id[b]; });
                for (size_t k = 1; k < n; ++k)
                {
                    if (id[order[k]] == id[order[k - 1]])
                    {
                        throw FatalError("particle " + std::to_string(id[order[k]]) + " is on two processors", FatalError::inDirectory(roots.front()/name));
                    }
                }
                reorder(whole.fields, order);
                whole.write(caseDir, control.format(), control.precision());
                std::cout << "    time " << name << ": " << n << " particles\n";
                ++written;
            }
            std::cout << "\nEnd\n";
            return written > 0 || times.empty() ? 0 : 1;
        }
    );
}
