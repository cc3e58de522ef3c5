#include "sph/PressurePass.H"

#include "boundaries/WallBoundary.H"
#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

namespace gsph
{

PressurePass::PressurePass(const TaitEquationOfState& eos, bool extrapolateWalls)
:
    eos_(eos),
    extrapolateWalls_(extrapolateWalls)
{}

void PressurePass::compute(ParticleSet& particles, const WallBoundary& walls)
{
    const size_t n = particles.size();
    pressure_.resize(n);
    soundSpeed_.resize(n);
    pOverRho2_.resize(n);
    volume_.resize(n);
    // Extrapolated walls get all four from the material, just after.
    const int* type = particles.type.data();
    forEachParticle(n, [&](size_t i)
    {
        if (extrapolateWalls_ && type[i] == boundary) return;
        const scalar rho = particles.density[i];
        pressure_[i] = eos_.pressure(rho);
        soundSpeed_[i] = eos_.soundSpeed(rho);
        pOverRho2_[i] = pressure_[i]/(rho*rho);
        volume_[i] = particles.mass[i]/rho;
    });
    if (extrapolateWalls_) extrapolateWalls(particles, walls);
}

void PressurePass::extrapolateWalls(ParticleSet& particles, const WallBoundary& walls)
{
    const size_t nReal = particles.nReal();
    const int* type = particles.type.data();
    walls.pressure
    (
        particles.position.data(), type, particles.density.data(), pressure_.data(), nReal,
        pressure_.data()
    );
    forEachParticle(nReal, [&](size_t i)
    {
        if (type[i] != boundary) return;
        const scalar r = eos_.density(pressure_[i]);
        particles.density[i] = r;
        soundSpeed_[i] = eos_.soundSpeed(r);
        pOverRho2_[i] = pressure_[i]/(r*r);
        volume_[i] = particles.mass[i]/r;
    });
    for (auto* field : {&particles.density, &pressure_, &soundSpeed_, &pOverRho2_, &volume_})
    {
        particles.copyToHalo(*field, true);
    }
}

} // namespace gsph
