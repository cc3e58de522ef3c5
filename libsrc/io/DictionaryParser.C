#include "io/DictionaryParser.H"

#include "core/FatalError.H"
#include "io/DictionaryText.H"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace gsph
{

using dictionaryText::canonicalName;
using dictionaryText::joinPath;
using dictionaryText::joinWords;
using dictionaryText::location;
using dictionaryText::readText;
using dictionaryText::whatIsAt;

namespace fs = std::filesystem;

namespace
{

//- Whether c is whitespace between tokens (newlines are counted separately).
bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

//- Whether c is one of the single-character punctuation tokens.
bool isPunctuation(char c)
{
    return c == ';' || c == '{' || c == '}' || c == '(' || c == ')';
}

//- The number of continuation bytes of a UTF-8 sequence led by c, or -1 if c cannot lead one.
int utf8Continuations(unsigned char c)
{
    if (c >= 0xC2 && c <= 0xDF)
    {
        return 1;
    }
    if (c >= 0xE0 && c <= 0xEF)
    {
        return 2;
    }
    if (c >= 0xF0 && c <= 0xF4)
    {
        return 3;
    }
    return -1;
}

//- Error unless text is printable ASCII, whitespace or well-formed UTF-8.
void checkText(const std::string& text, const std::string& file)
{
    int line = 1;
    std::size_t i = 0;
    while (i < text.size())
    {
        const auto c = static_cast<unsigned char>(text[i]);
        bool good = true;
        std::size_t length = 1;
        if (c == '\n')
        {
            ++line;
        }
        else if (c < 0x80)
        {
            good = (c >= 0x20 && c != 0x7F) || isBlank(static_cast<char>(c));
        }
        else
        {
            const int continuations = utf8Continuations(c);
            good = continuations > 0 && i + continuations < text.size();
            for (int k = 1; good && k <= continuations; ++k)
            {
                good = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
            }
            length += std::max(continuations, 0);
        }
        if (!good)
        {
            char hex[8];
            std::snprintf(hex, sizeof(hex), "0x%02X", static_cast<unsigned>(c));
            throw FatalError
            (
                "binary or non-text content: expected a text dictionary, found byte "
              + std::string(hex),
                location(file, line, "")
            );
        }
        i += length;
    }
}

} // namespace


Dictionary::Parser::Parser
(
    const std::string& text,
    const std::string& file,
    std::vector<std::string>& includeStack,
    bool isMain
)
:
    file_(file),
    pos_(0),
    includeStack_(includeStack),
    isMain_(isMain)
{
    checkText(text, file_);
    tokenise(text);
}


void Dictionary::Parser::tokenise(const std::string& text)
{
    const std::size_t n = text.size();
    std::size_t i = 0;
    int line = 1;
    while (i < n)
    {
        const char c = text[i];
        if (c == '\n')
        {
            ++line;
            ++i;
        }
        else if (isBlank(c))
        {
            ++i;
        }
        else if (c == '/' && i + 1 < n && text[i + 1] == '/')
        {
            while (i < n && text[i] != '\n')
            {
                ++i;
            }
        }
        else if (c == '/' && i + 1 < n && text[i + 1] == '*')
        {
            const int start = line;
            const std::size_t close = text.find("*/", i + 2);
            if (close == std::string::npos)
            {
                fail
                (
                    "unterminated comment: expected '*/' to close the '/*' opened on line "
                  + std::to_string(start) + ", found end of file",
                    start,
                    ""
                );
            }
            line += static_cast<int>(std::count(text.begin() + i, text.begin() + close, '\n'));
            i = close + 2;
        }
        else if (isPunctuation(c))
        {
            tokens_.push_back({Token::Kind::punct, std::string(1, c), line});
            ++i;
        }
        else if (c == '"')
        {
            std::string value;
            ++i;
            while (i < n && text[i] != '"' && text[i] != '\n')
            {
                if (text[i] == '\\' && i + 1 < n && (text[i + 1] == '"' || text[i + 1] == '\\'))
                {
                    ++i;
                }
                value += text[i];
                ++i;
            }
            if (i == n || text[i] != '"')
            {
                fail
                (
                    "unterminated string: expected a closing '\"' before the end of the line, found "
                  + std::string(i == n ? "end of file" : "end of line"),
                    line,
                    ""
                );
            }
            ++i;
            tokens_.push_back({Token::Kind::string, value, line});
        }
        else
        {
            const std::size_t start = i;
            while
            (
                i < n && text[i] != '\n' && !isBlank(text[i]) && !isPunctuation(text[i])
             && text[i] != '"'
             && !(text[i] == '/' && i + 1 < n && (text[i + 1] == '/' || text[i + 1] == '*'))
            )
            {
                ++i;
            }
            tokens_.push_back({Token::Kind::word, text.substr(start, i - start), line});
        }
    }
    tokens_.push_back({Token::Kind::end, "", line});
}


const Dictionary::Token& Dictionary::Parser::next()
{
    const Token& token = tokens_[pos_];
    if (pos_ + 1 < tokens_.size())
    {
        ++pos_;
    }
    return token;
}


const Dictionary::Token& Dictionary::Parser::peek() const
{
    return tokens_[pos_];
}


void Dictionary::Parser::fail(const std::string& reason, int line, const std::string& key) const
{
    throw FatalError(reason, location(file_, line, key));
}


std::string Dictionary::Parser::describe(const Token& token)
{
    switch (token.kind)
    {
        case Token::Kind::end:
            return "end of file";
        case Token::Kind::string:
            return "'\"" + token.text + "\"'";
        default:
            return "'" + token.text + "'";
    }
}


void Dictionary::Parser::parseBody(Dictionary& dict, bool fileTop, bool braced)
{
    for (;;)
    {
        const Token& token = next();
        if (token.kind == Token::Kind::end)
        {
            if (braced)
            {
                fail
                (
                    "unbalanced braces: expected '}' to close the dictionary opened on line "
                  + std::to_string(dict.line_) + ", found end of file",
                    dict.line_,
                    dict.path_
                );
            }
            return;
        }
        if (isPunct(token, '}'))
        {
            if (!braced)
            {
                fail("unbalanced braces: found '}' without a matching '{'", token.line, dict.path_);
            }
            if (isPunct(peek(), ';'))
            {
                next();
            }
            return;
        }
        if (token.kind != Token::Kind::word)
        {
            fail("expected a keyword, found " + describe(token), token.line, dict.path_);
        }
        if (token.text[0] == '#')
        {
            parseDirective(dict, token);
        }
        else if (isPunct(peek(), '{'))
        {
            next();
            parseSubDict(dict, token, fileTop);
        }
        else
        {
            parseValue(dict, token);
        }
    }
}


void Dictionary::Parser::parseDirective(Dictionary& dict, const Token& directive)
{
    if (directive.text != "#include")
    {
        fail
        (
            "unknown directive: expected '#include', found '" + directive.text + "'",
            directive.line,
            ""
        );
    }
    const Token& name = next();
    if (name.kind != Token::Kind::string)
    {
        fail
        (
            "expected a quoted file name after '#include', found " + describe(name),
            name.line,
            ""
        );
    }
    fs::path file(name.text);
    if (file.is_relative())
    {
        file = fs::path(file_).parent_path() / file;
    }
    file = file.lexically_normal();
    std::string text;
    if (!readText(file, text))
    {
        fail
        (
            "cannot open included file: expected a readable file '" + file.string()
          + "', found " + whatIsAt(file),
            name.line,
            ""
        );
    }
    const std::string canonical = canonicalName(file);
    if (std::find(includeStack_.begin(), includeStack_.end(), canonical) != includeStack_.end())
    {
        fail
        (
            "include cycle: expected no file to include itself, found "
          + joinWords(includeStack_) + " -> " + canonical,
            name.line,
            ""
        );
    }
    includeStack_.push_back(canonical);
    Parser(text, file.string(), includeStack_, false).parseBody(dict, true, false);
    includeStack_.pop_back();
}


void Dictionary::Parser::checkDuplicate(const Dictionary& dict, const Token& key) const
{
    if (const Entry* first = dict.findEntry(key.text))
    {
        fail
        (
            "duplicate key: expected each key once per dictionary, found '" + key.text
          + "' again (first at " + location(first->file, first->line, "") + ")",
            key.line,
            joinPath(dict.path_, key.text)
        );
    }
}


void Dictionary::Parser::parseSubDict(Dictionary& dict, const Token& key, bool fileTop)
{
    const bool isHeader = fileTop && key.text == "FoamFile";
    if (!isHeader)
    {
        checkDuplicate(dict, key);
    }
    Dictionary child(file_, key.line, joinPath(dict.path_, key.text));
    parseBody(child, false, true);
    if (isHeader)
    {
        if (isMain_)
        {
            if (dict.header_)
            {
                fail
                (
                    "duplicate key: expected one FoamFile header, found a second",
                    key.line,
                    key.text
                );
            }
            child.getChoiceOrDefault("format", "ascii", {"ascii"});
            // OpenFOAM's header entries: a misspelt one is an error as in any other block.
            child.checkKeys({"version", "format", "class", "object", "location", "note", "arch"});
            dict.header_ = std::make_shared<const Dictionary>(std::move(child));
        }
        return;
    }
    dict.entries_.push_back({key.text, file_, key.line, {}, static_cast<int>(dict.subDicts_.size())});
    dict.subDicts_.push_back(std::move(child));
}


void Dictionary::Parser::parseValue(Dictionary& dict, const Token& key)
{
    checkDuplicate(dict, key);
    const std::string path = joinPath(dict.path_, key.text);
    Entry entry{key.text, file_, key.line, {}, -1};
    std::vector<int> openLines;
    int lastLine = key.line;
    for (;;)
    {
        const Token& token = next();
        const bool ends = token.kind == Token::Kind::end || isPunct(token, ';')
            || isPunct(token, '{') || isPunct(token, '}');
        if (ends && !openLines.empty())
        {
            fail
            (
                "unbalanced parentheses: expected ')' to close the '(' opened on line "
              + std::to_string(openLines.back()) + ", found " + describe(token),
                token.line,
                path
            );
        }
        if (ends && entry.tokens.empty())
        {
            fail("expected a value after the key, found " + describe(token), token.line, path);
        }
        if (isPunct(token, ')') && openLines.empty())
        {
            fail("unbalanced parentheses: found ')' without a matching '('", token.line, path);
        }
        const bool onLaterLine = openLines.empty() && !entry.tokens.empty() && token.line > lastLine;
        if ((ends && !isPunct(token, ';')) || (!ends && onLaterLine))
        {
            fail
            (
                "missing ';': expected ';' after the value '" + joined(entry.tokens)
              + "', found " + describe(token) + " on line " + std::to_string(token.line),
                lastLine,
                path
            );
        }
        if (ends)
        {
            break;
        }
        if (isPunct(token, '('))
        {
            openLines.push_back(token.line);
        }
        else if (isPunct(token, ')'))
        {
            openLines.pop_back();
        }
        entry.tokens.push_back(token);
        if (openLines.empty())
        {
            lastLine = token.line;
        }
    }
    dict.entries_.push_back(std::move(entry));
}

} // namespace gsph
