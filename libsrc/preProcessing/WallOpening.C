#include "preProcessing/WallOpening.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"

namespace gsph
{

std::vector<WallOpening> WallOpening::readAll(const Dictionary& dict, const std::map<std::string, int>& wallGroups)
{
    std::vector<WallOpening> openings;
    if (!dict.found("openings")) return openings;
    const Dictionary& entries = dict.subDict("openings");
    for (const auto& name : entries.keys())
    {
        const Dictionary& o = entries.subDict(name);
        o.checkKeys({"min", "max", "plugGroup"});
        WallOpening opening;
        opening.box = AxisBox::read(o);
        opening.name = name;
        opening.where = o.where("min");
        opening.plugGroup = o.getOrDefaultBounded<int>("plugGroup", 0, 0, 1000000);
        if (opening.plugGroup == 1)
        {
            throw FatalError("plugGroup 1 of opening '" + name + "' is the walls' group; a plug needs a group of its own",
                             o.where("plugGroup"));
        }
        for (const auto& [face, group] : wallGroups)
        {
            if (group == opening.plugGroup)
            {
                throw FatalError("plugGroup " + std::to_string(group) + " of opening '" + name
                                 + "' is the group of wall '" + face + "'; a plug needs a group of its own", o.where("plugGroup"));
            }
        }
        openings.push_back(opening);
    }
    return openings;
}

} // namespace gsph
