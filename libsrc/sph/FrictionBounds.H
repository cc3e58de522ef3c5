#pragma once
// The friction pass of a step: the Coulomb friction bounds the integrators
// apply to each material particle's velocity (CoulombFriction), from the
// side walls of a narrow channel (2 mu_w p / (rho W), SidewallFriction) and
// from coulomb walls (mu_w times the push of the wall particles, summed by
// the force pass into this pass's wall sums). Each boundary group of
// coulomb walls with friction has its own sums, normal and bound (its slot):
// where two such groups meet at a corner each holds by mu_w times its own
// push, mu_1 |F_1| + mu_2 |F_2|, not by one bound along their mean normal.
// A case with neither pays nothing: no sums are made, no bound is set, any() is false.

#include "bodyForces/SidewallFriction.H"
#include "core/Dimension.H"
#include "sph/CoulombFriction.H"

#include <algorithm>
#include <memory>
#include <vector>

namespace gsph
{

class BoundaryConditions;
class ParticleSet;
class StressPass;

//- The side walls' and coulomb walls' friction bounds of each material particle.
class FrictionBounds
{
public:
    //- Friction from the given side walls (null for plane strain) and the coulomb walls.
    explicit FrictionBounds(std::unique_ptr<SidewallFriction> sidewalls);

    //- Note each coulomb wall particle's mu_w and slot (halo included), after a neighbour rebuild.
    void markWalls(const ParticleSet& particles, const BoundaryConditions& boundaries);

    //- mu_w of each coulomb wall particle, -1 on every other (halo included).
    const scalar* wallMu() const { return wallMu_.data(); }

    //- Slot of each coulomb wall particle's group, -1 on frictionless and other particles (halo included).
    const int* wallSlot() const { return wallSlot_.data(); }

    //- Number of slots: the boundary groups of coulomb walls with friction, in group order.
    size_t slots() const { return slotMu_.size(); }

    //- Zero the coulomb walls' sums of nReal particles, before the force pass adds to them.
    void resetWallSums(size_t nReal);

    //- Pressure force per unit mass from slot k's walls on particle i, at i slots() + k
    //- (the force pass adds to it).
    Vector* wallForce() { return wallForce_.data(); }

    //- Colour gradient sum_w V_w grad W of slot k's walls at particle i, at i slots() + k
    //- (the force pass adds to it).
    Vector* wallColour() { return wallColour_.data(); }

    //- The side walls' bound 2 mu max(p, 0) / (rho W) of each real material particle (none without
    //- side walls); stress gives each particle's mu(I) where the walls are limited by it (else null).
    void setSidewalls(const ParticleSet& particles, const std::vector<scalar>& pressure, const StressPass* stress);

    //- Each slot's bound of each real material particle from the wall sums: mu_w N
    //- along the slot's wall normal n = -colour/|colour|, none where its walls pull.
    void setWalls(const ParticleSet& particles);

    //- True if some particle has a bound, at the state of the last set.
    bool any() const
    {
        return sidewallFriction_.any()
            || std::any_of(wallFriction_.begin(), wallFriction_.end(), [](const CoulombFriction& f) { return f.any(); });
    }

    //- Apply the side walls' and every slot's friction of particle i over dt to its
    //- updated velocity v: each stops a particle, never reverses it.
    void apply(Vector& v, size_t i, scalar dt) const
    {
        if (sidewallFriction_.any()) sidewallFriction_.apply(v, i, dt);
        for (const CoulombFriction& slot : wallFriction_)
        {
            if (slot.any()) slot.apply(v, i, dt);
        }
    }

    //- The side walls' model (null for plane strain).
    const SidewallFriction* sidewalls() const { return sidewalls_.get(); }

    //- The side walls' friction of each particle.
    const CoulombFriction& sidewallFriction() const { return sidewallFriction_; }

    //- The friction of slot k's coulomb walls on each particle.
    const CoulombFriction& wallFriction(size_t k) const { return wallFriction_[k]; }

private:
    //- The side walls' model (null for plane strain).
    std::unique_ptr<SidewallFriction> sidewalls_;
    //- mu_w of each coulomb wall particle, -1 elsewhere (halo included).
    std::vector<scalar> wallMu_;
    //- Slot of each coulomb wall particle with friction, -1 elsewhere (halo included).
    std::vector<int> wallSlot_;
    //- mu_w of each slot.
    std::vector<scalar> slotMu_;
    //- Pressure force per unit mass on each particle from each slot's walls.
    std::vector<Vector> wallForce_;
    //- Colour gradient of each slot's walls at each particle.
    std::vector<Vector> wallColour_;
    //- The side walls' friction on each particle.
    CoulombFriction sidewallFriction_;
    //- Each slot's friction on each particle.
    std::vector<CoulombFriction> wallFriction_;
};

} // namespace gsph
