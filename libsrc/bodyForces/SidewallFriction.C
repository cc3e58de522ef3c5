#include "bodyForces/SidewallFriction.H"

#include "io/Dictionary.H"

namespace gsph
{

std::unique_ptr<SidewallFriction> SidewallFriction::create(const Dictionary& dict)
{
    std::vector<std::string> valid = Selector::names();
    valid.push_back("none");
    std::vector<std::string> keys{"sidewallFriction"};
    for (const auto& n : Selector::names()) keys.push_back(n + "Coeffs");
    dict.checkKeys(keys);
    const std::string name = dict.getChoice("sidewallFriction", valid);
    if (name == "none") return nullptr;
    if (dim != 2)
    {
        throw FatalError
        (
            "sidewallFriction '" + name + "' averages a flow over the width between two side walls, a plane"
            " (two-dimensional) model; in " + std::to_string(dim) + "D model the walls as boundary particles"
            " and set sidewallFriction none",
            dict.where("sidewallFriction")
        );
    }
    return Selector::create
    (
        "sidewallFriction", name, dict.where("sidewallFriction"), dict.modelCoeffs("sidewallFriction", name)
    );
}

} // namespace gsph
