#include "io/Dictionary.H"
#include "io/DictionaryText.H"

#include "core/FatalError.H"

#include "ExpectError.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace dictionaryTest
{

namespace
{

namespace fs = std::filesystem;
using gsph::Dictionary;
using gsph::FatalError;
using gsph::test::expectError;

//- Expect parsing text (as file "test.dict") to fail with a message containing every part.
void expectParseError(const std::string& text, std::initializer_list<std::string> parts)
{
    expectError([&] { Dictionary::readString(text, "test.dict"); }, parts);
}

//- "(first first+1 ...)" with count components.
std::string vectorText(int first, int count = gsph::dim)
{
    std::string text = "(";
    for (int i = 0; i < count; ++i)
    {
        text += (i > 0 ? " " : "") + std::to_string(first + i);
    }
    return text + ")";
}

//- The vector (first, first+1, ...).
gsph::Vector vectorOf(int first)
{
    gsph::Vector value;
    for (int i = 0; i < gsph::dim; ++i)
    {
        value[i] = first + i;
    }
    return value;
}

//- A fresh folder under the system temporary folder, removed at the end of the test.
struct TempDir
{
    explicit TempDir(const std::string& name)
    :
        path
        (
            fs::temp_directory_path()
          / ("gsphDictionaryTest-" + name + "-" + std::to_string(std::random_device{}()))
        )
    {
        fs::remove_all(path);
        fs::create_directories(path);
    }

    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path, ec);
    }

    //- Write text to the file at relative (creating its folders) and return its path.
    fs::path write(const fs::path& relative, const std::string& text) const
    {
        const fs::path file = path / relative;
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

    //- The folder.
    fs::path path;
};

} // namespace


// * * * * * * * * * * * * * * * * * Syntax * * * * * * * * * * * * * * * * //

TEST(Dictionary, readsScalarsIntegersAndWords)
{
    const Dictionary dict = Dictionary::readString
    (
        "dt 1e-4;\nnSteps 100;\n\nname   dam;\nbig 12345678901;\nplus +2.5;\n",
        "system/controlDict"
    );
    EXPECT_EQ(dict.fileName(), "system/controlDict");
    EXPECT_DOUBLE_EQ(dict.get<double>("dt"), 1e-4);
    EXPECT_EQ(dict.get<int>("nSteps"), 100);
    EXPECT_DOUBLE_EQ(dict.get<double>("nSteps"), 100.0);
    EXPECT_EQ(dict.get<long>("big"), 12345678901L);
    EXPECT_EQ(dict.get<std::string>("name"), "dam");
    EXPECT_DOUBLE_EQ(dict.get<double>("plus"), 2.5);
    EXPECT_EQ(dict.keys(), (std::vector<std::string>{"dt", "nSteps", "name", "big", "plus"}));
    EXPECT_TRUE(dict.found("dt"));
    EXPECT_FALSE(dict.found("dT"));
    EXPECT_FALSE(dict.isDict("dt"));
    EXPECT_EQ(dict.lineOf("name"), 4);
    EXPECT_EQ(dict.where("name"), "file 'system/controlDict', line 4, key 'name'");
    EXPECT_EQ(dict.get<std::string>("dt"), "1e-4");
}

TEST(Dictionary, joinsMultiTokenValuesWithOneSpace)
{
    const Dictionary dict = Dictionary::readString("solver  a   b\tc ;\n", "test.dict");
    EXPECT_EQ(dict.get<std::string>("solver"), "a b c");
}

TEST(Dictionary, readsNestedDictionariesWithTheirLocations)
{
    const Dictionary dict = Dictionary::readString
    (
        "rheology\n"
        "{\n"
        "    model muIRegularised;\n"
        "    muIRegularisedCoeffs\n"
        "    {\n"
        "        d 0.5e-3;\n"
        "    }\n"
        "};\n"
        "inline { a 1; b { c 2; } }\n"
        "after 1;\n",
        "constant/rheologyProperties"
    );
    EXPECT_EQ(dict.keys(), (std::vector<std::string>{"rheology", "inline", "after"}));
    EXPECT_TRUE(dict.isDict("rheology"));
    const Dictionary& rheology = dict.subDict("rheology");
    EXPECT_EQ(rheology.fileName(), "constant/rheologyProperties");
    EXPECT_EQ(rheology.get<std::string>("model"), "muIRegularised");
    const Dictionary& coeffs = rheology.subDict("muIRegularisedCoeffs");
    EXPECT_DOUBLE_EQ(coeffs.get<double>("d"), 0.5e-3);
    EXPECT_EQ(coeffs.lineOf("d"), 6);
    EXPECT_EQ
    (
        coeffs.where("d"),
        "file 'constant/rheologyProperties', line 6, key 'rheology/muIRegularisedCoeffs/d'"
    );
    EXPECT_EQ(dict.subDict("inline").subDict("b").get<int>("c"), 2);
    EXPECT_EQ(dict.lineOf("after"), 10);
    EXPECT_EQ(coeffs.get<std::string>("d"), "0.5e-3");
    EXPECT_EQ(dict.subDict("inline").subDict("b").get<std::string>("c"), "2");
}

TEST(Dictionary, readsTheFoamFileHeaderApartFromTheEntries)
{
    const Dictionary dict = Dictionary::readString
    (
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
        "    object controlDict;\n}\n\nendTime 1;\n",
        "controlDict"
    );
    EXPECT_EQ(dict.keys(), std::vector<std::string>{"endTime"});
    EXPECT_FALSE(dict.found("FoamFile"));
    ASSERT_TRUE(dict.hasHeader());
    EXPECT_EQ(dict.header().get<std::string>("object"), "controlDict");
    EXPECT_EQ(dict.header().get<std::string>("class"), "dictionary");
    EXPECT_DOUBLE_EQ(dict.header().get<double>("version"), 2.0);

    const Dictionary bare = Dictionary::readString("endTime 1;\n", "bare");
    EXPECT_FALSE(bare.hasHeader());
    expectError([&] { bare.header(); }, {"missing FoamFile header", "file 'bare'"});

    expectParseError
    (
        "FoamFile\n{\n    format binary;\n}\na 1;\n",
        {"unknown format 'binary'", "valid choices are: ascii", "line 3", "key 'FoamFile/format'"}
    );
    expectParseError
    (
        "FoamFile { version 2.0; }\nFoamFile { version 2.0; }\na 1;\n",
        {"duplicate", "FoamFile", "line 2"}
    );
    expectParseError
    (
        "FoamFile\n{\n    version 2.0;\n    formt ascii;\n}\na 1;\n",
        {"unknown key 'formt'", "did you mean 'format'", "line 4", "key 'FoamFile/formt'"}
    );
}

TEST(Dictionary, readsVectorsAndNestedLists)
{
    const Dictionary dict = Dictionary::readString
    (
        "g " + vectorText(-1) + ";\n"
        "blocks\n"
        "(\n"
        "    " + vectorText(0) + "\n"
        "    " + vectorText(10) + "\n"
        ");\n"
        "numbers (1 2.5 -3e2);\n"
        "names (\"a b\" c);\n"
        "none ();\n",
        "test.dict"
    );
    EXPECT_EQ(dict.get<gsph::Vector>("g"), vectorOf(-1));
    const std::vector<gsph::Vector> blocks = dict.get<std::vector<gsph::Vector>>("blocks");
    ASSERT_EQ(blocks.size(), 2U);
    EXPECT_EQ(blocks[0], vectorOf(0));
    EXPECT_EQ(blocks[1], vectorOf(10));
    EXPECT_EQ(dict.lineOf("blocks"), 2);
    EXPECT_EQ(dict.get<std::vector<double>>("numbers"), (std::vector<double>{1, 2.5, -300}));
    EXPECT_EQ(dict.get<std::vector<std::string>>("names"), (std::vector<std::string>{"a b", "c"}));
    EXPECT_TRUE(dict.get<std::vector<double>>("none").empty());
    EXPECT_EQ(dict.get<std::string>("g"), vectorText(-1));
    EXPECT_EQ(dict.get<std::string>("blocks"), "(" + vectorText(0) + " " + vectorText(10) + ")");
    EXPECT_EQ(dict.get<std::string>("names"), "(\"a b\" c)");
}

TEST(Dictionary, readsQuotedStrings)
{
    const Dictionary dict = Dictionary::readString
    (
        "title \"dam break // not a comment /* either */\";\n"
        "escaped \"say \\\"hi\\\" \\\\ done\";\n"
        "mixed \"x y\" z;\n"
        "empty \"\";\n",
        "test.dict"
    );
    EXPECT_EQ(dict.get<std::string>("title"), "dam break // not a comment /* either */");
    EXPECT_EQ(dict.get<std::string>("escaped"), "say \"hi\" \\ done");
    EXPECT_EQ(dict.get<std::string>("mixed"), "\"x y\" z");
    EXPECT_EQ(dict.get<std::string>("empty"), "");
}

TEST(Dictionary, skipsCommentsAndCountsTheirLines)
{
    const Dictionary dict = Dictionary::readString
    (
        "// a line comment\n"
        "a 1; // trailing\n"
        "/* a block\n"
        "   comment over\n"
        "   lines */ b /* inside */ 2;\n"
        "path constant/polyMesh;\n"
        "c 3;//touching\n",
        "test.dict"
    );
    EXPECT_EQ(dict.keys(), (std::vector<std::string>{"a", "b", "path", "c"}));
    EXPECT_EQ(dict.get<int>("b"), 2);
    EXPECT_EQ(dict.lineOf("b"), 5);
    EXPECT_EQ(dict.get<std::string>("path"), "constant/polyMesh");
    EXPECT_EQ(dict.get<int>("c"), 3);
    EXPECT_EQ(dict.lineOf("c"), 7);
}

TEST(Dictionary, readsOpenFoamSwitches)
{
    const Dictionary dict = Dictionary::readString
    (
        "a true; b false; c on; d off; e yes; f no; g maybe; h 1;\n",
        "test.dict"
    );
    EXPECT_TRUE(dict.get<bool>("a"));
    EXPECT_FALSE(dict.get<bool>("b"));
    EXPECT_TRUE(dict.get<bool>("c"));
    EXPECT_FALSE(dict.get<bool>("d"));
    EXPECT_TRUE(dict.get<bool>("e"));
    EXPECT_FALSE(dict.get<bool>("f"));
    expectError
    (
        [&] { dict.get<bool>("g"); },
        {"expected a switch (true/false, on/off, yes/no), found 'maybe'", "line 1", "key 'g'"}
    );
    expectError([&] { dict.get<bool>("h"); }, {"found '1'", "key 'h'"});
}


// * * * * * * * * * * * * * * * * * Includes  * * * * * * * * * * * * * * * //

TEST(Dictionary, includesFilesRelativeToTheIncludingFile)
{
    const TempDir dir("include");
    dir.write("case/constant/gravity", "g " + vectorText(0) + ";\n");
    dir.write
    (
        "case/system/common/settings",
        "// shared settings\n"
        "cfl 0.2;\n"
        "#include \"../../constant/gravity\"\n"
    );
    dir.write("case/system/coeffs", "\n\nd 0.5;\n");
    const fs::path main = dir.write
    (
        "case/system/controlDict",
        "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
        "#include \"common/settings\"\n"
        "model\n"
        "{\n"
        "    #include \"coeffs\"\n"
        "}\n"
        "endTime 1;\n"
    );
    const Dictionary dict = Dictionary::readFile(main);
    EXPECT_EQ(dict.keys(), (std::vector<std::string>{"cfl", "g", "model", "endTime"}));
    EXPECT_DOUBLE_EQ(dict.get<double>("cfl"), 0.2);
    EXPECT_EQ(dict.get<gsph::Vector>("g"), vectorOf(0));
    EXPECT_DOUBLE_EQ(dict.subDict("model").get<double>("d"), 0.5);
    EXPECT_EQ(dict.lineOf("endTime"), 7);

    // Included entries report the file and line they were read from.
    const std::string settings = (dir.path / "case/system/common/settings").string();
    EXPECT_EQ(dict.where("cfl"), "file '" + settings + "', line 2, key 'cfl'");
    const std::string gravity = (dir.path / "case/constant/gravity").lexically_normal().string();
    EXPECT_EQ(dict.where("g"), "file '" + gravity + "', line 1, key 'g'");
    const std::string coeffs = (dir.path / "case/system/coeffs").string();
    EXPECT_EQ(dict.subDict("model").where("d"), "file '" + coeffs + "', line 3, key 'model/d'");

    // readString resolves includes relative to the given file name too.
    const Dictionary fromString = Dictionary::readString
    (
        "#include \"coeffs\"\n",
        (dir.path / "case/system/other").string()
    );
    EXPECT_DOUBLE_EQ(fromString.get<double>("d"), 0.5);
}

TEST(Dictionary, detectsIncludeCycles)
{
    const TempDir dir("cycle");
    dir.write("b", "b 1;\n#include \"a\"\n");
    const fs::path a = dir.write("a", "a 1;\n#include \"b\"\n");
    expectError
    (
        [&] { Dictionary::readFile(a); },
        {"include cycle", (dir.path / "b").string(), "line 2", (dir.path / "a").string()}
    );
    const fs::path self = dir.write("self", "x 1;\n\n#include \"self\"\n");
    expectError([&] { Dictionary::readFile(self); }, {"include cycle", "line 3"});
}

TEST(Dictionary, reportsMissingIncludedFile)
{
    const TempDir dir("missingInclude");
    const fs::path main = dir.write("main", "a 1;\n#include \"nowhere\"\n");
    expectError
    (
        [&] { Dictionary::readFile(main); },
        {"cannot open included file", "nowhere", "file '" + main.string() + "'", "line 2"}
    );
    expectParseError
    (
        "a 1;\n#include nowhere\n",
        {"expected a quoted file name after '#include', found 'nowhere'", "line 2"}
    );
    expectParseError
    (
        "a 1;\n#inputMode merge;\n",
        {"unknown directive", "'#inputMode'", "test.dict", "line 2"}
    );
}


// * * * * * * * * * * * * * * * *  Syntax errors  * * * * * * * * * * * * * //

TEST(Dictionary, reportsMissingSemicolon)
{
    expectParseError
    (
        "a 1;\nb 2\nc 3;\n",
        {"missing ';'", "file 'test.dict', line 2, key 'b'", "found 'c' on line 3"}
    );
    expectParseError
    (
        "sub\n{\n    x 1\n}\n",
        {"missing ';'", "line 3", "key 'sub/x'", "found '}'"}
    );
    expectParseError("a 1", {"missing ';'", "line 1", "key 'a'", "found end of file"});
    expectParseError("a 1;\nb;\n", {"expected a value", "line 2", "key 'b'", "found ';'"});
}

TEST(Dictionary, reportsUnbalancedBraces)
{
    expectParseError
    (
        "sub\n{\n    x 1;\n",
        {"unbalanced braces", "expected '}'", "file 'test.dict', line 1, key 'sub'", "end of file"}
    );
    expectParseError
    (
        "a 1;\n}\n",
        {"unbalanced braces", "line 2", "found '}' without a matching '{'"}
    );
    expectParseError("a 1;\n{ b 1; }\n", {"expected a keyword, found '{'", "line 2"});
}

TEST(Dictionary, reportsUnbalancedParentheses)
{
    expectParseError
    (
        "g (0 1;\n",
        {"unbalanced parentheses", "expected ')'", "line 1", "key 'g'", "found ';'"}
    );
    expectParseError
    (
        "a 1;\ng 0 1);\n",
        {"unbalanced parentheses", "line 2", "key 'g'", "found ')' without a matching '('"}
    );
    expectParseError
    (
        "blocks\n(\n    (0 0)\n    (1 2\n);\n",
        {"unbalanced parentheses", "opened on line 2", "line 5", "key 'blocks'"}
    );
    expectParseError("(0 1);\n", {"expected a keyword, found '('", "line 1"});
}

TEST(Dictionary, reportsUnterminatedCommentAndString)
{
    expectParseError
    (
        "a 1;\n/* never\nclosed\nb 2;\n",
        {"unterminated comment", "expected '*/'", "file 'test.dict', line 2", "end of file"}
    );
    expectParseError
    (
        "a 1;\ntitle \"abc;\nb 2;\n",
        {"unterminated string", "file 'test.dict', line 2", "end of line"}
    );
    expectParseError("a 1;\ntitle \"abc", {"unterminated string", "line 2", "end of file"});
}

TEST(Dictionary, reportsDuplicateKeys)
{
    expectParseError
    (
        "a 1;\nb 2;\na 3;\n",
        {"duplicate key", "file 'test.dict', line 3, key 'a'", "first at file 'test.dict', line 1"}
    );
    expectParseError
    (
        "sub\n{\n    x 1;\n    x 2;\n}\n",
        {"duplicate key", "line 4", "key 'sub/x'", "line 3"}
    );
    expectParseError("a 1;\na { b 1; }\n", {"duplicate key", "line 2", "key 'a'"});
    expectParseError("a { b 1; }\na 2;\n", {"duplicate key", "line 2", "key 'a'"});
    // The same key in different dictionaries is fine.
    EXPECT_NO_THROW(Dictionary::readString("a 1;\nsub { a 2; }\n", "test.dict"));

    const TempDir dir("duplicate");
    dir.write("inc", "\na 2;\n");
    const fs::path main = dir.write("main", "a 1;\n#include \"inc\"\n");
    expectError
    (
        [&] { Dictionary::readFile(main); },
        {"duplicate key", "file '" + (dir.path / "inc").string() + "', line 2, key 'a'"}
    );
}


// * * * * * * * * * * * * * * * * File errors * * * * * * * * * * * * * * * //

TEST(Dictionary, reportsMissingFile)
{
    const TempDir dir("missing");
    const fs::path file = dir.path / "controlDict";
    expectError
    (
        [&] { Dictionary::readFile(file); },
        {"cannot open dictionary", "file '" + file.string() + "'"}
    );
    expectError([&] { Dictionary::readFile(dir.path); }, {"cannot open dictionary", "found a folder"});
}

TEST(Dictionary, namesWhatStandsInPlaceOfADictionary)
{
    const TempDir dir("inPlace");
    const fs::path file = dir.write("controlDict", "a 1;\n");
    const fs::path absent = dir.path/"absent";
    const fs::path dangling = dir.path/"dangling";
    const fs::path loop = dir.path/"loop";
    fs::create_symlink("nowhere", dangling);
    fs::create_symlink("loop.back", loop);
    fs::create_symlink("loop", dir.path/"loop.back");
    EXPECT_FALSE(gsph::dictionaryText::present(absent));
    for (const fs::path& path : {file, dir.path, dangling, loop}) EXPECT_TRUE(gsph::dictionaryText::present(path)) << path;
    EXPECT_EQ(gsph::dictionaryText::whatIsAt(absent), "none");
    EXPECT_EQ(gsph::dictionaryText::whatIsAt(file), "a file");
    EXPECT_EQ(gsph::dictionaryText::whatIsAt(dir.path), "a folder");
    const std::string noFile = "a symbolic link that leads to no file";
    // Nothing at the path: an optional dictionary is empty; a link to nothing or a loop is an error.
    EXPECT_TRUE(Dictionary::readFileIfPresent(absent).keys().empty());
    EXPECT_EQ(Dictionary::readFileIfPresent(file).get<int>("a"), 1);
    for (const fs::path& path : {dangling, loop})
    {
        EXPECT_EQ(gsph::dictionaryText::whatIsAt(path).rfind(noFile, 0), 0u) << path;
        expectError([&] { Dictionary::readFileIfPresent(path); }, {"cannot open dictionary", noFile, path.string()});
    }
    expectError([&] { Dictionary::readFileIfPresent(dir.path); }, {"found a folder"});
}

TEST(Dictionary, reportsEmptyDictionary)
{
    expectParseError("", {"empty dictionary", "file 'test.dict'"});
    expectParseError("  // only a comment\n/* and\n another */\n\n", {"empty dictionary"});
    expectParseError("FoamFile { version 2.0; }\n", {"empty dictionary"});

    const TempDir dir("empty");
    const fs::path file = dir.write("controlDict", "");
    expectError
    (
        [&] { Dictionary::readFile(file); },
        {"empty dictionary", "file '" + file.string() + "'"}
    );
    // An empty sub-dictionary is a valid entry.
    EXPECT_TRUE(Dictionary::readString("sub {}\n", "test.dict").isDict("sub"));
}

TEST(Dictionary, reportsBinaryContent)
{
    expectParseError
    (
        std::string("a 1;\nb \0\x01\x02;\n", 12),
        {"binary or non-text content", "file 'test.dict', line 2", "0x00"}
    );
    expectParseError("a 1;\n\n\xff\xfe;\n", {"binary or non-text content", "line 3", "0xFF"});
    expectParseError("a \x7f;\n", {"binary or non-text content", "line 1"});
    expectParseError("a \xc3;\n", {"binary or non-text content", "0xC3"});

    // UTF-8 text and all whitespace kinds are text.
    const Dictionary dict = Dictionary::readString
    (
        "// grain size in \xc2\xb5m\r\na\t1;\f\vunit \"\xc2\xb5m\";\n",
        "test.dict"
    );
    EXPECT_EQ(dict.get<int>("a"), 1);
    EXPECT_EQ(dict.get<std::string>("unit"), "\xc2\xb5m");
}


// * * * * * * * * * * * * * * * * Lookup errors  * * * * * * * * * * * * * * //

TEST(Dictionary, reportsMissingKeysAndSubDictionaries)
{
    const Dictionary dict = Dictionary::readString
    (
        "a 1;\nsub\n{\n    b 2;\n}\n",
        "constant/transportProperties"
    );
    expectError
    (
        [&] { dict.get<double>("rho"); },
        {"missing key", "file 'constant/transportProperties'", "key 'rho'"}
    );
    expectError
    (
        [&] { dict.subDict("sub").get<int>("n"); },
        {"missing key", "file 'constant/transportProperties', line 2, key 'sub/n'"}
    );
    EXPECT_EQ(dict.subDict("sub").lineOf("n"), 2);
    expectError([&] { dict.subDict("coeffs"); }, {"missing sub-dictionary", "key 'coeffs'"});
    expectError
    (
        [&] { dict.subDict("a"); },
        {"expected a dictionary 'a { ... }', found '1'", "line 1", "key 'a'"}
    );
    expectError
    (
        [&] { dict.get<double>("sub"); },
        {"expected a value, found a dictionary", "line 2", "key 'sub'"}
    );
}

TEST(Dictionary, reportsWrongTypes)
{
    const Dictionary dict = Dictionary::readString
    (
        "x abc;\ny 1.0x;\nn 1.5;\nq nan;\nr inf;\ns 1e999;\nt \"1.0\";\n"
        "big 99999999999;\nu 1 2;\nv +-1;\nw -2;\n"
        "list\n(\n    " + vectorText(0) + "\n    (abc " + vectorText(0, gsph::dim - 1).substr(1) + "\n);\n",
        "test.dict"
    );
    expectError
    (
        [&] { dict.get<double>("x"); },
        {"expected a number, found 'abc'", "file 'test.dict', line 1, key 'x'"}
    );
    expectError([&] { dict.get<double>("y"); }, {"expected a number, found '1.0x'", "line 2"});
    expectError([&] { dict.get<int>("n"); }, {"expected an integer, found '1.5'", "line 3"});
    expectError([&] { dict.get<long>("n"); }, {"expected an integer, found '1.5'", "key 'n'"});
    expectError([&] { dict.get<double>("q"); }, {"found 'nan'", "line 4"});
    expectError([&] { dict.get<double>("r"); }, {"found 'inf'", "line 5"});
    expectError([&] { dict.get<double>("s"); }, {"found '1e999'", "line 6"});
    expectError([&] { dict.get<double>("t"); }, {"expected a number", "line 7"});
    expectError([&] { dict.get<int>("big"); }, {"expected an integer", "line 8"});
    EXPECT_EQ(dict.get<long>("big"), 99999999999L);
    expectError([&] { dict.get<double>("u"); }, {"expected a number, found '1 2'", "line 9"});
    expectError([&] { dict.get<double>("v"); }, {"found '+-1'", "line 10"});
    EXPECT_EQ(dict.get<int>("w"), -2);
    expectError
    (
        [&] { dict.get<std::vector<gsph::Vector>>("list"); },
        {"expected a number, found 'abc'", "line 15", "key 'list'"}
    );
    expectError([&] { dict.get<gsph::Vector>("x"); }, {"expected a vector", "found 'abc'"});
    expectError([&] { dict.get<std::vector<double>>("w"); }, {"expected a list of numbers"});
    expectError
    (
        [&] { dict.get<std::vector<std::string>>("list"); },
        {"expected a word or a string, found '('", "line 14"}
    );
    expectError([&] { dict.get<std::vector<gsph::Vector>>("x"); }, {"expected a list of vectors"});
}

TEST(Dictionary, saysWhenQuotesAreTheFault)
{
    const Dictionary dict = Dictionary::readString
    (
        "t \"0.002\";\nn \"4\";\nb \"yes\";\nx abc;\nw \"abc\";\n", "test.dict"
    );
    const std::string note = "(a quoted string: write ";
    expectError
    (
        [&] { dict.get<double>("t"); },
        {"expected a number, found '0.002' " + note + "a number without the quotes)", "line 1", "key 't'"}
    );
    expectError([&] { dict.get<int>("n"); }, {note + "an integer without the quotes)", "line 2"});
    expectError([&] { dict.get<bool>("b"); }, {note + "a switch without the quotes)", "line 3"});
    // No note where the quotes are not the fault: a word, quoted or not, that is no number.
    for (const std::string key : {"w", "x"})
    {
        try
        {
            dict.get<double>(key);
            ADD_FAILURE() << "the word of '" << key << "' was read as a number";
        }
        catch (const FatalError& error)
        {
            EXPECT_NE(std::string(error.what()).find("found 'abc'"), std::string::npos) << error.what();
            EXPECT_EQ(std::string(error.what()).find("quoted"), std::string::npos) << error.what();
        }
    }
}

TEST(Dictionary, reportsValuesOutOfBounds)
{
    const Dictionary dict = Dictionary::readString("cfl 1.5;\nn -1;\nalpha 0.5;\n", "test.dict");
    expectError
    (
        [&] { dict.getBounded<double>("cfl", 0.0, 1.0); },
        {"expected a value in [0, 1], found 1.5", "file 'test.dict', line 1, key 'cfl'"}
    );
    expectError
    (
        [&] { dict.getBounded<int>("n", 0, 10); },
        {"expected a value in [0, 10], found -1", "line 2", "key 'n'"}
    );
    expectError([&] { dict.getBounded<long>("n", 0L, 10L); }, {"[0, 10], found -1"});
    EXPECT_DOUBLE_EQ(dict.getBounded<double>("alpha", 0.0, 0.5), 0.5);
    EXPECT_DOUBLE_EQ(dict.getBounded<double>("alpha", 0.5, 1.0), 0.5);
    EXPECT_DOUBLE_EQ(dict.getOrDefaultBounded<double>("beta", 0.25, 0.0, 1.0), 0.25);
    EXPECT_EQ(dict.getOrDefaultBounded<int>("m", 3, 0, 5), 3);
    expectError
    (
        [&] { dict.getOrDefaultBounded<double>("cfl", 0.5, 0.0, 1.0); },
        {"expected a value in [0, 1], found 1.5", "line 1"}
    );
    expectError([&] { dict.getBounded<double>("rho", 0.0, 1.0); }, {"missing key", "key 'rho'"});
}

TEST(Dictionary, reportsUnknownChoicesWithTheValidNames)
{
    const Dictionary dict = Dictionary::readString("a 1;\nkernel quintic;\n", "test.dict");
    expectError
    (
        [&] { dict.getChoice("kernel", {"wendlandC2", "cubicSpline"}); },
        {
            "unknown kernel 'quintic'; valid choices are: wendlandC2 cubicSpline",
            "file 'test.dict', line 2, key 'kernel'"
        }
    );
    EXPECT_EQ(dict.getChoice("kernel", {"wendlandC2", "quintic"}), "quintic");
    EXPECT_EQ(dict.getChoiceOrDefault("scheme", "leapfrog", {"leapfrog", "euler"}), "leapfrog");
    expectError
    (
        [&] { dict.getChoiceOrDefault("kernel", "wendlandC2", {"wendlandC2"}); },
        {"unknown kernel 'quintic'; valid choices are: wendlandC2", "line 2"}
    );
    expectError([&] { dict.getChoice("model", {"a"}); }, {"missing key", "key 'model'"});
}

TEST(Dictionary, reportsVectorsOfTheWrongSize)
{
    const Dictionary dict = Dictionary::readString
    (
        "a 1;\ng " + vectorText(0, gsph::dim + 1) + ";\nh " + vectorText(0, gsph::dim - 1) + ";\n"
        "blocks\n(\n    " + vectorText(0) + "\n    " + vectorText(0, gsph::dim + 1) + "\n);\n",
        "test.dict"
    );
    const std::string expected = "expected a vector of " + std::to_string(gsph::dim) + " components";
    expectError
    (
        [&] { dict.get<gsph::Vector>("g"); },
        {expected, "found " + std::to_string(gsph::dim + 1), "file 'test.dict', line 2, key 'g'"}
    );
    expectError
    (
        [&] { dict.get<gsph::Vector>("h"); },
        {expected, "found " + std::to_string(gsph::dim - 1), "line 3", "key 'h'"}
    );
    expectError
    (
        [&] { dict.get<std::vector<gsph::Vector>>("blocks"); },
        {expected, "line 7", "key 'blocks'"}
    );
}


// * * * * * * * * * * * * * * * *  Defaults  * * * * * * * * * * * * * * * * //

TEST(Dictionary, usesDefaultsOnlyForAbsentKeys)
{
    const Dictionary dict = Dictionary::readString("dt 0.1;\nname \"x\";\nbad abc;\n", "test.dict");
    EXPECT_DOUBLE_EQ(dict.getOrDefault<double>("dt", 1.0), 0.1);
    EXPECT_DOUBLE_EQ(dict.getOrDefault<double>("endTime", 2.0), 2.0);
    EXPECT_EQ(dict.getOrDefault<int>("n", 7), 7);
    EXPECT_EQ(dict.getOrDefault<long>("n", 8L), 8L);
    EXPECT_TRUE(dict.getOrDefault<bool>("flag", true));
    EXPECT_EQ(dict.getOrDefault<std::string>("name", "y"), "x");
    EXPECT_EQ(dict.getOrDefault<std::string>("other", "y"), "y");
    EXPECT_EQ(dict.getOrDefault<gsph::Vector>("g", vectorOf(3)), vectorOf(3));
    EXPECT_EQ(dict.getOrDefault<std::vector<double>>("l", {1.0}), std::vector<double>{1.0});
    EXPECT_EQ
    (
        dict.getOrDefault<std::vector<std::string>>("w", {"a"}),
        std::vector<std::string>{"a"}
    );
    EXPECT_EQ(dict.getOrDefault<std::vector<gsph::Vector>>("v", {}).size(), 0U);
    expectError([&] { dict.getOrDefault<double>("bad", 1.0); }, {"expected a number", "line 3"});
}


// * * * * * * * * * * * * * * * * checkKeys * * * * * * * * * * * * * * * * //

TEST(Dictionary, checkKeysSuggestsTheNearestKey)
{
    const std::vector<std::string> allowed{"dt", "endTime", "writeInterval"};
    EXPECT_NO_THROW(Dictionary::readString("dt 1;\nendTime 2;\n", "test.dict").checkKeys(allowed));
    expectError
    (
        [&] { Dictionary::readString("dt 1;\nendTme 2;\n", "test.dict").checkKeys(allowed); },
        {
            "unknown key 'endTme'; did you mean 'endTime'? valid keys are: dt endTime writeInterval",
            "file 'test.dict', line 2, key 'endTme'"
        }
    );
    expectError
    (
        [&] { Dictionary::readString("WRITEINTERVAL 1;\n", "test.dict").checkKeys(allowed); },
        {"did you mean 'writeInterval'?"}
    );
    try
    {
        Dictionary::readString("dt 1;\nsomethingElse 2;\n", "test.dict").checkKeys(allowed);
        ADD_FAILURE() << "no FatalError thrown";
    }
    catch (const FatalError& error)
    {
        const std::string message = error.what();
        EXPECT_NE(message.find("unknown key 'somethingElse'; valid keys are:"), std::string::npos)
            << message;
        EXPECT_EQ(message.find("did you mean"), std::string::npos) << message;
    }
    const Dictionary nested = Dictionary::readString("sub\n{\n    nmae 1;\n}\n", "test.dict");
    expectError
    (
        [&] { nested.subDict("sub").checkKeys({"name", "value"}); },
        {"did you mean 'name'?", "line 3", "key 'sub/nmae'"}
    );
}


// * * * * * * * * * * * * * * * * * Fuzzing * * * * * * * * * * * * * * * * //

TEST(Dictionary, randomMutationsParseOrThrowFatalError)
{
    const std::string valid =
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    object fuzz;\n}\n"
        "// comment\n"
        "dt 1e-4; /* block */\n"
        "name \"dam break\";\n"
        "flag on;\n"
        "g " + vectorText(0) + ";\n"
        "blocks ( " + vectorText(1) + " " + vectorText(2) + " );\n"
        "names (a \"b c\");\n"
        "rheology\n{\n    model muI;\n    coeffs { d 0.5; mu (0.4 0.6); }\n}\n";
    ASSERT_NO_THROW(Dictionary::readString(valid, "fuzz.dict"));

    const std::string structural = ";{}()\"/*\n #";
    std::mt19937 random(20240611);
    int parsed = 0;
    int rejected = 0;
    for (int trial = 0; trial < 3000; ++trial)
    {
        std::string text = valid;
        const int edits = 1 + static_cast<int>(random() % 3);
        for (int e = 0; e < edits && !text.empty(); ++e)
        {
            const std::size_t at = random() % text.size();
            const char byte = random() % 2 == 0
                ? structural[random() % structural.size()]
                : static_cast<char>(random() % 256);
            switch (random() % 3)
            {
                case 0:
                    text.erase(at, 1 + random() % 3);
                    break;
                case 1:
                    text.insert(at, 1, byte);
                    break;
                default:
                    text[at] = byte;
                    break;
            }
        }
        try
        {
            const Dictionary dict = Dictionary::readString(text, "fuzz.dict");
            ++parsed;
            for (const std::string& key : dict.keys())
            {
                try
                {
                    dict.get<double>(key);
                }
                catch (const FatalError&) {}
                try
                {
                    dict.get<std::vector<gsph::Vector>>(key);
                }
                catch (const FatalError&) {}
                try
                {
                    dict.subDict(key).checkKeys({"model"});
                }
                catch (const FatalError&) {}
            }
        }
        catch (const FatalError&)
        {
            ++rejected;
        }
        catch (const std::exception& error)
        {
            ADD_FAILURE() << "non-FatalError exception '" << error.what() << "' for:\n" << text;
        }
        catch (...)
        {
            ADD_FAILURE() << "unknown exception for:\n" << text;
        }
    }
    EXPECT_GT(parsed, 0);
    EXPECT_GT(rejected, 0);
}

} // namespace dictionaryTest
