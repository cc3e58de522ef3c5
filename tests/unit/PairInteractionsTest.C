// The pair terms the neighbour loops call (PairInteractions.H): each against
// its formula on a pair whose numbers can be worked by hand, and against the
// symmetries the loops rely on (antisymmetric forces, symmetric sums).

#include "sph/PairInteractions.H"

#include <gtest/gtest.h>

#include <cmath>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace pairInteractionsTest
{

using namespace gsph;

//- A vector along the first axis.
Vector alongX(scalar a)
{
    Vector v = Vector::Zero();
    v[0] = a;
    return v;
}

TEST(PairInteractions, PressureAndContinuityOfAPairAlongX)
{
    const Vector gradW = alongX(-2.0);
    // -m_j (P_i/rho_i^2 + P_j/rho_j^2) gradW and m_j v_ij . gradW.
    EXPECT_DOUBLE_EQ(pair::pressure(3.0, 0.5, 0.25, gradW)[0], 4.5);
    EXPECT_DOUBLE_EQ(pair::continuity(3.0, alongX(1.0), gradW), -6.0);
}

TEST(PairInteractions, HarmonicViscositySumIsLedByTheSmallerViscosity)
{
    EXPECT_DOUBLE_EQ(pair::harmonicViscositySum(2.0, 2.0), 4.0);
    EXPECT_DOUBLE_EQ(pair::harmonicViscositySum(0.0, 5.0), 0.0);
    EXPECT_DOUBLE_EQ(pair::harmonicViscositySum(0.0, 0.0), 0.0);
    // 4 ab/(a + b) lies between 2 min and 4 min, whatever the larger one.
    EXPECT_DOUBLE_EQ(pair::harmonicViscositySum(1.0, 3.0), 3.0);
    EXPECT_LT(pair::harmonicViscositySum(1.0, 1e6), 4.0);
    EXPECT_DOUBLE_EQ(pair::harmonicViscositySum(1.0, 3.0), pair::harmonicViscositySum(3.0, 1.0));
}

TEST(PairInteractions, ViscousSignalOfEq22IsTheApproachRateOverTheRegularisedDistance)
{
    const scalar h = 0.1, r = 0.05;
    const scalar inverseR2 = 1/(r*r + 0.01*h*h);
    EXPECT_NEAR(pair::viscousSignal(h, alongX(-2.0), alongX(r), inverseR2), h*2.0*r/(r*r + 0.01*h*h), 1e-14);
    // Receding or approaching, the same magnitude.
    EXPECT_DOUBLE_EQ(pair::viscousSignal(h, alongX(2.0), alongX(r), inverseR2),
                     pair::viscousSignal(h, alongX(-2.0), alongX(r), inverseR2));
}

TEST(PairInteractions, CorrectedGradientIsTheMeanCorrectionApplied)
{
    const Vector gradW = Vector::Constant(1.5);
    EXPECT_TRUE(pair::correctedGradient(Tensor::Identity(), Tensor::Identity(), gradW).isApprox(gradW));
    EXPECT_TRUE(pair::correctedGradient(2*Tensor::Identity(), Tensor::Zero(), gradW).isApprox(gradW));
    EXPECT_TRUE(pair::correctedGradient(3*Tensor::Identity(), Tensor::Identity(), gradW).isApprox(2*gradW));
}

TEST(PairInteractions, MomentMatrixAndLaplacianMomentOfOnePair)
{
    // F < 0 for a kernel decreasing with r: each pair adds -V F r (x) r, positive along r.
    const scalar F = -4.0, volume = 0.5;
    const Vector rij = alongX(0.2);
    Tensor M = Tensor::Zero();
    pair::addMomentMatrix(M, volume, F*rij, rij);
    EXPECT_DOUBLE_EQ(M(0, 0), 0.08);
    EXPECT_DOUBLE_EQ(M(dim - 1, dim - 1), 0.0);
    // -4 0.04^2/(0.04 + 1e-4), worked by hand: -0.0064/0.0401.
    EXPECT_NEAR(pair::laplacianMoment(F, 0.04, 1e-4), -0.15960099750623441, 1e-15);
}

} // namespace pairInteractionsTest
