#include "sph/SphSchemes.H"

#include "io/Dictionary.H"
#include "kernels/Kernel.H"
#include "timeControl/TimeIntegrator.H"

namespace gsph
{

SphSchemes SphSchemes::read(const Dictionary& dict)
{
    std::vector<std::string> allowed
    {
        "kernel", "hFactor", "artificialViscosity", "densityDiffusion", "viscousTerm",
        "clampBoundaryDensity", "wallContact", "wallVelocity", "wallPressure", "gradientCorrection", "timeScheme"
    };
    for (const auto& scheme : TimeIntegrator::Selector::names()) allowed.push_back(scheme + "Coeffs");
    dict.checkKeys(allowed);
    SphSchemes s;
    s.kernel = dict.getChoiceOrDefault("kernel", s.kernel, Kernel::Selector::names());
    s.hFactor = dict.getOrDefaultBounded<double>("hFactor", s.hFactor, 0.5, 4.0);
    if (dict.found("artificialViscosity"))
    {
        const Dictionary& av = dict.subDict("artificialViscosity");
        av.checkKeys({"alpha"});
        s.alpha = av.getBounded<double>("alpha", 0.0, 10.0);
        s.artificialViscosity = s.alpha > 0;
    }
    if (dict.found("densityDiffusion"))
    {
        const Dictionary& dd = dict.subDict("densityDiffusion");
        dd.checkKeys({"model", "delta"});
        const std::string model =
            dd.getChoice("model", {"none", "molteniColagrossi", "fourtakas"});
        s.diffusion = model == "none" ? Diffusion::none
            : model == "molteniColagrossi" ? Diffusion::molteniColagrossi
            : Diffusion::fourtakas;
        if (s.diffusion != Diffusion::none) s.delta = dd.getBounded<double>("delta", 0.0, 1.0);
    }
    const std::string viscous =
        dict.getChoiceOrDefault("viscousTerm", std::string("none"), {"none", "laminar", "stressTensor"});
    s.viscous = viscous == "none" ? Viscous::none
        : viscous == "laminar" ? Viscous::laminar
        : Viscous::stressTensor;
    s.clampBoundaryDensity = dict.getOrDefault<bool>("clampBoundaryDensity", s.clampBoundaryDensity);
    s.gradientCorrection = dict.getOrDefault<bool>("gradientCorrection", s.gradientCorrection);
    s.wallContact = dict.getOrDefault<bool>("wallContact", s.wallContact);
    const std::string velocity = s.extrapolateWallVelocity ? "extrapolated" : "particle";
    s.extrapolateWallVelocity =
        dict.getChoiceOrDefault("wallVelocity", velocity, {"extrapolated", "particle"}) == "extrapolated";
    const std::string pressure = s.extrapolateWallPressure ? "extrapolated" : "dynamic";
    s.extrapolateWallPressure =
        dict.getChoiceOrDefault("wallPressure", pressure, {"extrapolated", "dynamic"}) == "extrapolated";
    return s;
}

} // namespace gsph
