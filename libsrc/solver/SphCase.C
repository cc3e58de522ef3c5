#include "solver/SphCase.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"
#include "io/TimeName.H"
#include "parallel/Communicator.H"
#include "parallel/ProcessorDirectories.H"
#include "solver/StartChecks.H"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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
    Communicator::world().onEveryRank([&]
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
    Communicator::world().onEveryRank([&]
    {
        start = TimeDirectory::read(root/startName);
        ParticleSet::fromFields(start.fields, "time directory '" + (root/startName).string() + "'");
    });
    SphCase c;
    Communicator::world().onEveryRank([&]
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
    c.name = std::filesystem::canonical(caseDir).filename().string();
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
    // The entries particleGen writes: a misspelt count would skip the check of the particles against it.
    particleProps.checkKeys({"spacing", "nMaterial", "nBoundary", "materialMass", "h0", "l0", "gateGroup"});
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
    Communicator::world().onEveryRank([&]
    {
        if (c.start.time != 0 && !dictionaryText::present(startDir/"uniform"/"time"))
        {
            throw FatalError
            (
                "missing: the run state of the start time (its time, step and the time scheme's state)",
                FatalError::inFile(startDir/"uniform"/"time")
            );
        }
    });
    ParticleSet particles = ParticleSet::fromFields(c.start.fields, "time directory '" + startDir.string() + "'");
    startChecks::checkSpacing(particles, spacing, particleProps);

    const std::filesystem::path boundaryFile = caseDir/"constant/boundaryProperties";
    const Dictionary boundaryDict = Dictionary::readFileIfPresent(boundaryFile);
    BoundaryConditions boundaries(boundaryDict, particles);
    boundaries.checkGroups(particles, c.start.time, boundaryDict);
    boundaries.checkPeriodicSpan(particles, spacing);
    boundaries.checkSymmetryPlaneWalls(particles, spacing);
    startChecks::checkParticleRecord(particles, particleProps, boundaries, c.start.timeIndex);

    // The side walls of a narrow channel (absent: plane strain).
    const std::filesystem::path sidewallFile = caseDir/"constant/sidewallProperties";
    std::unique_ptr<SidewallFriction> sidewalls;
    if (dictionaryText::present(sidewallFile))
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
    // The treatment's fields come first; the scheme adds its own and its history of them.
    const std::vector<std::string> treatmentFields = p.extraNames;
    c.integrator->initialise(p);
    const std::vector<std::string> schemeFields = c.integrator->ownFields();
    std::vector<std::string> schemeHistory;
    for (size_t k = treatmentFields.size(); k < p.extraNames.size(); ++k)
    {
        if (std::find(schemeFields.begin(), schemeFields.end(), p.extraNames[k]) == schemeFields.end())
        {
            schemeHistory.push_back(p.extraNames[k]);
        }
    }
    std::vector<std::string> missing;
    Communicator::world().onEveryRank([&]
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
            for (size_t i = 0; i < p.nReal(); ++i)
            {
                if (!std::isfinite(found->second[i]))
                {
                    throw FatalError
                    (
                        "field '" + p.extraNames[k] + "' of particle " + std::to_string(i) + " (id "
                      + std::to_string(p.id[i]) + "): expected a finite number",
                        FatalError::inFile(startDir/p.extraNames[k])
                    );
                }
            }
            p.extra[k] = found->second;
        }
        startChecks::checkCarriedFields(treatmentFields, schemeFields, schemeHistory, missing, c.start.timeIndex, startDir);
    });
    c.integrator->restore(c.start, missing.empty());
    c.system->boundaries().outlets().restore(c.start);
    startChecks::checkRunState(c.start, *c.integrator, c.system->boundaries().outlets());
    const auto restSince = c.start.state.find(TimeDirectory::restSinceKey);
    if (restSince != c.start.state.end()) c.rest.setRestSince(restSince->second);
    return c;
}

} // namespace gsph
