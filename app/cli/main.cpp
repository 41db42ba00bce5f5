// seeker-cli: Seeker's headless face. Every command has --help; errors go to stderr;
// exit 0 success, 1 failure (bad input, failed work), 2 usage error.
#include <cstdio>
#include <exception>
#include <csignal>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "seeker_version.h"

namespace {

using namespace seeker::cli;

// Every command: its name, its function (one file each, cmd_*.cpp) and its lines of the top help.
struct Command {
    const char* name;
    int (*run)(const seeker::cli::Argv&);
    const char* synopsis;
};
const Command kCommands[] = {
    {"scenario", cmdScenario,
     "  scenario validate FILE...   check scenario files; one error line per problem\n  scenario info FILE          describe a scenario\n  scenario "
     "generate           make a cluttered map (--level 1-4 --seed S -o FILE), or a whole\n                              random search mission "
     "(--mission)\n  scenario needs-search FILE  the best blind path against planners that look, for every T\n  scenario import GIS -o FILE a "
     "geo-referenced search mission from GeoJSON, KML, Shapefile or\n                              GeoPackage obstacles and areas (GDAL)\n"},
    {"render", cmdRender,
     "  render FILE -o OUT.svg      draw a scenario (obstacles, zones, UAV start, target routes),\n                              or flown paths with "
     "--trajectories T.json\n"},
    {"simulate", cmdSimulate, "  simulate FILE               run episodes of a policy and print their outcomes\n"},
    {"evaluate", cmdEvaluate, "  evaluate SCENARIO           the paper's metrics of a planner over N shared seeds, stored\n"},
    {"benchmark", cmdBenchmark, "  benchmark SCENARIO...       every planner on the same seeds: found-all, steps, curves\n"},
    {"runs", cmdRuns, "  runs list|show|export       the runs in the results database\n"},
    {"train", cmdTrain, "  train SCENARIO -o POLICY    train a DDPG policy (progress, checkpoints, resume)\n"},
    {"train-generalist", cmdTrainGeneralist, "  train-generalist -o POLICY  one policy for any map, trained on random search missions\n"},
    {"compare", cmdCompare, "  compare SCENARIO --policy P DDPG beside the Dijkstra benchmark on the same seeds\n"},
    {"reproduce", cmdReproduce,
     "  reproduce table2|table3     train, compare and write the paper's tables with ours (--seeds N:\n                              over N training "
     "seeds through a sweep, with 95 % intervals)\n"},
    {"sweep", cmdSweep,
     "  sweep plan|run|submit|status|collect|stats SWEEP\n                              sweeps over scenarios x seeds x settings, on this machine or "
     "as a\n                              Slurm job array; merged results and statistics\n"},
    {"export", cmdExport,
     "  export SCENARIO -o FILE     one simulated flight as a QGroundControl .plan, QGC WPL, KML or\n                              GeoJSON "
     "(--format, --planner or --policy, --seed)\n"},
    {"report", cmdReport, "  report RUN -o FILE          a stored run as PDF, HTML or CSV\n"},
    {"demo", cmdDemo, "  demo                        simulate the shipped env1 and write its picture\n"},
};

const char* kHelpHead = R"(seeker-cli - Seeker's headless mission planner

Usage: seeker-cli COMMAND [ARGS...]

Commands:
)";
const char* kHelpFoot = R"(
Options:
  --help, -h                  help for seeker-cli or for one command
  --version                   print the version

Exit status: 0 success, 1 failure, 2 usage error.
)";

void printTopHelp(std::ostream& os) {
    os << kHelpHead;
    for (const Command& c : kCommands) os << c.synopsis;
    os << kHelpFoot;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace seeker::cli;
    // A file-size limit (ulimit -f) makes a write fail like a full disk instead of killing us, so
    // the failure is reported and recorded.
    std::signal(SIGXFSZ, SIG_IGN);
    Argv args(argv + 1, argv + argc);
    if (args.empty()) {
        printTopHelp(std::cerr);
        return kExitUsage;
    }
    const std::string cmd = args[0];
    Argv rest(args.begin() + 1, args.end());
    try {
        if (cmd == "--help" || cmd == "-h" || cmd == "help") {
            printTopHelp(std::cout);
            return kExitOk;
        }
        if (cmd == "--version") {
            std::cout << "seeker-cli " << SEEKER_VERSION << "\n";
            return kExitOk;
        }
        for (const Command& c : kCommands)
            if (cmd == c.name) return c.run(rest);
        std::cerr << "seeker-cli: error: unknown command '" << cmd << "'\nTry 'seeker-cli --help'.\n";
        return kExitUsage;
    } catch (const std::exception& e) {
        // Expected failures are reported by the commands; this is the last guard.
        std::cerr << "seeker-cli " << cmd << ": internal error: " << e.what() << "\n";
        return kExitFailure;
    }
}
