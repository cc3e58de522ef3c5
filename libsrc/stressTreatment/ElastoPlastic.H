#pragma once
// The carried stress of stressRelaxation without its Maxwell relaxation: an
// elastic solid of shear modulus G up to the yield surface |tau| = mu(I) p,
// onto which a trial stress beyond it is returned radially (an elastic -
// perfectly plastic solid whose yield stress follows the mu(I) law, as in the
// elasto-viscoplastic mu(I) model of Dunatunga & Kamrin 2015). Below yield
// the stress does not relax at all, so the particle noise in the strain rate
// cannot make a deposit at rest creep; where the material flows, the stress
// sits on the yield surface, mu(I) p along the strain rate, as with
// stressRelaxation. Needs a frictional rheology.

#include "stressTreatment/StressRelaxation.H"

namespace gsph
{

//- dtau/dt = G gammaDot' + W tau - tau W, |tau| <= mu(I) p (radial return).
class ElastoPlastic : public StressRelaxation
{
public:
    //- Read shearModulusFraction and compactViscosityFraction, as stressRelaxation.
    ElastoPlastic(const Dictionary& coeffs, const Rheology& rheology, scalar rho0, scalar c0);

    //- Name of the treatment.
    std::string name() const override { return "elastoPlastic"; }

    //- The yield surface comes from the rheology's mu(I) p.
    bool needsFrictionalRheology() const override { return true; }

protected:
    //- No relaxation below yield: the plastic limit alone bounds the stress.
    scalar relaxationRate(scalar /*eta*/) const override { return 0; }
};

} // namespace gsph
