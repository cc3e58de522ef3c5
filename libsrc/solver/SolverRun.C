#include "solver/SolverRun.H"

#include "core/Application.H"
#include "core/FatalError.H"
#include "core/StopSignal.H"
#include "io/AtomicDirectory.H"
#include "io/TimeName.H"
#include "io/VtkWriter.H"
#include "parallel/Communicator.H"
#include "solver/OutletHistory.H"
#include "particles/ParticleType.H"

#include <cmath>
#include <unistd.h>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace gsph
{

namespace
{

//- "(x y)" for a vector.
std::string show(const Vector& v)
{
    std::ostringstream s;
    s << std::setprecision(6) << "(";
    for (int d = 0; d < dim; ++d) s << (d ? " " : "") << v[d];
    s << ")";
    return s.str();
}

} // namespace

SolverRun::SolverRun(const Application& app)
:
    app_(app),
    case_(app.parallel() ? SphCase::readDecomposed(app.caseDir()) : SphCase::read(app.caseDir()))
{
    AtomicDirectory::removeStale(case_.timeRoot);
    t_ = case_.start.time;
    step_ = case_.start.timeIndex;
    case_.control->scheduleAfter(t_);
    if (case_.control->writeVtk())
    {
        vtk_ = std::make_unique<VtkWriter>(case_.timeRoot/"VTK", case_.name);
    }
    const Outlets& outlets = case_.system->boundaries().outlets();
    if (outlets.any())
    {
        outletHistory_ = std::make_unique<OutletHistory>(case_.caseDir, case_.startName, t_, outlets);
    }
    // The times up to the start, the start itself by its name: a time's name is
    // rounded, so a start stopped by a signal may be named above its exact time.
    for (const auto& [time, name] : listTimes(case_.timeRoot))
    {
        if (time > t_ && name != case_.startName) continue;
        written_.push_back(name);
    }
}

SolverRun::~SolverRun() = default;

void SolverRun::checkState() const
{
    const ParticleSet& p = case_.system->particles();
    std::string reason;
    for (size_t i = 0; i < p.nReal() && reason.empty(); ++i)
    {
        const bool finite = p.position[i].allFinite() && p.velocity[i].allFinite()
            && std::isfinite(p.density[i]);
        if (!finite)
        {
            reason =
                "particle " + std::to_string(p.id[i]) + " at " + show(p.position[i])
              + " has a non-finite position, velocity or density at time "
              + timeName(t_, 10) + " (step " + std::to_string(step_) + "). "
                "Likely causes: a step too large for the forces (lower maxCo), "
                "a viscosity too large for the chosen stress treatment, "
                "or particles packed too closely at start.";
        }
    }
    const long escaped = reason.empty() ? case_.system->boundaries().escaped(p) : -1;
    if (escaped >= 0)
    {
        reason =
            "particle " + std::to_string(p.id[escaped]) + " at "
          + show(p.position[escaped]) + " left the domain "
          + show(case_.system->boundaries().domainMin()) + " - "
          + show(case_.system->boundaries().domainMax()) + " at time " + timeName(t_, 10)
          + ". Likely causes: walls too thin for the kernel support (use more layers), "
            "a sound speed too low for the flow speed (raise c0), or an unstable step "
            "(lower maxCo; under verlet a density diffusion above delta 0.1 can grow between "
            "the Euler steps: lower delta or eulerInterval, or use predictorCorrector).";
    }
    // Collective: a failure on one rank stops every rank with its message.
    Communicator::world().throwIfAnyFailed(reason, "time " + timeName(t_, 10));
}

void SolverRun::checkWalls()
{
    travelledSinceWallCheck_ = 0;
    const SphSystem& system = *case_.system;
    const ParticleSet& p = system.particles();
    const WallLeakCheck::Through through = system.throughWall();
    // The lowest identity over the ranks: the rank that holds it reports.
    const double none = std::numeric_limits<double>::max();
    const double mine = through.particle >= 0 ? p.id[through.particle] : none;
    const Communicator& comm = Communicator::world();
    const double lowest = comm.min(mine);
    std::string reason;
    if (through.particle >= 0 && mine == lowest)
    {
        const size_t i = static_cast<size_t>(through.particle);
        std::ostringstream why;
        why << std::setprecision(3) << "particle " << p.id[i] << " at " << show(p.position[i])
            << " went through the wall of boundary group " << through.group
            << " at time " << timeName(t_, 10) << " (step " << step_ << "): it is within "
            << WallLeakCheck::radiusFraction << " spacings of a wall particle behind the wall's "
            << "surface layer, moving at " << p.velocity[i].norm() << " m/s (c0 = "
            << system.eos().c0() << " m/s). Likely causes: ";
        if (!system.schemes().wallContact) why << "the walls' contact turned off (wallContact no in system/sphSchemes), ";
        why << "a sound speed too low for the speed the material hits the wall at (raise c0 "
            << "in constant/physicalProperties), or a step too large (lower maxCo).";
        reason = why.str();
    }
    comm.throwIfAnyFailed(reason, "time " + timeName(t_, 10));
}

std::string SolverRun::write(bool timeDirectory)
{
    Profiler::Scope timer(case_.system->profiler(), Profiler::output);
    const ParticleSet& p = case_.system->particles();
    TimeDirectory out;
    out.time = t_;
    out.timeIndex = step_;
    out.state[TimeDirectory::deltaTKey] = deltaT_;
    out.state[TimeDirectory::restSinceKey] = case_.rest.restSince();
    for (const auto& [key, value] : case_.integrator->state()) out.state[key] = value;
    const Outlets& outlets = case_.system->boundaries().outlets();
    if (outlets.any())
    {
        for (const auto& [key, value] : outlets.state()) out.state[key] = value;
    }
    out.fields = p.stateFields();
    if (const ProcessorDomain* domain = case_.system->domain())
    {
        out.uniform["decomposition"] = domain->decomposition().text();
    }
    FieldData derived = case_.system->derivedFields();
    auto& isStatic = derived.labels["static"];
    isStatic.resize(p.nReal());
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        isStatic[i] = p.type[i] == material && derived.scalars["speed"][i] < case_.staticSpeed;
    }
    for (auto& [name, values] : derived.scalars) out.fields.scalars[name] = std::move(values);
    out.fields.labels["static"] = std::move(isStatic);
    const std::string name = timeDirectory
      ? out.write(case_.timeRoot, case_.control->format(), case_.control->precision()).filename().string()
      : case_.startName;
    if (vtk_)
    {
        std::vector<Vector> points(p.position.begin(), p.position.begin() + p.nReal());
        vtk_->write(t_, points, out.fields);
        const Communicator& comm = Communicator::world();
        if (comm.parallel() && comm.master())
        {
            vtk_->writeDecomposedPvd(case_.caseDir/"VTK"/(case_.name + ".pvd"), comm.size());
        }
    }
    if (outletHistory_) outletHistory_->flush();
    if (written_.empty() || written_.back() != name) written_.push_back(name);
    purge();
    return name;
}

void SolverRun::purge()
{
    const int keep = case_.control->purgeWrite();
    if (keep <= 0) return;
    while (written_.size() > static_cast<size_t>(keep) + 1)
    {
        // written_[0] is the initial state: always kept. The old time is first
        // renamed to a hidden name, so a kill while removing it never leaves a
        // half-deleted time directory (removeStale clears the rest).
        const auto old = case_.timeRoot/written_[1];
        const auto hidden = case_.timeRoot/("." + written_[1] + ".tmp." + std::to_string(::getpid()));
        std::filesystem::rename(old, hidden);
        std::filesystem::remove_all(hidden);
        written_.erase(written_.begin() + 1);
    }
}

void SolverRun::logWrite(const std::string& name) const
{
    const ParticleSet& p = case_.system->particles();
    scalar kinetic = 0;
    scalar maxSpeed = 0;
    size_t moving = 0;
    for (size_t i = 0; i < p.nReal(); ++i)
    {
        if (p.type[i] != material) continue;
        const scalar speed2 = p.velocity[i].squaredNorm();
        kinetic += 0.5*p.mass[i]*speed2;
        maxSpeed = std::max(maxSpeed, std::sqrt(speed2));
        if (std::sqrt(speed2) >= case_.staticSpeed) ++moving;
    }
    const Communicator& comm = Communicator::world();
    kinetic = comm.sum(kinetic);
    maxSpeed = comm.max(maxSpeed);
    const long movingAll = comm.sum(static_cast<long>(moving));
    const long material = comm.sum(static_cast<long>(p.nMaterial()));
    const double mass = comm.sum(p.materialMass());
    std::cout << "Time = " << timeName(t_, 10) << "\n"
              << "deltaT = " << deltaT_ << "  (limited by " << binding_ << "), step "
              << step_ << "\n"
              << "Kinetic energy = " << kinetic << " J  max speed = " << maxSpeed
              << " m/s  moving particles = " << movingAll << " of " << material << "\n"
              << "Material mass = " << std::setprecision(12) << mass;
    const Outlets& outlets = case_.system->boundaries().outlets();
    if (outlets.any())
    {
        std::cout << "  through the outlets = " << outlets.mass() << " (" << outlets.count() << " particles)";
    }
    std::cout << std::setprecision(6) << "\n"
              << "Writing time " << name << "\n"
              << app_.timesLine() << "\n\n" << std::flush;
}

void SolverRun::logSummary() const
{
    const ParticleSet& p = case_.system->particles();
    Profiler& prof = case_.system->profiler();
    const double wall = app_.clockTime();
    double parts = 0;
    for (int k = 0; k < Profiler::nParts; ++k) parts += prof.seconds(Profiler::Part(k));
    const Communicator& comm = Communicator::world();
    const long real = comm.sum(static_cast<long>(p.nReal()));
    const long material = comm.sum(static_cast<long>(p.nMaterial()));
    const double allParticleSteps = comm.sum(particleSteps_);
    std::cout << "Summary\n"
              << "    particles            : " << real << " (material " << material
              << ", boundary " << real - material << ")\n"
              << "    steps                : " << stepsThisRun_ << "\n"
              << "    force evaluations    : "
              << stepsThisRun_*case_.integrator->evaluationsPerStep() + (stepsThisRun_ > 0) << "\n"
              << "    simulated time       : " << t_ - case_.start.time << " s\n"
              << "    wall time            : " << wall << " s\n"
              << "    particle-steps per s : " << (wall > 0 ? allParticleSteps/wall : 0) << "\n"
              << "    share of wall time   :";
    for (int k = 0; k < Profiler::nParts; ++k)
    {
        std::cout << " " << Profiler::name(Profiler::Part(k)) << " "
                  << std::fixed << std::setprecision(1)
                  << 100*prof.seconds(Profiler::Part(k))/std::max(wall, 1e-12) << "%"
                  << std::defaultfloat << std::setprecision(6) << (k + 1 < Profiler::nParts ? "," : "");
    }
    std::cout << ", other " << std::fixed << std::setprecision(1)
              << 100*std::max(0.0, wall - parts)/std::max(wall, 1e-12) << "%\n"
              << std::defaultfloat << std::setprecision(6);
    if (const ProcessorDomain* domain = case_.system->domain())
    {
        // The processor halo: copies received per real particle, and the doubles sent per step.
        const double received = static_cast<double>(p.processorHalo().received());
        const double fraction = p.nReal() > 0 ? received/static_cast<double>(p.nReal()) : 0;
        const double perStep = stepsThisRun_ > 0
            ? static_cast<double>(comm.doublesExchanged())/static_cast<double>(stepsThisRun_) : 0;
        const long migrated = comm.sum(domain->migrated());
        std::cout << "    ranks                : " << comm.size() << ", imbalance (largest over mean) "
                  << domain->imbalance() << ", rebalances " << domain->rebalances();
        if (domain->rebalances() > 0) std::cout << " (last left " << domain->imbalanceAfterRebalance() << ")";
        std::cout << ", particles migrated " << migrated << "\n"
                  << "    processor halo       : copies per real particle mean "
                  << comm.sum(fraction)/comm.size() << ", largest " << comm.max(fraction)
                  << "; sent per step per rank mean " << comm.sum(perStep)/comm.size()*8/1024
                  << " KiB, largest " << comm.max(perStep)*8/1024 << " KiB\n";
        // Computing: the profiled parts less the time spent communicating (waits included).
        const double communicating = comm.seconds();
        const std::vector<double> computing = comm.gather(parts - communicating);
        const std::vector<double> waiting = comm.gather(communicating);
        std::cout << "    seconds per rank     : computing";
        for (const double c : computing) std::cout << " " << std::setprecision(3) << c;
        std::cout << ", communicating";
        for (const double w : waiting) std::cout << " " << w;
        std::cout << std::setprecision(6) << "\n";
    }
}

int SolverRun::run()
{
    StopSignal::install();
    SphSystem& system = *case_.system;
    TimeControl& control = *case_.control;
    const ParticleSet& p = system.particles();
    const Communicator& comm = Communicator::world();
    std::cout << "Starting from time " << case_.startName << ": " << comm.sum(static_cast<long>(p.nReal()))
              << " particles (" << comm.sum(static_cast<long>(p.nMaterial())) << " material";
    if (comm.parallel()) std::cout << " on " << comm.size() << " ranks";
    std::cout << "), h = " << system.h() << " m, time scheme "
              << case_.integrator->name();
    if (system.friction().sidewalls())
    {
        std::cout << ", side walls " << system.friction().sidewalls()->name() << " " << system.friction().sidewalls()->width()
                  << " m apart";
        if (system.friction().sidewalls()->limitedByMaterial()) std::cout << " (bounded by the material's mu(I))";
    }
    const Halo& halo = system.boundaries().halo();
    for (int d = 0; d < dim; ++d)
    {
        if (halo.symmetrySide(d) != 0) std::cout << ", symmetry plane " << "xyz"[d] << " = " << halo.symmetryPlane(d);
    }
    const Outlets& outlets = system.boundaries().outlets();
    if (outlets.any())
    {
        std::cout << ", " << outlets.boxCount() << " outlet box" << (outlets.boxCount() > 1 ? "es" : "");
        if (outlets.count() > 0) std::cout << " (" << outlets.mass() << " through them so far)";
    }
    std::cout << "\n\n" << std::flush;

    system.prepare(t_);
    if (outletHistory_) outletHistory_->record(t_, system.boundaries().outlets());
    system.computeRates();
    const WallLeakCheck& leaks = system.leakCheck();
    if (leaks.interiorCount() > 0)
    {
        std::cout << "Through-wall test: " << leaks.interiorCount() << " wall particles behind the walls' surface layers\n\n";
    }
    else if (comm.sum(static_cast<long>(p.nReal() - p.nMaterial())) > 0)
    {
        std::cout << "Warning: no wall is three or more layers of a lattice of the case's spacing thick, "
                  << "so a particle that goes through a wall is not detected\n\n";
    }
    std::cout << std::flush;
    checkState();
    checkWalls();
    // The start's frame of a new VTK series, with the derived fields. The start
    // time on disk is left as it was written: initial conditions keep the groups
    // that a boundary removes at the start (a gate), so the case can be run again.
    if (vtk_ && vtk_->entries().empty()) write(false);

    std::string reason = control.finished(t_)
      ? "nothing to run: the start time is already at or past the end of the run (controlDict, endTime)"
      : "end time reached";
    while (!control.finished(t_))
    {
        const TimeStepLimits limits = system.limits();
        const scalar stable = std::min(limits.step(control.courant()), control.maxDeltaT());
        binding_ = limits.binding(control.courant());
        if (binding_ == "viscous" && !warnedViscousLimit_ && !case_.integrator->stableUnderViscousLimit())
        {
            std::cout << "Warning: at time " << timeName(t_, 10) << " the viscous limit sets the step, and "
                      << "timeScheme " << case_.integrator->name() << " is unstable for an explicit "
                      << "viscous term; use timeScheme predictorCorrector (system/sphSchemes)\n" << std::flush;
            warnedViscousLimit_ = true;
        }
        // The floor applies to the stable step, not to a step shortened to hit a write time.
        if (!(stable >= control.minDeltaT()))
        {
            std::ostringstream why;
            why << std::setprecision(6) << "the time step fell to " << stable
                << " s, below minDeltaT = " << control.minDeltaT() << " s, at time " << t_
                << " (limited by " << binding_ << "; force " << limits.force << ", acoustic "
                << limits.acoustic << ", viscous " << limits.viscous << "). Likely causes: "
                "a viscosity cap too high for the resolution, or exploding forces.";
            throw FatalError(why.str(), "time " + timeName(t_, 10));
        }
        deltaT_ = control.clipStep(t_, stable);
        case_.integrator->step(system, t_, deltaT_);
        t_ += deltaT_;
        ++step_;
        ++stepsThisRun_;
        particleSteps_ += static_cast<double>(p.nReal());
        checkState();

        scalar maxSpeed = 0;
        scalar maxWallSpeed = 0;
        for (size_t i = 0; i < p.nReal(); ++i)
        {
            scalar& fastest = p.type[i] == material ? maxSpeed : maxWallSpeed;
            fastest = std::max(fastest, p.velocity[i].norm());
        }
        std::vector<double> largest{maxSpeed, maxWallSpeed};
        comm.max(largest);
        maxSpeed = largest[0];
        // No material particle has moved further than this against a wall since the last test.
        travelledSinceWallCheck_ += (largest[0] + largest[1])*deltaT_;
        const bool atRest = case_.rest.update(t_, maxSpeed);
        const bool stop = comm.any(StopSignal::requested());
        if (atRest) reason = "the material came to rest";
        if (stop) reason = "stopped by signal " + std::to_string(comm.max(static_cast<long>(StopSignal::signal())));
        const bool writeNow = control.writeDue(t_, step_) || control.finished(t_) || atRest || stop;

        // Rebuilding the lists at every written time makes a run resumed from
        // that time follow the uninterrupted run bit for bit.
        system.prepare(t_, writeNow);
        if (outletHistory_) outletHistory_->record(t_, system.boundaries().outlets());
        system.computeRates();
        if (writeNow || travelledSinceWallCheck_ >= system.leakCheck().checkDistance())
        {
            checkWalls();
        }
        if (writeNow)
        {
            const std::string name = write();
            control.scheduleAfter(t_);
            logWrite(name);
        }
        if (atRest || stop) break;
    }
    std::cout << "Run ended: " << reason << " at time " << timeName(t_, 10) << "\n\n";
    logSummary();
    std::cout << "\nEnd\n";
    return 0;
}

} // namespace gsph
