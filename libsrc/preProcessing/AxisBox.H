#pragma once
// An axis-aligned box [min, max) of particleGen's dictionary: the tank, a
// block's bounds, an opening in the walls.

#include "core/Dimension.H"

namespace gsph
{

class Dictionary;

//- An axis-aligned box, its lower corner included and its upper one not.
struct AxisBox
{
    //- Lower corner.
    Vector min = Vector::Zero();
    //- Upper corner.
    Vector max = Vector::Zero();

    //- Read the min and max corners of dict; error at max unless max exceeds min in every direction.
    static AxisBox read(const Dictionary& dict);

    //- Whether the point x is in the box (min included, max not).
    bool contains(const Vector& x) const;

    //- The box's extent along each axis.
    Vector extent() const { return max - min; }
};

} // namespace gsph
