#include "sph/WallVelocityPass.H"

#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

namespace gsph
{

WallVelocityPass::WallVelocityPass(bool extrapolate)
:
    extrapolate_(extrapolate)
{}

void WallVelocityPass::classify(const ParticleSet& particles, const scalar* wallMu)
{
    // Walls seen as no-slip (mirrored or their own velocity) or, for coulomb
    // walls, as slipping (the material's own velocity).
    seenAs_.assign(particles.nReal(), WallBoundary::Seen::own);
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        if (particles.type[i] != boundary) continue;
        if (wallMu[i] >= 0) seenAs_[i] = WallBoundary::Seen::mean;
        else if (extrapolate_) seenAs_[i] = WallBoundary::Seen::mirrored;
    }
}

void WallVelocityPass::compute(const ParticleSet& particles, const WallBoundary& walls)
{
    velocity_.resize(particles.size());
    walls.velocity
    (
        particles.position.data(), particles.velocity.data(), particles.type.data(),
        seenAs_.data(), particles.nReal(), velocity_.data()
    );
    particles.copyToHalo(velocity_);
}

} // namespace gsph
