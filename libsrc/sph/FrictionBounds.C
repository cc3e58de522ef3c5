#include "sph/FrictionBounds.H"

#include "boundaries/BoundaryConditions.H"
#include "core/FatalError.H"
#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "sph/StressPass.H"

#include <algorithm>
#include <limits>

namespace gsph
{

FrictionBounds::FrictionBounds(std::unique_ptr<SidewallFriction> sidewalls)
:
    sidewalls_(std::move(sidewalls))
{}

void FrictionBounds::markWalls(const ParticleSet& particles, const BoundaryConditions& boundaries)
{
    wallMu_.assign(particles.size(), -1);
    wallSlot_.assign(particles.size(), -1);
    // The groups with friction that this set holds (halo included), in group
    // order; the slots may renumber at a rebuild, as nothing carries over
    // between evaluations.
    std::vector<int> groups;
    for (size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.type[i] != boundary) continue;
        const WallFriction& wall = boundaries.wallFriction(particles.group[i]);
        if (wall.kind() != WallFriction::Kind::coulomb) continue;
        wallMu_[i] = wall.mu();
        if (wall.mu() > 0 && (groups.empty() || groups.back() != particles.group[i]))
        {
            groups.push_back(particles.group[i]);
        }
    }
    std::sort(groups.begin(), groups.end());
    groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
    slotMu_.clear();
    for (int g : groups) slotMu_.push_back(boundaries.wallFriction(g).mu());
    for (size_t i = 0; i < particles.size(); ++i)
    {
        if (!(wallMu_[i] > 0)) continue;
        wallSlot_[i] = static_cast<int>(std::lower_bound(groups.begin(), groups.end(), particles.group[i]) - groups.begin());
    }
    wallFriction_.resize(slotMu_.size());
}

void FrictionBounds::resetWallSums(size_t nReal)
{
    wallForce_.assign(nReal*slots(), Vector::Zero());
    wallColour_.assign(nReal*slots(), Vector::Zero());
}

void FrictionBounds::setSidewalls(const ParticleSet& particles, const std::vector<scalar>& pressure, const StressPass* stress)
{
    if (!sidewalls_) return;
    const int* type = particles.type.data();
    const scalar* rho = particles.density.data();
    if (sidewalls_->limitedByMaterial() && !stress)
    {
        throw FatalError("side walls bounded by the material's mu(I) need the stress pass (viscousTerm stressTensor)");
    }
    const StressPass* limit = sidewalls_->limitedByMaterial() ? stress : nullptr;
    sidewallFriction_.reset(particles.nReal());
    forEachParticle(particles.nReal(), [&](size_t i)
    {
        if (type[i] != material) return;
        const scalar mu = limit ? limit->friction(i) : std::numeric_limits<scalar>::infinity();
        // In the plane of the flow every direction is along the side walls.
        sidewallFriction_.set(i, sidewalls_->deceleration(pressure[i], rho[i], mu), Vector::Zero());
    });
    sidewallFriction_.finish();
}

void FrictionBounds::setWalls(const ParticleSet& particles)
{
    const int* type = particles.type.data();
    const size_t nSlots = slots();
    for (CoulombFriction& slot : wallFriction_) slot.reset(particles.nReal());
    forEachParticle(particles.nReal(), [&](size_t i)
    {
        if (type[i] != material) return;
        for (size_t k = 0; k < nSlots; ++k)
        {
            // The colour gradient sum_w V_w grad_i W of the slot's walls points
            // into them: n is their normal into the material, N their push
            // along it (none if they pull).
            const Vector& colour = wallColour_[i*nSlots + k];
            const scalar size = colour.norm();
            if (!(size > 0)) continue;
            const Vector n = -colour/size;
            const scalar push = wallForce_[i*nSlots + k].dot(n);
            if (push > 0) wallFriction_[k].set(i, slotMu_[k]*push, n);
        }
    });
    for (CoulombFriction& slot : wallFriction_) slot.finish();
}

} // namespace gsph
