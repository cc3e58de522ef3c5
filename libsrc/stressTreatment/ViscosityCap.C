#include "stressTreatment/ViscosityCap.H"

#include "io/Dictionary.H"
#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleSet.H"
#include "rheology/Rheology.H"

#include <limits>

namespace gsph
{

namespace
{
const StressTreatment::Selector::Add<ViscosityCap> addViscosityCap("viscosityCap");
}

ViscosityCap::ViscosityCap(const Dictionary& coeffs, const Rheology& rheology, scalar /*rho0*/, scalar /*c0*/)
:
    etaMax_
    (
        coeffs.found("etaMax")
      ? coeffs.getBounded<double>("etaMax", 1e-12, 1e300)
      : std::numeric_limits<double>::infinity()
    ),
    viscousNumber_(coeffs.getOrDefaultBounded<double>("viscousNumber", 0.125, 1e-6, 0.5)),
    compactFraction_
    (
        rheology.frictional() || coeffs.found("compactViscosityFraction")
      ? compactViscosityFraction(coeffs)
      : std::numeric_limits<double>::infinity()
    )
{
    coeffs.checkKeys({"etaMax", "viscousNumber", "compactViscosityFraction"});
}

void ViscosityCap::stress
(
    const ParticleSet& /*particles*/,
    const StressInputs& in,
    std::vector<Tensor>& tau
) const
{
    forEachParticle(in.n, [&](size_t i)
    {
        tau[i] = std::min(in.viscosity[i], etaMax_)*deviatoricStrainRate(in.velocityGradient[i]);
    });
}

scalar ViscosityCap::viscousTimeStep
(
    const ParticleSet& particles,
    const StressInputs& in,
    scalar h
) const
{
    scalar maxNu = 0;
    for (size_t i = 0; i < in.n; ++i)
    {
        maxNu = std::max(maxNu, std::min(in.viscosity[i], etaMax_)/particles.density[i]);
    }
    if (!(maxNu > 0)) return std::numeric_limits<scalar>::infinity();
    return viscousNumber_*h*h/maxNu;
}

} // namespace gsph
