// particleGen: builds the initial particles of a case from system/particleGenDict,
// in two or three dimensions (the vertical is the last axis: y in 2D, z in 3D):
// a tank with walls of several layers of boundary particles on the faces the
// case names (edges and corners filled), blocks of material (boxes, and in 3D
// vertical cylinders) on a square or staggered lattice (a box's lattice
// stretched to fill it exactly with fitBoxes), openings cut in the walls (a
// silo's orifice, left open or closed by a plug of its own group), an
// optional gate (a plane normal to x), and a density that puts the material in hydrostatic
// equilibrium under its own weight. Writes 0/ and constant/particleProperties,
// and prints the case's summary.

#include "core/Application.H"
#include "core/FatalError.H"
#include "equationOfState/TaitEquationOfState.H"
#include "io/AtomicDirectory.H"
#include "io/Dictionary.H"
#include "io/TimeDirectory.H"
#include "io/TimeName.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

using namespace gsph;

namespace
{

//- The vertical axis (gravity acts along its negative direction in the lattice frame).
constexpr int vertical = dim - 1;

//- The names of the tank's faces: (low, high) for each axis.
const std::array<std::pair<std::string, std::string>, 3> faceNames
{{
    {"left", "right"},
    {dim == 2 ? "bottom" : "back", dim == 2 ? "top" : "front"},
    {"bottom", "top"}
}};

//- The (low, high) face names of axis d in this dimension.
const std::pair<std::string, std::string>& facesOf(int d)
{
    return faceNames[d == vertical ? 2 : d];
}

//- All face names of this dimension, for error messages.
std::vector<std::string> allFaces()
{
    std::vector<std::string> names;
    for (int d = 0; d < dim; ++d)
    {
        names.push_back(facesOf(d).first);
        names.push_back(facesOf(d).second);
    }
    std::sort(names.begin(), names.end());
    return names;
}

//- A block of material: an axis-aligned box or (3D) a vertical cylinder.
struct Block
{
    //- Entry name.
    std::string name;
    //- Whether it is a cylinder (else a box).
    bool cylinder = false;
    //- Lower corner of the box, or of the cylinder's bounding box.
    Vector min = Vector::Zero();
    //- Upper corner of the box, or of the cylinder's bounding box.
    Vector max = Vector::Zero();
    //- Centre of the cylinder's base.
    Vector centre = Vector::Zero();
    //- Radius of the cylinder.
    scalar radius = 0;
    //- Initial velocity.
    Vector velocity = Vector::Zero();

    //- Horizontal distance of x from the cylinder's axis.
    scalar axisDistance(const Vector& x) const
    {
        Vector d = x - centre;
        d[vertical] = 0;
        return d.norm();
    }

    //- Whether the point x is in the block.
    bool contains(const Vector& x) const
    {
        if (!((x.array() >= min.array()).all() && (x.array() < max.array()).all())) return false;
        return !cylinder || axisDistance(x) < radius;
    }

    //- Whether x lies over or under the block, within margin horizontally.
    bool covers(const Vector& x, scalar margin) const
    {
        if (cylinder) return axisDistance(x) <= radius + margin;
        for (int d = 0; d < vertical; ++d)
        {
            if (x[d] < min[d] - margin || x[d] > max[d] + margin) return false;
        }
        return true;
    }

    //- Height of the block.
    scalar height() const { return max[vertical] - min[vertical]; }

    //- Volume of a box (an area in 2D).
    scalar boxVolume() const { return (max - min).prod(); }
};

//- Read the min/max corners of a box entry, checking max > min.
void readBox(const Dictionary& dict, Vector& lo, Vector& hi)
{
    lo = dict.get<Vector>("min");
    hi = dict.get<Vector>("max");
    if (!(hi.array() > lo.array()).all())
    {
        throw FatalError("max must exceed min in every direction", dict.where("max"));
    }
}

//- Read block entry name: a box (min, max) or, in 3D, a cylinder (centre, radius, height).
Block readBlock(const Dictionary& b, const std::string& name)
{
    Block block;
    block.name = name;
    block.cylinder = b.getChoiceOrDefault("shape", std::string("box"), {"box", "cylinder"}) == "cylinder";
    block.velocity = b.getOrDefault<Vector>("velocity", Vector::Zero());
    if (!block.cylinder)
    {
        b.checkKeys({"shape", "min", "max", "velocity"});
        readBox(b, block.min, block.max);
        return block;
    }
    if (dim != 3)
    {
        throw FatalError("a cylinder is a 3-D block; in 2-D use a box", b.where("shape"));
    }
    b.checkKeys({"shape", "centre", "radius", "height", "velocity"});
    block.centre = b.get<Vector>("centre");
    block.radius = b.getBounded<double>("radius", 1e-9, 1e6);
    const scalar height = b.getBounded<double>("height", 1e-9, 1e6);
    block.min = block.centre - Vector::Constant(block.radius);
    block.max = block.centre + Vector::Constant(block.radius);
    block.min[vertical] = block.centre[vertical];
    block.max[vertical] = block.centre[vertical] + height;
    return block;
}

//- A box cut out of the walls (a silo's orifice): its wall sites are left
//- out, or made a plug of their own boundary group.
struct Opening
{
    //- Lower corner.
    Vector min = Vector::Zero();
    //- Upper corner.
    Vector max = Vector::Zero();
    //- Boundary group of the plug that closes it, or 0 for an open hole.
    int plugGroup = 0;
    //- Entry name.
    std::string name;
    //- Where the entry is, for errors.
    std::string where;

    //- Whether the site x is in the opening (min included, max not).
    bool contains(const Vector& x) const
    {
        return (x.array() >= min.array()).all() && (x.array() < max.array()).all();
    }
};

//- Read the openings entry: boxes that cut the walls' layers, each open or
//- closed by a plug group that no wall face uses (whether it cuts a wall is
//- checked as the walls are built).
std::vector<Opening> readOpenings(const Dictionary& dict, const std::map<std::string, int>& wallGroups)
{
    std::vector<Opening> openings;
    if (!dict.found("openings")) return openings;
    const Dictionary& entries = dict.subDict("openings");
    for (const auto& name : entries.keys())
    {
        const Dictionary& o = entries.subDict(name);
        o.checkKeys({"min", "max", "plugGroup"});
        Opening opening;
        readBox(o, opening.min, opening.max);
        opening.name = name;
        opening.where = o.where("min");
        opening.plugGroup = o.getOrDefaultBounded<int>("plugGroup", 0, 0, 1000000);
        if (opening.plugGroup == 1)
        {
            throw FatalError("plugGroup 1 of opening '" + name + "' is the walls' group; a plug needs a group of its own",
                             o.where("plugGroup"));
        }
        for (const auto& [face, group] : wallGroups)
        {
            if (group == opening.plugGroup)
            {
                throw FatalError("plugGroup " + std::to_string(group) + " of opening '" + name
                                 + "' is the group of wall '" + face + "'; a plug needs a group of its own", o.where("plugGroup"));
            }
        }
        openings.push_back(opening);
    }
    return openings;
}

//- Number of lattice sites of spacing dx in [lo, hi).
int sites(scalar lo, scalar hi, scalar dx)
{
    return static_cast<int>(std::floor((hi - lo)/dx + 1e-9));
}

//- The number of particles along each axis that fits the box b on a lattice
//- near the spacing dx: the nearest whole number to length/dx, at least one.
Vector fittedCounts(const Block& b, scalar dx)
{
    Vector counts;
    for (int d = 0; d < dim; ++d) counts[d] = std::max(1.0, std::round((b.max[d] - b.min[d])/dx));
    return counts;
}

//- Call visit(x, index) at each site lo + (index + 1/2) dx of the box [lo, hi), the first axis fastest.
void forEachSite(const Vector& lo, const Vector& hi, scalar dx, const std::function<void(const Vector&, const std::array<int, dim>&)>& visit)
{
    std::array<int, dim> n{}, index{};
    for (int d = 0; d < dim; ++d)
    {
        n[d] = sites(lo[d], hi[d], dx);
        if (n[d] <= 0) return;
    }
    while (true)
    {
        Vector x;
        for (int d = 0; d < dim; ++d) x[d] = lo[d] + (index[d] + 0.5)*dx;
        visit(x, index);
        int d = 0;
        while (d < dim && ++index[d] == n[d]) index[d++] = 0;
        if (d == dim) return;
    }
}

//- Adds particles to the set being built.
class Builder
{
public:
    //- Add one particle standing for the given volume.
    void add(const Vector& x, const Vector& v, int type, int group, scalar volume)
    {
        const size_t i = set_.nReal();
        set_.resize(i + 1);
        volume_.push_back(volume);
        set_.position[i] = x;
        set_.velocity[i] = v;
        set_.type[i] = type;
        set_.group[i] = group;
        set_.id[i] = static_cast<int>(i);
    }

    //- The particles.
    ParticleSet& set() { return set_; }

    //- The volume particle i stands for.
    scalar volume(size_t i) const { return volume_[i]; }

private:
    //- The set.
    ParticleSet set_;
    //- The volume each particle stands for.
    std::vector<scalar> volume_;
};

} // namespace

int main(int argc, char** argv)
{
    namespace po = boost::program_options;
    po::options_description options("particleGen options");
    options.add_options()("overwrite", "replace an existing 0/ directory");
    return Application::main
    (
        argc, argv, "particleGen",
        "Generates the initial particles (0/) of a case from system/particleGenDict.",
        options,
        [](Application& app)
        {
            const auto caseDir = app.caseDir();
            const Dictionary dict = Dictionary::readFile(caseDir/"system/particleGenDict");
            dict.checkKeys({"spacing", "lattice", "fitBoxes", "wallLayers", "tank", "walls", "wallGroups", "openings", "blocks", "gate"});
            const Dictionary physical = Dictionary::readFile(caseDir/"constant/physicalProperties");
            const TaitEquationOfState eos
            (
                physical.getBounded<double>("rho0", 1e-6, 1e6),
                physical.getBounded<double>("c0", 1e-6, 1e6),
                physical.getOrDefaultBounded<double>("gamma", 7.0, 1.0, 20.0)
            );
            const Vector g = physical.get<Vector>("g");
            const scalar gMag = g.norm();
            // The weight acts along the last axis, downwards, in the lattice frame.
            const scalar gNormal = -g[vertical];

            const scalar dx = dict.getBounded<double>("spacing", 1e-7, 10.0);
            // The volume of one cell of the lattice (an area in 2D).
            const scalar cellVolume = std::pow(dx, dim);
            const bool staggered = dict.getChoiceOrDefault("lattice", std::string("square"), {"square", "staggered"}) == "staggered";
            // Whether each box's lattice is stretched to fill it exactly (its volume and mass as given).
            const bool fitBoxes = dict.getOrDefault<bool>("fitBoxes", false);
            const int layers = dict.getOrDefaultBounded<int>("wallLayers", 3, 1, 20);
            Vector tankMin, tankMax;
            readBox(dict.subDict("tank"), tankMin, tankMax);
            dict.subDict("tank").checkKeys({"min", "max"});
            // The tank must hold a lattice: more than a spacing across, and sites an int can number.
            const Vector extent = tankMax - tankMin;
            double sites = 1;
            for (int d = 0; d < dim; ++d) sites *= extent[d]/dx + 2*layers + 1;
            if (!(dx < extent.minCoeff()) || sites > std::numeric_limits<int>::max())
            {
                throw FatalError
                (
                    "expected a spacing below the tank's smallest extent, " + std::to_string(extent.minCoeff())
                  + " m, giving fewer than " + std::to_string(std::numeric_limits<int>::max())
                  + " lattice sites; found " + dict.get<std::string>("spacing") + " ("
                  + std::to_string(sites) + " sites)",
                    dict.where("spacing")
                );
            }

            // Walls on the named faces; each face's particles join group 1 or the one wallGroups gives it.
            std::vector<std::string> walls{"left", "right", "bottom"};
            if (dict.found("walls")) walls = dict.get<std::vector<std::string>>("walls");
            const std::vector<std::string> faces = allFaces();
            std::string faceList;
            for (const auto& f : faces) faceList += (faceList.empty() ? "" : " ") + f;
            for (const auto& w : walls)
            {
                if (std::find(faces.begin(), faces.end(), w) == faces.end())
                {
                    throw FatalError("unknown wall '" + w + "'; valid choices are: " + faceList, dict.where("walls"));
                }
            }
            auto hasWall = [&](const std::string& w)
            {
                return std::find(walls.begin(), walls.end(), w) != walls.end();
            };
            std::map<std::string, int> wallGroup;
            if (dict.found("wallGroups"))
            {
                const Dictionary& groups = dict.subDict("wallGroups");
                for (const auto& face : groups.keys())
                {
                    if (!hasWall(face))
                    {
                        throw FatalError("'" + face + "' is not one of the walls (" + faceList + " that 'walls' names)", groups.where(face));
                    }
                    wallGroup[face] = groups.getBounded<int>(face, 1, 1000000);
                }
            }

            std::vector<Block> blocks;
            const Dictionary& blockDicts = dict.subDict("blocks");
            for (const auto& name : blockDicts.keys())
            {
                const Dictionary& b = blockDicts.subDict(name);
                Block block = readBlock(b, name);
                if (!((block.min.array() >= tankMin.array() - 1e-12).all()
                   && (block.max.array() <= tankMax.array() + 1e-12).all()))
                {
                    // A cylinder may be cut by a tank face through its axis (a quarter column
                    // between two symmetry planes), by no other.
                    bool cutThroughAxis = block.cylinder && block.centre[vertical] >= tankMin[vertical] - 1e-12
                        && block.max[vertical] <= tankMax[vertical] + 1e-12;
                    for (int d = 0; d < dim && cutThroughAxis; ++d)
                    {
                        if (d == vertical) continue;
                        const scalar c = block.centre[d], tol = 1e-9*block.radius;
                        const bool onMin = std::abs(c - tankMin[d]) <= tol, onMax = std::abs(c - tankMax[d]) <= tol;
                        cutThroughAxis = (onMin || block.min[d] >= tankMin[d] - tol) && (onMax || block.max[d] <= tankMax[d] + tol);
                    }
                    if (!cutThroughAxis)
                    {
                        throw FatalError
                        (
                            "block '" + name + "' is not inside the tank"
                          + std::string(block.cylinder ? " (a cylinder may be cut only by a tank face through its axis)" : ""),
                            b.where(block.cylinder ? "centre" : "max")
                        );
                    }
                    block.min = block.min.cwiseMax(tankMin);
                    block.max = block.max.cwiseMin(tankMax);
                }
                blocks.push_back(block);
            }
            if (blocks.empty()) throw FatalError("no material block", dict.where("blocks"));

            // Hydrostatic density at a point: depth below the top of the blocks over or under it.
            auto hydrostaticDensity = [&](const Vector& x, scalar margin)
            {
                scalar top = -1e300;
                for (const auto& b : blocks)
                {
                    if (b.covers(x, margin)) top = std::max(top, b.max[vertical]);
                }
                const scalar depth = top - x[vertical];
                if (depth <= 0) return eos.rho0();
                return eos.density(eos.rho0()*gNormal*depth);
            };

            // Material: boxes on a lattice from their lower corner (staggered: odd
            // rows shifted by dx/2 along x); cylinders on the tank's lattice.
            Builder build;
            // The volume the first block's particles stand for (they are added first), for the summary.
            scalar columnVolume = 0;
            for (const auto& b : blocks)
            {
                const Vector origin = b.cylinder ? tankMin : b.min;
                Vector lo = origin, hi = b.max;
                if (b.cylinder)
                {
                    for (int d = 0; d < dim; ++d) lo[d] = origin[d] + std::floor((b.min[d] - origin[d])/dx + 1e-9)*dx;
                }
                // A fitted box holds a whole number of particles along each axis:
                // the sites of a unit lattice of that many, scaled to the box.
                const bool fitted = fitBoxes && !b.cylinder;
                const Vector counts = fitted ? fittedCounts(b, dx) : Vector::Zero();
                const Vector spacing = fitted ? Vector((b.max - b.min).cwiseQuotient(counts)) : Vector::Constant(dx);
                const scalar volume = fitted ? spacing.prod() : cellVolume;
                forEachSite(fitted ? Vector::Zero() : lo, fitted ? counts : hi, fitted ? 1 : dx,
                    [&](const Vector& site, const std::array<int, dim>& index)
                {
                    Vector x = fitted ? Vector(b.min + site.cwiseProduct(spacing)) : site;
                    if (staggered && index[vertical] % 2) x[0] += 0.5*spacing[0];
                    if (b.contains(x)) build.add(x, b.velocity, material, 0, volume);
                });
                if (&b == &blocks.front()) columnVolume = build.set().nReal()*volume;
            }
            const size_t nMaterial = build.set().nReal();

            // Walls: the sites of the tank grown by 'layers' rows on each walled face
            // that lie outside the tank, so that edges and corners are filled. A site
            // beyond several faces joins the group of the first of them.
            Vector wallMin = tankMin, wallMax = tankMax;
            for (int d = 0; d < dim; ++d)
            {
                if (hasWall(facesOf(d).first)) wallMin[d] -= layers*dx;
                if (hasWall(facesOf(d).second)) wallMax[d] += layers*dx;
            }
            const std::vector<Opening> openings = readOpenings(dict, wallGroup);
            // The wall sites each opening cuts, to refuse an opening that cuts none.
            std::vector<long> cut(openings.size(), 0);
            forEachSite(wallMin, wallMax, dx, [&](const Vector& x, const std::array<int, dim>&)
            {
                for (int d = 0; d < dim; ++d)
                {
                    const std::string* face = x[d] < tankMin[d] ? &facesOf(d).first
                        : x[d] > tankMax[d] ? &facesOf(d).second : nullptr;
                    if (!face) continue;
                    for (size_t k = 0; k < openings.size(); ++k)
                    {
                        if (!openings[k].contains(x)) continue;
                        ++cut[k];
                        if (openings[k].plugGroup > 0) build.add(x, Vector::Zero(), boundary, openings[k].plugGroup, cellVolume);
                        return;
                    }
                    const auto group = wallGroup.find(*face);
                    build.add(x, Vector::Zero(), boundary, group == wallGroup.end() ? 1 : group->second, cellVolume);
                    return;
                }
            });
            for (size_t k = 0; k < openings.size(); ++k)
            {
                if (cut[k] == 0)
                {
                    throw FatalError("opening '" + openings[k].name + "' cuts no wall: no site of a wall's layers lies in it",
                                     openings[k].where);
                }
            }

            // Gate: a plane of boundary particles just beyond x = gate.x, across the
            // tank up to its top, in its own group.
            int gateGroup = 0;
            if (dict.found("gate"))
            {
                const Dictionary& gate = dict.subDict("gate");
                gate.checkKeys({"x", "layers", "top", "group"});
                const scalar gx = gate.getBounded<double>("x", tankMin[0], tankMax[0]);
                const int gateLayers = gate.getOrDefaultBounded<int>("layers", layers, 1, 20);
                const scalar top = gate.getOrDefaultBounded<double>("top", tankMax[vertical], tankMin[vertical] + dx, 1e6);
                gateGroup = gate.getOrDefaultBounded<int>("group", 2, 2, 1000000);
                for (const auto& [face, group] : wallGroup)
                {
                    if (group == gateGroup)
                    {
                        throw FatalError("the gate's group " + std::to_string(gateGroup) + " is the group of the "
                                         + face + " wall; give the gate a group of its own", gate.where(gate.found("group") ? "group" : "x"));
                    }
                }
                for (const auto& o : openings)
                {
                    if (o.plugGroup == gateGroup)
                    {
                        throw FatalError("the gate's group " + std::to_string(gateGroup) + " is an opening's plugGroup; "
                                         "give the gate a group of its own", gate.where(gate.found("group") ? "group" : "x"));
                    }
                }
                Vector lo = tankMin, hi = tankMax;
                lo[0] = gx;
                hi[0] = gx + gateLayers*dx;
                hi[vertical] = top;
                // The material ends half a spacing before the gate; closer than a quarter is inside it.
                const ParticleSet& sofar = build.set();
                for (size_t i = 0; i < sofar.nReal(); ++i)
                {
                    const Vector& x = sofar.position[i];
                    if (sofar.type[i] == material && x[0] > gx - 0.25*dx && x[0] < hi[0] + 0.25*dx && x[vertical] < top)
                    {
                        throw FatalError
                        (
                            "the gate cuts the material: a material particle lies at x = " + std::to_string(x[0])
                          + ", within a quarter spacing of the gate's plane x = " + std::to_string(gx)
                          + " or beyond it, under its top; put the gate where the material ends",
                            gate.where("x")
                        );
                    }
                }
                forEachSite(lo, hi, dx, [&](const Vector& x, const std::array<int, dim>&)
                {
                    build.add(x, Vector::Zero(), boundary, gateGroup, cellVolume);
                });
            }

            ParticleSet& p = build.set();
            if (p.nMaterial() == 0)
            {
                throw FatalError("no material particle: no lattice site of the spacing lies in the blocks", dict.where("blocks"));
            }
            for (size_t i = 0; i < p.nReal(); ++i)
            {
                const scalar margin = p.type[i] == boundary ? (layers + 1)*dx : 0;
                p.density[i] = hydrostaticDensity(p.position[i], margin);
                p.mass[i] = p.density[i]*build.volume(i);
            }

            const auto zero = caseDir/"0";
            if (std::filesystem::exists(zero) && !app.options().count("overwrite"))
            {
                throw FatalError
                (
                    "time directory 0/ exists; remove it or run with -overwrite",
                    "case '" + caseDir.string() + "'"
                );
            }
            for (const auto& [t, name] : listTimes(caseDir))
            {
                if (t > 0) std::cout << "Note: later time directory " << name << " exists and is left alone\n";
            }

            // Summary of the case.
            // The column's length is its x-extent (a box) or its radius R0 (a cylinder).
            const Block& column = blocks.front();
            const scalar h0 = column.height();
            const scalar l0 = column.cylinder ? column.radius : column.max[0] - column.min[0];
            const scalar tauC = std::sqrt(h0/std::max(gMag, 1e-12));
            const scalar speed = std::sqrt(2*gMag*h0);
            scalar hFactor = 1.3;
            if (std::filesystem::exists(caseDir/"system/sphSchemes"))
            {
                hFactor = Dictionary::readFile(caseDir/"system/sphSchemes").getOrDefault<double>("hFactor", 1.3);
            }
            scalar courant = 0.2;
            if (std::filesystem::exists(caseDir/"system/controlDict"))
            {
                courant = Dictionary::readFile(caseDir/"system/controlDict").getOrDefault<double>("maxCo", 0.2);
            }

            TimeDirectory initial;
            initial.fields = p.stateFields();
            initial.state["deltaT"] = 0;
            initial.write(caseDir, WriteFormat::binary, 6);

            std::ostringstream props;
            props << std::setprecision(17)
                  << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                  << "    class       dictionary;\n    object      particleProperties;\n}\n\n"
                  << "// Written by particleGen from system/particleGenDict.\n"
                  << "spacing         " << dx << ";\n"
                  << "nMaterial       " << nMaterial << ";\n"
                  << "nBoundary       " << p.nReal() - nMaterial << ";\n"
                  << "materialMass    " << p.materialMass() << ";        // kg (kg/m in 2-D)\n"
                  << "h0              " << h0 << ";\n"
                  << "l0              " << l0 << ";        // R0 for a cylinder\n"
                  << "gateGroup       " << gateGroup << ";\n";
            AtomicDirectory::writeFileAtomic(caseDir/"constant/particleProperties", props.str());

            std::cout << std::setprecision(6)
                      << "Particles\n"
                      << "    material         : " << nMaterial << "\n"
                      << "    boundary         : " << p.nReal() - nMaterial << "\n"
                      << "    material mass    : " << p.materialMass() << (dim == 2 ? " kg/m\n" : " kg\n")
                      << "Column (first block '" << column.name << "')\n"
                      << "    h0               : " << h0 << " m\n"
                      << (column.cylinder ? "    R0               : " : "    l0               : ") << l0 << " m\n"
                      << (column.cylinder ? "    a = h0/R0        : " : "    a = h0/l0        : ") << h0/l0 << "\n"
                      << "    tau_c            : " << tauC << " s\n";
            if (!column.cylinder)
            {
                const scalar filled = columnVolume/column.boxVolume();
                std::cout << "    particles' volume: " << 100*filled << " % of the box's"
                          << (fitBoxes ? " (fitBoxes)" : filled < 1 - 1e-9 ? " (fitBoxes yes fills it)" : "") << "\n";
            }
            std::cout << "Numerics\n"
                      << "    recommended c0   : " << 10*speed << " m/s (10 sqrt(2 g h0)); set "
                      << eos.c0() << " m/s\n"
                      << "    expected first dt: " << courant*hFactor*dx/eos.c0()
                      << " s (maxCo h / c0)\n"
                      << "Wrote 0/ and constant/particleProperties\n\nEnd\n";
            return 0;
        }
    );
}
