#pragma once
// An opening of particleGen's dictionary (an entry of 'openings'): a box cut
// out of the tank's walls, such as a silo's orifice, whose wall sites are left
// out or made a plug of their own boundary group.

#include "preProcessing/AxisBox.H"

#include <map>
#include <string>
#include <vector>

namespace gsph
{

class Dictionary;

//- A box cut out of the walls: an open hole, or a plug of its own group.
struct WallOpening
{
    //- The box the walls' sites are cut from.
    AxisBox box;
    //- Boundary group of the plug that closes it, or 0 for an open hole.
    int plugGroup = 0;
    //- Entry name.
    std::string name;
    //- Where the entry is, for errors.
    std::string where;

    //- Read the openings entry of dict (none if absent), each open or closed by a plug
    //- group that none of wallGroups (face -> group) uses; error at the entry otherwise.
    static std::vector<WallOpening> readAll(const Dictionary& dict, const std::map<std::string, int>& wallGroups);
};

} // namespace gsph
