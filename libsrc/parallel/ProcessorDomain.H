#pragma once
// This rank's part of a decomposed run: the decomposition (system/
// decomposeParDict's method, the cuts of the time it started from), the
// migration of particles that crossed a cut, and the rebalancing of the
// cuts when particles crowd into some subdomains (a collapse moves its mass).
// Both happen at neighbour-list rebuilds, on every rank together.

#include "parallel/Decomposition.H"
#include "parallel/DecompositionMethod.H"
#include "parallel/ParticleWeights.H"

#include <memory>

namespace gsph
{

class Dictionary;
class ParticleSet;

//- The decomposition of a parallel run and the moves that keep it owned and balanced.
class ProcessorDomain
{
public:
    //- From system/decomposeParDict and the start time's cuts.
    ProcessorDomain(const Dictionary& decomposeParDict, Decomposition decomposition);

    //- The current cuts.
    const Decomposition& decomposition() const { return decomposition_; }

    //- Rebalance if the imbalance exceeds maxImbalance, then send every real
    //- particle to the rank owning its position (collective).
    void distribute(ParticleSet& particles);

    //- Largest rank's load (ParticleWeights) over the mean, at the last distribute (before any rebalance).
    double imbalance() const { return imbalance_; }

    //- The imbalance right after the last rebalance (0 if none yet).
    double imbalanceAfterRebalance() const { return imbalanceAfter_; }

    //- Number of rebalances so far.
    long rebalances() const { return rebalances_; }

    //- Particles sent to other ranks so far.
    long migrated() const { return migrated_; }

    //- The key maxImbalance of decomposeParDict (default 1.2): 0, or above 1.
    static double readMaxImbalance(const Dictionary& decomposeParDict);

    //- Imbalance (largest over the mean) of the per-rank loads.
    static double imbalanceOf(const std::vector<double>& loads);

    //- Send every real particle to the rank decomposition gives it (collective).
    static long migrate(ParticleSet& particles, const Decomposition& decomposition);

private:
    //- The method that recuts on a rebalance.
    std::unique_ptr<DecompositionMethod> method_;
    //- The particles' weights.
    ParticleWeights weights_;
    //- The cuts.
    Decomposition decomposition_;
    //- Imbalance beyond which the cuts are rebuilt (0: never).
    double maxImbalance_ = 0;
    //- Last measured imbalance.
    double imbalance_ = 1;
    //- Imbalance after the last rebalance.
    double imbalanceAfter_ = 0;
    //- Rebalances so far.
    long rebalances_ = 0;
    //- Particles migrated so far.
    long migrated_ = 0;
};

} // namespace gsph
