#pragma once
// Outlets (constant/boundaryProperties): boxes where material leaves the run,
// as grains falling out of a silo's orifice into a bin. A material particle
// inside one is removed at the next rebuild of the neighbour lists (written
// times force one, so no written state holds such a particle), and the mass
// and number removed are kept, over every rank, in the run's state. A box
// must lie beyond the kernel's reach of every wall and hold no material when
// a run starts, so that what it removes has left the flow.

#include "core/Dimension.H"

#include <map>
#include <string>
#include <vector>

namespace gsph
{

class Dictionary;
class ParticleSet;
struct TimeDirectory;

//- The outlet boxes and what has left through them.
class Outlets
{
public:
    //- No outlet.
    Outlets() = default;

    //- Read the outlets entry: named boxes { min (...); max (...); } (closed: a
    //- particle on a face is inside).
    explicit Outlets(const Dictionary& dict);

    //- True if the case has an outlet.
    bool any() const { return !boxes_.empty(); }

    //- The number of outlet boxes.
    size_t boxCount() const { return boxes_.size(); }

    //- Refuse a box that does not overlap the domain box [domainMin, domainMax], naming
    //- its entry: material would leave the domain before it reached it.
    void checkOverlaps(const Vector& domainMin, const Vector& domainMax) const;

    //- Refuse a box within reach (the kernel's support) of a wall particle or
    //- with material inside it, naming its entry (collective over the ranks).
    void checkClearOf(const ParticleSet& particles, scalar reach) const;

    //- Remove the real material particles inside an outlet box (collective
    //- over the ranks); true if any rank removed one.
    bool drain(ParticleSet& particles);

    //- The material mass removed so far, over every rank (kg, or kg/m in 2D).
    scalar mass() const { return mass_; }

    //- The number of material particles removed so far, over every rank.
    long count() const { return count_; }

    //- The run state's key of the mass the outlets have removed.
    static constexpr const char* massKey = "outletMass";
    //- The run state's key of the number of particles the outlets have removed.
    static constexpr const char* countKey = "outletParticles";

    //- The run's state entries: the mass and number removed.
    std::map<std::string, double> state() const;

    //- Resume from the state entries the start time holds (none: nothing removed yet).
    void restore(const TimeDirectory& start);

private:
    //- One box.
    struct Box
    {
        //- Lower corner.
        Vector min;
        //- Upper corner.
        Vector max;
        //- Its name.
        std::string name;
        //- Where its entry is, for errors.
        std::string where;

        //- Distance from a point to the box (0 inside or on a face).
        scalar distance(const Vector& x) const;
    };

    //- The boxes.
    std::vector<Box> boxes_;
    //- Mass removed so far.
    scalar mass_ = 0;
    //- Particles removed so far.
    long count_ = 0;
};

} // namespace gsph
