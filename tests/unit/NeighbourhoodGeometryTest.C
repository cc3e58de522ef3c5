// Unit tests of the neighbourhood geometry pass (NeighbourhoodGeometry): on a
// lattice block the corrected velocity gradient of a linear velocity field
// is exact wherever the correction applies (Bonet & Lok 1999), the interior
// corrections are close to the identity and to 1, truncated neighbourhoods
// keep the plain kernel, and nothing depends on the number of threads.

#include "LatticeBlock.H"
#include "kernels/Kernel.H"
#include "kernels/KernelTable.H"
#include "neighbours/Halo.H"
#include "neighbours/NeighbourSearch.H"
#include "particles/ParticleSet.H"
#include "sph/NeighbourhoodGeometry.H"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace neighbourhoodGeometryTest
{

namespace
{

using gsph::dim;
using gsph::scalar;
using gsph::Tensor;
using gsph::Vector;

//- A lattice block of 10 sites a side, spacing dx, its lists built, and v = A x on it.
class Block
{
public:
    Block()
    :
        kernel_(gsph::Kernel::create("wendlandC2", "NeighbourhoodGeometryTest")),
        table_(*kernel_, h_),
        search_(table_.radius(), 0.1),
        particles_(gsph::test::latticeBlock(10, dx_, 1000))
    {
        search_.rebuild(particles_, gsph::Halo(), nullptr);
        for (int a = 0; a < dim; ++a)
            for (int b = 0; b < dim; ++b) A_(a, b) = 0.3*(a + 1) - 0.7*b + 0.1*a*b;
        velocity_.resize(particles_.size());
        for (size_t i = 0; i < particles_.size(); ++i) velocity_[i] = A_*particles_.position[i];
        volume_.assign(particles_.size(), std::pow(dx_, dim));
    }

    //- Run the pass.
    void compute(gsph::NeighbourhoodGeometry& g)
    {
        g.compute(search_, table_, particles_, volume_.data(), velocity_.data(), h_, true, true);
    }

    //- Lattice spacing and smoothing length.
    const scalar dx_ = 0.01, h_ = 1.3*0.01;
    //- The kernel and its table.
    std::unique_ptr<gsph::Kernel> kernel_;
    gsph::KernelTable table_;
    //- The search.
    gsph::NeighbourSearch search_;
    //- The lattice, in the search's order.
    gsph::ParticleSet particles_;
    //- The linear velocity field's matrix.
    Tensor A_;
    //- Velocities and volumes.
    std::vector<Vector> velocity_;
    std::vector<scalar> volume_;
};

} // namespace

// Where the correction applies, the corrected gradient L M^-1 is A to round-off; the interior is
// nearly complete (M^-1 within 5 % of the identity, the Laplacian factor
// within 5 % of 1); the corners are truncated and keep the plain kernel.
TEST(NeighbourhoodGeometry, LinearVelocityGradientIsExactWhereCorrected)
{
    Block b;
    gsph::NeighbourhoodGeometry g;
    b.compute(g);
    const auto& L = g.velocityGradient();
    const auto& C = g.gradientCorrection();
    const auto& K = g.laplacianCorrection();
    ASSERT_EQ(L.size(), b.particles_.nReal());
    int corrected = 0, interior = 0, plain = 0;
    for (size_t i = 0; i < b.particles_.nReal(); ++i)
    {
        const Vector& x = b.particles_.position[i];
        bool inside = true, corner = true;
        for (int d = 0; d < dim; ++d)
        {
            const bool far = x[d] > b.table_.radius() && x[d] < 10*b.dx_ - b.table_.radius();
            inside = inside && far;
            corner = corner && (x[d] < b.dx_ || x[d] > 9*b.dx_);
        }
        if (!C[i].isIdentity(0))
        {
            ++corrected;
            EXPECT_LT((L[i] - b.A_).norm(), 1e-10*b.A_.norm()) << "site " << i;
        }
        if (inside)
        {
            ++interior;
            EXPECT_LT((C[i] - Tensor::Identity()).norm(), 0.05) << "site " << i;
            EXPECT_NEAR(K[i], 1, 0.05) << "site " << i;
        }
        if (corner)
        {
            ++plain;
            EXPECT_TRUE(C[i].isIdentity(0)) << "corner site " << i << " is truncated";
        }
    }
    EXPECT_GT(interior, 0);
    EXPECT_GT(corrected, interior);
    EXPECT_GT(plain, 0);
}

// The same bits on one thread and on two.
TEST(NeighbourhoodGeometry, IndependentOfThreads)
{
    Block b;
    for (size_t i = 0; i < b.velocity_.size(); ++i) b.velocity_[i][0] += 0.01*std::sin(31.0*i);
    gsph::NeighbourhoodGeometry one, two;
    const int before = omp_get_max_threads();
    omp_set_num_threads(1);
    b.compute(one);
    omp_set_num_threads(2);
    b.compute(two);
    omp_set_num_threads(before);
    EXPECT_EQ(one.velocityGradient(), two.velocityGradient());
    EXPECT_EQ(one.gradientCorrection(), two.gradientCorrection());
    EXPECT_EQ(one.laplacianCorrection(), two.laplacianCorrection());
}

} // namespace neighbourhoodGeometryTest
