#include "stressTreatment/ElastoPlastic.H"

namespace gsph
{

namespace
{

const StressTreatment::Selector::Add<ElastoPlastic> addElastoPlastic("elastoPlastic");

} // namespace

ElastoPlastic::ElastoPlastic(const Dictionary& coeffs, const Rheology& rheology, scalar rho0, scalar c0)
:
    StressRelaxation(coeffs, rheology, rho0, c0)
{}

} // namespace gsph
