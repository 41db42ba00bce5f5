#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "agent/session.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "eval/compare.h"
#include "eval/record.h"
#include "eval/trajectories.h"
#include "scenario_io/scenario_io.h"
#include "seeker_version.h"
#include "store/store.h"
#include "cli/sweep_exec.h"
#include "sweep/sweep.h"

namespace seeker::cli {

namespace {

const char* kCompareHelp = R"(Usage: seeker-cli compare SCENARIO --policy POLICY [--planner NAME] [--generalist FILE]
                          [--episodes N] [--seed S] [--json] [--trajectories OUT.json]
                          [--db PATH] [--no-store]

Flies the trained POLICY (DDPG) and a planner on the same N episodes (default 20, seeds S,
S+1, ...; S = 1), prints one row each in Table II's layout and a sentence saying which did
better (more episodes with every target found, then fewer median steps). The planner is the
paper's Dijkstra benchmark unless --planner names another (oracle, dijkstra-exact, lawnmower,
expanding-square, belief-greedy, belief-lookahead, random, or the learned generalist and
generalist-lookahead, flying the shipped generalist or --generalist FILE); beside the benchmark,
the paper's numbers are printed
for the paper's own maps as shipped (an edited env4 is not the paper's). The comparison is
stored as one run. Every planner at once: seeker-cli benchmark.
)";

void printPaper(std::ostream& os, const std::optional<PaperRow>& p) {
    if (!p) return;
    os << "\npaper (Table " << p->table << ", " << p->label << "): success " << p->successDdpg << " / " << p->successBench << " %, path "
       << p->pathDdpg << " / " << p->pathBench << ", steps " << p->stepsDdpg << " / " << p->stepsBench << ", hits " << p->hitsDdpg << " / "
       << p->hitsBench << "  (DDPG / benchmark)\n";
}

nlohmann::ordered_json comparisonJson(const Scenario& s, const Comparison& c, long long episodes, uint64_t seed, int64_t runId) {
    nlohmann::ordered_json j;
    j["scenario"] = s.name;
    j["episodes"] = episodes;
    j["seed"] = seed;
    j["ddpg"] = c.first.json();
    j["benchmark"] = c.second.json();
    j["verdict"] = {{"better", c.verdict.better < 0 ? "neither" : c.verdict.better == 0 ? "policy" : "planner"}, {"sentence", c.verdict.sentence}};
    if (const auto& p = c.paper)
        j["paper"] = {{"table", p->table},
                      {"success", {p->successDdpg, p->successBench}},
                      {"path_length", {p->pathDdpg, p->pathBench}},
                      {"steps", {p->stepsDdpg, p->stepsBench}},
                      {"obstacle_hits_per_episode", {p->hitsDdpg, p->hitsBench}}};
    if (runId) j["run_id"] = runId;
    return j;
}

}  // namespace

int cmdCompare(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "compare", kCompareHelp,
                                {{"--policy", "", true},
                                 {"--planner", "", true},
                                 {"--generalist", "", true},
                                 {"--episodes", "-n", true},
                                 {"--seed", "", true},
                                 {"--json", "", false},
                                 {"--trajectories", "", true},
                                 {"--db", "", true},
                                 {"--no-store", "", false}},
                                args))
        return *done;
    if (args.positional().size() != 1) return usageError("compare", "give exactly one SCENARIO file");
    if (!args.has("--policy")) return usageError("compare", "--policy POLICY is required");
    long long episodes = 20;
    unsigned long long seed = 1;
    if (!args.integer("--episodes", episodes, 1, 100000, err) || !args.unsignedInt("--seed", seed, err)) return usageError("compare", err);
    auto loaded = loadScenarioFile(args.positional()[0]);
    if (reportFailure(loaded)) return kExitFailure;
    const Scenario& s = *loaded.value;
    if (refusesTeam("compare", s)) return kExitFailure;
    Environment env(s);
    const std::string plannerName = args.value("--planner").value_or("dijkstra");
    const std::string generalist = args.value("--generalist").value_or("");
    if (const std::string e = generalistFileMisuse(args, {args.value("--planner").value_or("")}, "--planner", false); !e.empty())
        return usageError("compare", e);
    Status opened;
    auto bench = makeAnyPlanner(plannerName, env, opened, generalist);
    if (!bench && isLearnedPlanner(plannerName)) return fail("compare", opened.error);  // its file cannot fly here
    if (!bench) return usageError("compare", opened.error);
    auto ddpg = makeTrainedPolicy(*args.value("--policy"), env, opened);
    if (!ddpg) {
        return fail("compare", opened.error);
    }
    std::unique_ptr<Store> store;
    if (!openStoreUnlessNoStore(args, "compare", store)) return kExitFailure;
    TrajectoryOutput trajectories("compare");
    if (!trajectories.open(args.value("--trajectories"), s)) return kExitFailure;
    EvalConfig cfg;
    cfg.episodes = int(episodes);
    cfg.seed = seed;
    cfg.tracesKept = store ? kStoredTrajectoriesPerPlanner : 0;  // what the database keeps
    cfg.tracesKeptMaxSteps = kMaxStoredTrajectorySteps;
    trajectories.attach(cfg);
    const Comparison c = compareOnSameSeeds(s, env, *ddpg, *bench, cfg);
    if (const std::string n = bench->notice(); !n.empty()) std::cerr << "seeker-cli compare: note: " << n << "\n";
    const std::vector<EvalResult> results = {c.first, c.second};
    int status = kExitOk;
    if (!trajectories.finish()) status = kExitFailure;
    int64_t runId = 0;
    if (store) {
        nlohmann::ordered_json config = {{"policy", *args.value("--policy")},
                                         {"planner", plannerName},
                                         {"episodes", episodes},
                                         {"seed", seed},
                                         {"scenario_file", args.positional()[0]}};
        if (!generalist.empty()) config["generalist"] = generalist;
        if (!storeEvaluation("compare", *store, s, RunKind::Compare, seed, config.dump(), results, runId, trajectories.failure()))
            status = kExitFailure;
    }
    if (args.has("--json")) {
        std::cout << comparisonJson(s, c, episodes, seed, runId).dump(2) << "\n";
        return status;
    }
    std::cout << "scenario " << s.name << ", " << episodes << " episodes, seeds " << seed << ".." << seed + uint64_t(episodes) - 1 << "\n\n";
    printTable(std::cout, results);
    std::cout << "\n" << c.verdict.sentence << "\n";
    printPaper(std::cout, c.paper);
    if (runId) std::cout << "stored as run " << runId << "\n";
    return status;
}

}  // namespace seeker::cli
