#pragma once
// Reading a case folder into a ready SphSystem: system/controlDict,
// system/sphSchemes (with the time scheme), constant/physicalProperties, constant/particleProperties,
// constant/rheologyProperties, constant/boundaryProperties and the start time.

#include "io/TimeDirectory.H"
#include "sph/SphSystem.H"
#include "timeControl/TimeIntegrator.H"
#include "timeControl/RestDetector.H"
#include "timeControl/TimeControl.H"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace gsph
{

class Dictionary;

//- Everything a solver run needs from a case folder.
struct SphCase
{
    //- The case folder.
    std::filesystem::path caseDir;
    //- The case's name: the case folder's, links resolved (one VTK series whatever path reaches it).
    std::string name;
    //- Where the time directories are: the case folder, or processorN in a decomposed run.
    std::filesystem::path timeRoot;
    //- Time and write control.
    std::unique_ptr<TimeControl> control;
    //- Run-until-rest detector (disabled unless system/controlDict has runUntilRest).
    RestDetector rest;
    //- Speed below which a material particle is flagged static.
    scalar staticSpeed = 0.01;
    //- The time directory the run starts from.
    TimeDirectory start;
    //- Name of the start time directory.
    std::string startName;
    //- The SPH system at the start time.
    std::unique_ptr<SphSystem> system;
    //- The time integrator (timeScheme of system/sphSchemes).
    std::unique_ptr<TimeIntegrator> integrator;

    //- Read the case; every error names the file, line and key.
    static SphCase read(const std::filesystem::path& caseDir);

    //- Read this rank's part of a decomposed case (processorN, from the latest
    //- time every rank has, or startTime) with system/decomposeParDict; collective:
    //- an error on any rank is thrown on all of them.
    static SphCase readDecomposed(const std::filesystem::path& caseDir);

private:
    //- Read the case (its system/controlDict already parsed) with its time
    //- directories under timeRoot, starting from startName, whose contents are
    //- start if given (read here, after the dictionaries, if not).
    static SphCase readAt
    (
        const std::filesystem::path& caseDir,
        const Dictionary& controlDict,
        const std::filesystem::path& timeRoot,
        const std::string& startName,
        std::optional<TimeDirectory> start
    );
};

} // namespace gsph
