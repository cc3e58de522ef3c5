#pragma once
// How the viscous stress of a stiff rheology enters an explicit scheme: the
// regularised eta of eq 16 is enormous in static zones, so it is either capped
// (with the matching viscous step limit) or relaxed as a state variable.
// Selected by name in constant/rheologyProperties (`stressTreatment name;`).

#include "core/Dimension.H"
#include "core/RunTimeSelectionTable.H"
#include "stressTreatment/StressInputs.H"

#include <memory>
#include <string>
#include <vector>

namespace gsph
{

class Dictionary;
class ParticleSet;
class Rheology;

//- Turns the rheology's viscosity into the stress the momentum equation uses.
class StressTreatment
{
public:
    //- The selection table, built from the coefficient block, the rheology, rho0 and c0.
    using Selector = RunTimeSelectionTable<StressTreatment, const Dictionary&, const Rheology&, scalar, scalar>;

    //- Destroyed through a pointer to the base.
    virtual ~StressTreatment() = default;

    //- Build the treatment named by 'stressTreatment' in dict (default for non-frictional rheologies: viscosityCap without a cap).
    static std::unique_ptr<StressTreatment> create
    (
        const Dictionary& dict,
        const Rheology& rheology,
        scalar rho0,
        scalar c0
    );

    //- Name of the treatment.
    virtual std::string name() const = 0;

    //- Register any state the treatment carries as extra particle fields.
    virtual void initialise(ParticleSet& /*particles*/) const {}

    //- The deviatoric stress tau_i for the momentum equation at the current stage.
    virtual void stress
    (
        const ParticleSet& particles,
        const StressInputs& in,
        std::vector<Tensor>& tau
    ) const = 0;

    //- Advance the material particles' carried state from its value at the start of the step over dt.
    virtual void advance
    (
        ParticleSet& /*particles*/,
        const std::vector<std::vector<scalar>>& /*extraAtStart*/,
        const StressInputs& /*in*/,
        const Rheology& /*rheology*/,
        scalar /*dt*/
    ) const {}

    //- Keep the stress tau[w] that each real wall particle w presents to the material in
    //- its carried state, so that it is written (treatments without state keep nothing).
    virtual void storeWallStress(ParticleSet& /*particles*/, const std::vector<Tensor>& /*tau*/) const {}

    //- Largest stable step of the viscous term for smoothing length h.
    virtual scalar viscousTimeStep(const ParticleSet& particles, const StressInputs& in, scalar h) const = 0;

    //- Viscosity of the stress's part eta_c L that goes through the compact
    //- operator, for rheology viscosity eta (rhoC0h = rho0 c0 h scales its bound).
    virtual scalar compactViscosity(scalar eta, scalar rhoC0h) const = 0;

    //- True if the stress stays finite where the rheology's viscosity is infinite.
    virtual bool boundsViscosity() const = 0;

    //- True if the treatment needs the yield stress mu p of a frictional rheology.
    virtual bool needsFrictionalRheology() const { return false; }

    //- Extra squared wave speed the treatment adds to the sound speed (e.g. shear waves).
    virtual scalar extraWaveSpeedSquared(scalar /*rho*/) const { return 0; }

    //- The bound of the compact part, in units of rho0 c0 h: coeffs' compactViscosityFraction
    //- (default 0.02, between 0 and 0.2).
    static scalar compactViscosityFraction(const Dictionary& coeffs);

    //- Deviatoric part of the strain-rate tensor gammaDot = L + L^T (eq 13).
    static Tensor deviatoricStrainRate(const Tensor& L);

    //- Magnitude sqrt(1/2 A:A) of a tensor (eq 14).
    static scalar magnitude(const Tensor& A) { return std::sqrt(0.5*A.squaredNorm()); }
};

} // namespace gsph
