#include "io/Dictionary.H"

#include "core/FatalError.H"
#include "io/DictionaryParser.H"
#include "io/DictionaryText.H"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace gsph
{

namespace fs = std::filesystem;

namespace
{

//- Parse text completely as a finite double (a leading '+' allowed).
bool parseDouble(const std::string& text, double& value)
{
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+')
    {
        ++begin;
        if (begin != end && *begin == '-')
        {
            return false;
        }
    }
    const auto [last, ec] = std::from_chars(begin, end, value);
    return ec == std::errc() && last == end && std::isfinite(value);
}

//- Parse text completely as an integer of type T (a leading '+' allowed).
template<class T>
bool parseInteger(const std::string& text, T& value)
{
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+')
    {
        ++begin;
        if (begin != end && *begin == '-')
        {
            return false;
        }
    }
    const auto [last, ec] = std::from_chars(begin, end, value);
    return ec == std::errc() && last == end;
}

//- Lower-case copy of text (ASCII only).
std::string lowerCase(std::string text)
{
    for (char& c : text)
    {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return text;
}

//- Parse text as a switch (true/false, on/off, yes/no, in any case).
bool parseSwitch(const std::string& text, bool& value)
{
    const std::string word = lowerCase(text);
    const bool on = word == "true" || word == "on" || word == "yes";
    const bool off = word == "false" || word == "off" || word == "no";
    value = on;
    return on || off;
}

//- Edit distance (insertions, deletions, substitutions, adjacent transpositions).
std::size_t editDistance(const std::string& a, const std::string& b)
{
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i)
    {
        d[i][0] = i;
    }
    for (std::size_t j = 0; j <= m; ++j)
    {
        d[0][j] = j;
    }
    for (std::size_t i = 1; i <= n; ++i)
    {
        for (std::size_t j = 1; j <= m; ++j)
        {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
            {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}

//- The allowed key matching key case-insensitively, else the nearest within
//  edit distance 3, else empty.
std::string nearestKey(const std::string& key, const std::vector<std::string>& allowed)
{
    const std::string lower = lowerCase(key);
    for (const std::string& candidate : allowed)
    {
        if (lowerCase(candidate) == lower)
        {
            return candidate;
        }
    }
    std::string best;
    std::size_t bestDistance = 4;
    for (const std::string& candidate : allowed)
    {
        const std::size_t distance = editDistance(key, candidate);
        if (distance < bestDistance)
        {
            best = candidate;
            bestDistance = distance;
        }
    }
    return best;
}

} // namespace


// * * * * * * * * * * * * * * * * Dictionary  * * * * * * * * * * * * * * * //

Dictionary::Dictionary(const std::string& file, int line, const std::string& path)
:
    fileName_(file),
    line_(line),
    path_(path)
{}


Dictionary Dictionary::readFile(const std::filesystem::path& file)
{
    std::string text;
    if (!dictionaryText::readText(file, text))
    {
        throw FatalError
        (
            "cannot open dictionary: expected a readable file, found " + dictionaryText::whatIsAt(file),
            dictionaryText::location(file.string(), 0, "")
        );
    }
    return readString(text, file.string());
}


Dictionary Dictionary::readFileIfPresent(const std::filesystem::path& file)
{
    return dictionaryText::present(file) ? readFile(file) : empty(file.string());
}


Dictionary Dictionary::empty(const std::string& fileName)
{
    return Dictionary(fileName, 0, "");
}

Dictionary Dictionary::readString(const std::string& text, const std::string& fileName)
{
    std::vector<std::string> includeStack;
    std::error_code ec;
    if (fs::is_regular_file(fileName, ec))
    {
        includeStack.push_back(dictionaryText::canonicalName(fileName));
    }
    Dictionary dict(fileName, 0, "");
    Parser(text, fileName, includeStack, true).parseBody(dict, true, false);
    if (dict.entries_.empty())
    {
        throw FatalError
        (
            "empty dictionary: expected at least one entry, found none",
            dictionaryText::location(fileName, 0, "")
        );
    }
    return dict;
}


const Dictionary::Entry* Dictionary::findEntry(const std::string& key) const
{
    for (const Entry& entry : entries_)
    {
        if (entry.key == key)
        {
            return &entry;
        }
    }
    return nullptr;
}


int Dictionary::lineOf(const std::string& key) const
{
    const Entry* entry = findEntry(key);
    return entry ? entry->line : line_;
}


std::string Dictionary::whereAt(const std::string& key, int line) const
{
    const Entry* entry = findEntry(key);
    return dictionaryText::location(entry ? entry->file : fileName_, line, dictionaryText::joinPath(path_, key));
}


std::string Dictionary::where(const std::string& key) const
{
    return whereAt(key, lineOf(key));
}


bool Dictionary::found(const std::string& key) const
{
    return findEntry(key) != nullptr;
}


bool Dictionary::isDict(const std::string& key) const
{
    const Entry* entry = findEntry(key);
    return entry && entry->subDict >= 0;
}


const Dictionary& Dictionary::modelCoeffs(const std::string& key, const std::string& model) const
{
    const std::string coeffs = model + "Coeffs";
    if (!isDict(coeffs))
    {
        throw FatalError(key + " '" + model + "' needs a sub-dictionary '" + coeffs + "'", where(key));
    }
    return subDict(coeffs);
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry* entry = findEntry(key);
    if (!entry)
    {
        throw FatalError
        (
            "missing sub-dictionary: expected '" + key + " { ... }', found none",
            where(key)
        );
    }
    if (entry->subDict < 0)
    {
        throw FatalError
        (
            "expected a dictionary '" + key + " { ... }', found '" + joined(entry->tokens) + "'",
            where(key)
        );
    }
    return subDicts_[entry->subDict];
}


std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> names;
    for (const Entry& entry : entries_)
    {
        names.push_back(entry.key);
    }
    return names;
}


const Dictionary& Dictionary::header() const
{
    if (!header_)
    {
        throw FatalError
        (
            "missing FoamFile header: expected 'FoamFile { ... }', found none",
            dictionaryText::location(fileName_, 0, "")
        );
    }
    return *header_;
}


const Dictionary::Entry& Dictionary::valueEntry(const std::string& key) const
{
    const Entry* entry = findEntry(key);
    if (!entry)
    {
        throw FatalError
        (
            "missing key: expected an entry '" + key + " <value>;', found none",
            where(key)
        );
    }
    if (entry->subDict >= 0)
    {
        throw FatalError("expected a value, found a dictionary", where(key));
    }
    return *entry;
}


bool Dictionary::isPunct(const Token& token, char c)
{
    return token.kind == Token::Kind::punct && token.text[0] == c;
}


bool Dictionary::isParenthesised(const std::vector<Token>& tokens)
{
    return tokens.size() >= 2 && isPunct(tokens.front(), '(') && isPunct(tokens.back(), ')');
}


std::string Dictionary::joined(const std::vector<Token>& tokens)
{
    if (tokens.size() == 1)
    {
        return tokens.front().text;
    }
    std::string text;
    for (std::size_t i = 0; i < tokens.size(); ++i)
    {
        const Token& token = tokens[i];
        if (i > 0 && !isPunct(tokens[i - 1], '(') && !isPunct(token, ')'))
        {
            text += ' ';
        }
        if (token.kind == Token::Kind::string)
        {
            text += '"';
            for (const char c : token.text)
            {
                if (c == '"' || c == '\\')
                {
                    text += '\\';
                }
                text += c;
            }
            text += '"';
        }
        else
        {
            text += token.text;
        }
    }
    return text;
}


std::string Dictionary::quotedNote
(
    const std::vector<Token>& tokens,
    const std::string& what,
    const std::function<bool(const std::string&)>& reads
)
{
    const bool quoted = tokens.size() == 1 && tokens.front().kind == Token::Kind::string;
    return quoted && reads(tokens.front().text) ? " (a quoted string: write " + what + " without the quotes)" : "";
}


double Dictionary::toDouble(const Token& token, const std::string& key) const
{
    double value = 0;
    if (token.kind != Token::Kind::word || !parseDouble(token.text, value))
    {
        throw FatalError
        (
            "expected a number, found '" + joined({token}) + "'"
          + quotedNote({token}, "a number", [](const std::string& text) { double v; return parseDouble(text, v); }),
            whereAt(key, token.line)
        );
    }
    return value;
}


void Dictionary::convert(const Entry& entry, double& value) const
{
    if (entry.tokens.size() != 1)
    {
        throw FatalError
        (
            "expected a number, found '" + joined(entry.tokens) + "'",
            where(entry.key)
        );
    }
    value = toDouble(entry.tokens.front(), entry.key);
}


template<class T>
void Dictionary::convertInteger(const Entry& entry, T& value) const
{
    if
    (
        entry.tokens.size() != 1 || entry.tokens.front().kind != Token::Kind::word
     || !parseInteger(entry.tokens.front().text, value)
    )
    {
        throw FatalError
        (
            "expected an integer, found '" + joined(entry.tokens) + "'"
          + quotedNote(entry.tokens, "an integer", [](const std::string& text) { T v; return parseInteger(text, v); }),
            where(entry.key)
        );
    }
}


void Dictionary::convert(const Entry& entry, int& value) const
{
    convertInteger(entry, value);
}


void Dictionary::convert(const Entry& entry, long& value) const
{
    convertInteger(entry, value);
}


void Dictionary::convert(const Entry& entry, bool& value) const
{
    const bool isWord = entry.tokens.size() == 1 && entry.tokens.front().kind == Token::Kind::word;
    if (!isWord || !parseSwitch(entry.tokens.front().text, value))
    {
        throw FatalError
        (
            "expected a switch (true/false, on/off, yes/no), found '" + joined(entry.tokens) + "'"
          + quotedNote(entry.tokens, "a switch", [](const std::string& text) { bool v; return parseSwitch(text, v); }),
            where(entry.key)
        );
    }
}


void Dictionary::convert(const Entry& entry, std::string& value) const
{
    value = joined(entry.tokens);
}


Vector Dictionary::toVector(const Entry& entry, std::size_t begin, std::size_t end) const
{
    const std::vector<Token> group(entry.tokens.begin() + begin, entry.tokens.begin() + end);
    std::string shape = "(x y";
    shape += dim == 3 ? " z)" : ")";
    if (group.size() < 2 || !isPunct(group.front(), '(') || !isPunct(group.back(), ')'))
    {
        throw FatalError
        (
            "expected a vector " + shape + ", found '" + joined(group) + "'",
            whereAt(entry.key, group.front().line)
        );
    }
    if (group.size() != static_cast<std::size_t>(dim) + 2)
    {
        throw FatalError
        (
            "expected a vector of " + std::to_string(dim) + " components " + shape + ", found "
          + std::to_string(group.size() - 2) + " in '" + joined(group) + "'",
            whereAt(entry.key, group.front().line)
        );
    }
    Vector value;
    for (int i = 0; i < dim; ++i)
    {
        value[i] = toDouble(group[i + 1], entry.key);
    }
    return value;
}


void Dictionary::convert(const Entry& entry, Vector& value) const
{
    value = toVector(entry, 0, entry.tokens.size());
}


void Dictionary::convert(const Entry& entry, std::vector<double>& value) const
{
    const std::vector<Token>& tokens = entry.tokens;
    if (!isParenthesised(tokens))
    {
        throw FatalError
        (
            "expected a list of numbers (a b ...), found '" + joined(tokens) + "'",
            where(entry.key)
        );
    }
    value.clear();
    for (std::size_t i = 1; i + 1 < tokens.size(); ++i)
    {
        value.push_back(toDouble(tokens[i], entry.key));
    }
}


void Dictionary::convert(const Entry& entry, std::vector<std::string>& value) const
{
    const std::vector<Token>& tokens = entry.tokens;
    if (!isParenthesised(tokens))
    {
        throw FatalError
        (
            "expected a list of words (a b ...), found '" + joined(tokens) + "'",
            where(entry.key)
        );
    }
    value.clear();
    for (std::size_t i = 1; i + 1 < tokens.size(); ++i)
    {
        if (tokens[i].kind == Token::Kind::punct)
        {
            throw FatalError
            (
                "expected a word or a string, found '" + tokens[i].text + "'",
                whereAt(entry.key, tokens[i].line)
            );
        }
        value.push_back(tokens[i].text);
    }
}


void Dictionary::convert(const Entry& entry, std::vector<Vector>& value) const
{
    const std::vector<Token>& tokens = entry.tokens;
    if (!isParenthesised(tokens))
    {
        throw FatalError
        (
            "expected a list of vectors ((x y) ...), found '" + joined(tokens) + "'",
            where(entry.key)
        );
    }
    value.clear();
    const std::size_t last = tokens.size() - 1;
    std::size_t i = 1;
    while (i < last)
    {
        std::size_t close = i;
        if (isPunct(tokens[i], '('))
        {
            while (close < last && !isPunct(tokens[close], ')'))
            {
                ++close;
            }
        }
        value.push_back(toVector(entry, i, close + 1));
        i = close + 1;
    }
}


std::string Dictionary::getChoice
(
    const std::string& key,
    const std::vector<std::string>& valid
) const
{
    const std::string value = get<std::string>(key);
    if (std::find(valid.begin(), valid.end(), value) == valid.end())
    {
        throw FatalError
        (
            "unknown " + key + " '" + value + "'; valid choices are: " + dictionaryText::joinWords(valid),
            where(key)
        );
    }
    return value;
}


std::string Dictionary::getChoiceOrDefault
(
    const std::string& key,
    const std::string& def,
    const std::vector<std::string>& valid
) const
{
    return found(key) ? getChoice(key, valid) : def;
}


void Dictionary::checkKeys(const std::vector<std::string>& allowed) const
{
    for (const Entry& entry : entries_)
    {
        if (std::find(allowed.begin(), allowed.end(), entry.key) != allowed.end())
        {
            continue;
        }
        std::string reason = "unknown key '" + entry.key + "';";
        const std::string suggestion = nearestKey(entry.key, allowed);
        if (!suggestion.empty())
        {
            reason += " did you mean '" + suggestion + "'?";
        }
        throw FatalError(reason + " valid keys are: " + dictionaryText::joinWords(allowed), where(entry.key));
    }
}


template<class T>
T Dictionary::get(const std::string& key) const
{
    T value;
    convert(valueEntry(key), value);
    return value;
}


template<class T>
T Dictionary::getOrDefault(const std::string& key, const T& def) const
{
    return found(key) ? get<T>(key) : def;
}


template<class T>
T Dictionary::getBounded(const std::string& key, const T& lo, const T& hi) const
{
    const T value = get<T>(key);
    if (value < lo || value > hi)
    {
        throw FatalError
        (
            "expected a value in [" + dictionaryText::numberText(lo) + ", " + dictionaryText::numberText(hi) + "], found "
          + joined(valueEntry(key).tokens),
            where(key)
        );
    }
    return value;
}


template<class T>
T Dictionary::getOrDefaultBounded
(
    const std::string& key,
    const T& def,
    const T& lo,
    const T& hi
) const
{
    return found(key) ? getBounded<T>(key, lo, hi) : def;
}


// The supported value types.
template double Dictionary::get(const std::string&) const;
template int Dictionary::get(const std::string&) const;
template long Dictionary::get(const std::string&) const;
template bool Dictionary::get(const std::string&) const;
template std::string Dictionary::get(const std::string&) const;
template Vector Dictionary::get(const std::string&) const;
template std::vector<double> Dictionary::get(const std::string&) const;
template std::vector<std::string> Dictionary::get(const std::string&) const;
template std::vector<Vector> Dictionary::get(const std::string&) const;

template double Dictionary::getOrDefault(const std::string&, const double&) const;
template int Dictionary::getOrDefault(const std::string&, const int&) const;
template long Dictionary::getOrDefault(const std::string&, const long&) const;
template bool Dictionary::getOrDefault(const std::string&, const bool&) const;
template std::string Dictionary::getOrDefault(const std::string&, const std::string&) const;
template Vector Dictionary::getOrDefault(const std::string&, const Vector&) const;
template std::vector<double> Dictionary::getOrDefault
(
    const std::string&,
    const std::vector<double>&
) const;
template std::vector<std::string> Dictionary::getOrDefault
(
    const std::string&,
    const std::vector<std::string>&
) const;
template std::vector<Vector> Dictionary::getOrDefault
(
    const std::string&,
    const std::vector<Vector>&
) const;

// The supported numeric types.
template double Dictionary::getBounded(const std::string&, const double&, const double&) const;
template int Dictionary::getBounded(const std::string&, const int&, const int&) const;
template long Dictionary::getBounded(const std::string&, const long&, const long&) const;

template double Dictionary::getOrDefaultBounded
(
    const std::string&,
    const double&,
    const double&,
    const double&
) const;
template int Dictionary::getOrDefaultBounded
(
    const std::string&,
    const int&,
    const int&,
    const int&
) const;
template long Dictionary::getOrDefaultBounded
(
    const std::string&,
    const long&,
    const long&,
    const long&
) const;

} // namespace gsph
