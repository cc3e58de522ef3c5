#include "io/DictionaryText.H"

#include <fstream>
#include <iterator>
#include <system_error>

namespace gsph
{

namespace dictionaryText
{

namespace fs = std::filesystem;

std::string location(const std::string& file, int line, const std::string& key)
{
    std::string text = "file '" + file + "'";
    if (line > 0)
    {
        text += ", line " + std::to_string(line);
    }
    if (!key.empty())
    {
        text += ", key '" + key + "'";
    }
    return text;
}


std::string joinPath(const std::string& path, const std::string& key)
{
    return path.empty() ? key : path + "/" + key;
}


std::string joinWords(const std::vector<std::string>& words)
{
    if (words.empty())
    {
        return "(none)";
    }
    std::string text = words.front();
    for (std::size_t i = 1; i < words.size(); ++i)
    {
        text += " " + words[i];
    }
    return text;
}


bool readText(const fs::path& file, std::string& text)
{
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
    {
        return false;
    }
    std::ifstream in(file, std::ios::binary);
    if (!in)
    {
        return false;
    }
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    // A UTF-8 byte-order mark, which some editors write, is no part of the first key.
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
    return !in.bad();
}


bool present(const fs::path& path)
{
    // A path that cannot be examined (a loop of links above it) counts as there: it is never taken as absent.
    std::error_code ec;
    return fs::symlink_status(path, ec).type() != fs::file_type::not_found;
}


std::string whatIsAt(const fs::path& path)
{
    std::error_code ec;
    const fs::file_status entry = fs::symlink_status(path, ec);
    if (entry.type() == fs::file_type::not_found) return "none";
    if (ec) return "a path that cannot be examined (" + ec.message() + ")";
    const fs::file_status target = fs::status(path, ec);
    if (fs::is_symlink(entry) && (ec || !fs::exists(target)))
    {
        return "a symbolic link that leads to no file (a loop of links, or a missing target)";
    }
    if (ec) return "a path that cannot be examined (" + ec.message() + ")";
    if (fs::is_directory(target)) return "a folder";
    if (fs::is_regular_file(target)) return "a file";
    return "something that is neither a file nor a folder";
}


std::string canonicalName(const fs::path& file)
{
    std::error_code ec;
    const fs::path canonical = fs::canonical(file, ec);
    return ec ? file.lexically_normal().string() : canonical.string();
}

} // namespace dictionaryText

} // namespace gsph
