#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "agent/session.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "eval/evaluate.h"
#include "eval/record.h"
#include "eval/trajectories.h"
#include "scenario_io/scenario_io.h"
#include "store/store.h"

namespace seeker::cli {

namespace {

const char* kEvaluateHelp = R"(Usage: seeker-cli evaluate SCENARIO [--planner NAME | --policy POLICY] [--generalist FILE]
                           [--episodes N] [--seed S] [--json] [--trajectories OUT.json]
                           [--db PATH] [--no-store] [--sensor-off]

Runs N episodes (default 20) of the planner on SCENARIO with seeds S, S+1, ... (default S = 1),
so planners evaluated with the same S face the same target trajectories. Prints the paper's
metrics (Table II's columns, mean and spread), or with --json one JSON object with the means
(success_rate, episode_success_rate, path_length, steps, obstacle_hits_per_episode), the
spread of every metric and per-episode rows.

  --planner NAME        dijkstra (the paper's benchmark, greedy earliest intercept; default),
                        dijkstra-exact (best visit order by dynamic programming, H <= 8),
                        oracle (perfect knowledge, the fewest steps: a lower bound),
                        lawnmower, expanding-square, belief-greedy, belief-lookahead
                        (search planners that see only what the UAV may know), random,
                        generalist (the learned policy alone) and generalist-lookahead (the
                        look-ahead planner guided by it)
  --policy POLICY       a trained policy (checkpoint from seeker-cli train)
  --generalist FILE     the generalist file generalist and generalist-lookahead fly (from
                        seeker-cli train-generalist; default the shipped one)
  --trajectories FILE   write every episode's trajectory as it ends (format: docs/trajectories.md)
  --db PATH             results database (default $XDG_DATA_HOME/seeker/seeker.db)
  --no-store            do not record the run in the database
  --sensor-off          the UAV's sensor sees nothing (the belief still learns that nothing was
                        seen where it looked): the planner flies its search plan to T, as it would
                        up to its first sighting (tools/open_loop_headroom.py); with --no-store

A team mission (a scenario with "uavs") is flown by a team planner: lawnmower, expanding-square,
belief-greedy (default), belief-lookahead, random, generalist, generalist-lookahead (docs/team.md);
its trajectory file (version 2) holds every UAV's positions and moves.
)";

void printEvaluationJson(const EvalResult& r, const Scenario& s, int64_t runId) {
    nlohmann::ordered_json j = r.json();
    j["scenario"] = s.name;
    j["scenario_hash"] = scenarioHash(s);
    if (runId) j["run_id"] = runId;
    std::cout << j.dump(2) << "\n";
}

void printEvaluation(const EvalResult& r, const Scenario& s, const std::string& file, uint64_t seed, const std::string& db, int64_t runId) {
    std::cout << "scenario " << s.name << " (" << file << "), " << r.episodes.size() << " episodes, seeds " << seed << ".."
              << seed + r.episodes.size() - 1 << "\n\n";
    printTable(std::cout, {r});
    std::cout << "\n(mean ±sample standard deviation; path length and steps until the last visit, or T)\n";
    if (runId) std::cout << "stored as run " << runId << " in " << db << "\n";
}

}  // namespace

int cmdEvaluate(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "evaluate", kEvaluateHelp,
                                {{"--planner", "", true},
                                 {"--episodes", "-n", true},
                                 {"--seed", "", true},
                                 {"--json", "", false},
                                 {"--trajectories", "", true},
                                 {"--db", "", true},
                                 {"--no-store", "", false},
                                 {"--policy", "", true},
                                 {"--generalist", "", true},
                                 {"--sensor-off", "", false}},
                                args))
        return *done;
    if (args.has("--policy") && args.has("--planner")) return usageError("evaluate", "give --planner or --policy, not both");
    if (args.positional().size() != 1) return usageError("evaluate", "give exactly one SCENARIO file");
    if (args.has("--sensor-off") && !args.has("--no-store"))
        return usageError("evaluate", "--sensor-off flies a UAV that cannot see, which is no evaluation to store: add --no-store");
    long long episodes = 20;
    unsigned long long seed = 1;
    if (!args.integer("--episodes", episodes, 1, 100000, err) || !args.unsignedInt("--seed", seed, err)) return usageError("evaluate", err);
    auto loaded = loadScenarioFile(args.positional()[0]);
    if (reportFailure(loaded)) return kExitFailure;
    const Scenario& s = *loaded.value;
    const bool isTeam = s.teamSize() > 1;
    // A team mission: a team planner (default belief-greedy with sequential allocation).
    const std::string plannerName = args.value("--planner").value_or(isTeam ? "belief-greedy" : "dijkstra");
    if (const std::string e = generalistFileMisuse(args, {args.value("--planner").value_or("")}, "--planner", true); !e.empty())
        return usageError("evaluate", e);
    const std::string generalistFile = args.value("--generalist").value_or("");
    Environment env(s);
    env.setSensorOff(args.has("--sensor-off"));
    const std::string policyFile = args.value("--policy").value_or("");
    Status opened;
    if (isTeam && !policyFile.empty())
        return usageError("evaluate", s.name + " is a team mission: give --planner NAME (a team flies generalist files as generalist)");
    std::unique_ptr<TeamPolicy> team = isTeam ? makeAnyTeamPlanner(plannerName, env, opened, generalistFile) : nullptr;
    auto planner = isTeam ? nullptr : plannerFor(plannerName, policyFile, env, opened, generalistFile);
    if (!planner && !team && policyFile.empty() && generalistFile.empty()) return usageError("evaluate", opened.error);
    if (!planner && !team) {
        return fail("evaluate", opened.error);
    }
    const std::string flying = team ? team->name() : planner->name();
    std::unique_ptr<Store> store;
    if (!openStoreUnlessNoStore(args, "evaluate", store)) return kExitFailure;
    TrajectoryOutput trajectories("evaluate");
    if (!trajectories.open(args.value("--trajectories"), s)) return kExitFailure;
    EvalConfig cfg;
    cfg.episodes = int(episodes);
    cfg.seed = seed;
    cfg.tracesKept = store ? kStoredTrajectoriesPerPlanner : 0;  // what the database keeps
    cfg.tracesKeptMaxSteps = kMaxStoredTrajectorySteps;
    trajectories.attach(cfg);
    const bool tty = ::isatty(2);
    auto progress = [&](int done, int total) {
        if (tty) std::cerr << "\r" << flying << ": episode " << done << "/" << total << std::flush;
    };
    EvalResult r = team ? evaluate(env, *team, cfg, {}, progress) : evaluate(env, *planner, cfg, {}, progress);
    if (tty) std::cerr << "\r\033[K";
    if (const std::string n = team ? team->notice() : planner->notice(); !n.empty()) std::cerr << "seeker-cli evaluate: note: " << n << "\n";
    int status = kExitOk;
    if (!trajectories.finish()) status = kExitFailure;
    int64_t runId = 0;
    if (store) {
        nlohmann::ordered_json config = {{"planner", flying}, {"episodes", episodes}, {"seed", seed}, {"scenario_file", args.positional()[0]}};
        if (!policyFile.empty()) config["policy"] = policyFile;
        if (!generalistFile.empty()) config["generalist"] = generalistFile;
        if (!storeEvaluation("evaluate", *store, s, RunKind::Evaluate, seed, config.dump(), {r}, runId, trajectories.failure()))
            status = kExitFailure;
    }
    if (args.has("--json"))
        printEvaluationJson(r, s, runId);
    else
        printEvaluation(r, s, args.positional()[0], seed, runId ? store->path() : std::string(), runId);
    return status;
}

}  // namespace seeker::cli
