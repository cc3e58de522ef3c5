#pragma once
// ParaView output: one VTK XML PolyData file (.vtp) per written time, with
// every particle a vertex cell, and a .pvd collection listing them by time;
// a decomposed run's master also lists every rank's files as the parts of
// each time in one collection of the whole domain. A collection keeps the
// times listed before a run's first frame, each with its parts, whether a
// serial or a decomposed run wrote them, as long as their files remain.

#include "core/Dimension.H"
#include "io/FieldData.H"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gsph
{

//- Writer of the `<base>_<index>.vtp` series and its `<base>.pvd` collection.
class VtkWriter
{
public:
    //- One data set of a collection.
    struct Entry
    {
        //- Its time.
        scalar time;
        //- Its part: 0, or the rank whose piece of the domain it holds.
        int part;
        //- Its file, relative to the collection's folder.
        std::string file;
        //- The same time, part and file.
        bool operator==(const Entry& other) const
        {
            return time == other.time && part == other.part && file == other.file;
        }
    };

    //- Construct for the output folder and base name, reading an existing `<base>.pvd` to append to.
    VtkWriter(const std::filesystem::path& folder, const std::string& baseName);

    //- Write the particles at time t; collection entries at times >= t are replaced.
    void write(scalar t, const std::vector<Vector>& points, const FieldData& fields);

    //- The collection entries in file order.
    const std::vector<Entry>& entries() const { return entries_; }

    //- Path of the collection file.
    std::filesystem::path pvdPath() const;

    //- Write the collection of a decomposed run as file: what file listed before
    //- this writer's first frame, then every entry of this run once per rank r,
    //- as part r, its file under ../processor<r>/VTK/ (relative to file), so
    //- ParaView opens the whole domain.
    void writeDecomposedPvd(const std::filesystem::path& file, int ranks);

private:
    //- The entries of the collection file whose files exist (a decomposition
    //- removed by decomposePar -force takes its files with it); none without it.
    static std::vector<Entry> readCollection(const std::filesystem::path& file);

    //- Rewrite the collection file from the entries.
    void writePvd() const;

    //- The collection's XML of the entries.
    static std::string collection(const std::vector<Entry>& entries);

    //- Index of a file name `<base>_<index>.vtp`, -1 for any other name.
    long fileIndex(const std::string& fileName) const;

    //- The output folder.
    std::filesystem::path folder_;
    //- Prefix of every file name.
    std::string baseName_;
    //- The collection entries in file order.
    std::vector<Entry> entries_;
    //- The time of this writer's first frame (infinite before it).
    scalar firstWrite_;
    //- What the decomposed run's collection listed before this run (read at its first write).
    std::optional<std::vector<Entry>> earlier_;
};

} // namespace gsph
