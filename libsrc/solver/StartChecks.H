#pragma once
// The checks of a run's start state that read more than one file: the
// particles against particleGen's record of them (constant/particleProperties),
// and the fields a model carries against what a resumed run needs. Each is
// collective over the ranks of a decomposed run where it sums over them.

#include "core/Dimension.H"

#include <filesystem>
#include <string>
#include <vector>

namespace gsph
{

class BoundaryConditions;
class Dictionary;
class Outlets;
class ParticleSet;
class TimeIntegrator;
struct TimeDirectory;

namespace startChecks
{

//- Error naming particleProperties' spacing unless the material particles'
//- mean volume m/rho is that of a lattice cell of the spacing, within a
//- factor 1.25 on the side (a box filled exactly stretches its lattice by at
//- most half a spacing; compression changes rho by about 1 %).
void checkSpacing(const ParticleSet& particles, scalar spacing, const Dictionary& particleProps);

//- At the first step, error naming particleProperties' nMaterial, nBoundary or
//- materialMass unless the start time's particles (over every rank) are as many
//- and as heavy as that record says (particleGen writes both; rsmCompare's table
//- reads the counts). A gate the record names (gateGroup) that boundaryProperties
//- does not list gets a note: it stays where it is, a fixed wall.
void checkParticleRecord
(
    const ParticleSet& particles,
    const Dictionary& particleProps,
    const BoundaryConditions& boundaries,
    long startIndex
);

//- A run writes each model's fields together: error naming the directory if
//- a time written after step 0 holds some of one model's fields without the
//- others (the stress treatment's fields; the time scheme's own, with its
//- history of the treatment's fields where it holds both). A model's fields
//- all absent (a model changed for the resumed run: another treatment, or
//- another time scheme) start afresh, with a note, and so does the scheme's
//- history of fields that start afresh; initial conditions (step 0) may give
//- any of them (an initial stress), the rest start afresh.
void checkCarriedFields
(
    const std::vector<std::string>& treatmentFields,
    const std::vector<std::string>& schemeFields,
    const std::vector<std::string>& schemeHistory,
    const std::vector<std::string>& missing,
    long startIndex,
    const std::filesystem::path& startDir
);

//- The run state of the start time (its uniform/time): error naming the
//- file, line and key if the rest timer (restSince) is neither -1 nor a time
//- up to the start, or, after step 0, if it is absent, if the last step
//- (deltaT) is not positive, or if the outlets' record holds one of its two
//- counts without the other (none: outlets added for the resumed run, which
//- start with nothing removed, with a note); the scheme and the outlets check
//- their own values. A note names any entry this run neither reads nor
//- writes (another model's, or a misspelt one: ignored).
void checkRunState(const TimeDirectory& start, const TimeIntegrator& integrator, const Outlets& outlets);

} // namespace startChecks

} // namespace gsph
