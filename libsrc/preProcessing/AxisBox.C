#include "preProcessing/AxisBox.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"

namespace gsph
{

AxisBox AxisBox::read(const Dictionary& dict)
{
    AxisBox box;
    box.min = dict.get<Vector>("min");
    box.max = dict.get<Vector>("max");
    if (!(box.max.array() > box.min.array()).all())
    {
        throw FatalError("max must exceed min in every direction", dict.where("max"));
    }
    return box;
}

bool AxisBox::contains(const Vector& x) const
{
    return (x.array() >= min.array()).all() && (x.array() < max.array()).all();
}

} // namespace gsph
