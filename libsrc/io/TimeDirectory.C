#include "io/TimeDirectory.H"

#include "core/FatalError.H"
#include "io/AtomicDirectory.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"
#include "io/FieldFile.H"
#include "io/TimeName.H"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace gsph
{

namespace
{

//- The 'class' of a field file's FoamFile header, or "" if it has none.
std::string fieldClass(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::string head(512, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<size_t>(in.gcount()));
    const size_t header = head.find("FoamFile");
    const size_t end = head.find('}');
    if (header != 0 || end == std::string::npos) return "";
    std::istringstream text(head.substr(0, end));
    std::string word;
    while (text >> word)
    {
        if (word == "class")
        {
            text >> word;
            if (!word.empty() && word.back() == ';') word.pop_back();
            return word;
        }
    }
    return "";
}

} // namespace

std::filesystem::path TimeDirectory::write
(
    const std::filesystem::path& caseDir,
    WriteFormat format,
    int precision
) const
{
    const std::filesystem::path dir = caseDir/timeName(time, precision);
    AtomicDirectory out(dir);
    for (const auto& [name, values] : fields.scalars)
    {
        FieldFile::write(out.path()/name, name, values, format, 17);
    }
    for (const auto& [name, values] : fields.vectors)
    {
        FieldFile::write(out.path()/name, name, values, format, 17);
    }
    for (const auto& [name, values] : fields.labels)
    {
        FieldFile::write(out.path()/name, name, values, format, 17);
    }
    std::filesystem::create_directories(out.path()/"uniform");
    std::ostringstream dict;
    dict << std::setprecision(17)
         << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
         << "    class       dictionary;\n    object      time;\n}\n\n"
         << "value       " << time << ";\n"
         << "index       " << timeIndex << ";\n";
    for (const auto& [key, value] : state) dict << key << "    " << value << ";\n";
    {
        std::ofstream file(out.path()/"uniform"/"time");
        file << dict.str();
        if (!file) throw FatalError("cannot write " + (out.path()/"uniform"/"time").string());
    }
    for (const auto& [name, text] : uniform)
    {
        std::ofstream file(out.path()/"uniform"/name);
        file << text;
        if (!file) throw FatalError("cannot write " + (out.path()/"uniform"/name).string());
    }
    out.commit();
    return dir;
}

TimeDirectory TimeDirectory::read(const std::filesystem::path& dir)
{
    if (!std::filesystem::is_directory(dir))
    {
        throw FatalError("time directory '" + dir.string() + "' does not exist");
    }
    TimeDirectory result;
    const std::string name = dir.filename().string();
    if (isTimeName(name)) result.time = std::stod(name);
    for (const auto& entry : std::filesystem::directory_iterator(dir))
    {
        if (!entry.is_regular_file()) continue;
        const std::string field = entry.path().filename().string();
        if (field.empty() || field[0] == '.') continue;
        const std::string kind = fieldClass(entry.path());
        if (kind == "scalarField") result.fields.scalars[field] = FieldFile::readScalars(entry.path(), field);
        else if (kind == "vectorField") result.fields.vectors[field] = FieldFile::readVectors(entry.path(), field);
        else if (kind == "labelField") result.fields.labels[field] = FieldFile::readLabels(entry.path(), field);
        else
        {
            throw FatalError
            (
                "not a particle field file (no FoamFile header with class scalarField, "
                "vectorField or labelField)",
                "file '" + entry.path().string() + "'"
            );
        }
    }
    if (std::filesystem::is_directory(dir/"uniform"))
    {
        for (const auto& entry : std::filesystem::directory_iterator(dir/"uniform"))
        {
            const std::string name = entry.path().filename().string();
            if (!entry.is_regular_file() || name == "time" || name.empty() || name[0] == '.') continue;
            std::ifstream file(entry.path());
            std::ostringstream text;
            text << file.rdbuf();
            result.uniform[name] = text.str();
        }
    }
    const std::filesystem::path uniform = dir/"uniform"/"time";
    if (dictionaryText::present(uniform))
    {
        const Dictionary dict = Dictionary::readFile(uniform);
        result.time = dict.get<double>("value");
        if (isTimeName(name) && !namesTime(name, result.time))
        {
            throw FatalError
            (
                "the time directory '" + name + "' holds the state of another time: expected a value that '"
              + name + "' names, found " + dict.get<std::string>("value"),
                dict.where("value")
            );
        }
        result.timeIndex = dict.get<long>("index");
        if (result.timeIndex < 0)
        {
            throw FatalError
            (
                "expected the step index of the time, zero or more, found " + dict.get<std::string>("index"),
                dict.where("index")
            );
        }
        result.stateFile = uniform;
        for (const auto& key : dict.keys())
        {
            if (key == "value" || key == "index") continue;
            result.state[key] = dict.get<double>(key);
            result.stateWhere[key] = dict.where(key);
        }
    }
    return result;
}

std::optional<long> TimeDirectory::stateCount(const std::string& key, const std::string& what, double most) const
{
    const auto found = state.find(key);
    if (found == state.end()) return std::nullopt;
    const scalar count = found->second;
    if (!(count >= 0) || count != std::floor(count) || count > most)
    {
        throw FatalError
        (
            "expected " + what + ", a whole number of zero or more, found " + dictionaryText::numberText(count),
            whereState(key)
        );
    }
    return static_cast<long>(count);
}

std::string TimeDirectory::whereState(const std::string& key) const
{
    const auto found = stateWhere.find(key);
    if (found != stateWhere.end()) return found->second;
    return (stateFile.empty() ? std::string("the run state") : FatalError::inFile(stateFile)) + ", key '" + key + "'";
}

} // namespace gsph
