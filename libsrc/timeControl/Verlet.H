#pragma once
// The Verlet scheme of Monaghan (1989) as DualSPHysics uses it: one force
// evaluation a step,
//   x^{n+1} = x^n + dt v^n + dt^2/2 F^n,
//   v^{n+1} = v^{n-1} + 2 dt F^n,  rho^{n+1} = rho^{n-1} + 2 dt D^n,
// and every eulerInterval steps an Euler step (v^{n+1} = v^n + dt F^n,
// rho^{n+1} = rho^n + dt D^n) that couples the even and odd sequences again.
// A stress treatment's carried state (the stress of stressRelaxation and
// elastoPlastic) leaps the same way, tau^{n+1} from tau^{n-1} over 2 dt with
// the rate at n (the velocity gradient and the Jaumann rotation of tau^n): a
// stress stepped by Euler from tau^n beside the leaping velocity feeds the
// leapfrog's odd-even mode, which an undamped elastic stress lets grow.
// The level n-1 is carried as extra particle fields (velocity0X, ...,
// density0, stressXX0, ...), so it follows reordering and is written with
// each time, and a resumed run continues exactly.

#include "timeControl/TimeIntegrator.H"

#include <string>
#include <vector>

namespace gsph
{

//- One-evaluation leapfrog-type scheme with periodic Euler steps.
class Verlet : public TimeIntegrator
{
public:
    //- Construct from the coefficient block (eulerInterval, default 40 as in DualSPHysics).
    explicit Verlet(const Dictionary& coeffs);

    //- Name of the scheme.
    std::string name() const override { return "verlet"; }

    //- Force evaluations per step.
    int evaluationsPerStep() const override { return 1; }

    //- No: the leapfrog (v^{n+1} = v^{n-1} + 2 dt F^n) amplifies diffusion modes.
    bool stableUnderViscousLimit() const override { return false; }

    //- Register the fields of level n-1; the extra fields already present (the
    //- treatment's state, registered when the system was built) leap too.
    void initialise(ParticleSet& particles) override;

    //- Level n-1 of velocity and density (historyNames).
    std::vector<std::string> ownFields() const override { return historyNames(); }

    //- Advance from t by dt; the system's rates must be those at t.
    void step(SphSystem& system, scalar t, scalar dt) override;

    //- The steps taken since the last Euler step.
    std::map<std::string, scalar> state() const override;

    //- Resume the Euler cycle; without history the next step is an Euler step.
    void restore(const TimeDirectory& start, bool historyFound) override;

    //- Names of the extra fields holding level n-1 of velocity and density (velocity components, then density).
    static std::vector<std::string> historyNames();

    //- Name of the extra field holding level n-1 of the carried field called name.
    static std::string historyName(const std::string& name) { return name + "0"; }

private:
    //- Steps between Euler steps.
    int eulerInterval_;
    //- Indices of the history fields among the extra fields (velocity components, then density).
    std::vector<int> history_;
    //- Steps since the last Euler step (0: the next step is one).
    int sinceEuler_ = 0;
    //- Indices of the carried extra fields (the treatment's state) that leap with the velocity.
    std::vector<int> carried_;
    //- Indices of their level n-1 fields, in the same order.
    std::vector<int> carriedHistory_;
    //- The level each carried field leaps from (n on an Euler step, else n-1), at its own index.
    std::vector<std::vector<scalar>> leapStart_;
};

} // namespace gsph
