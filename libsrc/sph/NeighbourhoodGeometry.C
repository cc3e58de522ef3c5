#include "sph/NeighbourhoodGeometry.H"

#include "neighbours/NeighbourLoop.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "sph/PairInteractions.H"

#include <Eigen/LU>

namespace gsph
{

namespace
{
//- Smallest det M of a neighbourhood complete enough for the gradient correction.
constexpr scalar minCompleteness = 0.5;
//- Largest Laplacian correction applied (beyond it the neighbourhood is truncated).
constexpr scalar maxLaplacianCorrection = 1.2;
}

void NeighbourhoodGeometry::compute
(
    const NeighbourSearch& search,
    const KernelTable& table,
    ParticleSet& particles,
    const scalar* volume,
    const Vector* velocity,
    scalar h,
    bool laplacian,
    bool gradient
)
{
    const size_t nReal = particles.nReal();
    const size_t n = particles.size();
    const Vector* x = particles.position.data();
    const int* type = particles.type.data();
    const scalar radius2 = table.radiusSquared();
    const NeighbourList& neighbours = search.list();
    // By pointer: the pair function captures by value, and a copied table would allocate.
    const KernelTable* kernel = &table;
    const scalar eta2 = 0.01*h*h;
    if (gradient) velocityGradient_.assign(nReal, Tensor::Zero());
    Tensor* L = velocityGradient_.data();
    gradientCorrection_.resize(n);
    laplacianCorrection_.resize(n);
    momentMatrix_.assign(nReal, Tensor::Zero());
    laplacianSum_.assign(nReal, 0);
    Tensor* M = momentMatrix_.data();
    scalar* S = laplacianSum_.data();
    // Both sums are symmetric in the pair.
    forEachParticleBySlices(search.slices(), [&](size_t i)
    {
        Tensor Mi = Tensor::Zero();
        Tensor Li = Tensor::Zero();
        scalar Si = 0;
        const Vector vi = velocity[i];
        forEachPair(neighbours, x, radius2, i, [=, &Mi, &Li, &Si](int j, const Vector& rij, scalar r2)
        {
            const bool real = static_cast<size_t>(j) < nReal;
            const scalar F = kernel->gradientFactor(r2);
            const Vector Frij = F*rij;
            pair::addMomentMatrix(Mi, volume[j], Frij, rij);
            if (real) pair::addMomentMatrix(M[j], volume[i], Frij, rij);
            if (gradient)
            {
                const Vector vij = vi - velocity[j];
                pair::addVelocityGradient(Li, volume[j], vij, Frij);
                if (real) pair::addVelocityGradient(L[j], volume[i], vij, Frij);
            }
            if (laplacian)
            {
                const scalar term = pair::laplacianMoment(F, r2, eta2);
                Si += volume[j]*term;
                if (real) S[j] += volume[i]*term;
            }
        });
        M[i] += Mi;
        if (gradient) L[i] += Li;
        S[i] += Si;
    });
    forEachParticle(nReal, [&](size_t i)
    {
        gradientCorrection_[i] = M[i].determinant() > minCompleteness
            ? Tensor(M[i].inverse()) : Tensor(Tensor::Identity());
        const scalar kappa = S[i] < 0 ? -dim/S[i] : 1;
        laplacianCorrection_[i] = kappa > 1/maxLaplacianCorrection && kappa < maxLaplacianCorrection ? kappa : 1;
        // Walls have no velocity gradient of their own: they present the material's stress.
        if (gradient)
        {
            L[i] = type[i] == material ? Tensor(L[i]*gradientCorrection_[i]) : Tensor(Tensor::Zero());
        }
    });
    particles.copyToHalo(gradientCorrection_);
    particles.copyToHalo(laplacianCorrection_);
}

} // namespace gsph
