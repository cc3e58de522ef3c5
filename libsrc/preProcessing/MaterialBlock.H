#pragma once
// A block of material of particleGen's dictionary (an entry of 'blocks'): an
// axis-aligned box, or in 3D a vertical cylinder, with an initial velocity.

#include "preProcessing/AxisBox.H"

#include <string>

namespace gsph
{

class Dictionary;

//- A block of material: an axis-aligned box or (3D) a vertical cylinder.
struct MaterialBlock
{
    //- Entry name.
    std::string name;
    //- Whether it is a cylinder (else a box).
    bool cylinder = false;
    //- The box, or the cylinder's bounding box.
    AxisBox box;
    //- Centre of the cylinder's base.
    Vector centre = Vector::Zero();
    //- Radius of the cylinder.
    scalar radius = 0;
    //- Initial velocity.
    Vector velocity = Vector::Zero();

    //- Read block entry dict called name: a box (min, max) or, in 3D, a cylinder (centre, radius, height).
    static MaterialBlock read(const Dictionary& dict, const std::string& name);

    //- Cut the block to the tank: error at dict's entry unless it lies inside it, or is a
    //- cylinder cut only by tank faces through its axis (a quarter column between two symmetry planes).
    void fitInto(const AxisBox& tank, const Dictionary& dict);

    //- Horizontal distance of x from the cylinder's axis.
    scalar axisDistance(const Vector& x) const;

    //- Whether the point x is in the block.
    bool contains(const Vector& x) const;

    //- Whether x lies over or under the block, within margin horizontally.
    bool covers(const Vector& x, scalar margin) const;

    //- Height of the block.
    scalar height() const;

    //- Volume of a box (an area in 2D).
    scalar boxVolume() const { return box.extent().prod(); }
};

} // namespace gsph
