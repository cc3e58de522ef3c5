#include "sph/FrictionBounds.H"

#include "boundaries/BoundaryConditions.H"
#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

#include <algorithm>

namespace gsph
{

FrictionBounds::FrictionBounds(std::unique_ptr<SidewallFriction> sidewalls)
:
    sidewalls_(std::move(sidewalls))
{}

void FrictionBounds::markWalls(const ParticleSet& particles, const BoundaryConditions& boundaries)
{
    wallMu_.assign(particles.size(), -1);
    for (size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.type[i] != boundary) continue;
        const WallFriction& wall = boundaries.wallFriction(particles.group[i]);
        if (wall.kind() == WallFriction::Kind::coulomb) wallMu_[i] = wall.mu();
    }
}

void FrictionBounds::resetWallSums(size_t nReal)
{
    wallForce_.assign(nReal, Vector::Zero());
    wallFrictionForce_.assign(nReal, Vector::Zero());
    wallColour_.assign(nReal, Vector::Zero());
}

void FrictionBounds::setSidewalls(const ParticleSet& particles, const std::vector<scalar>& pressure)
{
    if (!sidewalls_) return;
    const int* type = particles.type.data();
    const scalar* rho = particles.density.data();
    sidewallFriction_.reset(particles.nReal());
    forEachParticle(particles.nReal(), [&](size_t i)
    {
        if (type[i] != material) return;
        // In the plane of the flow every direction is along the side walls.
        sidewallFriction_.set(i, sidewalls_->deceleration(pressure[i], rho[i]), Vector::Zero());
    });
    sidewallFriction_.finish();
}

void FrictionBounds::setWalls(const ParticleSet& particles)
{
    const int* type = particles.type.data();
    wallFriction_.reset(particles.nReal());
    forEachParticle(particles.nReal(), [&](size_t i)
    {
        // The colour gradient sum_w mu_w V_w grad_i W points into the walls
        // that hold (a frictionless one does not tilt it at a corner): n is
        // the wall normal into the material, N the push along it (none if it pulls).
        const scalar size = wallColour_[i].norm();
        if (type[i] != material || !(size > 0)) return;
        const Vector n = -wallColour_[i]/size;
        const scalar push = wallForce_[i].dot(n);
        if (push > 0) wallFriction_.set(i, std::max(wallFrictionForce_[i].dot(n), scalar(0)), n);
    });
    wallFriction_.finish();
}

} // namespace gsph
