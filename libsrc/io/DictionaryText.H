#pragma once
// The text helpers that Dictionary and its Parser share: where an entry is
// (file, line, key path), lists of words and numbers in messages, and reading
// a file (and saying what stands in its place when it cannot be read).

#include <charconv>
#include <filesystem>
#include <string>
#include <vector>

namespace gsph
{

namespace dictionaryText
{

//- "file 'F', line N, key 'K'", leaving out the line if 0 and the key if empty.
std::string location(const std::string& file, int line, const std::string& key);

//- The slash-separated path of key inside the dictionary at path.
std::string joinPath(const std::string& path, const std::string& key);

//- The words separated by single spaces, or "(none)" if there are none.
std::string joinWords(const std::vector<std::string>& words);

//- The shortest text that reads back as exactly value (any arithmetic type).
template<class T>
std::string numberText(const T& value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

//- The text of a file (a leading UTF-8 byte-order mark dropped), or false if it cannot be read.
bool readText(const std::filesystem::path& file, std::string& text);

//- Whether anything is at path: a file, a folder, or a symbolic link even if it leads nowhere.
bool present(const std::filesystem::path& path);

//- What is at path, for a message: "none", "a folder", "a file", "a symbolic link that leads to no file ...", ...
std::string whatIsAt(const std::filesystem::path& path);

//- The canonical form of an existing path (for include-cycle detection).
std::string canonicalName(const std::filesystem::path& file);

} // namespace dictionaryText

} // namespace gsph
