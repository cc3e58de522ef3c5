#pragma once
// The predictor-corrector integrator of Monaghan (1994) used by SPHysics
// (method.md eqs 17-19): a half step with the rates at t^n, the rates at the
// half step, and phi^{n+1} = 2 phi^{n+1/2} - phi^n. Two force evaluations a
// step, no history: the default scheme, as in the study.

#include "timeControl/TimeIntegrator.H"

#include <vector>

namespace gsph
{

//- Advances an SphSystem by one step; keeps its scratch between steps.
class PredictorCorrector : public TimeIntegrator
{
public:
    //- Construct with default settings.
    PredictorCorrector() = default;

    //- Construct from the (empty) coefficient block.
    explicit PredictorCorrector(const Dictionary& coeffs);

    //- Name of the scheme.
    std::string name() const override { return "predictorCorrector"; }

    //- Force evaluations per step.
    int evaluationsPerStep() const override { return 2; }

    //- Advance from t by dt; the system's rates must be those at t (after prepare and computeRates).
    void step(SphSystem& system, scalar t, scalar dt) override;

private:
    //- Positions at t^n.
    std::vector<Vector> x0_;
    //- Velocities at t^n.
    std::vector<Vector> v0_;
    //- Densities at t^n.
    std::vector<scalar> rho0_;
    //- Extra state at t^n.
    std::vector<std::vector<scalar>> extra0_;
};

} // namespace gsph
