#pragma once
// Which wall particles lie behind a wall's surface layer, so that a material
// particle that comes near one has gone through the surface: the test a run
// stops on ("particles escaping"). A wall of boundary particles on a lattice
// of spacing dx is interior where a particle's every lattice neighbour (the
// 3^dim - 1 within sqrt(dim) dx) is a wall particle too: the middle layers of
// a wall of three or more, not its surface layers, edges or the outer corner
// of two walls. Material at rest beside a wall keeps about a spacing from its
// surface layer, and so 1.5 dx or more from the layer behind it; a particle
// that crosses the surface layer passes within dx/2 (2D) or dx/sqrt(2) (3D)
// of an interior particle, inside the test radius of 0.75 dx, whatever its
// path. Material that runs off the end of an open wall never meets an
// interior particle. Found once, at the first neighbour rebuild, by the
// particles' permanent identity, so it holds through reordering, migration
// between ranks and the rigid motion of a gate.

#include "core/Dimension.H"

#include <vector>

namespace gsph
{

class NeighbourList;
class ParticleSet;

//- The interior wall particles by identity.
class WallLeakCheck
{
public:
    //- Find the interior wall particles from the Verlet lists (halo included) of
    //- particles on a lattice of the given spacing; collective over the ranks.
    void classify(const ParticleSet& particles, const NeighbourList& list, scalar spacing);

    //- True once classify() has run.
    bool classified() const { return classified_; }

    //- Number of interior wall particles over all ranks (zero for walls thinner than three layers).
    long interiorCount() const { return count_; }

    //- Per particle identity: 1 for an interior wall particle; null if there is none.
    const char* interiorById() const { return count_ > 0 ? interior_.data() : nullptr; }

    //- Distance, in spacings, within which material at an interior wall particle has gone
    //- through the wall's surface (the walls' contact radius, ForcePass::wallContactFraction).
    static constexpr scalar radiusFraction = 0.75;

private:
    //- 1 for an interior wall particle, by identity.
    std::vector<char> interior_;
    //- Number of interior wall particles over all ranks.
    long count_ = 0;
    //- True once classify() has run.
    bool classified_ = false;
};

} // namespace gsph
