#include "io/VtkWriter.H"

#include "core/FatalError.H"
#include "io/AtomicDirectory.H"
#include "io/DictionaryText.H"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <locale>
#include <numeric>
#include <sstream>
#include <system_error>

namespace gsph
{

namespace fs = std::filesystem;

namespace
{

static_assert(dim >= 1 && dim <= 3, "VTK points have at most three coordinates");
static_assert(sizeof(int) == sizeof(std::int32_t), "label fields are written as Int32");

//- Parse the whole of text as a finite scalar.
bool parseFinite(const std::string& text, scalar& value)
{
    const char* last = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), last, value);
    return !text.empty() && ec == std::errc() && ptr == last && std::isfinite(value);
}

//- The text with the XML special characters replaced by entities.
std::string xmlEscaped(const std::string& text)
{
    std::string escaped;
    for (const char c : text)
    {
        switch (c)
        {
            case '&': escaped += "&amp;"; break;
            case '<': escaped += "&lt;"; break;
            case '>': escaped += "&gt;"; break;
            case '"': escaped += "&quot;"; break;
            case '\'': escaped += "&apos;"; break;
            default: escaped += c;
        }
    }
    return escaped;
}

//- The text with the predefined XML entities replaced by their characters.
std::string xmlUnescaped(const std::string& text)
{
    static const std::pair<const char*, char> entities[] =
    {
        {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}
    };
    std::string plain;
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        const auto entity = std::find_if
        (
            std::begin(entities), std::end(entities),
            [&](const auto& e) { return text.compare(i, std::strlen(e.first), e.first) == 0; }
        );
        if (entity == std::end(entities))
        {
            plain += text[i];
        }
        else
        {
            plain += entity->second;
            i += std::strlen(entity->first) - 1;
        }
    }
    return plain;
}

//- Set value to the attribute name of the XML tag text; false if it has none.
bool attribute(const std::string& tag, const std::string& name, std::string& value)
{
    const char* space = " \t\r\n";
    for
    (
        std::size_t at = tag.find(name);
        at != std::string::npos;
        at = tag.find(name, at + name.size())
    )
    {
        const std::size_t equals = tag.find_first_not_of(space, at + name.size());
        if (at == 0 || !std::strchr(space, tag[at - 1]) || equals == std::string::npos || tag[equals] != '=')
        {
            continue;
        }
        const std::size_t open = tag.find_first_not_of(space, equals + 1);
        if (open == std::string::npos || (tag[open] != '"' && tag[open] != '\''))
        {
            return false;
        }
        const std::size_t close = tag.find(tag[open], open + 1);
        if (close == std::string::npos)
        {
            return false;
        }
        value = xmlUnescaped(tag.substr(open + 1, close - open - 1));
        return true;
    }
    return false;
}

//- The host byte order as VTK names it; the raw data is written in it.
const char* byteOrder()
{
    const std::uint16_t one = 1;
    unsigned char first = 0;
    std::memcpy(&first, &one, 1);
    return first == 1 ? "LittleEndian" : "BigEndian";
}

//- Append values to the raw appended data after a UInt64 byte count; returns its offset.
template<class T>
std::size_t appendArray(std::string& data, const std::vector<T>& values)
{
    const std::size_t offset = data.size();
    const std::uint64_t bytes = values.size()*sizeof(T);
    data.append(reinterpret_cast<const char*>(&bytes), sizeof(bytes));
    data.append(reinterpret_cast<const char*>(values.data()), bytes);
    return offset;
}

//- The vectors as x y z triples, zero beyond the build's dimension.
std::vector<double> triples(const std::vector<Vector>& vectors)
{
    std::vector<double> xyz(3*vectors.size(), 0.0);
    for (std::size_t i = 0; i < vectors.size(); ++i)
    {
        for (int d = 0; d < dim; ++d)
        {
            xyz[3*i + d] = vectors[i][d];
        }
    }
    return xyz;
}

} // namespace


VtkWriter::VtkWriter(const fs::path& folder, const std::string& baseName)
:
    folder_(folder),
    baseName_(baseName),
    entries_(),
    firstWrite_(std::numeric_limits<scalar>::infinity())
{
    if (baseName_.empty() || baseName_.find('/') != std::string::npos)
    {
        throw FatalError("invalid VTK base name '" + baseName_ + "'", "folder '" + folder_.string() + "'");
    }
    entries_ = readCollection(pvdPath());
}


fs::path VtkWriter::pvdPath() const
{
    return folder_/(baseName_ + ".pvd");
}


void VtkWriter::write(scalar t, const std::vector<Vector>& points, const FieldData& fields)
{
    const std::string where = "folder '" + folder_.string() + "'";
    if (!std::isfinite(t))
    {
        throw FatalError("cannot write VTK output at a non-finite time", where);
    }
    const std::size_t n = points.size();
    const auto checkLength = [&](const std::string& name, std::size_t length)
    {
        if (length != n)
        {
            throw FatalError
            (
                "field '" + name + "' has " + std::to_string(length)
              + " values for " + std::to_string(n) + " points",
                where
            );
        }
    };
    for (const auto& [name, field] : fields.scalars)
    {
        checkLength(name, field.size());
    }
    for (const auto& [name, field] : fields.vectors)
    {
        checkLength(name, field.size());
    }
    for (const auto& [name, field] : fields.labels)
    {
        checkLength(name, field.size());
    }

    std::error_code ec;
    fs::create_directories(folder_, ec);
    if (ec)
    {
        throw FatalError("cannot create the VTK folder: " + ec.message(), where);
    }

    // Entries at or after t belong to a run being restarted from an earlier time.
    std::vector<Entry> kept;
    std::vector<Entry> dropped;
    for (const Entry& entry : entries_)
    {
        (entry.time < t ? kept : dropped).push_back(entry);
    }
    long index = 0;
    for (const Entry& entry : kept)
    {
        index = std::max(index, fileIndex(entry.file) + 1);
    }
    const std::string fileName = baseName_ + "_" + std::to_string(index) + ".vtp";

    std::string appended;
    std::ostringstream xml;
    xml.imbue(std::locale::classic());
    const auto dataArray = [&](const char* type, const std::string& name, int components, std::size_t offset)
    {
        xml << "        <DataArray type=\"" << type << "\" Name=\"" << xmlEscaped(name) << '"';
        if (components > 1)
        {
            xml << " NumberOfComponents=\"" << components << '"';
        }
        xml << " format=\"appended\" offset=\"" << offset << "\"/>\n";
    };
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"" << byteOrder()
        << "\" header_type=\"UInt64\">\n"
        << "  <PolyData>\n"
        << "    <FieldData>\n"
        << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
        << dictionaryText::numberText(t) << "</DataArray>\n"
        << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "      <PointData>\n";
    for (const auto& [name, field] : fields.scalars)
    {
        dataArray("Float64", name, 1, appendArray(appended, field));
    }
    for (const auto& [name, field] : fields.vectors)
    {
        dataArray("Float64", name, 3, appendArray(appended, triples(field)));
    }
    for (const auto& [name, field] : fields.labels)
    {
        dataArray("Int32", name, 1, appendArray(appended, field));
    }
    xml << "      </PointData>\n"
        << "      <Points>\n";
    dataArray("Float64", "Points", 3, appendArray(appended, triples(points)));
    xml << "      </Points>\n"
        << "      <Verts>\n";
    std::vector<std::int64_t> connectivity(n);
    std::iota(connectivity.begin(), connectivity.end(), 0);
    dataArray("Int64", "connectivity", 1, appendArray(appended, connectivity));
    std::vector<std::int64_t> offsets(n);
    std::iota(offsets.begin(), offsets.end(), 1);
    dataArray("Int64", "offsets", 1, appendArray(appended, offsets));
    xml << "      </Verts>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "  <AppendedData encoding=\"raw\">\n"
        << "   _";
    AtomicDirectory::writeFileAtomic
    (
        folder_/fileName,
        xml.str() + appended + "\n  </AppendedData>\n</VTKFile>\n"
    );

    kept.push_back(Entry{t, 0, fileName});
    entries_ = std::move(kept);
    firstWrite_ = std::min(firstWrite_, t);
    writePvd();

    // Only once the collection no longer lists them are the replaced files of
    // this series removed (another series' files, a rank's, are left alone).
    for (const Entry& entry : dropped)
    {
        if (entry.file != fileName && fileIndex(entry.file) >= 0)
        {
            fs::remove(folder_/entry.file, ec);
        }
    }
}


std::vector<VtkWriter::Entry> VtkWriter::readCollection(const fs::path& pvd)
{
    std::vector<Entry> entries;
    std::error_code ec;
    if (!fs::exists(pvd, ec))
    {
        return entries;
    }
    const std::string where = "file '" + pvd.string() + "'";
    std::ifstream in(pvd, std::ios::binary);
    if (!in)
    {
        throw FatalError("cannot open the VTK collection file", where);
    }
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("<Collection") == std::string::npos)
    {
        throw FatalError("not a VTK collection file: no <Collection> element", where);
    }
    for
    (
        std::size_t at = text.find("<DataSet");
        at != std::string::npos;
        at = text.find("<DataSet", at + 1)
    )
    {
        const std::string lineWhere =
            where + ", line " + std::to_string(1 + std::count(text.begin(), text.begin() + at, '\n'));
        const std::size_t close = text.find('>', at);
        if (close == std::string::npos)
        {
            throw FatalError("unterminated DataSet element", lineWhere);
        }
        const std::string tag = text.substr(at, close - at);
        std::string timeText;
        std::string file;
        std::string partText = "0";
        scalar time = 0;
        if
        (
            !attribute(tag, "timestep", timeText)
         || !attribute(tag, "file", file)
         || !parseFinite(timeText, time)
        )
        {
            throw FatalError("DataSet element without a valid timestep and file", lineWhere);
        }
        attribute(tag, "part", partText);
        int part = 0;
        const char* partEnd = partText.data() + partText.size();
        const auto [partPtr, partError] = std::from_chars(partText.data(), partEnd, part);
        if (partError != std::errc() || partPtr != partEnd || part < 0)
        {
            throw FatalError("DataSet element with a part '" + partText + "' that is no rank", lineWhere);
        }
        if (fs::exists(pvd.parent_path()/file, ec)) entries.push_back(Entry{time, part, file});
    }
    return entries;
}


void VtkWriter::writePvd() const
{
    AtomicDirectory::writeFileAtomic(pvdPath(), collection(entries_));
}

void VtkWriter::writeDecomposedPvd(const std::filesystem::path& file, int ranks)
{
    // What the collection listed before this run (a serial run's times, or an
    // earlier decomposition's), read at the first call, then this run's frames once per rank.
    if (!earlier_)
    {
        earlier_.emplace();
        for (const Entry& entry : readCollection(file))
        {
            if (entry.time < firstWrite_) earlier_->push_back(entry);
        }
    }
    std::vector<Entry> entries = *earlier_;
    for (const Entry& entry : entries_)
    {
        if (entry.time < firstWrite_) continue;
        for (int r = 0; r < ranks; ++r)
        {
            entries.push_back(Entry{entry.time, r, "../processor" + std::to_string(r) + "/VTK/" + entry.file});
        }
    }
    std::filesystem::create_directories(file.parent_path());
    AtomicDirectory::writeFileAtomic(file, collection(entries));
}

std::string VtkWriter::collection(const std::vector<Entry>& entries)
{
    std::ostringstream xml;
    xml.imbue(std::locale::classic());
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"" << byteOrder() << "\">\n"
        << "  <Collection>\n";
    for (const Entry& entry : entries)
    {
        xml << "    <DataSet timestep=\"" << dictionaryText::numberText(entry.time) << "\" group=\"\" part=\""
            << entry.part << "\" file=\"" << xmlEscaped(entry.file) << "\"/>\n";
    }
    xml << "  </Collection>\n"
        << "</VTKFile>\n";
    return xml.str();
}

long VtkWriter::fileIndex(const std::string& fileName) const
{
    const std::string prefix = baseName_ + "_";
    const std::string suffix = ".vtp";
    if
    (
        fileName.size() <= prefix.size() + suffix.size()
     || fileName.compare(0, prefix.size(), prefix) != 0
     || fileName.compare(fileName.size() - suffix.size(), suffix.size(), suffix) != 0
    )
    {
        return -1;
    }
    const char* first = fileName.data() + prefix.size();
    const char* last = fileName.data() + fileName.size() - suffix.size();
    long index = -1;
    const auto [ptr, ec] = std::from_chars(first, last, index);
    return ec == std::errc() && ptr == last && index >= 0 ? index : -1;
}

} // namespace gsph
