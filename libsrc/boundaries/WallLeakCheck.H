#pragma once
// Which wall particles lie behind a wall's surface layer, so that a material
// particle that comes near one has gone through the surface: the test a run
// stops on ("particles escaping"). A wall of boundary particles on a lattice
// of spacing dx is interior where a particle's every lattice neighbour (the
// 3^dim - 1 within sqrt(dim) dx) is a wall particle too: the middle layers of
// a wall of three or more, not its surface layers, edges or the outer corner
// of two walls. Fixed walls count each other as neighbours; a moving group
// (a gate) counts only its own particles, so a gate standing on the floor at
// the start does not make the floor's surface particles beneath it interior.
// Material at rest beside a wall keeps about a spacing from its surface
// layer, and so 1.5 dx or more from the layer behind it; a particle that
// crosses the surface layer passes within dx/2 (2D) or dx/sqrt(2) (3D) of an
// interior particle, inside the test radius of 0.75 dx, whatever its path,
// and so stays inside that radius over half a spacing of its path or more:
// testing whenever the fastest material and wall particles may have closed a
// quarter of a spacing catches it. Material that runs off the end of an open
// wall never meets an interior particle. Found once, at the first neighbour
// rebuild, by the particles' permanent identity, so it holds through
// reordering, migration between ranks and the rigid motion of a gate. The
// test itself visits the interior wall particles' material partners
// (WallNeighbourList), outside the force pass.

#include "core/Dimension.H"

#include <vector>

namespace gsph
{

class BoundaryConditions;
class NeighbourList;
class ParticleSet;
class WallNeighbourList;

//- The interior wall particles by identity.
class WallLeakCheck
{
public:
    //- Find the interior wall particles from the Verlet lists (halo included) of
    //- particles on a lattice of the given spacing, with the walls' motions from
    //- boundaries; collective over the ranks.
    void classify
    (
        const ParticleSet& particles,
        const NeighbourList& list,
        const BoundaryConditions& boundaries,
        scalar spacing
    );

    //- True once classify() has run.
    bool classified() const { return classified_; }

    //- List the real interior wall particles by index; after each neighbour rebuild.
    void index(const ParticleSet& particles);

    //- Number of interior wall particles over all ranks (zero for walls thinner than three layers).
    long interiorCount() const { return count_; }

    //- A material particle that has gone through a wall, and the wall's group.
    struct Through
    {
        //- Its index (a halo copy's if only a copy is near the wall); -1 for none.
        long particle = -1;
        //- Boundary group of the interior wall particle it is at.
        int group = 0;
    };

    //- The material particle of lowest identity on this rank within radiusFraction
    //- spacings of an interior wall particle (partners: each real wall particle's
    //- material partners).
    Through find(const ParticleSet& particles, const WallNeighbourList& partners) const;

    //- The distance (m) material may close on a wall between two tests (checkDistanceFraction spacings).
    scalar checkDistance() const { return checkDistanceFraction*spacing_; }

    //- Distance, in spacings, within which material at an interior wall particle has gone
    //- through the wall's surface (the walls' contact radius, ForcePass::wallContactFraction).
    static constexpr scalar radiusFraction = 0.75;

    //- Distance, in spacings, material may close on a wall between two tests: half the
    //- shortest chord of the test's ball that a crossing path can cut (2 sqrt(0.75^2 - 1/2) dx
    //- in 3D, where the path passes dx/sqrt(2) from the particle; 1.1 dx in 2D).
    static constexpr scalar checkDistanceFraction = 0.25;

private:
    //- 1 for an interior wall particle, by identity.
    std::vector<char> interior_;
    //- Indices of the real interior wall particles, as of the last index().
    std::vector<int> interiorIndex_;
    //- Number of interior wall particles over all ranks.
    long count_ = 0;
    //- The lattice spacing given to classify() (m).
    scalar spacing_ = 0;
    //- True once classify() has run.
    bool classified_ = false;
};

} // namespace gsph
