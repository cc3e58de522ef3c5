#include "core/Application.H"

#include "core/Dimension.H"
#include "core/DimensionDispatch.H"
#include "core/FatalError.H"
#include "parallel/CollectiveError.H"
#include "parallel/Communicator.H"

#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace gsph
{

namespace po = boost::program_options;

namespace
{
//- Thrown to end the run after -help without an error.
struct HelpShown {};
}

Application::Application
(
    int argc,
    char** argv,
    const std::string& name,
    const std::string& description,
    const po::options_description& extra
)
:
    name_(name),
    start_(std::chrono::steady_clock::now())
{
    for (int k = 0; k < argc; ++k) command_ += (k ? " " : "") + std::string(argv[k]);
    po::options_description common("Options");
    common.add_options()
        ("case", po::value<std::string>()->default_value("."), "case folder")
        ("help", "print this usage and exit");
    common.add(extra);
    try
    {
        // Options spelt out in full (no guessing of abbreviations) and no words
        // besides them (none is positional).
        const auto style = (po::command_line_style::unix_style | po::command_line_style::allow_long_disguise)
            & ~po::command_line_style::allow_guessing;
        const po::positional_options_description none;
        po::store(po::command_line_parser(argc, argv).options(common).style(style).positional(none).run(), options_);
        po::notify(options_);
    }
    catch (const po::too_many_positional_options_error&)
    {
        throw FatalError("expected only options, found a word that belongs to none (try -help)", "command line of " + name);
    }
    catch (const po::error& e)
    {
        throw FatalError(std::string(e.what()) + " (try -help)", "command line of " + name);
    }
    if (options_.count("help"))
    {
        std::cout << "Usage: " << name << " [OPTIONS]\n" << description << "\n\n" << common << "\n";
        throw HelpShown();
    }
    caseDir_ = std::filesystem::absolute(options_["case"].as<std::string>()).lexically_normal();
    if (caseDir_.filename().empty()) caseDir_ = caseDir_.parent_path();
    if (!std::filesystem::is_directory(caseDir_))
    {
        throw FatalError
        (
            "case folder '" + caseDir_.string() + "' "
          + (std::filesystem::exists(caseDir_) ? "is not a folder (give the case's folder, not a file in it)"
                                               : "does not exist"),
            "-case"
        );
    }
}

int Application::main
(
    int argc,
    char** argv,
    const std::string& name,
    const std::string& description,
    const po::options_description& extra,
    const std::function<int(Application&)>& body
)
{
    // Only the master rank of a parallel run writes the log.
    std::ostringstream discarded;
    std::streambuf* log = std::cout.rdbuf();
    const auto finish = [&](int code)
    {
        std::cout << std::flush;
        std::cout.rdbuf(log);
        Communicator::stop();
        return code;
    };
    const auto report = [&](const std::string& reason, const std::string& where)
    {
        std::cout << std::flush;
        std::cerr << "\n--> FATAL ERROR in " << name << "\n    " << reason << "\n";
        if (!where.empty()) std::cerr << "    at " << where << "\n";
        std::cerr << "\nFOAM exiting\n" << std::flush;
    };
    const Communicator& comm = Communicator::world();
    try
    {
        Application app(argc, argv, name, description, extra);
        DimensionDispatch::runMatchingBuild(app.caseDir(), argv);
        if (app.parallel())
        {
            Communicator::start();
            if (!comm.master()) std::cout.rdbuf(discarded.rdbuf());
        }
        app.banner();
        return finish(body(app));
    }
    catch (const HelpShown&)
    {
        return finish(0);
    }
    catch (const CollectiveError& e)
    {
        if (comm.master()) report(e.reason(), e.where());
        return finish(1);
    }
    catch (const FatalError& e)
    {
        if (!comm.parallel()) return finish((report(e.reason(), e.where()), 1));
        report("processor " + std::to_string(comm.rank()) + ": " + e.reason(), e.where());
        Communicator::abort(1);
    }
    catch (const std::exception& e)
    {
        if (!comm.parallel()) return finish((report(e.what(), ""), 1));
        report("processor " + std::to_string(comm.rank()) + ": " + e.what(), "");
        Communicator::abort(1);
    }
}

void Application::banner() const
{
    const std::time_t now = std::time(nullptr);
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    std::cout
        << "/*---------------------------------------------------------------------------*\\\n"
        << "  granularSPH " << GSPH_VERSION << "  |  " << name_ << "\n"
        << "\\*---------------------------------------------------------------------------*/\n"
        << "Exec   : " << command_ << "\n"
        << "Date   : " << std::put_time(std::localtime(&now), "%b %d %Y %H:%M:%S") << "\n"
        << "Case   : " << caseDir_.string() << "\n"
        << "nThreads : " << threads << "\n";
    const Communicator& comm = Communicator::world();
    if (comm.parallel()) std::cout << "nProcs : " << comm.size() << "\n";
    std::cout
        << "Dimension : " << dim << "\n\n";
}

double Application::executionTime() const
{
    return static_cast<double>(std::clock())/CLOCKS_PER_SEC;
}

double Application::clockTime() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Application::timesLine() const
{
    std::ostringstream line;
    line << std::fixed << std::setprecision(2) << "ExecutionTime = " << executionTime()
         << " s  ClockTime = " << clockTime() << " s";
    return line.str();
}

} // namespace gsph
