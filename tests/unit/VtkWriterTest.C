// VTK output, checked by reading it back with VTK's own reader (tests/unit/readVtk.py).

#include "core/FatalError.H"
#include "io/VtkWriter.H"

#include "TemporaryDirectory.H"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace vtkWriterTest
{

using namespace gsph;
namespace fs = std::filesystem;
using namespace gsph::test;

namespace
{

//- The reader script: in GSPH_TEST_SOURCE_DIR (or its unit/) if defined, else next to this file.
fs::path readVtkScript()
{
#ifdef GSPH_TEST_SOURCE_DIR
    const fs::path dir(GSPH_TEST_SOURCE_DIR);
    return fs::exists(dir/"readVtk.py") ? dir/"readVtk.py" : dir/"unit"/"readVtk.py";
#else
    return fs::path(__FILE__).parent_path()/"readVtk.py";
#endif
}

//- The python interpreters tried: GSPH_PYTHON if defined, else python3 and the system python3.
std::vector<std::string> pythonCandidates()
{
#ifdef GSPH_PYTHON
    return {GSPH_PYTHON};
#else
    // A python3 first on the PATH (pyenv, conda) may lack the system's python3-vtk9.
    return {"python3", "/usr/bin/python3"};
#endif
}

//- Run command, returning its exit status and, in output, its stdout and stderr.
int run(const std::string& command, std::string& output)
{
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe)
    {
        return -1;
    }
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0)
    {
        output.append(buffer, n);
    }
    const int status = ::pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

//- The output lines of readVtk.py keyed by their first two words ("dataset 0", "field 1 pressure" ...).
std::map<std::string, std::vector<std::string>> parseReport(const std::string& output)
{
    std::map<std::string, std::vector<std::string>> report;
    std::istringstream lines(output);
    std::string line;
    while (std::getline(lines, line))
    {
        std::istringstream words(line);
        std::vector<std::string> tokens;
        std::string word;
        while (words >> word)
        {
            tokens.push_back(word);
        }
        if (tokens.empty())
        {
            continue;
        }
        std::string key = tokens[0];
        std::size_t keyWords = tokens[0] == "field" ? 3 : tokens[0] == "times" ? 1 : 2;
        for (std::size_t i = 1; i < keyWords && i < tokens.size(); ++i)
        {
            key += " " + tokens[i];
        }
        report[key] = std::vector<std::string>(tokens.begin() + std::min(keyWords, tokens.size()), tokens.end());
    }
    return report;
}

//- Seven particles in 2D (or 3D) at time index k.
std::vector<Vector> testPoints(int k)
{
    std::vector<Vector> points;
    for (int i = 0; i < 7; ++i)
    {
        Vector p = Vector::Zero();
        p[0] = 0.1*i + k;
        p[1] = -0.3*i + 1.0/3.0;
        points.push_back(p);
    }
    return points;
}

//- Pressure, velocity and type of the seven particles at time index k.
FieldData testFields(int k)
{
    FieldData fields;
    for (int i = 0; i < 7; ++i)
    {
        fields.scalars["pressure"].push_back(1000.0*i + 0.125 + k);
        Vector u = Vector::Zero();
        u[0] = i + 0.5;
        u[1] = -i/7.0 - k;
        fields.vectors["velocity"].push_back(u);
        fields.labels["type"].push_back(i % 2);
    }
    return fields;
}

//- The values as readVtk.py prints them: repr of doubles is exact, so compare parsed numbers.
std::vector<double> numbers(const std::vector<std::string>& words, std::size_t from)
{
    std::vector<double> values;
    for (std::size_t i = from; i < words.size(); ++i)
    {
        values.push_back(std::strtod(words[i].c_str(), nullptr));
    }
    return values;
}

} // namespace


TEST(VtkWriter, VtkReadsBackWhatWasWritten)
{
    const fs::path script = readVtkScript();
    ASSERT_TRUE(fs::exists(script)) << "reader script not found: " << script;

    TemporaryDirectory dir;
    const fs::path vtk = dir.path/"VTK";
    {
        VtkWriter writer(vtk, "particles");
        writer.write(0, testPoints(0), testFields(0));
        writer.write(0.05, testPoints(1), testFields(1));
    }
    EXPECT_TRUE(fs::exists(vtk/"particles_0.vtp"));
    EXPECT_TRUE(fs::exists(vtk/"particles_1.vtp"));

    // The script exits with 3 if the interpreter lacks vtk (127: no such interpreter).
    std::string output;
    std::string tried;
    int status = 3;
    for (const std::string& python : pythonCandidates())
    {
        output.clear();
        tried += " '" + python + "'";
        status = run
        (
            "'" + python + "' '" + script.string() + "' '" + (vtk/"particles.pvd").string()
          + "' pressure velocity type",
            output
        );
        if (status != 3 && status != 127)
        {
            break;
        }
    }
    ASSERT_TRUE(status != 3 && status != 127)
        << "python3-vtk9 is a required test dependency, but no interpreter tried (" << tried
        << " ) can import vtk: install python3-vtk9 (python3 -c \"import vtk\" must work)\n" << output;
    ASSERT_EQ(0, status) << output;
    const auto report = parseReport(output);
    ASSERT_EQ(1u, report.count("times")) << output;
    EXPECT_EQ(std::vector<std::string>({"2"}), report.at("times"));

    const double times[] = {0, 0.05};
    for (int k = 0; k < 2; ++k)
    {
        const std::string index = std::to_string(k);
        ASSERT_EQ(1u, report.count("dataset " + index)) << output;
        const std::vector<std::string>& dataset = report.at("dataset " + index);
        ASSERT_EQ(10u, dataset.size()) << output;
        EXPECT_EQ(times[k], std::strtod(dataset[1].c_str(), nullptr));
        EXPECT_EQ("particles_" + index + ".vtp", dataset[3]);
        EXPECT_EQ("7", dataset[5]);
        EXPECT_EQ("7", dataset[7]);
        EXPECT_EQ(times[k], std::strtod(dataset[9].c_str(), nullptr));

        std::vector<double> expectedPoints;
        for (const Vector& p : testPoints(k))
        {
            for (int d = 0; d < 3; ++d)
            {
                expectedPoints.push_back(d < dim ? p[d] : 0.0);
            }
        }
        EXPECT_EQ(expectedPoints, numbers(report.at("points " + index), 0));

        const FieldData fields = testFields(k);
        const std::vector<std::string>& pressure = report.at("field " + index + " pressure");
        ASSERT_GE(pressure.size(), 2u);
        EXPECT_EQ("double", pressure[0]);
        EXPECT_EQ("1", pressure[1]);
        EXPECT_EQ(fields.scalars.at("pressure"), numbers(pressure, 2));

        const std::vector<std::string>& velocity = report.at("field " + index + " velocity");
        ASSERT_GE(velocity.size(), 2u);
        EXPECT_EQ("double", velocity[0]);
        EXPECT_EQ("3", velocity[1]);
        std::vector<double> expectedVelocity;
        for (const Vector& u : fields.vectors.at("velocity"))
        {
            for (int d = 0; d < 3; ++d)
            {
                expectedVelocity.push_back(d < dim ? u[d] : 0.0);
            }
        }
        EXPECT_EQ(expectedVelocity, numbers(velocity, 2));

        const std::vector<std::string>& type = report.at("field " + index + " type");
        ASSERT_GE(type.size(), 2u);
        EXPECT_EQ("int", type[0]);
        EXPECT_EQ("1", type[1]);
        EXPECT_EQ(std::vector<std::string>({"0", "1", "0", "1", "0", "1", "0"}),
            std::vector<std::string>(type.begin() + 2, type.end()));
    }
}


TEST(VtkWriter, ResumedRunAppendsAndDropsLaterTimes)
{
    TemporaryDirectory dir;
    {
        VtkWriter writer(dir.path, "particles");
        EXPECT_TRUE(writer.entries().empty());
        for (const double t : {0.0, 0.1, 0.2})
        {
            writer.write(t, testPoints(0), testFields(0));
        }
    }
    {
        VtkWriter resumed(dir.path, "particles");
        const std::vector<VtkWriter::Entry> before
        {
            {0.0, 0, "particles_0.vtp"}, {0.1, 0, "particles_1.vtp"}, {0.2, 0, "particles_2.vtp"}
        };
        EXPECT_EQ(before, resumed.entries());
        resumed.write(0.3, testPoints(1), testFields(1));
        EXPECT_EQ(4u, resumed.entries().size());
    }
    {
        // Restarted from 0.1: the entries at 0.1 and later are replaced.
        VtkWriter restarted(dir.path, "particles");
        restarted.write(0.1, testPoints(1), testFields(1));
        const std::vector<VtkWriter::Entry> after
        {
            {0.0, 0, "particles_0.vtp"}, {0.1, 0, "particles_1.vtp"}
        };
        EXPECT_EQ(after, restarted.entries());
    }
    EXPECT_EQ(2u, VtkWriter(dir.path, "particles").entries().size());
    EXPECT_TRUE(fs::exists(dir.path/"particles_1.vtp"));
    EXPECT_FALSE(fs::exists(dir.path/"particles_2.vtp"));
    EXPECT_FALSE(fs::exists(dir.path/"particles_3.vtp"));
    for (const auto& entry : fs::directory_iterator(dir.path))
    {
        EXPECT_NE('.', entry.path().filename().string()[0]) << "temporary left: " << entry.path();
    }
}


// A decomposed run's collection of the whole domain keeps the times a serial
// run listed before it; a serial run after it keeps each rank's part; a
// listed file that is gone (its decomposition removed) is dropped.
TEST(VtkWriter, CollectionKeepsEarlierRunsWithTheirParts)
{
    TemporaryDirectory dir;
    {
        VtkWriter serial(dir.path/"VTK", "case");
        serial.write(0.0, testPoints(0), testFields(0));
        serial.write(0.1, testPoints(0), testFields(0));
    }
    {
        VtkWriter rank0(dir.path/"processor0"/"VTK", "case");
        VtkWriter rank1(dir.path/"processor1"/"VTK", "case");
        for (const double t : {0.2, 0.3})
        {
            rank1.write(t, testPoints(1), testFields(1));
            rank0.write(t, testPoints(0), testFields(0));
            rank0.writeDecomposedPvd(dir.path/"VTK"/"case.pvd", 2);
        }
    }
    const std::vector<VtkWriter::Entry> decomposed
    {
        {0.0, 0, "case_0.vtp"}, {0.1, 0, "case_1.vtp"},
        {0.2, 0, "../processor0/VTK/case_0.vtp"}, {0.2, 1, "../processor1/VTK/case_0.vtp"},
        {0.3, 0, "../processor0/VTK/case_1.vtp"}, {0.3, 1, "../processor1/VTK/case_1.vtp"}
    };
    EXPECT_EQ(decomposed, VtkWriter(dir.path/"VTK", "case").entries()) << "the serial times kept, each rank a part";
    {
        // Serial again, resumed from 0.3 after the ranks' 0.2.
        VtkWriter serial(dir.path/"VTK", "case");
        serial.write(0.3, testPoints(0), testFields(0));
    }
    std::vector<VtkWriter::Entry> resumed(decomposed.begin(), decomposed.begin() + 4);
    resumed.push_back({0.3, 0, "case_2.vtp"});
    EXPECT_EQ(resumed, VtkWriter(dir.path/"VTK", "case").entries()) << "each rank's part kept";
    EXPECT_TRUE(fs::exists(dir.path/"processor1"/"VTK"/"case_1.vtp")) << "another series' file is left alone";
    fs::remove_all(dir.path/"processor1");
    resumed.erase(resumed.begin() + 3);
    EXPECT_EQ(resumed, VtkWriter(dir.path/"VTK", "case").entries()) << "the removed rank's file dropped";
}


TEST(VtkWriter, WritesCollectionAndPolyData)
{
    TemporaryDirectory dir;
    VtkWriter writer(dir.path, "particles");
    writer.write(0.1, testPoints(0), testFields(0));
    std::ifstream pvd(writer.pvdPath());
    const std::string collection((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
    EXPECT_NE(collection.find("type=\"Collection\""), std::string::npos) << collection;
    EXPECT_NE(collection.find("timestep=\"0.1\""), std::string::npos) << collection;
    EXPECT_NE(collection.find("file=\"particles_0.vtp\""), std::string::npos) << collection;

    std::ifstream vtp(dir.path/"particles_0.vtp", std::ios::binary);
    const std::string polyData((std::istreambuf_iterator<char>(vtp)), std::istreambuf_iterator<char>());
    EXPECT_NE(polyData.find("type=\"PolyData\""), std::string::npos);
    EXPECT_NE(polyData.find("NumberOfPoints=\"7\""), std::string::npos);
    EXPECT_NE(polyData.find("<Verts>"), std::string::npos);
    EXPECT_NE(polyData.find("type=\"Int32\" Name=\"type\""), std::string::npos);
}


TEST(VtkWriter, ErrorsThrow)
{
    TemporaryDirectory dir;
    VtkWriter writer(dir.path, "particles");
    FieldData fields = testFields(0);
    fields.scalars["pressure"].pop_back();
    EXPECT_THROW(writer.write(0, testPoints(0), fields), FatalError);
    EXPECT_THROW(writer.write(std::nan(""), testPoints(0), testFields(0)), FatalError);
    EXPECT_THROW(VtkWriter(dir.path, ""), FatalError);

    std::ofstream(dir.path/"broken.pvd") << "<VTKFile><Collection><DataSet file=\"a.vtp\"/></Collection></VTKFile>";
    try
    {
        VtkWriter broken(dir.path, "broken");
        ADD_FAILURE() << "no FatalError";
    }
    catch (const FatalError& error)
    {
        EXPECT_NE(std::string(error.what()).find("broken.pvd"), std::string::npos) << error.what();
    }
}


TEST(FieldData, SizeIsTheCommonLength)
{
    EXPECT_EQ(0u, FieldData().size());
    FieldData fields = testFields(0);
    EXPECT_EQ(7u, fields.size());
    fields.labels["type"].push_back(1);
    EXPECT_THROW(fields.size(), FatalError);
}

} // namespace vtkWriterTest
