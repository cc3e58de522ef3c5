// The through-wall test (WallLeakCheck, through SphSystem): which wall
// particles are interior, counted by hand for a tank of three-layer walls and
// for a periodic floor; material where it belongs (beside a wall, at the
// corner, run off the open end of a floor) is never found, and material
// that has crossed a wall's surface layer is, with that wall's group,
// whether the walls' contact is on or off. Walls of two layers have no
// interior, and the test is off for them. In 3D each scene is extruded over
// six spacings of a periodic y (twice the search width), so every count is
// six times the 2D one.

#include "boundaries/BoundaryConditions.H"
#include "equationOfState/TaitEquationOfState.H"
#include "io/Dictionary.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "sph/SphSchemes.H"
#include "sph/SphSystem.H"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace wallLeakCheckTest
{

namespace
{

using gsph::dim;
using gsph::ParticleSet;
using gsph::scalar;
using gsph::Vector;

constexpr scalar dx = 0.01;
constexpr scalar rho0 = 1000;

//- Copies of the scene across a periodic y in 3D (one in 2D).
constexpr int across = dim == 3 ? 6 : 1;

//- The periodic y of a 3D scene (nothing in 2D).
const std::string acrossPeriodic = dim == 3 ? " y (0 0.06);" : "";

//- A point at x along the floor, copy k across and y up (spacings).
Vector at(scalar x, int k, scalar y)
{
    Vector p = Vector::Constant((k + 0.5)*dx);
    p[0] = x*dx;
    p[dim - 1] = y*dx;
    return p;
}

//- Particles added one by one, in spacings.
struct Scene
{
    //- Positions (m).
    std::vector<Vector> position;
    //- Types.
    std::vector<int> type;
    //- Groups.
    std::vector<int> group;

    //- Add a particle at (x, y) spacings of type t in group g (its copies across in 3D, in order).
    void add(scalar x, scalar y, int t, int g)
    {
        for (int k = 0; k < across; ++k)
        {
            position.push_back(at(x, k, y));
            type.push_back(t);
            group.push_back(g);
        }
    }

    //- A tank nx wide and ny high with walls of the given layers on its left
    //- (group 2), bottom and right (group 1), grown at the corners as particleGen grows them.
    void addTank(int nx, int ny, int layers, bool right = true)
    {
        for (int a = -layers; a < nx + (right ? layers : 0); ++a)
        {
            for (int b = -layers; b < ny; ++b)
            {
                if (a >= 0 && a < nx && b >= 0) continue;
                add(a + 0.5, b + 0.5, gsph::boundary, a < 0 && b >= 0 ? 2 : 1);
            }
        }
    }

    //- The particle set (at rest, rho0, a spacing's volume each).
    ParticleSet particles() const
    {
        ParticleSet p;
        p.resize(position.size());
        for (size_t k = 0; k < position.size(); ++k)
        {
            p.position[k] = position[k];
            p.velocity[k] = Vector::Zero();
            p.density[k] = rho0;
            p.mass[k] = rho0*dx*dx;
            p.type[k] = type[k];
            p.group[k] = group[k];
            p.id[k] = static_cast<int>(k);
        }
        return p;
    }
};

//- The scene as a system (no viscous term, the given contact; periodic directions
//- and group entries of boundaryProperties), prepared and with its rates.
std::unique_ptr<gsph::SphSystem> prepared
(
    const Scene& scene,
    bool contact,
    const std::string& periodic = "",
    const std::string& groups = ""
)
{
    const std::string directions = periodic + acrossPeriodic;
    const std::string boundaries = (directions.empty() ? "" : "periodic {" + directions + " }\n") + groups;
    gsph::SphSchemes schemes;
    schemes.viscous = gsph::SphSchemes::Viscous::none;
    schemes.wallContact = contact;
    const ParticleSet p = scene.particles();
    const gsph::Dictionary dict = boundaries.empty()
        ? gsph::Dictionary::empty("boundaryProperties")
        : gsph::Dictionary::readString(boundaries, "boundaryProperties");
    gsph::BoundaryConditions bc(dict, p);
    Vector gravity = Vector::Zero();
    gravity[dim - 1] = -9.81;
    auto system = std::make_unique<gsph::SphSystem>
    (
        p, schemes, dx, gsph::TaitEquationOfState(rho0, 20, 7), gravity, nullptr, nullptr, std::move(bc)
    );
    system->prepare(0, true);
    system->computeRates();
    return system;
}

//- The identity and wall group of the particle the test finds, (-1, 0) for none.
std::pair<int, int> found(const gsph::SphSystem& system)
{
    const auto through = system.throughWall();
    return {through.particle < 0 ? -1 : system.particles().id[through.particle], through.group};
}

} // namespace

// 3 layers on the left, bottom and right of a tank 6 x 4: the middle column of
// each side wall from the corner row up to one below its top (5 each), the
// middle row of the floor across the whole width grown at both ends (10), less
// the two corners the columns hold.
TEST(WallLeakCheck, InteriorIsTheMiddleLayerOfEachWall)
{
    Scene scene;
    scene.addTank(6, 4, 3);
    scene.add(3.5, 2.5, gsph::material, 0);
    const auto system = prepared(scene, true);
    EXPECT_EQ(system->leakCheck().interiorCount(), (5 + 5 + 10 - 2)*across);
    EXPECT_EQ(found(*system).first, -1);
}

// A gate (group 3, removed later, so moving) of three columns standing on the
// floor of the same tank, on the floor's lattice: its own middle column less
// its top and bottom rows (2) joins the tank's 18. The floor's surface
// particle under the gate's middle column is not interior, nor is the
// gate's bottom one: a moving group is a wall of its own.
TEST(WallLeakCheck, GateOnTheFloorIsAWallOfItsOwn)
{
    Scene scene;
    scene.addTank(6, 4, 3);
    for (int a = 3; a < 6; ++a)
    {
        for (int b = 0; b < 4; ++b) scene.add(a + 0.5, b + 0.5, gsph::boundary, 3);
    }
    scene.add(1.5, 2.5, gsph::material, 0);
    const auto system = prepared(scene, true, "", "boundaries { gate { group 3; motion removed; time 1; } }");
    EXPECT_EQ(system->leakCheck().interiorCount(), (5 + 5 + 10 - 2 + 2)*across);
}

// A floor periodic along x: no ends, so the whole middle row is interior.
TEST(WallLeakCheck, PeriodicFloorHasNoEnds)
{
    Scene scene;
    for (int a = 0; a < 8; ++a)
    {
        for (int b = -3; b < 0; ++b) scene.add(a + 0.5, b + 0.5, gsph::boundary, 1);
        scene.add(a + 0.5, 0.5, gsph::material, 0);
    }
    const auto system = prepared(scene, true, " x (0 0.08);");
    EXPECT_EQ(system->leakCheck().interiorCount(), 8*across);
    EXPECT_EQ(found(*system).first, -1);
}

// Material where it belongs is not found: half a spacing off the floor and
// the left wall, pressed into the corner (a quarter spacing off both), and
// run off the open right end of a floor and fallen below it. Material that
// crossed the surface layer is found with its wall's group, with the contact
// on or off: into the floor between its first two layers, into the left wall
// half a spacing behind its surface layer, and at a particle of the left
// wall's middle layer. With several through, the lowest identity is named.
TEST(WallLeakCheck, FindsOnlyMaterialThroughTheSurfaceLayer)
{
    struct Probe { scalar x, y; int group; };
    const std::vector<Probe> probes
    {
        {3.5, 0.5, 0}, {0.5, 3.5, 0}, {0.25, 0.25, 0}, {6.6, -1.5, 0},
        {2.5, -1.0, 1}, {-1.0, 2.0, 2}, {-1.4, 3.5, 2}
    };
    for (const bool contact : {true, false})
    {
        for (const Probe& probe : probes)
        {
            Scene scene;
            scene.addTank(6, 5, 3, false);
            const int first = static_cast<int>(scene.position.size());
            scene.add(probe.x, probe.y, gsph::material, 0);
            const auto [id, group] = found(*prepared(scene, contact));
            EXPECT_EQ(id, probe.group ? first : -1) << "at (" << probe.x << " " << probe.y << "), contact " << contact;
            EXPECT_EQ(group, probe.group) << "at (" << probe.x << " " << probe.y << "), contact " << contact;
        }
        Scene scene;
        scene.addTank(6, 5, 3, false);
        const int first = static_cast<int>(scene.position.size());
        for (const Probe& probe : probes) scene.add(probe.x, probe.y, gsph::material, 0);
        EXPECT_EQ(found(*prepared(scene, contact)), std::make_pair(first + 4*across, 1)) << "the lowest identity";
    }
}

// Walls of two layers have no interior, so the test is off and marks nothing.
TEST(WallLeakCheck, TwoLayersHaveNoInterior)
{
    Scene scene;
    scene.addTank(6, 4, 2);
    scene.add(2.5, -1.0, gsph::material, 0);
    const auto system = prepared(scene, false);
    EXPECT_EQ(system->leakCheck().interiorCount(), 0);
    EXPECT_EQ(found(*system).first, -1);
}

} // namespace wallLeakCheckTest
