#pragma once
// The boundary groups of a case (constant/boundaryProperties): their motion
// and wall condition, the periodic directions and symmetry planes (the halo),
// the outlets where material leaves the run, and the domain outside which a
// particle has escaped.

#include "boundaries/BoundaryMotion.H"
#include "boundaries/Outlets.H"
#include "boundaries/WallFriction.H"
#include "neighbours/Halo.H"

#include <array>
#include <string>
#include <vector>

namespace gsph
{

class Dictionary;
class ParticleSet;

//- Every boundary group's motion, the periodic directions and symmetry planes, the outlets and the domain box.
class BoundaryConditions
{
public:
    //- Read from constant/boundaryProperties; initial particles set the default domain.
    BoundaryConditions(const Dictionary& dict, const ParticleSet& initial);

    //- Error naming its group key if a listed boundary has no boundary particle
    //- at startTime (unless removed by then, after time 0; collective); dict is the one read.
    void checkGroups(const ParticleSet& particles, scalar startTime, const Dictionary& dict) const;

    //- Error naming the periodic entry if the particles do not fill a periodic
    //- direction's range (a gap of more than a spacing, or particles beyond it;
    //- collective).
    void checkPeriodicSpan(const ParticleSet& particles, scalar spacing) const;

    //- Error naming the symmetry plane's entry if the fixed walls' particles
    //- nearest it lie more than 0.625 and at most 1.5 spacings from it: with
    //- their mirror images the walls then have a gap there of more than 1.25
    //- spacings, through which the material leaks (a tank that does not end at
    //- the plane on the walls' lattice; farther, the walls leave an opening
    //- there, as a silo's orifice; collective).
    void checkSymmetryPlaneWalls(const ParticleSet& particles, scalar spacing) const;

    //- Set the prescribed velocity of every boundary particle at time t.
    void applyVelocity(ParticleSet& particles, scalar t) const;

    //- Remove the particles of groups removed by time t; true if any was removed.
    bool removeGroups(ParticleSet& particles, scalar t) const;

    //- The periodic directions and symmetry planes.
    const Halo& halo() const { return halo_; }

    //- The outlets and what has left through them.
    const Outlets& outlets() const { return outlets_; }

    //- The outlets, to drain or restore.
    Outlets& outlets() { return outlets_; }

    //- Index of the first real particle outside the domain box, or -1.
    long escaped(const ParticleSet& particles) const;

    //- Lower corner of the domain box.
    const Vector& domainMin() const { return domainMin_; }

    //- Upper corner of the domain box.
    const Vector& domainMax() const { return domainMax_; }

    //- Velocity of group g at time t (zero for groups without an entry).
    Vector groupVelocity(int g, scalar t) const;

    //- Wall condition of group g (noSlip for groups without an entry).
    const WallFriction& wallFriction(int g) const;

    //- True if some group is a coulomb wall.
    bool anyCoulombWall() const;

    //- True if group g is a fixed wall (listed as fixed, or not listed).
    bool isWall(int g) const;

    //- True if boundaryProperties lists group g.
    bool listsGroup(int g) const;

private:
    //- Set the domain box to the initial particles' box grown by half its size.
    void defaultDomain(const ParticleSet& initial);

    //- Read the symmetry planes (symmetryPlane { x 0; }): every initial particle
    //- must lie on one side of each (or on it).
    void readSymmetryPlanes(const Dictionary& planes, const ParticleSet& initial);

    //- Name of each listed boundary (as motions_).
    std::vector<std::string> names_;
    //- Motion of each listed group.
    std::vector<BoundaryMotion> motions_;
    //- Wall condition of each listed group (as motions_).
    std::vector<WallFriction> frictions_;
    //- Periodic directions and symmetry planes.
    Halo halo_;
    //- The entry of each direction's symmetry plane, for errors (empty if none).
    std::array<std::string, dim> symmetryWhere_{};
    //- Where material leaves the run.
    Outlets outlets_;
    //- Lower corner of the domain box.
    Vector domainMin_ = Vector::Constant(-1e30);
    //- Upper corner of the domain box.
    Vector domainMax_ = Vector::Constant(1e30);
};

} // namespace gsph
