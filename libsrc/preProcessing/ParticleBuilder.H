#pragma once
// The particle set particleGen builds, one particle at a time, with the
// volume each particle stands for (its mass once the density is known).

#include "particles/ParticleSet.H"

#include <vector>

namespace gsph
{

//- Adds particles to the set being built.
class ParticleBuilder
{
public:
    //- Add one particle at x with velocity v, of the given type and group, standing for volume.
    void add(const Vector& x, const Vector& v, int type, int group, scalar volume);

    //- The particles.
    ParticleSet& set() { return set_; }

    //- The volume particle i stands for.
    scalar volume(size_t i) const { return volume_[i]; }

private:
    //- The set.
    ParticleSet set_;
    //- The volume each particle stands for.
    std::vector<scalar> volume_;
};

} // namespace gsph
