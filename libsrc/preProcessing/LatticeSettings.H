#pragma once
// The lattice of particleGen's dictionary: the spacing, the kind of lattice
// (square, or staggered rows), whether boxes are filled exactly (fitBoxes)
// and the number of wall layers.

#include "core/Dimension.H"

namespace gsph
{

class Dictionary;

//- How particleGen lays its particles out.
struct LatticeSettings
{
    //- Read spacing, lattice (square or staggered), fitBoxes and wallLayers of dict; error naming a bad entry.
    static LatticeSettings read(const Dictionary& dict);

    //- The volume of one cell of the lattice (an area in 2D).
    scalar cellVolume() const;

    //- The spacing of the lattice.
    scalar spacing = 0;
    //- Whether odd rows are shifted by half a spacing along x.
    bool staggered = false;
    //- Whether each box's lattice is stretched to fill it exactly (its volume and mass as given), and the walls' to fit the tank.
    bool fitBoxes = false;
    //- The number of layers of wall particles.
    int wallLayers = 3;
};

} // namespace gsph
