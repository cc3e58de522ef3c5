// The pressure pass (gsph::PressurePass) on a column of material over a floor
// of wall particles, with one wall particle far from the material: with
// dynamic walls every particle's pressure, sound speed, P/rho^2 and volume
// are the equation of state's at its own density, and no density changes;
// with extrapolated walls the material's are the same, each wall particle
// takes the density of the pressure it gathers from the material (Tait's
// inverse), never below rho0 (the pressure is clipped at zero), and the wall
// out of the material's reach keeps p = 0 and rho0.

#include "boundaries/WallBoundary.H"
#include "equationOfState/TaitEquationOfState.H"
#include "kernels/Kernel.H"
#include "kernels/KernelTable.H"
#include "neighbours/Halo.H"
#include "neighbours/NeighbourSearch.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "sph/PressurePass.H"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace pressurePassTest
{

namespace
{

using gsph::dim;
using gsph::scalar;
using gsph::Vector;

constexpr scalar rho0 = 1550, c0 = 20, g = 9.81, dx = 0.01;
//- Columns and rows of material, rows of floor.
constexpr int columns = 6, rows = 8, floorRows = 3;

//- A material column in (roughly) hydrostatic compression on a floor, a lone wall particle far off,
//- its lists and the walls' material partners built.
class Column
{
public:
    Column()
    :
        eos_(rho0, c0, 7),
        kernel_(gsph::Kernel::create("wendlandC2", "PressurePassTest")),
        table_(*kernel_, 1.3*dx),
        search_(table_.radius(), 0.1),
        walls_(table_, gravity())
    {
        auto add = [&](int i, int j, int type)
        {
            const size_t k = particles_.size();
            particles_.resize(k + 1);
            particles_.position[k] = Vector::Zero();
            particles_.position[k][0] = (i + 0.5)*dx;
            particles_.position[k][dim - 1] = (j + 0.5)*dx;
            const scalar depth = (rows - j - 0.5)*dx;
            // Material slightly off the hydrostatic density, so that no two are alike.
            particles_.density[k] = type == gsph::material
                ? eos_.density(rho0*g*depth)*(1 + 1e-4*std::sin(7.0*k)) : rho0*(1 + 1e-3*std::cos(3.0*k));
            particles_.mass[k] = rho0*std::pow(dx, dim);
            particles_.type[k] = type;
            particles_.group[k] = type == gsph::material ? 0 : 1;
            particles_.id[k] = static_cast<int>(k);
        };
        for (int i = 0; i < columns; ++i)
        {
            for (int j = -floorRows; j < rows; ++j) add(i, j, j < 0 ? gsph::boundary : gsph::material);
        }
        add(columns + 20, -1, gsph::boundary);
        far_ = particles_.id.back();
        search_.rebuild(particles_, gsph::Halo(), nullptr);
        walls_.build(search_.list(), particles_.type.data(), particles_.nReal());
        density_ = particles_.density;
    }

    //- Gravity along the last axis.
    static Vector gravity()
    {
        Vector v = Vector::Zero();
        v[dim - 1] = -g;
        return v;
    }

    //- The equation of state.
    gsph::TaitEquationOfState eos_;
    //- The kernel and its table.
    std::unique_ptr<gsph::Kernel> kernel_;
    gsph::KernelTable table_;
    //- The search and the walls.
    gsph::NeighbourSearch search_;
    gsph::WallBoundary walls_;
    //- The particles, in the search's order, and their densities before any pass.
    gsph::ParticleSet particles_;
    std::vector<scalar> density_;
    //- The id of the wall particle out of the material's reach.
    int far_ = -1;
};

//- The four fields of particle i agree with the equation of state at density rho and pressure p.
void expectEquationOfState(const gsph::PressurePass& pass, const Column& c, size_t i, scalar rho, scalar p)
{
    EXPECT_DOUBLE_EQ(pass.pressure()[i], p) << "particle " << i;
    EXPECT_DOUBLE_EQ(pass.soundSpeed()[i], c.eos_.soundSpeed(rho)) << "particle " << i;
    EXPECT_DOUBLE_EQ(pass.pOverRho2()[i], p/(rho*rho)) << "particle " << i;
    EXPECT_DOUBLE_EQ(pass.volume()[i], c.particles_.mass[i]/rho) << "particle " << i;
}

} // namespace

// Dynamic walls: the equation of state everywhere, and every density as it was.
TEST(PressurePass, DynamicWallsFollowTheEquationOfStateAtTheirOwnDensity)
{
    Column c;
    gsph::PressurePass pass(c.eos_, false);
    pass.compute(c.particles_, c.walls_);
    ASSERT_EQ(pass.pressure().size(), c.particles_.size());
    for (size_t i = 0; i < c.particles_.size(); ++i)
    {
        EXPECT_EQ(c.particles_.density[i], c.density_[i]) << "particle " << i;
        expectEquationOfState(pass, c, i, c.density_[i], c.eos_.pressure(c.density_[i]));
    }
}

// Extrapolated walls: the material as before; each wall particle at the density of its gathered,
// non-negative pressure; the floor under the column compressed, the far wall at rest.
TEST(PressurePass, ExtrapolatedWallsTakeTheDensityOfTheirPressure)
{
    Column c;
    gsph::PressurePass pass(c.eos_, true);
    pass.compute(c.particles_, c.walls_);
    int compressed = 0;
    for (size_t i = 0; i < c.particles_.size(); ++i)
    {
        if (c.particles_.type[i] == gsph::material)
        {
            EXPECT_EQ(c.particles_.density[i], c.density_[i]) << "particle " << i;
            expectEquationOfState(pass, c, i, c.density_[i], c.eos_.pressure(c.density_[i]));
            continue;
        }
        const scalar p = pass.pressure()[i];
        EXPECT_GE(p, 0) << "wall particle " << i;
        EXPECT_NEAR(c.particles_.density[i], c.eos_.density(p), 1e-9*rho0) << "wall particle " << i;
        // The gathered pressure stays as gathered; the density follows from it.
        expectEquationOfState(pass, c, i, c.particles_.density[i], p);
        if (c.particles_.id[i] == c.far_)
        {
            EXPECT_EQ(p, 0);
            EXPECT_DOUBLE_EQ(c.particles_.density[i], rho0);
        }
        // Under the column the floor carries at least the weight of the column's depth.
        if (p > rho0*g*(rows - 1)*dx) ++compressed;
    }
    EXPECT_GT(compressed, 0);
}

} // namespace pressurePassTest
