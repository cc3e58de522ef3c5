#pragma once
// The halo: copies of the particles near a side of the domain that the pair
// loops see beyond it, one mechanism for every kind of copy. A periodic
// direction copies the particles near one side, shifted by the box length,
// beyond the other; a symmetry plane (OpenFOAM's symmetryPlane) copies the
// particles near it as their mirror images, velocities and tensors reflected;
// in a decomposed run each image (the particle itself included) also goes to
// every other rank whose subdomain it comes near (ProcessorHalo).

#include "core/Dimension.H"
#include "parallel/Decomposition.H"
#include "particles/ParticleSet.H"

#include <array>
#include <string>

namespace gsph
{

//- The periodic directions and symmetry planes of the domain and the halo they need.
class Halo
{
public:
    //- No periodic direction, no symmetry plane.
    Halo() = default;

    //- Make direction d periodic over [lo, hi); where is the entry that asked for it, for errors.
    void setPeriodic(int d, scalar lo, scalar hi, const std::string& where = "");

    //- A symmetry plane normal to direction d at x_d = plane, the particles on
    //- the side of sign side (+1: x_d > plane, -1: x_d < plane).
    void setSymmetryPlane(int d, scalar plane, int side);

    //- True if any direction is periodic or has a symmetry plane.
    bool any() const;

    //- True if direction d is periodic.
    bool periodic(int d) const { return periodic_[d]; }

    //- Lower bound of periodic direction d.
    scalar periodicMin(int d) const { return lo_[d]; }

    //- Upper bound of periodic direction d.
    scalar periodicMax(int d) const { return hi_[d]; }

    //- The entry that made direction d periodic, for errors (empty if none was given).
    const std::string& periodicWhere(int d) const { return where_[d]; }

    //- The side (+1 or -1) of the particles of direction d's symmetry plane; 0 for none.
    int symmetrySide(int d) const { return side_[d]; }

    //- Position of direction d's symmetry plane.
    scalar symmetryPlane(int d) const { return plane_[d]; }

    //- Bring real particles back inside: those that left a periodic box
    //- through the other side, those that crossed a symmetry plane as their
    //- mirror images.
    void wrap(ParticleSet& particles) const;

    //- Rebuild the halo copies of every real particle within width of a
    //- periodic side or a symmetry plane (edges and corners included) and,
    //- given a decomposition, the processor copies of every image within
    //- width of another rank's subdomain (collective).
    void build(ParticleSet& particles, scalar width, const Decomposition* decomposition = nullptr) const;

private:
    //- Which directions are periodic.
    std::array<bool, dim> periodic_{};
    //- Lower bound of each periodic direction.
    Vector lo_ = Vector::Zero();
    //- Upper bound of each periodic direction.
    Vector hi_ = Vector::Zero();
    //- The entry that made each direction periodic (empty if none was given).
    std::array<std::string, dim> where_{};
    //- Side of the particles of each direction's symmetry plane (0: none).
    std::array<int, dim> side_{};
    //- Position of each direction's symmetry plane.
    Vector plane_ = Vector::Zero();
};

} // namespace gsph
