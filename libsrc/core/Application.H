#pragma once
// What every application shares: `-case DIR` and `-help` (Boost.Program_options),
// the OpenFOAM-style banner, execution and clock times, and turning a
// FatalError into "FATAL ERROR" on stderr with exit code 1. An application
// that offers `-parallel` starts MPI for it: only the master rank logs, an
// error every rank meets together is reported once, and one that a single
// rank meets alone aborts all of them with its message.

#include <boost/program_options.hpp>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

namespace gsph
{

//- Command line, case folder and log conventions of one application run.
class Application
{
public:
    //- Parse the command line of application name with its own extra options.
    Application
    (
        int argc,
        char** argv,
        const std::string& name,
        const std::string& description,
        const boost::program_options::options_description& extra
    );

    //- Run body with the parsed application; returns the process exit code.
    static int main
    (
        int argc,
        char** argv,
        const std::string& name,
        const std::string& description,
        const boost::program_options::options_description& extra,
        const std::function<int(Application&)>& body
    );

    //- The case folder (absolute).
    const std::filesystem::path& caseDir() const { return caseDir_; }

    //- The parsed options.
    const boost::program_options::variables_map& options() const { return options_; }

    //- True for a -parallel run (an application that offers the option).
    bool parallel() const { return options_.count("parallel") > 0; }

    //- Print the banner: version, command, case, date and threads.
    void banner() const;

    //- CPU seconds used so far.
    double executionTime() const;

    //- Wall seconds since start.
    double clockTime() const;

    //- "ExecutionTime = x s  ClockTime = y s".
    std::string timesLine() const;

private:
    //- Application name.
    std::string name_;
    //- The command line as typed.
    std::string command_;
    //- The case folder.
    std::filesystem::path caseDir_;
    //- Parsed options.
    boost::program_options::variables_map options_;
    //- Start of the run.
    std::chrono::steady_clock::time_point start_;
};

} // namespace gsph
