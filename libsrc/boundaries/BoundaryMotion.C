#include "boundaries/BoundaryMotion.H"

#include "boundaries/WallFriction.H"
#include "io/Dictionary.H"

namespace gsph
{

BoundaryMotion::BoundaryMotion(const Dictionary& dict)
:
    group_(dict.getBounded<int>("group", 1, 1000000)),
    kind_(Kind::fixed)
{
    const std::string motion = dict.getChoice("motion", {"fixed", "translating", "removed"});
    // The keys of each motion, and those of the group's wall condition.
    auto allowed = [](std::vector<std::string> keys)
    {
        for (const auto& k : WallFriction::keys()) keys.push_back(k);
        return keys;
    };
    if (motion == "fixed")
    {
        dict.checkKeys(allowed({"group", "motion"}));
    }
    else if (motion == "translating")
    {
        dict.checkKeys(allowed({"group", "motion", "velocity", "startTime", "endTime"}));
        kind_ = Kind::translating;
        velocity_ = dict.get<Vector>("velocity");
        time_ = dict.getOrDefault<double>("startTime", 0.0);
        endTime_ = dict.getOrDefault<double>("endTime", std::numeric_limits<double>::max());
    }
    else
    {
        dict.checkKeys(allowed({"group", "motion", "time"}));
        kind_ = Kind::removed;
        time_ = dict.getOrDefaultBounded<double>("time", 0.0, 0.0, 1e30);
    }
}

Vector BoundaryMotion::velocity(scalar t) const
{
    if (kind_ == Kind::translating && t >= time_ && t < endTime_) return velocity_;
    return Vector::Zero();
}

} // namespace gsph
