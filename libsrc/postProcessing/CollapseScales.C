#include "postProcessing/CollapseScales.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"

#include <cmath>
#include <limits>

namespace gsph
{

CollapseScales::CollapseScales(scalar h0, scalar l0, scalar gravity)
:
    h0_(h0),
    l0_(l0),
    gravity_(gravity)
{
    if (!(h0_ > 0) || !(l0_ > 0) || !(gravity_ > 0))
    {
        throw FatalError
        (
            "the column height h0, its length l0 and |g| must be positive; found h0 = "
          + std::to_string(h0_) + " m, l0 = " + std::to_string(l0_) + " m, |g| = "
          + std::to_string(gravity_) + " m/s^2",
            "CollapseScales"
        );
    }
}


CollapseScales CollapseScales::read(const std::filesystem::path& caseDir)
{
    const scalar big = std::numeric_limits<scalar>::max();
    const std::filesystem::path sampleFile = caseDir/"system/surfaceSampleDict";
    const Dictionary sampleDict = Dictionary::readFileIfPresent(sampleFile);
    const Dictionary particles = Dictionary::readFile(caseDir/"constant/particleProperties");
    const scalar h0 = sampleDict.found("referenceLength")
        ? sampleDict.getBounded<double>("referenceLength", 1e-12, big)
        : particles.getBounded<double>("h0", 1e-12, big);
    const scalar l0 = particles.getBounded<double>("l0", 1e-12, big);
    const Dictionary physical = Dictionary::readFile(caseDir/"constant/physicalProperties");
    const scalar gravity = physical.get<Vector>("g").norm();
    if (!(gravity > 0))
    {
        throw FatalError("gravity must not be zero: tau_c = sqrt(h0/|g|)", physical.where("g"));
    }
    return CollapseScales(h0, l0, gravity);
}


scalar CollapseScales::tauC() const
{
    return std::sqrt(h0_/gravity_);
}

} // namespace gsph
