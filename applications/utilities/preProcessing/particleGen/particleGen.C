// particleGen: builds the initial particles of a case from system/particleGenDict,
// in two or three dimensions (the vertical is the last axis: y in 2D, z in 3D):
// a tank with walls of several layers of boundary particles on the faces the
// case names (edges and corners filled), blocks of material (boxes, and in 3D
// vertical cylinders) on a square or staggered lattice (with fitBoxes a box's
// lattice stretched to fill it exactly, and the walls' to fit the tank), openings cut in the walls (a
// silo's orifice, left open or closed by a plug of its own group), an
// optional gate (a plane normal to x), and a density that puts the material in hydrostatic
// equilibrium under its own weight. Writes 0/ and constant/particleProperties,
// and prints the case's summary.

#include "core/Application.H"
#include "core/FatalError.H"
#include "equationOfState/TaitEquationOfState.H"
#include "io/AtomicDirectory.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"
#include "io/TimeDirectory.H"
#include "io/TimeName.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "preProcessing/AxisBox.H"
#include "preProcessing/LatticeSettings.H"
#include "preProcessing/LatticeSites.H"
#include "preProcessing/MaterialBlock.H"
#include "preProcessing/ParticleBuilder.H"
#include "preProcessing/TankFaces.H"
#include "preProcessing/WallOpening.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

using namespace gsph;

namespace
{

//- The vertical axis (gravity acts along its negative direction in the lattice frame).
constexpr int vertical = latticeSites::vertical;

//- Check that the tank holds the lattice with its wall layers: more than a
//- spacing across, and sites an int can number; error at spacing otherwise.
void checkSpacing(const Dictionary& dict, const AxisBox& tank, const LatticeSettings& lattice)
{
    const scalar dx = lattice.spacing;
    const int layers = lattice.wallLayers;
    const Vector extent = tank.extent();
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
}

//- The faces that have walls (default: left, right, bottom); error at walls for an unknown face or one named twice.
std::vector<std::string> readWalls(const Dictionary& dict)
{
    std::vector<std::string> walls{"left", "right", "bottom"};
    if (dict.found("walls")) walls = dict.get<std::vector<std::string>>("walls");
    const std::vector<std::string> faces = TankFaces::all();
    for (auto w = walls.begin(); w != walls.end(); ++w)
    {
        if (std::find(faces.begin(), faces.end(), *w) == faces.end())
        {
            throw FatalError("unknown wall '" + *w + "'; valid choices are: " + TankFaces::list(), dict.where("walls"));
        }
        if (std::find(walls.begin(), w, *w) != w)
        {
            throw FatalError("the wall '" + *w + "' is named twice; expected each face once", dict.where("walls"));
        }
    }
    return walls;
}

//- Whether walls names the face.
bool hasWall(const std::vector<std::string>& walls, const std::string& face)
{
    return std::find(walls.begin(), walls.end(), face) != walls.end();
}

//- The group of each wall face that wallGroups names (the others join group 1); error for a face without a wall.
std::map<std::string, int> readWallGroups(const Dictionary& dict, const std::vector<std::string>& walls)
{
    std::map<std::string, int> wallGroup;
    if (!dict.found("wallGroups")) return wallGroup;
    const Dictionary& groups = dict.subDict("wallGroups");
    for (const auto& face : groups.keys())
    {
        if (!hasWall(walls, face))
        {
            throw FatalError("'" + face + "' is not one of the walls (" + TankFaces::list() + " that 'walls' names)",
                             groups.where(face));
        }
        wallGroup[face] = groups.getBounded<int>(face, 1, 1000000);
    }
    return wallGroup;
}

//- The blocks of material, each cut to the tank; error if there is none.
std::vector<MaterialBlock> readBlocks(const Dictionary& dict, const AxisBox& tank)
{
    std::vector<MaterialBlock> blocks;
    const Dictionary& blockDicts = dict.subDict("blocks");
    for (const auto& name : blockDicts.keys())
    {
        const Dictionary& b = blockDicts.subDict(name);
        MaterialBlock block = MaterialBlock::read(b, name);
        block.fitInto(tank, b);
        blocks.push_back(block);
    }
    if (blocks.empty()) throw FatalError("no material block", dict.where("blocks"));
    return blocks;
}

//- The spacing of the walls' lattice along each axis: the spacing, or with fitBoxes
//- the nearest to it that puts a whole number of sites across the tank, so that each
//- face lies half a spacing beyond the rows inside it (a wall's first row half a
//- spacing outside it; a symmetry plane or periodic side at the middle of a
//- spacing) — along every axis but the vertical under an open top, where no face
//- is. An axis the spacing already fits keeps it exactly.
Vector wallSpacing(const AxisBox& tank, const std::vector<std::string>& walls, const LatticeSettings& lattice)
{
    Vector spacing = Vector::Constant(lattice.spacing);
    if (!lattice.fitBoxes) return spacing;
    const Vector counts = latticeSites::fittedCounts(tank, lattice.spacing);
    for (int d = 0; d < dim; ++d)
    {
        if (d == vertical && !hasWall(walls, TankFaces::of(d).second)) continue;
        const scalar fitted = tank.extent()[d]/counts[d];
        if (std::abs(fitted - lattice.spacing) > 1e-9*lattice.spacing) spacing[d] = fitted;
    }
    return spacing;
}

//- The volume of a cell of the lattice of spacing (the lattice's own cell volume where it is the plain one).
scalar cellVolume(const Vector& spacing, const LatticeSettings& lattice)
{
    return spacing == Vector::Constant(lattice.spacing) ? lattice.cellVolume() : spacing.prod();
}

//- Add the blocks' material: boxes on a lattice from their lower corner (fitted: stretched
//- to hold a whole number of particles; staggered: odd rows shifted by half a spacing along
//- x), cylinders on the plain lattice from the tank's corner (never fitted). Returns the
//- volume the first block's particles stand for.
scalar addMaterial
(
    ParticleBuilder& build,
    const std::vector<MaterialBlock>& blocks,
    const AxisBox& tank,
    const LatticeSettings& lattice
)
{
    const scalar dx = lattice.spacing;
    scalar columnVolume = 0;
    for (const auto& b : blocks)
    {
        const Vector origin = b.cylinder ? tank.min : b.box.min;
        Vector lo = origin, hi = b.box.max;
        if (b.cylinder)
        {
            for (int d = 0; d < dim; ++d) lo[d] = origin[d] + std::floor((b.box.min[d] - origin[d])/dx + 1e-9)*dx;
        }
        // A fitted box holds a whole number of particles along each axis:
        // the sites of a unit lattice of that many, scaled to the box.
        const bool fitted = lattice.fitBoxes && !b.cylinder;
        const Vector counts = fitted ? latticeSites::fittedCounts(b.box, dx) : Vector::Zero();
        const Vector spacing = fitted ? Vector(b.box.extent().cwiseQuotient(counts)) : Vector::Constant(dx);
        const scalar volume = cellVolume(spacing, lattice);
        latticeSites::forEachSite(fitted ? Vector::Zero() : lo, fitted ? counts : hi, fitted ? 1 : dx,
            [&](const Vector& site, const std::array<int, dim>& index)
        {
            Vector x = fitted ? Vector(b.box.min + site.cwiseProduct(spacing)) : site;
            if (lattice.staggered && index[vertical] % 2) x[0] += 0.5*spacing[0];
            if (b.contains(x)) build.add(x, b.velocity, material, 0, volume);
        });
        if (&b == &blocks.front()) columnVolume = build.set().nReal()*volume;
    }
    return columnVolume;
}

//- Add the walls: the sites of the tank grown by wallLayers rows on each walled face that
//- lie outside the tank, so that edges and corners are filled, on the walls' lattice
//- (wallLattice, from wallSpacing). A site beyond several faces joins the group of the first of them; a
//- site in an opening is left out or joins its plug. Error for an opening that cuts no wall.
void addWalls
(
    ParticleBuilder& build,
    const AxisBox& tank,
    const std::vector<std::string>& walls,
    const std::map<std::string, int>& wallGroup,
    const std::vector<WallOpening>& openings,
    const Vector& wallLattice,
    const LatticeSettings& lattice
)
{
    const scalar volume = cellVolume(wallLattice, lattice);
    const int layers = lattice.wallLayers;
    Vector wallMin = tank.min, wallMax = tank.max;
    for (int d = 0; d < dim; ++d)
    {
        if (hasWall(walls, TankFaces::of(d).first)) wallMin[d] -= layers*wallLattice[d];
        if (hasWall(walls, TankFaces::of(d).second)) wallMax[d] += layers*wallLattice[d];
    }
    // The wall sites each opening cuts, to refuse an opening that cuts none.
    std::vector<long> cut(openings.size(), 0);
    latticeSites::forEachSite(wallMin, wallMax, wallLattice, [&](const Vector& x, const std::array<int, dim>&)
    {
        for (int d = 0; d < dim; ++d)
        {
            const std::string* face = x[d] < tank.min[d] ? &TankFaces::of(d).first
                : x[d] > tank.max[d] ? &TankFaces::of(d).second : nullptr;
            if (!face) continue;
            for (size_t k = 0; k < openings.size(); ++k)
            {
                if (!openings[k].box.contains(x)) continue;
                ++cut[k];
                if (openings[k].plugGroup > 0) build.add(x, Vector::Zero(), boundary, openings[k].plugGroup, volume);
                return;
            }
            const auto group = wallGroup.find(*face);
            build.add(x, Vector::Zero(), boundary, group == wallGroup.end() ? 1 : group->second, volume);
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
}

//- Add the gate of dict, if it has one: a plane of boundary particles just beyond
//- x = gate.x, across the tank up to its top on the walls' lattice (wallLattice, the
//- spacing along x), in a group of its own. Returns its
//- group (0: no gate); error for a group another wall or plug has, or a gate that cuts the material.
int addGate
(
    ParticleBuilder& build,
    const Dictionary& dict,
    const AxisBox& tank,
    const std::map<std::string, int>& wallGroup,
    const std::vector<WallOpening>& openings,
    const Vector& wallLattice,
    const LatticeSettings& lattice
)
{
    if (!dict.found("gate")) return 0;
    const scalar dx = lattice.spacing;
    const Dictionary& gate = dict.subDict("gate");
    gate.checkKeys({"x", "layers", "top", "group"});
    const scalar gx = gate.getBounded<double>("x", tank.min[0], tank.max[0]);
    const int gateLayers = gate.getOrDefaultBounded<int>("layers", lattice.wallLayers, 1, 20);
    const scalar top = gate.getOrDefaultBounded<double>("top", tank.max[vertical], tank.min[vertical] + dx, 1e6);
    const int gateGroup = gate.getOrDefaultBounded<int>("group", 2, 2, 1000000);
    const std::string groupWhere = gate.where(gate.found("group") ? "group" : "x");
    for (const auto& [face, group] : wallGroup)
    {
        if (group == gateGroup)
        {
            throw FatalError("the gate's group " + std::to_string(gateGroup) + " is the group of the "
                             + face + " wall; give the gate a group of its own", groupWhere);
        }
    }
    for (const auto& o : openings)
    {
        if (o.plugGroup == gateGroup)
        {
            throw FatalError("the gate's group " + std::to_string(gateGroup) + " is an opening's plugGroup; "
                             "give the gate a group of its own", groupWhere);
        }
    }
    // Across the tank the gate's rows are the walls'; along x its own spacing's.
    Vector spacing = wallLattice;
    spacing[0] = dx;
    Vector lo = tank.min, hi = tank.max;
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
    latticeSites::forEachSite(lo, hi, spacing, [&](const Vector& x, const std::array<int, dim>&)
    {
        build.add(x, Vector::Zero(), boundary, gateGroup, cellVolume(spacing, lattice));
    });
    return gateGroup;
}

//- Give every particle the hydrostatic density of its depth below the top of the blocks
//- over or under it (walls: within their layers of a block), and the mass of its volume.
void setHydrostaticState
(
    ParticleBuilder& build,
    const std::vector<MaterialBlock>& blocks,
    const TaitEquationOfState& eos,
    scalar gNormal,
    const LatticeSettings& lattice
)
{
    ParticleSet& p = build.set();
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        const scalar margin = p.type[i] == boundary ? (lattice.wallLayers + 1)*lattice.spacing : 0;
        scalar top = -1e300;
        for (const auto& b : blocks)
        {
            if (b.covers(p.position[i], margin)) top = std::max(top, b.box.max[vertical]);
        }
        const scalar depth = top - p.position[i][vertical];
        p.density[i] = depth <= 0 ? eos.rho0() : eos.density(eos.rho0()*gNormal*depth);
        p.mass[i] = p.density[i]*build.volume(i);
    }
}

//- Error naming the case unless 0/ is new or -overwrite is given; note the later times left alone.
void checkInitialTime(const std::filesystem::path& caseDir, bool overwrite)
{
    if (std::filesystem::exists(caseDir/"0") && !overwrite)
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
}

//- The text of constant/particleProperties: the case's record of what particleGen built.
std::string particleProperties(const ParticleSet& p, size_t nMaterial, scalar dx, scalar h0, scalar l0, int gateGroup)
{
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
    return props.str();
}

//- A numeric entry of a system/ dictionary of the case, or value if the file or the entry is absent.
scalar systemEntry(const std::filesystem::path& caseDir, const std::string& file, const std::string& key, scalar value)
{
    return Dictionary::readFileIfPresent(caseDir/"system"/file).getOrDefault<double>(key, value);
}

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

            const LatticeSettings lattice = LatticeSettings::read(dict);
            const scalar dx = lattice.spacing;
            const AxisBox tank = AxisBox::read(dict.subDict("tank"));
            dict.subDict("tank").checkKeys({"min", "max"});
            checkSpacing(dict, tank, lattice);
            const std::vector<std::string> walls = readWalls(dict);
            const std::map<std::string, int> wallGroup = readWallGroups(dict, walls);
            const std::vector<MaterialBlock> blocks = readBlocks(dict, tank);

            ParticleBuilder build;
            const scalar columnVolume = addMaterial(build, blocks, tank, lattice);
            const size_t nMaterial = build.set().nReal();
            const std::vector<WallOpening> openings = WallOpening::readAll(dict, wallGroup);
            const Vector wallLattice = wallSpacing(tank, walls, lattice);
            addWalls(build, tank, walls, wallGroup, openings, wallLattice, lattice);
            const int gateGroup = addGate(build, dict, tank, wallGroup, openings, wallLattice, lattice);
            ParticleSet& p = build.set();
            if (p.nMaterial() == 0)
            {
                throw FatalError("no material particle: no lattice site of the spacing lies in the blocks", dict.where("blocks"));
            }
            // The weight acts along the last axis, downwards, in the lattice frame.
            setHydrostaticState(build, blocks, eos, -g[vertical], lattice);
            checkInitialTime(caseDir, app.options().count("overwrite"));

            // Summary of the case.
            // The column's length is its x-extent (a box) or its radius R0 (a cylinder).
            const MaterialBlock& column = blocks.front();
            const scalar h0 = column.height();
            const scalar l0 = column.cylinder ? column.radius : column.box.extent()[0];
            const scalar tauC = std::sqrt(h0/std::max(gMag, 1e-12));
            const scalar speed = std::sqrt(2*gMag*h0);
            const scalar hFactor = systemEntry(caseDir, "sphSchemes", "hFactor", 1.3);
            const scalar courant = systemEntry(caseDir, "controlDict", "maxCo", 0.2);

            // Checked before 0/ is written, so that a record that cannot be written leaves nothing.
            const std::filesystem::path record = caseDir/"constant/particleProperties";
            // A link to nothing is written over, as nothing is.
            std::error_code ec;
            const std::filesystem::file_status recordStatus = std::filesystem::status(record, ec);
            if (std::filesystem::exists(recordStatus) && !std::filesystem::is_regular_file(recordStatus))
            {
                throw FatalError
                (
                    "cannot write particleGen's record of the particles there: expected a file or nothing, "
                    "found " + dictionaryText::whatIsAt(record),
                    FatalError::inFile(record)
                );
            }
            TimeDirectory initial;
            initial.fields = p.stateFields();
            initial.state[TimeDirectory::deltaTKey] = 0;
            initial.write(caseDir, WriteFormat::binary, 6);
            AtomicDirectory::writeFileAtomic(record, particleProperties(p, nMaterial, dx, h0, l0, gateGroup));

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
                          << (lattice.fitBoxes ? " (fitBoxes)" : filled < 1 - 1e-9 ? " (fitBoxes yes fills it)" : "") << "\n";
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
