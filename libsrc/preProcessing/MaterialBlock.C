#include "preProcessing/MaterialBlock.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "preProcessing/LatticeSites.H"

#include <cmath>

namespace gsph
{

MaterialBlock MaterialBlock::read(const Dictionary& dict, const std::string& name)
{
    MaterialBlock block;
    block.name = name;
    block.cylinder = dict.getChoiceOrDefault("shape", std::string("box"), {"box", "cylinder"}) == "cylinder";
    block.velocity = dict.getOrDefault<Vector>("velocity", Vector::Zero());
    if (!block.cylinder)
    {
        dict.checkKeys({"shape", "min", "max", "velocity"});
        block.box = AxisBox::read(dict);
        return block;
    }
    if (dim != 3)
    {
        throw FatalError("a cylinder is a 3-D block; in 2-D use a box", dict.where("shape"));
    }
    dict.checkKeys({"shape", "centre", "radius", "height", "velocity"});
    constexpr int vertical = latticeSites::vertical;
    block.centre = dict.get<Vector>("centre");
    block.radius = dict.getBounded<double>("radius", 1e-9, 1e6);
    const scalar height = dict.getBounded<double>("height", 1e-9, 1e6);
    block.box.min = block.centre - Vector::Constant(block.radius);
    block.box.max = block.centre + Vector::Constant(block.radius);
    block.box.min[vertical] = block.centre[vertical];
    block.box.max[vertical] = block.centre[vertical] + height;
    return block;
}

void MaterialBlock::fitInto(const AxisBox& tank, const Dictionary& dict)
{
    if ((box.min.array() >= tank.min.array() - 1e-12).all() && (box.max.array() <= tank.max.array() + 1e-12).all())
    {
        return;
    }
    constexpr int vertical = latticeSites::vertical;
    bool cutThroughAxis = cylinder && centre[vertical] >= tank.min[vertical] - 1e-12
        && box.max[vertical] <= tank.max[vertical] + 1e-12;
    for (int d = 0; d < dim && cutThroughAxis; ++d)
    {
        if (d == vertical) continue;
        const scalar c = centre[d], tol = 1e-9*radius;
        const bool onMin = std::abs(c - tank.min[d]) <= tol, onMax = std::abs(c - tank.max[d]) <= tol;
        cutThroughAxis = (onMin || box.min[d] >= tank.min[d] - tol) && (onMax || box.max[d] <= tank.max[d] + tol);
    }
    if (!cutThroughAxis)
    {
        throw FatalError
        (
            "block '" + name + "' is not inside the tank"
          + std::string(cylinder ? " (a cylinder may be cut only by a tank face through its axis)" : ""),
            dict.where(cylinder ? "centre" : "max")
        );
    }
    box.min = box.min.cwiseMax(tank.min);
    box.max = box.max.cwiseMin(tank.max);
}

scalar MaterialBlock::axisDistance(const Vector& x) const
{
    Vector d = x - centre;
    d[latticeSites::vertical] = 0;
    return d.norm();
}

bool MaterialBlock::contains(const Vector& x) const
{
    return box.contains(x) && (!cylinder || axisDistance(x) < radius);
}

bool MaterialBlock::covers(const Vector& x, scalar margin) const
{
    if (cylinder) return axisDistance(x) <= radius + margin;
    for (int d = 0; d < latticeSites::vertical; ++d)
    {
        if (x[d] < box.min[d] - margin || x[d] > box.max[d] + margin) return false;
    }
    return true;
}

scalar MaterialBlock::height() const
{
    return box.max[latticeSites::vertical] - box.min[latticeSites::vertical];
}

} // namespace gsph
