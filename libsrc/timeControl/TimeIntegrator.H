#pragma once
// A time integrator advances an SphSystem by one step from the rates at the
// start of the step. Schemes are chosen by name ('timeScheme' in
// system/sphSchemes, coefficients in '<name>Coeffs') through a selection
// table that each scheme joins in its own file.

#include "core/Dimension.H"
#include "core/RunTimeSelectionTable.H"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace gsph
{

class Dictionary;
class ParticleSet;
class SphSystem;
struct TimeDirectory;

//- Base of the time-integration schemes.
class TimeIntegrator
{
public:
    //- The selection table, built from the scheme's coefficient block.
    using Selector = RunTimeSelectionTable<TimeIntegrator, const Dictionary&>;

    //- Destroyed through a pointer to the base.
    virtual ~TimeIntegrator() = default;

    //- Build the scheme named by 'timeScheme' in system/sphSchemes (default predictorCorrector).
    static std::unique_ptr<TimeIntegrator> create(const Dictionary& sphSchemes);

    //- Name of the scheme.
    virtual std::string name() const = 0;

    //- Force evaluations per step.
    virtual int evaluationsPerStep() const = 0;

    //- Whether the scheme stays stable when an explicit viscous term sets the step.
    virtual bool stableUnderViscousLimit() const { return true; }

    //- Register any history the scheme carries between steps as extra particle
    //- fields; called once the system has registered the treatment's fields.
    virtual void initialise(ParticleSet& /*particles*/) {}

    //- The extra fields initialise registers of the scheme's own (not the
    //- history it keeps of the treatment's fields, which goes with them).
    virtual std::vector<std::string> ownFields() const { return {}; }

    //- Advance from t by dt; the system's rates must be those at t (after prepare and computeRates).
    virtual void step(SphSystem& system, scalar t, scalar dt) = 0;

    //- Scalars to write with a time directory so that a resumed run continues exactly.
    virtual std::map<std::string, scalar> state() const { return {}; }

    //- Resume from the state of the start time; historyFound says whether its history fields were read.
    virtual void restore(const TimeDirectory& /*start*/, bool /*historyFound*/) {}
};

} // namespace gsph
