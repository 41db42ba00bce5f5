// seeker-cli: Seeker's headless face. Every command has --help; errors go to stderr;
// exit 0 success, 1 failure (bad input, failed work), 2 usage error.
#include <cstdio>
#include <exception>
#include <csignal>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "seeker_version.h"

namespace seeker::cli {

int usageError(const std::string& command, const std::string& message) {
    std::cerr << "seeker-cli " << command << ": error: " << message << "\n"
              << "Try 'seeker-cli " << command << " --help'.\n";
    return kExitUsage;
}

bool wantsHelp(const Argv& args) {
    for (const auto& a : args)
        if (a == "--help" || a == "-h") return true;
    return false;
}

}  // namespace seeker::cli

namespace {

const char* kTopHelp = R"(seeker-cli - Seeker's headless mission planner

Usage: seeker-cli COMMAND [ARGS...]

Commands:
  scenario validate FILE...   check scenario files; one error line per problem
  scenario info FILE          describe a scenario
  scenario generate           make a cluttered map (--level 1-4 --seed S -o FILE), or a whole
                              random search mission (--mission)
  scenario needs-search FILE  the best blind path against planners that look, for every T
  scenario import GIS -o FILE a geo-referenced search mission from GeoJSON, KML, Shapefile or
                              GeoPackage obstacles and areas (GDAL)
  render FILE -o OUT.svg      draw a scenario (obstacles, zones, UAV start, target routes),
                              or flown paths with --trajectories T.json
  simulate FILE               run episodes of a policy and print their outcomes
  evaluate SCENARIO           the paper's metrics of a planner over N shared seeds, stored
  benchmark SCENARIO...       every planner on the same seeds: found-all, steps, curves
  runs list|show|export       the runs in the results database
  train SCENARIO -o POLICY    train a DDPG policy (progress, checkpoints, resume)
  train-generalist -o POLICY  one policy for any map, trained on random search missions
  compare SCENARIO --policy P DDPG beside the Dijkstra benchmark on the same seeds
  reproduce table2|table3     train, compare and write the paper's tables with ours (--seeds N:
                              over N training seeds through a sweep, with 95 % intervals)
  sweep plan|run|submit|status|collect|stats SWEEP
                              sweeps over scenarios x seeds x settings, on this machine or as a
                              Slurm job array; merged results and statistics
  export SCENARIO -o FILE     one simulated flight as a QGroundControl .plan, QGC WPL, KML or
                              GeoJSON (--format, --planner or --policy, --seed)
  report RUN -o FILE          a stored run as PDF, HTML or CSV
  demo                        simulate the shipped env1 and write its picture

Options:
  --help, -h                  help for seeker-cli or for one command
  --version                   print the version

Exit status: 0 success, 1 failure, 2 usage error.
)";

}  // namespace

int main(int argc, char** argv) {
    using namespace seeker::cli;
    // A file-size limit (ulimit -f) makes a write fail like a full disk instead of killing us, so
    // the failure is reported and recorded.
    std::signal(SIGXFSZ, SIG_IGN);
    Argv args(argv + 1, argv + argc);
    if (args.empty()) {
        std::cerr << kTopHelp;
        return kExitUsage;
    }
    const std::string cmd = args[0];
    Argv rest(args.begin() + 1, args.end());
    try {
        if (cmd == "--help" || cmd == "-h" || cmd == "help") {
            std::cout << kTopHelp;
            return kExitOk;
        }
        if (cmd == "--version") {
            std::cout << "seeker-cli " << SEEKER_VERSION << "\n";
            return kExitOk;
        }
        if (cmd == "scenario") return cmdScenario(rest);
        if (cmd == "render") return cmdRender(rest);
        if (cmd == "simulate") return cmdSimulate(rest);
        if (cmd == "demo") return cmdDemo(rest);
        if (cmd == "evaluate") return cmdEvaluate(rest);
        if (cmd == "runs") return cmdRuns(rest);
        if (cmd == "train") return cmdTrain(rest);
        if (cmd == "compare") return cmdCompare(rest);
        if (cmd == "reproduce") return cmdReproduce(rest);
        if (cmd == "report") return cmdReport(rest);
        if (cmd == "benchmark") return cmdBenchmark(rest);
        if (cmd == "export") return cmdExport(rest);
        if (cmd == "sweep") return cmdSweep(rest);
        if (cmd == "train-generalist") return cmdTrainGeneralist(rest);
        std::cerr << "seeker-cli: error: unknown command '" << cmd << "'\nTry 'seeker-cli --help'.\n";
        return kExitUsage;
    } catch (const std::exception& e) {
        // Expected failures are reported by the commands; this is the last guard.
        std::cerr << "seeker-cli " << cmd << ": internal error: " << e.what() << "\n";
        return kExitFailure;
    }
}
