#pragma once
// The wall-velocity pass of a step: the velocity each particle presents to the
// viscous terms (halo included). Material particles present their own; wall
// particles, classified at each neighbour rebuild, present their prescribed
// velocity, its mirror 2 v_w - <v> about the material's (no-slip on the wall
// surface, Adami, Hu & Adams 2012), or for coulomb walls the material's own
// <v> (WallBoundary::velocity).

#include "boundaries/WallBoundary.H"
#include "core/Dimension.H"

#include <vector>

namespace gsph
{

class ParticleSet;

//- The velocity every particle presents to the viscous terms.
class WallVelocityPass
{
public:
    //- The pass; no-slip walls mirror the material's velocity if extrapolate is set.
    explicit WallVelocityPass(bool extrapolate);

    //- How each real wall particle presents its velocity: slipping where wallMu >= 0 (a
    //- coulomb wall), else mirrored or its own; called after each neighbour rebuild.
    void classify(const ParticleSet& particles, const scalar* wallMu);

    //- The presented velocity of every particle (halo included) at the particles' velocities.
    void compute(const ParticleSet& particles, const WallBoundary& walls);

    //- The presented velocity (halo included).
    const std::vector<Vector>& velocity() const { return velocity_; }

private:
    //- True if no-slip walls present the mirrored velocity.
    bool extrapolate_;
    //- How each real particle presents its velocity.
    std::vector<WallBoundary::Seen> seenAs_;
    //- The presented velocity (halo included).
    std::vector<Vector> velocity_;
};

} // namespace gsph
