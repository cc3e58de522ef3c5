#pragma once
// The friction pass of a step: the Coulomb friction bounds the integrators
// apply to each material particle's velocity (CoulombFriction), from the
// side walls of a narrow channel (2 mu_w p / (rho W), SidewallFriction) and
// from coulomb walls (mu_w times the push of the wall particles, summed by
// the force pass into this pass's wall sums). A case with neither pays
// nothing: no sums are made, no bound is set, any() is false.

#include "bodyForces/SidewallFriction.H"
#include "core/Dimension.H"
#include "sph/CoulombFriction.H"

#include <memory>
#include <vector>

namespace gsph
{

class BoundaryConditions;
class ParticleSet;

//- The side walls' and coulomb walls' friction bounds of each material particle.
class FrictionBounds
{
public:
    //- Friction from the given side walls (null for plane strain) and the coulomb walls.
    explicit FrictionBounds(std::unique_ptr<SidewallFriction> sidewalls);

    //- Note each coulomb wall particle's mu_w (halo included), after a neighbour rebuild.
    void markWalls(const ParticleSet& particles, const BoundaryConditions& boundaries);

    //- mu_w of each coulomb wall particle, -1 on every other (halo included).
    const scalar* wallMu() const { return wallMu_.data(); }

    //- Zero the coulomb walls' sums of nReal particles, before the force pass adds to them.
    void resetWallSums(size_t nReal);

    //- Pressure force per unit mass from coulomb walls on each particle (the force pass adds to it).
    Vector* wallForce() { return wallForce_.data(); }

    //- The same force weighted by each wall's mu_w (the force pass adds to it).
    Vector* wallFrictionForce() { return wallFrictionForce_.data(); }

    //- Colour gradient sum_w mu_w V_w grad W of the coulomb walls (the force pass adds to it).
    Vector* wallColour() { return wallColour_.data(); }

    //- The side walls' bound 2 mu_w max(p, 0) / (rho W) of each real material particle (none without side walls).
    void setSidewalls(const ParticleSet& particles, const std::vector<scalar>& pressure);

    //- The coulomb walls' bound of each real material particle from the wall sums:
    //- mu_w N along the wall normal n = -colour/|colour|, none where the wall pulls.
    void setWalls(const ParticleSet& particles);

    //- True if some particle has a bound, at the state of the last set.
    bool any() const { return sidewallFriction_.any() || wallFriction_.any(); }

    //- Apply both frictions of particle i over dt to its updated velocity v: each
    //- stops a particle, never reverses it.
    void apply(Vector& v, size_t i, scalar dt) const
    {
        if (sidewallFriction_.any()) sidewallFriction_.apply(v, i, dt);
        if (wallFriction_.any()) wallFriction_.apply(v, i, dt);
    }

    //- The side walls' model (null for plane strain).
    const SidewallFriction* sidewalls() const { return sidewalls_.get(); }

    //- The side walls' friction of each particle.
    const CoulombFriction& sidewallFriction() const { return sidewallFriction_; }

    //- The coulomb walls' friction of each particle.
    const CoulombFriction& wallFriction() const { return wallFriction_; }

private:
    //- The side walls' model (null for plane strain).
    std::unique_ptr<SidewallFriction> sidewalls_;
    //- mu_w of each coulomb wall particle, -1 elsewhere (halo included).
    std::vector<scalar> wallMu_;
    //- Pressure force per unit mass on each particle from coulomb walls.
    std::vector<Vector> wallForce_;
    //- The same force weighted by each wall's mu_w.
    std::vector<Vector> wallFrictionForce_;
    //- Colour gradient of the coulomb walls at each particle, weighted by their mu_w.
    std::vector<Vector> wallColour_;
    //- The side walls' friction on each particle.
    CoulombFriction sidewallFriction_;
    //- The coulomb walls' friction on each particle.
    CoulombFriction wallFriction_;
};

} // namespace gsph
