// granularSPHFoam: weakly compressible SPH solver for granular (mu(I)) and
// Newtonian flows on an OpenFOAM-style case folder.

#include "core/Application.H"
#include "solver/SolverRun.H"

int main(int argc, char** argv)
{
    return gsph::Application::main
    (
        argc, argv, "granularSPHFoam",
        "Runs the SPH solver on a case from its latest (or start) time directory to endTime,\n"
        "or until the material comes to rest; writes time directories and VTK/.\n"
        "With -parallel (under mpirun -np N) each rank runs its subdomain of a case\n"
        "decomposed by decomposePar, in processor<rank>/.",
        []
        {
            boost::program_options::options_description options("Parallel");
            options.add_options()("parallel", "run on the decomposed case (processor*/) under MPI");
            return options;
        }(),
        [](gsph::Application& app)
        {
            gsph::SolverRun run(app);
            return run.run();
        }
    );
}
