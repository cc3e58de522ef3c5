#pragma once
// The recursive-descent parser of Dictionary: it tokenises one file's text
// (checking that it is text), follows its #include directives and fills a
// Dictionary with its entries, each with the file and line it came from.

#include "io/Dictionary.H"

#include <string>
#include <vector>

namespace gsph
{

//- Tokenises one file's text and parses its entries into a dictionary.
class Dictionary::Parser
{
public:
    //- Tokenise text read from file; includeStack holds the files being read.
    Parser
    (
        const std::string& text,
        const std::string& file,
        std::vector<std::string>& includeStack,
        bool isMain
    );

    //- Parse entries into dict up to the end of the file (or its '}' if braced).
    void parseBody(Dictionary& dict, bool fileTop, bool braced);

private:
    //- Split the text into tokens, ending with an end token.
    void tokenise(const std::string& text);

    //- The next token (the end token again once at the end).
    const Token& next();

    //- The next token, without consuming it.
    const Token& peek() const;

    //- Parse "#include "file"" into dict.
    void parseDirective(Dictionary& dict, const Token& directive);

    //- Parse the sub-dictionary after "key {" into dict.
    void parseSubDict(Dictionary& dict, const Token& key, bool fileTop);

    //- Parse the value after key up to its ';' into dict.
    void parseValue(Dictionary& dict, const Token& key);

    //- Error if dict already holds key.
    void checkDuplicate(const Dictionary& dict, const Token& key) const;

    //- Throw a FatalError at line of this file.
    [[noreturn]] void fail(const std::string& reason, int line, const std::string& key) const;

    //- A token as quoted in messages.
    static std::string describe(const Token& token);

    //- The file being parsed.
    std::string file_;
    //- Its tokens.
    std::vector<Token> tokens_;
    //- Index of the next token.
    std::size_t pos_;
    //- Canonical names of the files being read, outermost first.
    std::vector<std::string>& includeStack_;
    //- Whether this is the file readFile/readString was given (its header is kept).
    bool isMain_;
};

} // namespace gsph
