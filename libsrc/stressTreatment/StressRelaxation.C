#include "stressTreatment/StressRelaxation.H"

#include "io/Dictionary.H"
#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "rheology/Rheology.H"

#include <cmath>
#include <limits>
#include <utility>

namespace gsph
{

namespace
{

const StressTreatment::Selector::Add<StressRelaxation> addStressRelaxation("stressRelaxation");

//- The (row, column) of each stored symmetric component.
const std::vector<std::pair<int, int>>& components()
{
    static const std::vector<std::pair<int, int>> result = []
    {
        std::vector<std::pair<int, int>> c;
        for (int a = 0; a < dim; ++a)
        {
            for (int b = a; b < dim; ++b) c.emplace_back(a, b);
        }
        return c;
    }();
    return result;
}

//- The stress tensor of particle i from the stored components starting at first.
Tensor gather(const std::vector<std::vector<scalar>>& extra, int first, size_t i)
{
    Tensor tau;
    int k = first;
    for (const auto& [a, b] : components())
    {
        tau(a, b) = tau(b, a) = extra[k++][i];
    }
    return tau;
}

//- Index of the first stress component among the extra fields.
int firstComponent(const ParticleSet& particles)
{
    const auto names = StressRelaxation::componentNames();
    for (size_t k = 0; k < particles.extraNames.size(); ++k)
    {
        if (particles.extraNames[k] == names.front()) return static_cast<int>(k);
    }
    throw FatalError("stressRelaxation: the particle set carries no stress fields");
}

} // namespace

std::vector<std::string> StressRelaxation::componentNames()
{
    const char axis[3] = {'X', 'Y', 'Z'};
    std::vector<std::string> names;
    for (const auto& [a, b] : components())
    {
        names.push_back(std::string("stress") + axis[a] + axis[b]);
    }
    return names;
}

StressRelaxation::StressRelaxation(const Dictionary& coeffs, const Rheology&, scalar rho0, scalar c0)
:
    G_(coeffs.getOrDefaultBounded<double>("shearModulusFraction", 0.5, 1e-6, 10.0)*rho0*c0*c0),
    compactFraction_(compactViscosityFraction(coeffs))
{
    coeffs.checkKeys({"shearModulusFraction", "compactViscosityFraction"});
}

void StressRelaxation::initialise(ParticleSet& particles) const
{
    // Each component is a tensor component along its two axes (a mirror image flips xy).
    const auto names = componentNames();
    const auto& comps = components();
    for (size_t k = 0; k < names.size(); ++k) particles.addExtra(names[k], {comps[k].first, comps[k].second});
}

void StressRelaxation::stress
(
    const ParticleSet& particles,
    const StressInputs& in,
    std::vector<Tensor>& tau
) const
{
    const int first = firstComponent(particles);
    forEachParticle(in.n, [&](size_t i) { tau[i] = gather(particles.extra, first, i); });
}

void StressRelaxation::advance
(
    ParticleSet& particles,
    const std::vector<std::vector<scalar>>& extraAtStart,
    const StressInputs& in,
    const Rheology& rheology,
    scalar dt
) const
{
    const int first = firstComponent(particles);
    const auto& comps = components();
    forEachParticle(in.n, [&](size_t i)
    {
        // Wall particles carry no stress: they present the material's.
        if (particles.type[i] != material) return;
        const Tensor tau0 = gather(extraAtStart, first, i);
        // The rates at the current stage: the velocity gradient's, and the
        // Jaumann rotation of the current stress (tau^n for a leap from
        // tau^{n-1}, the predicted stress in a corrector).
        const Tensor tau = gather(particles.extra, first, i);
        const Tensor& L = in.velocityGradient[i];
        const Tensor spin = 0.5*(L - L.transpose());
        const Tensor source =
            G_*deviatoricStrainRate(L) + spin*tau - tau*spin;

        // Exact integral of the Maxwell decay rate lambda = G/eta over dt.
        const scalar lambda = relaxationRate(in.viscosity[i]);
        const scalar x = lambda*dt;
        const scalar decay = std::exp(-x);
        const scalar weight = x > 1e-12 ? -std::expm1(-x)/lambda : dt;
        Tensor next = decay*tau0 + weight*source;

        if (rheology.frictional())
        {
            const scalar limit =
                rheology.friction(in.strainRate[i], in.pressure[i])*in.pressure[i];
            const scalar size = magnitude(next);
            if (size > limit) next *= limit/size;
        }

        int k = first;
        for (const auto& [a, b] : comps) particles.extra[k++][i] = next(a, b);
    });
}

void StressRelaxation::storeWallStress(ParticleSet& particles, const std::vector<Tensor>& tau) const
{
    const int first = firstComponent(particles);
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        if (particles.type[i] != boundary) continue;
        int k = first;
        for (const auto& [a, b] : components()) particles.extra[k++][i] = tau[i](a, b);
    }
}

scalar StressRelaxation::relaxationRate(scalar eta) const
{
    return eta > 0 ? G_/eta : std::numeric_limits<scalar>::infinity();
}

scalar StressRelaxation::viscousTimeStep
(
    const ParticleSet& /*particles*/,
    const StressInputs& /*in*/,
    scalar /*h*/
) const
{
    return std::numeric_limits<scalar>::infinity();
}

} // namespace gsph
