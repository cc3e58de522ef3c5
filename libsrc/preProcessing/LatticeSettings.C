#include "preProcessing/LatticeSettings.H"

#include "io/Dictionary.H"

#include <cmath>
#include <string>

namespace gsph
{

LatticeSettings LatticeSettings::read(const Dictionary& dict)
{
    LatticeSettings lattice;
    lattice.spacing = dict.getBounded<double>("spacing", 1e-7, 10.0);
    lattice.staggered = dict.getChoiceOrDefault("lattice", std::string("square"), {"square", "staggered"}) == "staggered";
    lattice.fitBoxes = dict.getOrDefault<bool>("fitBoxes", false);
    lattice.wallLayers = dict.getOrDefaultBounded<int>("wallLayers", 3, 1, 20);
    return lattice;
}

scalar LatticeSettings::cellVolume() const
{
    return std::pow(spacing, dim);
}

} // namespace gsph
