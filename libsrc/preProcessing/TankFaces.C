#include "preProcessing/TankFaces.H"

#include "preProcessing/LatticeSites.H"

#include <algorithm>
#include <array>

namespace gsph
{

namespace
{

//- The names of the tank's faces: (low, high) along x, along y in 3D, and along the vertical.
const std::array<std::pair<std::string, std::string>, 3> faceNames
{{
    {"left", "right"},
    {dim == 2 ? "bottom" : "back", dim == 2 ? "top" : "front"},
    {"bottom", "top"}
}};

} // namespace

const std::pair<std::string, std::string>& TankFaces::of(int d)
{
    return faceNames[d == latticeSites::vertical ? 2 : d];
}

std::vector<std::string> TankFaces::all()
{
    std::vector<std::string> names;
    for (int d = 0; d < dim; ++d)
    {
        names.push_back(of(d).first);
        names.push_back(of(d).second);
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string TankFaces::list()
{
    std::string text;
    for (const auto& name : all()) text += (text.empty() ? "" : " ") + name;
    return text;
}

} // namespace gsph
