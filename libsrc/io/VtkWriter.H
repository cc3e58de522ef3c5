#pragma once
// ParaView output: one VTK XML PolyData file (.vtp) per written time, with
// every particle a vertex cell, and a .pvd collection listing them by time;
// a decomposed run's master also lists every rank's files as the parts of
// each time in one collection of the whole domain.

#include "core/Dimension.H"
#include "io/FieldData.H"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace gsph
{

//- Writer of the `<base>_<index>.vtp` series and its `<base>.pvd` collection.
class VtkWriter
{
public:
    //- Construct for the output folder and base name, reading an existing `<base>.pvd` to append to.
    VtkWriter(const std::filesystem::path& folder, const std::string& baseName);

    //- Write the particles at time t; collection entries at times >= t are replaced.
    void write(scalar t, const std::vector<Vector>& points, const FieldData& fields);

    //- The collection entries as (time, file name relative to the folder).
    const std::vector<std::pair<scalar, std::string>>& entries() const { return entries_; }

    //- Path of the collection file.
    std::filesystem::path pvdPath() const;

    //- Write the collection of a decomposed run as file: every entry of this
    //- writer once per rank r, as part r, its file under
    //- ../processor<r>/VTK/ (relative to file), so ParaView opens the whole domain.
    void writeDecomposedPvd(const std::filesystem::path& file, int ranks) const;

private:
    //- Read the entries of an existing collection file.
    void readPvd();

    //- Rewrite the collection file from the entries.
    void writePvd() const;

    //- The collection's XML: each entry's parts (part number, file), as many for each entry, in entry order.
    std::string collection(const std::vector<std::pair<int, std::string>>& parts) const;

    //- Index of a file name `<base>_<index>.vtp`, -1 for any other name.
    long fileIndex(const std::string& fileName) const;

    //- The output folder.
    std::filesystem::path folder_;
    //- Prefix of every file name.
    std::string baseName_;
    //- The collection entries in file order.
    std::vector<std::pair<scalar, std::string>> entries_;
};

} // namespace gsph
