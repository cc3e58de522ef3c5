#pragma once
// Reader of OpenFOAM dictionary syntax: "key value;" entries, nested
// "name { ... }" dictionaries, parenthesised lists, quoted strings, // and /* */
// comments, #include "file" and an optional FoamFile header. Every entry keeps
// the file and line it came from, so that each error can say where it is.
//
// A value ends at its ';'. A value item at parenthesis depth zero that starts
// on a later line than the previous item is taken as a missing ';' (OpenFOAM
// lists may still open on the line after their key and span many lines).

#include "core/Dimension.H"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gsph
{

//- A parsed OpenFOAM-style dictionary with typed, checked lookups.
class Dictionary
{
public:
    //- Read and parse a dictionary file (its #include paths are relative to its folder).
    static Dictionary readFile(const std::filesystem::path& file);

    //- An empty dictionary standing for an optional file or block that is absent.
    static Dictionary empty(const std::string& fileName);

    //- The dictionary in file, or an empty one named after it if nothing is there (an optional
    //- dictionary); anything else in its place (a folder, a link to nothing) is an error, as in readFile.
    static Dictionary readFileIfPresent(const std::filesystem::path& file);

    //- Parse dictionary text; fileName is used in messages and to resolve #include.
    static Dictionary readString(const std::string& text, const std::string& fileName);

    //- The file this dictionary was opened in.
    const std::string& fileName() const { return fileName_; }

    //- Line of the entry key, or the line this dictionary opened on (0 at top level) if absent.
    int lineOf(const std::string& key) const;

    //- Location of an entry: "file 'F', line N, key 'path/key'".
    std::string where(const std::string& key) const;

    //- Whether the entry exists (value or sub-dictionary).
    bool found(const std::string& key) const;

    //- Whether the entry exists and is a sub-dictionary.
    bool isDict(const std::string& key) const;

    //- The sub-dictionary of that name; error if missing or not a dictionary.
    const Dictionary& subDict(const std::string& key) const;

    //- The coefficients <model>Coeffs of the model named by entry key; an
    //- error naming key and the sub-dictionary if it is missing.
    const Dictionary& modelCoeffs(const std::string& key, const std::string& model) const;

    //- The entry names in file order (the FoamFile header excluded).
    std::vector<std::string> keys() const;

    //- Whether the file had a FoamFile header (top-level dictionary only).
    bool hasHeader() const { return static_cast<bool>(header_); }

    //- The FoamFile header; error if there is none.
    const Dictionary& header() const;

    //- The value converted to T (double, int, long, bool, std::string, Vector,
    //  std::vector<double>, std::vector<std::string>, std::vector<Vector>); error if missing.
    template<class T>
    T get(const std::string& key) const;

    //- The value converted to T, or def if the key is absent.
    template<class T>
    T getOrDefault(const std::string& key, const T& def) const;

    //- The numeric value, which must lie in [lo, hi]; error if missing.
    template<class T>
    T getBounded(const std::string& key, const T& lo, const T& hi) const;

    //- The numeric value, which must lie in [lo, hi], or def if the key is absent.
    template<class T>
    T getOrDefaultBounded(const std::string& key, const T& def, const T& lo, const T& hi) const;

    //- The value, which must be one of valid; error if missing or unknown.
    std::string getChoice(const std::string& key, const std::vector<std::string>& valid) const;

    //- The value, which must be one of valid, or def if the key is absent.
    std::string getChoiceOrDefault
    (
        const std::string& key,
        const std::string& def,
        const std::vector<std::string>& valid
    ) const;

    //- Error on the first key not in allowed, suggesting the nearest allowed key.
    void checkKeys(const std::vector<std::string>& allowed) const;

private:
    //- The recursive-descent parser that fills dictionaries (io/DictionaryParser.H).
    class Parser;

    //- One lexical token of the dictionary text.
    struct Token
    {
        //- What the token is.
        enum class Kind { word, string, punct, end };
        //- What the token is.
        Kind kind;
        //- The word, the unquoted string or the punctuation character.
        std::string text;
        //- Line of the token in its file.
        int line;
    };

    //- One entry: a value (its tokens) or a sub-dictionary (an index into subDicts_).
    struct Entry
    {
        //- The key.
        std::string key;
        //- The file the entry was read from (differs from fileName_ for included entries).
        std::string file;
        //- Line of the key.
        int line;
        //- The value tokens, empty for a sub-dictionary.
        std::vector<Token> tokens;
        //- Index into subDicts_, or -1 for a value.
        int subDict;
    };

    //- Construct an empty dictionary opened in file at line, with its path from the top.
    Dictionary(const std::string& file, int line, const std::string& path);

    //- The entry of that key, or nullptr.
    const Entry* findEntry(const std::string& key) const;

    //- The value entry of that key; error if missing or a sub-dictionary.
    const Entry& valueEntry(const std::string& key) const;

    //- Location of an entry with an explicit line (of a token inside a multi-line value).
    std::string whereAt(const std::string& key, int line) const;

    //- Whether token is the punctuation character c.
    static bool isPunct(const Token& token, char c);

    //- Whether the tokens start with '(' and end with ')'.
    static bool isParenthesised(const std::vector<Token>& tokens);

    //- The value tokens as one canonical text ("a b", "(0 1)", "((0 0) (1 2))").
    static std::string joined(const std::vector<Token>& tokens);

    //- The note for a message where the tokens are one quoted string that, unquoted, reads as `what`
    //- ("a number") by reads; empty otherwise.
    static std::string quotedNote
    (
        const std::vector<Token>& tokens,
        const std::string& what,
        const std::function<bool(const std::string&)>& reads
    );

    //- Convert one token to a double; error naming the key if it is not a finite number.
    double toDouble(const Token& token, const std::string& key) const;

    //- Convert a value to double.
    void convert(const Entry& entry, double& value) const;

    //- Convert a value to the integer type T (int or long), rejecting fractions and overflow.
    template<class T>
    void convertInteger(const Entry& entry, T& value) const;

    //- Convert a value to int.
    void convert(const Entry& entry, int& value) const;

    //- Convert a value to long.
    void convert(const Entry& entry, long& value) const;

    //- Convert a value to bool (true/false, on/off, yes/no).
    void convert(const Entry& entry, bool& value) const;

    //- Convert a value to its canonical text (a single string without its quotes).
    void convert(const Entry& entry, std::string& value) const;

    //- Convert a parenthesised list of exactly dim numbers.
    void convert(const Entry& entry, Vector& value) const;

    //- Convert a parenthesised list of numbers.
    void convert(const Entry& entry, std::vector<double>& value) const;

    //- Convert a parenthesised list of words or strings.
    void convert(const Entry& entry, std::vector<std::string>& value) const;

    //- Convert a parenthesised list of parenthesised vectors.
    void convert(const Entry& entry, std::vector<Vector>& value) const;

    //- Convert the tokens [begin, end) of entry, a "(x y ...)" group, to a Vector.
    Vector toVector(const Entry& entry, std::size_t begin, std::size_t end) const;

    //- The file this dictionary was opened in.
    std::string fileName_;
    //- Line of the key that opened this dictionary (0 at top level).
    int line_;
    //- Slash-separated path of this dictionary from the top level (empty at top level).
    std::string path_;
    //- The entries in file order.
    std::vector<Entry> entries_;
    //- The sub-dictionaries, indexed by Entry::subDict.
    std::vector<Dictionary> subDicts_;
    //- The FoamFile header, null if absent.
    std::shared_ptr<const Dictionary> header_;
};

} // namespace gsph
