// What the commands share: the opening (help, options, usage errors), error lines, the results
// table, the store and trajectory outputs, the shipped scenarios' folder.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "agent/session.h"
#include "scenario/describe.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/install_paths.h"
#include "eval/record.h"
#include "render/svg.h"
#include "store/store.h"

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

std::optional<int> openCommand(const Argv& argv, const char* command, const char* help, const std::vector<OptionSpec>& options, Args& args) {
    if (wantsHelp(argv)) {
        std::cout << help;
        return kExitOk;
    }
    std::string err;
    if (!args.parse(argv, options, err)) return usageError(command, err);
    return std::nullopt;
}

int failWith(const std::string& command, const std::string& message) {
    std::cerr << "seeker-cli " << command << ": error: " << message << "\n";
    return kExitFailure;
}

SvgOptions traceSvg(const EpisodeTrace& tr) {
    SvgOptions opt;
    opt.showRoutes = false;
    for (size_t i = 0; !tr.targets.empty() && i < tr.targets[0].size(); ++i) {
        SvgPath p;
        for (const auto& step : tr.targets) p.points.push_back(step[i]);
        p.color = i == 0 ? "#1f77b4" : "#17becf";
        p.width = 0.18;
        p.label = "target " + std::to_string(i) + (i == 0 ? " (leader)" : "");
        opt.paths.push_back(p);
    }
    SvgPath u;
    u.points = tr.uav;
    u.color = "#d62728";
    u.label = "UAV";
    opt.paths.push_back(u);
    for (int s : tr.hitSteps) opt.marks.push_back(tr.uav[size_t(s)]);
    return opt;
}

std::string scenarioDirectory() { return shippedDirectory(ShippedData::Scenarios); }

namespace {

std::string cell(const Stat& s, int precision) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(precision) << s.mean;
    if (s.n > 1) os << " ±" << std::setprecision(precision) << s.stddev;
    return os.str();
}

// Pads to a width counted in characters, not bytes ("±" is two bytes).
std::string pad(const std::string& s, size_t width) {
    size_t chars = 0;
    for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
    return s + std::string(chars < width ? width - chars : 1, ' ');
}
std::string fixed(double v, int precision) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(precision) << v;
    return os.str();
}
}  // namespace

void printTable(std::ostream& os, const std::vector<EvalResult>& results) {
    size_t name = 16;  // as wide as the longest planner's name ("generalist-lookahead") and a space
    for (const auto& r : results) name = std::max(name, r.planner.size() + 2);
    os << pad("planner", name) << pad("success %", 13) << pad("all found %", 13) << pad("path length", 16) << pad("steps", 13) << pad("hits/ep", 13)
       << pad("hit % steps", 13) << pad("decide ms/st", 14) << "plan ms/ep\n";
    for (const auto& r : results) {
        const auto s = r.summary();
        os << pad(r.planner, name) << pad(cell(s.successRate, 1), 13) << pad(cell(s.episodeSuccessRate, 1), 13) << pad(cell(s.pathLength, 2), 16)
           << pad(cell(s.steps, 1), 13) << pad(cell(s.obstacleHits, 2), 13) << pad(cell(s.hitPercentSteps, 2), 13)
           << pad(fixed(s.decisionMsPerStep.mean, 4), 14) << fixed(s.planningMs.mean, 2) << "\n";
    }
}

std::string teamRefusal(const Scenario& s, const std::string& command) {
    return oneUavRefusal(s, command, "benchmark flies a team: its planners, the speed-up over one UAV and the team lower bound");
}

bool refusesTeam(const std::string& command, const Scenario& s) {
    if (s.teamSize() == 1) return false;
    std::cerr << "seeker-cli " << command << ": error: " << teamRefusal(s, command) << "\n";
    return true;
}

std::unique_ptr<Policy> plannerFor(const std::string& name, const std::string& policyFile, const Environment& env, Status& error,
                                   const std::string& generalistFile) {
    if (env.teamSize() > 1) return error = Status::failure(teamRefusal(env.scenario(), "this command"), ErrorKind::BadInput), nullptr;
    if (!policyFile.empty()) return makeTrainedPolicy(policyFile, env, error);
    return makeAnyPlanner(name, env, error, generalistFile);
}

std::string generalistFileMisuse(const Args& args, const std::vector<std::string>& planners, const std::string& option, bool policyReplacesPlanner) {
    if (!args.has("--generalist")) return {};
    if (args.value("--generalist")->empty()) return "--generalist needs a file";
    if (policyReplacesPlanner && args.has("--policy"))
        return "give --policy FILE (a file's policy flown alone) or --generalist FILE (the file the learned planners fly), not both";
    if (fliesGeneralistFile(planners)) return {};
    if (option == "--planners") return "--generalist FILE is flown by the learned planners: add generalist or generalist-lookahead to --planners";
    const std::string given = planners.size() == 1 && !planners[0].empty() ? " (" + planners[0] + " flies no generalist file)" : "";
    return "--generalist FILE is flown by the learned planners: add --planner generalist or --planner generalist-lookahead" + given;
}

bool openStoreUnlessNoStore(const Args& args, const std::string& command, std::unique_ptr<Store>& store) {
    if (args.has("--no-store")) return true;
    Status err;
    store = Store::open(args.value("--db").value_or(Store::defaultPath()), Store::Mode::ReadWrite, err);
    if (store) return true;
    std::cerr << "seeker-cli " << command << ": error: " << err.error << "\n(use --no-store to run without recording)\n";
    return false;
}

bool storeEvaluation(const std::string& command, Store& store, const Scenario& s, RunKind kind, uint64_t seed, const std::string& configJson,
                     const std::vector<EvalResult>& results, int64_t& runId, const std::string& failure) {
    if (Status st = recordEvaluation(store, s, kind, seed, configJson, results, runId, failure); !st) {
        std::cerr << "seeker-cli " << command << ": error: results not fully stored: " << st.error
                  << (runId ? "; run " + std::to_string(runId) + " is marked failed" : std::string()) << "\n";
        runId = 0;
        return false;
    }
    return true;
}

bool TrajectoryOutput::open(const std::optional<std::string>& path, const Scenario& s) {
    if (!path) return true;
    path_ = *path;
    if (Status err = writer_.open(path_, s); !err) {
        std::cerr << "seeker-cli " << command_ << ": error: " << path_ << ": " << err.error << "\n";
        return false;
    }
    active_ = true;
    return true;
}

void TrajectoryOutput::attach(EvalConfig& cfg) {
    if (!active_) return;
    cfg.onEpisode = [this](const std::string& planner, const EvaluatedEpisode& e) {
        const Status err = writer_.add(trajectoryFromEpisode(planner, e));
        if (err) return true;
        std::cerr << "seeker-cli " << command_ << ": error: " << path_ << ": " << err.error << "\n";
        failed_ = true;
        failure_ = "the trajectory file " + path_ + " could not be written (" + err.error + "): the evaluation stopped";
        return false;  // stop: the file cannot hold the rest
    };
}

bool TrajectoryOutput::finish() {
    if (!active_) return true;
    if (failed_) return false;
    const Status err = writer_.commit();
    if (err) return true;
    std::cerr << "seeker-cli " << command_ << ": error: " << path_ << ": " << err.error << "\n";
    failure_ = "the trajectory file " + path_ + " could not be written (" + err.error + ")";
    return false;
}

}  // namespace seeker::cli
