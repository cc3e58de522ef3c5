#pragma once
// The faces of particleGen's tank by name: left and right along x, bottom and
// top along the vertical (the last axis: y in 2D, z in 3D), and in 3D back and
// front along y.

#include "core/Dimension.H"

#include <string>
#include <utility>
#include <vector>

namespace gsph
{

//- The named faces of an axis-aligned tank of this build's dimension.
class TankFaces
{
public:
    //- The (low, high) face names of axis d.
    static const std::pair<std::string, std::string>& of(int d);

    //- All face names of this dimension, sorted.
    static std::vector<std::string> all();

    //- All face names, separated by spaces, for error messages.
    static std::string list();
};

} // namespace gsph
