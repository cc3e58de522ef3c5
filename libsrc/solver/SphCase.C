#include "solver/SphCase.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/TimeName.H"
#include "parallel/Communicator.H"
#include "parallel/ProcessorDirectories.H"
#include "particles/ParticleType.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <tuple>

namespace gsph
{

namespace
{

//- Read a required dictionary of the case.
Dictionary readDict(const std::filesystem::path& caseDir, const std::string& relative)
{
    return Dictionary::readFile(caseDir/relative);
}

//- The start time directory: the latest one, or the one named by startTime.
std::string startDirectory(const std::filesystem::path& caseDir, const TimeControl& control)
{
    const auto times = listTimes(caseDir);
    if (times.empty())
    {
        throw FatalError
        (
            "no time directory in case '" + caseDir.string() + "' (run particleGen first)"
        );
    }
    if (control.startFromLatest()) return times.back().second;
    const std::string name = findTime(times, control.startTime());
    if (!name.empty()) return name;
    const Dictionary controlDict = readDict(caseDir, "system/controlDict");
    throw FatalError
    (
        "startFrom startTime, but no time directory for startTime " + controlDict.getOrDefault<std::string>("startTime", "0")
      + "; the case has " + std::to_string(times.size()) + (times.size() == 1 ? " time, " : " times, from ")
      + times.front().second + (times.size() == 1 ? "" : " to " + times.back().second),
        controlDict.where("startTime")
    );
}

//- Error naming particleProperties' spacing unless the material particles'
//- mean volume m/rho is that of a lattice cell of the spacing, within a
//- factor 1.25 on the side (a box filled exactly stretches its lattice by at
//- most half a spacing; compression changes rho by about 1 %).
void checkSpacing(const ParticleSet& particles, scalar spacing, const Dictionary& particleProps)
{
    double volume = 0;
    long count = 0;
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        if (particles.type[i] != material) continue;
        volume += particles.mass[i]/particles.density[i];
        ++count;
    }
    // Over every rank of a decomposed run.
    const Communicator& comm = Communicator::world();
    volume = comm.sum(volume);
    count = comm.sum(count);
    if (count == 0) return;
    const scalar side = std::pow(volume/count, 1.0/dim);
    if (side > 1.25*spacing || side < spacing/1.25)
    {
        throw FatalError
        (
            "the particles are not of this spacing: their mean volume m/rho is that of a lattice of spacing "
          + std::to_string(side) + " m, and the kernel would be sized by " + particleProps.get<std::string>("spacing")
          + " m (particleGen writes both: run it again, with -overwrite, and remove the later times)",
            particleProps.where("spacing")
        );
    }
}

//- At the first step, error naming particleProperties' nMaterial, nBoundary or materialMass
//- unless the start time's particles (over every rank) are as many and as heavy as that
//- record says (particleGen writes both; rsmCompare's table reads the counts). A gate the record names (gateGroup) that
//- boundaryProperties does not list gets a note: it stays where it is, a fixed wall.
void checkParticleRecord
(
    const ParticleSet& particles,
    const Dictionary& particleProps,
    const BoundaryConditions& boundaries,
    long startIndex
)
{
    const Communicator& comm = Communicator::world();
    // Every rank alike: the step is the whole run's, not one part's.
    if (comm.max(startIndex) != 0) return;
    const int gateGroup = particleProps.getOrDefault<int>("gateGroup", 0);
    long nMaterial = 0, nBoundary = 0, nGate = 0;
    for (size_t i = 0; i < particles.nReal(); ++i)
    {
        if (particles.type[i] == material) ++nMaterial;
        else ++nBoundary;
        if (particles.type[i] == boundary && gateGroup > 0 && particles.group[i] == gateGroup) ++nGate;
    }
    // Over every rank of a decomposed run.
    nMaterial = comm.sum(nMaterial);
    nBoundary = comm.sum(nBoundary);
    nGate = comm.sum(nGate);
    const std::array<std::tuple<const char*, const char*, long>, 2> records
    {{
        {"nMaterial", "material", nMaterial},
        {"nBoundary", "boundary", nBoundary}
    }};
    for (const auto& [key, kind, count] : records)
    {
        if (particleProps.found(key) && particleProps.get<long>(key) != count)
        {
            throw FatalError
            (
                "the start time holds " + std::to_string(count) + " " + kind
              + " particles, not the " + particleProps.get<std::string>(key) + " that particleGen recorded"
                " (it writes both: run it again, with -overwrite, or mend the record)",
                particleProps.where(key)
            );
        }
    }
    // The record has 17 digits; a decomposed run sums in another order.
    const double mass = comm.sum(static_cast<double>(particles.materialMass()));
    if (particleProps.found("materialMass"))
    {
        const double recorded = particleProps.get<double>("materialMass");
        if (!(std::abs(mass - recorded) <= 1e-9*std::abs(recorded)))
        {
            std::ostringstream text;
            text << std::setprecision(9) << "the start time's material has a mass of " << mass
                 << ", not the " << recorded << " that particleGen recorded"
                    " (it writes both: run it again, with -overwrite, or mend the record)";
            throw FatalError(text.str(), particleProps.where("materialMass"));
        }
    }
    if (nGate > 0 && !boundaries.listsGroup(gateGroup) && comm.master())
    {
        std::cout << "Note: the gate's group " << gateGroup << " (gateGroup of " << particleProps.fileName()
                  << ") has no boundary in boundaryProperties: the gate stays, a fixed wall\n\n";
    }
}

//- Run check on every rank together: if it fails on any, every rank throws
//- that error, so no rank is left waiting in a collective call.
template<class Check>
void onEveryRank(const Check& check)
{
    std::string reason;
    std::string where;
    try
    {
        check();
    }
    catch (const FatalError& e)
    {
        reason = e.reason();
        where = e.where();
    }
    Communicator::world().throwIfAnyFailed(reason, where);
}

//- The carried fields of one model: its name and the fields' names.
struct CarriedFields
{
    //- The model, as the messages name it.
    std::string model;
    //- The names of the fields it carries.
    std::vector<std::string> names;
};

//- A run writes each model's fields together: error naming the directory if
//- a time written after step 0 holds some of one model's fields without the
//- others (the stress treatment's fields with the time scheme's history of
//- them; the scheme's own fields). A model's fields all absent (a model
//- changed for the resumed run) start afresh, with a note; initial conditions
//- (step 0) may give any of them (an initial stress), the rest start afresh.
void checkCarriedFields
(
    const std::vector<std::string>& all,
    const std::vector<std::string>& schemeOwn,
    const std::vector<std::string>& missing,
    long startIndex,
    const std::filesystem::path& startDir
)
{
    CarriedFields treatment{"stress treatment", {}};
    CarriedFields scheme{"time scheme", {}};
    for (const auto& name : all)
    {
        const bool own = std::find(schemeOwn.begin(), schemeOwn.end(), name) != schemeOwn.end();
        (own ? scheme : treatment).names.push_back(name);
    }
    for (const CarriedFields& fields : {treatment, scheme})
    {
        std::vector<std::string> absent;
        for (const auto& name : fields.names)
        {
            if (std::find(missing.begin(), missing.end(), name) != missing.end()) absent.push_back(name);
        }
        if (!absent.empty() && absent.size() < fields.names.size() && startIndex > 0)
        {
            throw FatalError
            (
                "missing carried field '" + absent.front() + "': the start time holds "
              + std::to_string(fields.names.size() - absent.size()) + " of the " + std::to_string(fields.names.size())
              + " fields of the " + fields.model + ", which a run writes together; resumed from here, the run would"
                " not follow the one that wrote it",
                FatalError::inDirectory(startDir)
            );
        }
        if (!absent.empty() && startIndex > 0)
        {
            std::cout << "Note: the start time holds none of the fields of the " << fields.model << " ("
                      << absent.front() << " ...); they start afresh, so the run does not follow the one that"
                      << " wrote it bit for bit\n\n";
        }
    }
}

} // namespace

SphCase SphCase::read(const std::filesystem::path& caseDir)
{
    const Dictionary controlDict = readDict(caseDir, "system/controlDict");
    const std::string startName = startDirectory(caseDir, TimeControl(controlDict));
    return readAt(caseDir, controlDict, caseDir, startName, std::nullopt);
}

SphCase SphCase::readDecomposed(const std::filesystem::path& caseDir)
{
    const Communicator& comm = Communicator::world();
    const std::filesystem::path root = processorDirectory(caseDir, comm.rank());
    std::vector<std::pair<scalar, std::string>> times;
    std::optional<Dictionary> controlDict;
    scalar wanted = 0;
    bool latest = true;
    onEveryRank([&]
    {
        controlDict = readDict(caseDir, "system/controlDict");
        const TimeControl control(*controlDict);
        latest = control.startFromLatest();
        wanted = control.startTime();
        const int decomposed = static_cast<int>(processorDirectories(caseDir).size());
        if (decomposed > 0 && decomposed != comm.size())
        {
            throw FatalError
            (
                "the case is decomposed into " + std::to_string(decomposed) + " subdomains (processor0 to processor"
              + std::to_string(decomposed - 1) + ") but the run has " + std::to_string(comm.size())
              + " ranks; run mpirun -np " + std::to_string(decomposed) + ", or set numberOfSubdomains and run decomposePar -force",
                FatalError::inFile(caseDir/"system/decomposeParDict")
            );
        }
        if (!std::filesystem::is_directory(root))
        {
            throw FatalError("a -parallel run needs the decomposed case: run decomposePar first", FatalError::inDirectory(root));
        }
        times = listTimes(root);
        if (times.empty()) throw FatalError("no time directory (run decomposePar first)", FatalError::inDirectory(root));
    });
    // The latest time every rank has: a run stopped while writing left it on some ranks only.
    if (latest) wanted = comm.min(times.back().first);
    const std::string startName = findTime(times, wanted);
    comm.throwIfAnyFailed
    (
        startName.empty() ? "no time directory for time " + std::to_string(wanted) + " (the other ranks have it)" : "",
        FatalError::inDirectory(root)
    );
    // This rank's own files first: an error in them must not leave the others
    // waiting in a reduction of the case's setup.
    TimeDirectory start;
    onEveryRank([&]
    {
        start = TimeDirectory::read(root/startName);
        ParticleSet::fromFields(start.fields, "time directory '" + (root/startName).string() + "'");
    });
    SphCase c;
    onEveryRank([&]
    {
        c = readAt(caseDir, *controlDict, root, startName, std::move(start));
        const auto cuts = c.start.uniform.find("decomposition");
        const std::filesystem::path cutsFile = root/startName/"uniform"/"decomposition";
        if (cuts == c.start.uniform.end())
        {
            throw FatalError("missing: the cuts of the decomposition (run decomposePar again)", FatalError::inFile(cutsFile));
        }
        Decomposition decomposition = Decomposition::read(Dictionary::readString(cuts->second, cutsFile.string()));
        c.system->decompose(std::make_unique<ProcessorDomain>(readDict(caseDir, "system/decomposeParDict"), std::move(decomposition)));
    });
    return c;
}

SphCase SphCase::readAt
(
    const std::filesystem::path& caseDir,
    const Dictionary& controlDict,
    const std::filesystem::path& timeRoot,
    const std::string& startName,
    std::optional<TimeDirectory> start
)
{
    SphCase c;
    c.caseDir = caseDir;
    c.timeRoot = timeRoot;
    c.control = std::make_unique<TimeControl>(controlDict);

    const Dictionary physical = readDict(caseDir, "constant/physicalProperties");
    physical.checkKeys({"rho0", "c0", "gamma", "g"});
    const TaitEquationOfState eos
    (
        physical.getBounded<double>("rho0", 1e-6, 1e6),
        physical.getBounded<double>("c0", 1e-6, 1e6),
        physical.getOrDefaultBounded<double>("gamma", 7.0, 1.0, 20.0)
    );
    const Vector g = physical.get<Vector>("g");

    if (controlDict.found("runUntilRest"))
    {
        c.rest = RestDetector(controlDict.subDict("runUntilRest"), g.norm());
    }
    c.staticSpeed = controlDict.getOrDefaultBounded<double>
    (
        "staticSpeed", c.rest.enabled() ? c.rest.threshold() : 0.01, 0.0, 1e6
    );

    const Dictionary particleProps = readDict(caseDir, "constant/particleProperties");
    const scalar spacing = particleProps.getBounded<double>("spacing", 1e-9, 1e6);

    const Dictionary schemesDict = readDict(caseDir, "system/sphSchemes");
    const SphSchemes schemes = SphSchemes::read(schemesDict);
    c.integrator = TimeIntegrator::create(schemesDict);

    std::unique_ptr<Rheology> rheology;
    std::unique_ptr<StressTreatment> treatment;
    if (schemes.viscous != SphSchemes::Viscous::none)
    {
        const Dictionary rheologyDict = readDict(caseDir, "constant/rheologyProperties");
        // The two choices and a coefficient block for every model either can name.
        std::vector<std::string> keys{"rheology", "stressTreatment"};
        for (const auto& n : Rheology::Selector::names()) keys.push_back(n + "Coeffs");
        for (const auto& n : StressTreatment::Selector::names()) keys.push_back(n + "Coeffs");
        rheologyDict.checkKeys(keys);
        rheology = Rheology::create(rheologyDict);
        if (schemes.viscous == SphSchemes::Viscous::stressTensor)
        {
            treatment = StressTreatment::create(rheologyDict, *rheology, eos.rho0(), eos.c0());
        }
    }

    c.startName = startName;
    const std::filesystem::path startDir = timeRoot/c.startName;
    c.start = start ? std::move(*start) : TimeDirectory::read(startDir);
    // Written with every time but the initial one, which particleGen may leave without it.
    onEveryRank([&]
    {
        if (c.start.time != 0 && !std::filesystem::exists(startDir/"uniform"/"time"))
        {
            throw FatalError
            (
                "missing: the run state of the start time (its time, step and the time scheme's state)",
                FatalError::inFile(startDir/"uniform"/"time")
            );
        }
    });
    ParticleSet particles = ParticleSet::fromFields(c.start.fields, "time directory '" + startDir.string() + "'");
    checkSpacing(particles, spacing, particleProps);

    const std::filesystem::path boundaryFile = caseDir/"constant/boundaryProperties";
    const Dictionary boundaryDict = std::filesystem::exists(boundaryFile)
      ? Dictionary::readFile(boundaryFile) : Dictionary::empty(boundaryFile.string());
    BoundaryConditions boundaries(boundaryDict, particles);
    boundaries.checkGroups(particles, c.start.time, boundaryDict);
    boundaries.checkPeriodicSpan(particles, spacing);
    checkParticleRecord(particles, particleProps, boundaries, c.start.timeIndex);

    // The side walls of a narrow channel (absent: plane strain).
    const std::filesystem::path sidewallFile = caseDir/"constant/sidewallProperties";
    std::unique_ptr<SidewallFriction> sidewalls;
    if (std::filesystem::exists(sidewallFile))
    {
        const Dictionary sidewallDict = Dictionary::readFile(sidewallFile);
        sidewalls = SidewallFriction::create(sidewallDict);
        if (sidewalls && sidewalls->limitedByMaterial() && !(treatment && rheology->frictional()))
        {
            throw FatalError
            (
                "limitByMaterialFriction bounds the side walls' friction by the material's mu(I): it needs a"
                " frictional rheology (muI, muIRegularised) and viscousTerm stressTensor",
                sidewallDict.modelCoeffs("sidewallFriction", sidewalls->name()).where("limitByMaterialFriction")
            );
        }
    }

    c.system = std::make_unique<SphSystem>
    (
        std::move(particles), schemes, spacing, eos, g, std::move(rheology),
        std::move(treatment), std::move(boundaries), std::move(sidewalls)
    );
    // Collective: before any check that one rank alone can fail.
    c.system->boundaries().outlets().checkClearOf(c.system->particles(), c.system->kernelRadius());

    // Carried model state (e.g. the stress of stressRelaxation, the time
    // scheme's history) from the start time.
    ParticleSet& p = c.system->particles();
    c.integrator->initialise(p);
    std::vector<std::string> missing;
    onEveryRank([&]
    {
        for (size_t k = 0; k < p.extraNames.size(); ++k)
        {
            const auto found = c.start.fields.scalars.find(p.extraNames[k]);
            if (found == c.start.fields.scalars.end())
            {
                missing.push_back(p.extraNames[k]);
                continue;
            }
            if (found->second.size() != p.nReal())
            {
                throw FatalError
                (
                    "field '" + p.extraNames[k] + "' has " + std::to_string(found->second.size())
                  + " values for " + std::to_string(p.nReal()) + " particles",
                    "time directory '" + startDir.string() + "'"
                );
            }
            p.extra[k] = found->second;
        }
        checkCarriedFields(p.extraNames, c.integrator->ownFields(), missing, c.start.timeIndex, startDir);
    });
    c.integrator->restore(c.start.state, missing.empty());
    if (c.start.state.count("restSince")) c.rest.setRestSince(c.start.state.at("restSince"));
    c.system->boundaries().outlets().restore(c.start.state);
    return c;
}

} // namespace gsph
