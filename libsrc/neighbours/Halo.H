#pragma once
// Periodic directions through halo (ghost) copies: particles near one side of
// a periodic box are copied, shifted by the box length, beyond the other side.
// The same mechanism serves a future domain decomposition.

#include "core/Dimension.H"
#include "particles/ParticleSet.H"

#include <array>

namespace gsph
{

//- Periodicity of the domain and the halo it needs.
class PeriodicHalo
{
public:
    //- No periodic direction.
    PeriodicHalo() = default;

    //- Make direction d periodic over [lo, hi).
    void setPeriodic(int d, scalar lo, scalar hi);

    //- True if any direction is periodic.
    bool any() const;

    //- True if direction d is periodic.
    bool periodic(int d) const { return periodic_[d]; }

    //- Move real particles that left a periodic box back inside.
    void wrap(ParticleSet& particles) const;

    //- Rebuild the halo copies of every real particle within width of a periodic side.
    void build(ParticleSet& particles, scalar width) const;

private:
    //- Which directions are periodic.
    std::array<bool, dim> periodic_{};
    //- Lower bound of each periodic direction.
    Vector lo_ = Vector::Zero();
    //- Upper bound of each periodic direction.
    Vector hi_ = Vector::Zero();
};

} // namespace gsph
