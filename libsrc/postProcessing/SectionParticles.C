#include "postProcessing/SectionParticles.H"

#include "core/FatalError.H"
#include "io/TimeDirectory.H"
#include "particles/ParticleType.H"
#include "postProcessing/SurfaceSampleSettings.H"

#include <algorithm>
#include <string>

namespace gsph
{

SectionParticles SectionParticles::read
(
    const TimeDirectory& time,
    const std::filesystem::path& dir,
    const SurfaceSampleSettings& s,
    bool motion
)
{
    const std::string where = "time directory '" + dir.string() + "'";
    const auto& position = FieldData::require(time.fields.vectors, "position", where);
    const auto& type = FieldData::require(time.fields.labels, "type", where);
    if (motion && !time.fields.labels.count("static") && !time.fields.scalars.count("speed"))
    {
        throw FatalError
        (
            "a snapshot needs the fields 'static' and 'speed' that the solver writes with each time, "
            "and this time has neither: initial conditions, which the solver leaves as they were "
            "written (take snapshots from a time the solver wrote)",
            where
        );
    }
    const std::vector<int>* isStatic = motion ? &FieldData::require(time.fields.labels, "static", where) : nullptr;
    const std::vector<scalar>* speed = motion ? &FieldData::require(time.fields.scalars, "speed", where) : nullptr;
    const std::size_t n = position.size();
    if (type.size() != n || (motion && (isStatic->size() != n || speed->size() != n)))
    {
        throw FatalError
        (
            motion ? "expected the fields position, type, static and speed of equal length"
                   : "expected the fields position and type of equal length",
            where
        );
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!position[i].allFinite())
        {
            throw FatalError("field 'position' of particle " + std::to_string(i) + ": expected finite components", where);
        }
    }
    SectionParticles out;
    std::vector<std::size_t> index;
    s.section.project(position, out.position, index);
    for (const std::size_t i : index)
    {
        out.type.push_back(type[i]);
        if (motion)
        {
            out.isStatic.push_back((*isStatic)[i]);
            out.speed.push_back((*speed)[i]);
        }
    }
    if (std::find(out.type.begin(), out.type.end(), static_cast<int>(material)) == out.type.end())
    {
        throw FatalError
        (
            "the section (" + s.describe() + ") holds no material particle at time " + dir.filename().string()
          + ": expected its origin (and halfWidth) on the material",
            FatalError::inFile(s.dictFile)
        );
    }
    return out;
}

} // namespace gsph
