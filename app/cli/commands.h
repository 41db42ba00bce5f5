#pragma once
// The CLI's commands (one file each, cmd_*.cpp, listed in main.cpp's table) and what they share
// (common.cpp): the opening, error lines, the results table, the store and trajectory outputs.
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/diagnostic.h"
#include "eval/evaluate.h"
#include "eval/trajectories.h"
#include "render/svg.h"
#include "store/records.h"

namespace seeker {
class Store;
}

namespace seeker::cli {

using Argv = std::vector<std::string>;

int cmdScenario(const Argv& args);
int cmdRender(const Argv& args);
int cmdSimulate(const Argv& args);
int cmdDemo(const Argv& args);
int cmdEvaluate(const Argv& args);
int cmdRuns(const Argv& args);
int cmdTrain(const Argv& args);
int cmdCompare(const Argv& args);
int cmdReproduce(const Argv& args);
int cmdReport(const Argv& args);
int cmdBenchmark(const Argv& args);
int cmdExport(const Argv& args);
int cmdSweep(const Argv& args);
int cmdTrainGeneralist(const Argv& args);
int scenarioImport(const Argv& args);

// Table II's layout, one row per result.
void printTable(std::ostream& os, const std::vector<EvalResult>& results);
// A planner by name (the learned ones flying generalistFile, empty: the shipped one), or a trained
// policy from its file when policyFile is given.
std::unique_ptr<Policy> plannerFor(const std::string& name, const std::string& policyFile, const Environment& env, Status& error,
                                   const std::string& generalistFile = "");
// --generalist FILE is flown by the learned planners only: the usage error when none of
// `planners` (those the command was given, by `option`: "--planner" or "--planners") is one of
// them, or when --generalist comes beside a --policy that replaces the planner (evaluate,
// export); empty when the use is fine.
std::string generalistFileMisuse(const Args& args, const std::vector<std::string>& planners, const std::string& option, bool policyReplacesPlanner);
// A command that flies one UAV given a team mission: says so on stderr (true) rather than fly
// its first UAV alone.
bool refusesTeam(const std::string& command, const Scenario& s);

// Prints every diagnostic of a failed load on stderr; true when the load failed.
template <class T> bool reportFailure(const Loaded<T>& loaded) {
    for (const auto& d : loaded.errors) std::cerr << d.str() << "\n";
    return !loaded.ok();
}
// Opens the results database unless the command was given --no-store (then store stays null);
// false, with the reason and the --no-store hint on stderr, when it cannot.
bool openStoreUnlessNoStore(const Args& args, const std::string& command, std::unique_ptr<Store>& store);
// An evaluation's results stored as a run (eval/record.h); false when not fully stored, said on
// stderr with the run marked failed, runId then 0 (nothing to point at as stored).
bool storeEvaluation(const std::string& command, Store& store, const Scenario& s, RunKind kind, uint64_t seed, const std::string& configJson,
                     const std::vector<EvalResult>& results, int64_t& runId, const std::string& failure = {});
// --trajectories FILE: opened before any episode runs, each episode written as it ends (memory:
// one episode), the file in place at finish(). Errors are reported on stderr as they happen.
class TrajectoryOutput {
public:
    TrajectoryOutput(std::string command) : command_(std::move(command)) {}
    // No path: does nothing. False (reported) when the output cannot be written.
    bool open(const std::optional<std::string>& path, const Scenario& s);
    void attach(EvalConfig& cfg);
    bool finish();                                           // true when nothing was asked or the file was written whole
    const std::string& failure() const { return failure_; }  // why it was not, for the stored run

private:
    std::string command_, path_, failure_;
    bool active_ = false, failed_ = false;
    TrajectoryWriter writer_;
};

// The shipped scenarios: $SEEKER_SCENARIO_DIR, else <prefix>/share/seeker/scenarios beside an
// installed executable, else the source tree this was built from.
std::string scenarioDirectory();
// A flown episode's paths (the targets', the UAV's) and hits for an SVG of its scene.
SvgOptions traceSvg(const EpisodeTrace& tr);

// Prints "seeker-cli CMD: error: MSG" and the hint to use --help; returns kExitUsage.
int usageError(const std::string& command, const std::string& message);
bool wantsHelp(const Argv& args);
// The opening every command shares: with --help or -h its help goes to stdout (exit 0);
// otherwise the options are parsed into args, a problem a usage error (exit 2). The exit status
// to return at once, or nullopt to go on.
std::optional<int> openCommand(const Argv& argv, const char* command, const char* help, const std::vector<OptionSpec>& options, Args& args);
// Prints "seeker-cli CMD: error: " and the parts, streamed, on stderr; returns kExitFailure.
int failWith(const std::string& command, const std::string& message);
template <class... Parts> int fail(const std::string& command, const Parts&... parts) {
    std::ostringstream os;
    (os << ... << parts);
    return failWith(command, os.str());
}

}  // namespace seeker::cli
