#include "solver/StartChecks.H"

#include "boundaries/BoundaryConditions.H"
#include "boundaries/Outlets.H"
#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "io/DictionaryText.H"
#include "io/TimeDirectory.H"
#include "parallel/Communicator.H"
#include "particles/ParticleSet.H"
#include "particles/ParticleType.H"
#include "timeControl/TimeIntegrator.H"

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

//- The carried fields of one model: its name and the fields' names.
struct CarriedFields
{
    //- The model, as the messages name it.
    std::string model;
    //- The names of the fields it carries.
    std::vector<std::string> names;
};

} // namespace

namespace startChecks
{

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

void checkCarriedFields
(
    const std::vector<std::string>& treatmentFields,
    const std::vector<std::string>& schemeFields,
    const std::vector<std::string>& schemeHistory,
    const std::vector<std::string>& missing,
    long startIndex,
    const std::filesystem::path& startDir
)
{
    const auto absentOf = [&](const std::vector<std::string>& names)
    {
        std::vector<std::string> absent;
        for (const auto& name : names)
        {
            if (std::find(missing.begin(), missing.end(), name) != missing.end()) absent.push_back(name);
        }
        return absent;
    };
    const bool treatmentFound = absentOf(treatmentFields).empty();
    const bool schemeFound = absentOf(schemeFields).empty();
    // The scheme's history of the treatment's fields goes with both: needed where both were found.
    std::vector<std::string> scheme = schemeFields;
    if (treatmentFound && schemeFound && !schemeFields.empty())
    {
        scheme.insert(scheme.end(), schemeHistory.begin(), schemeHistory.end());
    }
    for (const CarriedFields& fields : {CarriedFields{"stress treatment", treatmentFields},
                                        CarriedFields{"time scheme", scheme}})
    {
        const std::vector<std::string> absent = absentOf(fields.names);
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
        if (!absent.empty() && startIndex > 0 && Communicator::world().master())
        {
            std::cout << "Note: the start time holds none of the fields of the " << fields.model << " ("
                      << absent.front() << " ...); they start afresh, so the run does not follow the one that"
                      << " wrote it bit for bit\n\n";
        }
    }
}

void checkRunState(const TimeDirectory& start, const TimeIntegrator& integrator, const Outlets& outlets)
{
    // The entries SolverRun writes with every time, then the scheme's and the outlets'.
    std::vector<std::string> kept{TimeDirectory::deltaTKey, TimeDirectory::restSinceKey};
    for (const auto& entry : integrator.state()) kept.push_back(entry.first);
    if (outlets.any())
    {
        for (const auto& entry : outlets.state()) kept.push_back(entry.first);
    }
    if (start.timeIndex > 0 && !start.state.count(TimeDirectory::restSinceKey))
    {
        throw FatalError
        (
            "missing: the rest timer, which every time a run writes holds; resumed from here, the run would"
            " not follow the one that wrote it",
            start.whereState(TimeDirectory::restSinceKey)
        );
    }
    // Outlets added for the resumed run start with nothing removed; one count without the other is damage.
    const bool massFound = start.state.count(Outlets::massKey) > 0;
    if (outlets.any() && start.timeIndex > 0 && massFound != (start.state.count(Outlets::countKey) > 0))
    {
        const std::string absent = massFound ? Outlets::countKey : Outlets::massKey;
        throw FatalError
        (
            "missing: the outlets' record holds the mass removed or the particles removed, not both; resumed"
            " from here, the run would not follow the one that wrote it",
            start.whereState(absent)
        );
    }
    if (outlets.any() && start.timeIndex > 0 && !massFound && Communicator::world().master())
    {
        std::cout << "Note: the start time holds no outlets' record (" << Outlets::massKey << ", " << Outlets::countKey
                  << "): the outlets start with nothing removed\n\n";
    }
    const auto restSince = start.state.find(TimeDirectory::restSinceKey);
    if (restSince != start.state.end() && restSince->second != -1
        && !(restSince->second >= 0 && restSince->second <= start.time))
    {
        throw FatalError
        (
            "expected the time the material came to rest, up to the start time " + dictionaryText::numberText(start.time)
          + ", or -1 (not at rest), found " + dictionaryText::numberText(restSince->second),
            start.whereState(TimeDirectory::restSinceKey)
        );
    }
    const auto deltaT = start.state.find(TimeDirectory::deltaTKey);
    if (deltaT != start.state.end() && !(deltaT->second > 0) && start.timeIndex > 0)
    {
        throw FatalError
        (
            "expected the last step's size, a positive number, found " + dictionaryText::numberText(deltaT->second),
            start.whereState(TimeDirectory::deltaTKey)
        );
    }
    std::string unread;
    for (const auto& entry : start.state)
    {
        if (std::find(kept.begin(), kept.end(), entry.first) == kept.end()) unread += " '" + entry.first + "'";
    }
    if (!unread.empty() && Communicator::world().master())
    {
        std::cout << "Note: the run state " << start.stateFile.string() << " holds" << unread
                  << ", which this run neither reads nor writes (another model's state, or a misspelt entry):"
                  << " ignored\n\n";
    }
}

} // namespace startChecks

} // namespace gsph
