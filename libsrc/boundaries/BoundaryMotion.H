#pragma once
// Prescribed motion of one group of dynamic boundary particles (Dalrymple &
// Knio 2001; Crespo et al. 2007): fixed, translating with a given velocity
// (a gate lifted at a given speed), or removed at a given time (a gate
// removed suddenly).

#include "core/Dimension.H"

#include <limits>

namespace gsph
{

class Dictionary;

//- How the particles of one boundary group move.
class BoundaryMotion
{
public:
    //- The kinds of motion.
    enum class Kind { fixed, translating, removed };

    //- Read one group's entry: group, motion and its parameters.
    explicit BoundaryMotion(const Dictionary& dict);

    //- Group number carried by the particles.
    int group() const { return group_; }

    //- Kind of motion.
    Kind kind() const { return kind_; }

    //- Velocity of the group's particles at time t.
    Vector velocity(scalar t) const;

    //- True if the group's particles are gone at time t.
    bool removedAt(scalar t) const { return kind_ == Kind::removed && t >= time_; }

private:
    //- Group number.
    int group_;
    //- Kind of motion.
    Kind kind_;
    //- Translation velocity.
    Vector velocity_ = Vector::Zero();
    //- Start of the translation, or time of removal.
    scalar time_ = 0;
    //- End of the translation.
    scalar endTime_ = std::numeric_limits<scalar>::infinity();
};

} // namespace gsph
