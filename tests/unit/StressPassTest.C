// The stress pass (gsph::StressPass) on a lattice block of material in simple
// shear v_x = gammaDot y under a uniform pressure, with the mu(I) rheology of
// the study's glass beads and the viscosityCap treatment without a cap: where
// the velocity gradient is exact (the corrected neighbourhoods), each
// particle's strain rate is gammaDot, its friction coefficient is the mu(I)
// law's at I = d gammaDot / sqrt(p / rho_s) (Jop, Forterre & Pouliquen 2006),
// and the stress the force pass gets back (rho^2 tau/rho^2 + eta_c L) has the
// magnitude mu(I) p of a frictional flow; under tension the granular pressure
// is zero and so is the stress; nothing depends on the number of threads.

#include "LatticeBlock.H"
#include "boundaries/WallBoundary.H"
#include "io/Dictionary.H"
#include "kernels/Kernel.H"
#include "kernels/KernelTable.H"
#include "neighbours/Halo.H"
#include "neighbours/NeighbourSearch.H"
#include "particles/ParticleSet.H"
#include "rheology/Rheology.H"
#include "sph/NeighbourhoodGeometry.H"
#include "sph/StressPass.H"
#include "stressTreatment/StressTreatment.H"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace stressPassTest
{

namespace
{

using gsph::dim;
using gsph::scalar;
using gsph::Tensor;
using gsph::Vector;

constexpr scalar rho0 = 1550;
constexpr scalar c0 = 20;
constexpr scalar shearRate = 10;    // 1/s
constexpr scalar pressure = 1000;   // Pa
constexpr int side = 10;            // lattice sites a side
// The glass beads of Lajeunesse et al. (2005) as in the study (method.md).
constexpr scalar d = 1.15e-3, rhoS = 2500, I0 = 0.279, thetaS = 20.9, theta2 = 32.76;

const std::string rheologyText =
    "rheology muIRegularised;\n"
    "muIRegularisedCoeffs { d 1.15e-3; rhoS 2500; phi 0.62; I0 0.279; thetaS 20.9; theta2 32.76;"
    " alphaR 1e-6; inertialNumberDensity grain; }\n"
    "stressTreatment viscosityCap;\nviscosityCapCoeffs { }\n";

//- A lattice block of 10 sites a side in simple shear, its lists and neighbourhoods built,
//- under a uniform pressure but for one particle under tension.
class ShearedBlock
{
public:
    ShearedBlock()
    :
        kernel_(gsph::Kernel::create("wendlandC2", "StressPassTest")),
        table_(*kernel_, h_),
        search_(table_.radius(), 0.1),
        walls_(table_, Vector::Zero()),
        dict_(gsph::Dictionary::readString(rheologyText, "constant/rheologyProperties")),
        rheology_(gsph::Rheology::create(dict_)),
        particles_(gsph::test::latticeBlock(side, dx_, rho0))
    {
        search_.rebuild(particles_, gsph::Halo(), nullptr);
        for (size_t i = 0; i < particles_.size(); ++i)
        {
            particles_.velocity[i] = Vector::Zero();
            particles_.velocity[i][0] = shearRate*particles_.position[i][1];
        }
        // The particle nearest the centre is under tension.
        for (size_t i = 0; i < particles_.size(); ++i)
        {
            const Vector centre = Vector::Constant(0.5*side*dx_);
            if ((particles_.position[i] - centre).norm() < (particles_.position[tension_] - centre).norm())
            {
                tension_ = i;
            }
        }
        pressure_.assign(particles_.size(), pressure);
        pressure_[tension_] = -50;
        const std::vector<scalar> volume(particles_.size(), std::pow(dx_, dim));
        geometry_.compute(search_, table_, particles_, volume.data(), particles_.velocity.data(), h_, true, true);
    }

    //- A stress pass of the block's rheology, computed on the given number of threads.
    std::unique_ptr<gsph::StressPass> computed(int threads)
    {
        auto pass = std::make_unique<gsph::StressPass>
        (
            *rheology_, gsph::StressTreatment::create(dict_, *rheology_, rho0, c0), rho0*c0*h_, particles_
        );
        const int before = omp_get_max_threads();
        omp_set_num_threads(threads);
        pass->compute(particles_, pressure_, geometry_, walls_);
        omp_set_num_threads(before);
        return pass;
    }

    //- True where the corrected velocity gradient is the exact one (an untruncated neighbourhood).
    bool exact(size_t i) const { return !geometry_.gradientCorrection()[i].isIdentity(0); }

    //- Lattice spacing and smoothing length.
    const scalar dx_ = 0.005, h_ = 1.3*0.005;
    //- The particle under tension.
    size_t tension_ = 0;
    //- The kernel and its table.
    std::unique_ptr<gsph::Kernel> kernel_;
    gsph::KernelTable table_;
    //- The search.
    gsph::NeighbourSearch search_;
    //- No walls.
    gsph::WallBoundary walls_;
    //- The rheologyProperties text and its rheology.
    gsph::Dictionary dict_;
    std::unique_ptr<gsph::Rheology> rheology_;
    //- The lattice, in the search's order, its pressures and neighbourhoods.
    gsph::ParticleSet particles_;
    std::vector<scalar> pressure_;
    gsph::NeighbourhoodGeometry geometry_;
};

//- The mu(I) law: mu_s + (mu_2 - mu_s)/(I0/I + 1).
scalar muOfI(scalar I)
{
    const scalar muS = std::tan(thetaS*M_PI/180), mu2 = std::tan(theta2*M_PI/180);
    return muS + (mu2 - muS)/(I0/I + 1);
}

} // namespace

// Strain rate gammaDot, the law's mu(I), and a stress of magnitude mu(I) p on
// every exactly sheared particle; none under tension.
TEST(StressPass, SimpleShearGivesTheFrictionalStressOfTheLaw)
{
    ShearedBlock b;
    const auto pass = b.computed(2);
    const size_t n = b.particles_.nReal();
    gsph::FieldData fields;
    pass->addFields(fields, n);
    const auto& rate = fields.scalars.at("strainRate");
    const auto& mu = fields.scalars.at("friction");
    const scalar I = d*shearRate/std::sqrt(pressure/rhoS);
    int checked = 0;
    for (size_t i = 0; i < n; ++i)
    {
        const Tensor& L = b.geometry_.velocityGradient()[i];
        const scalar rho = b.particles_.density[i];
        const Tensor tau = rho*rho*pass->tauOverRho2()[i] + pass->compactViscosity()[i]*L;
        if (i == b.tension_)
        {
            EXPECT_EQ(pass->compactViscosity()[i], 0);
            EXPECT_EQ(tau.norm(), 0);
            continue;
        }
        if (!b.exact(i)) continue;
        ++checked;
        EXPECT_NEAR(rate[i], shearRate, 1e-9*shearRate) << "particle " << i;
        EXPECT_NEAR(mu[i], muOfI(I), 1e-9) << "particle " << i;
        EXPECT_NEAR(gsph::StressTreatment::magnitude(tau), muOfI(I)*pressure, 1e-6*pressure)
            << "particle " << i;
        // The shear stress has the sense of the shear.
        EXPECT_GT(tau(0, 1), 0) << "particle " << i;
    }
    EXPECT_TRUE(b.exact(b.tension_));
    EXPECT_GT(checked, 10);
}

// The same bits on one thread and on two.
TEST(StressPass, IndependentOfThreads)
{
    ShearedBlock b;
    const auto one = b.computed(1);
    const auto two = b.computed(2);
    const size_t n = b.particles_.size();
    for (size_t i = 0; i < n; ++i)
    {
        EXPECT_EQ(one->tauOverRho2()[i], two->tauOverRho2()[i]) << "particle " << i;
        EXPECT_EQ(one->compactViscosity()[i], two->compactViscosity()[i]) << "particle " << i;
    }
}

} // namespace stressPassTest
