#include <cstdio>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "core/install_paths.h"
#include "env/rollout.h"
#include "eval/evaluate.h"
#include "render/svg.h"
#include "scenario_io/scenario_io.h"

namespace seeker::cli {

namespace {

const char* kSimulateHelp = R"(Usage: seeker-cli simulate FILE [--policy random|dijkstra] [--episodes N] [--seed S] [--json]
                           [--svg OUT.svg]

Runs N episodes (default 1) of the policy on scenario FILE. Episode k uses the seed S + k
(S defaults to 1), so any two planners given the same S face the same targets.
Prints one line per episode, or with --json one JSON object with per-episode outcomes.
--svg draws the first episode's flown path and the targets' trails.
)";

nlohmann::ordered_json outcomeJson(const EpisodeOutcome& o) {
    nlohmann::ordered_json j;
    j["seed"] = o.seed;
    j["steps"] = o.steps;
    j["targets"] = o.targets;
    j["visited"] = o.visited;
    j["success"] = o.success;
    j["terminated"] = o.terminated;
    j["truncated"] = o.truncated;
    j["obstacle_hits"] = o.obstacleHits;
    j["boundary_steps"] = o.boundarySteps;
    j["distance"] = o.distance;
    j["steps_to_last_visit"] = o.stepsToLastVisit;
    j["path_to_last_visit"] = o.pathToLastVisit;
    j["return"] = o.returnSum;
    j["return_terms"] = {{"target", o.returnTerms.target},
                         {"obstacle", o.returnTerms.obstacle},
                         {"boundary", o.returnTerms.boundary},
                         {"progress", o.returnTerms.progress},
                         {"visit", o.returnTerms.visit}};
    nlohmann::ordered_json vs = nlohmann::ordered_json::array();
    for (int v : o.visitedStep) vs.push_back(v < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v));
    j["visited_step"] = vs;
    return j;
}

}  // namespace

int cmdSimulate(const Argv& a) {
    Args args;
    std::string err;
    if (auto done =
            openCommand(a, "simulate", kSimulateHelp,
                        {{"--policy", "", true}, {"--episodes", "-n", true}, {"--seed", "", true}, {"--json", "", false}, {"--svg", "", true}}, args))
        return *done;
    if (args.positional().size() != 1) return usageError("simulate", "give exactly one scenario FILE");
    long long episodes = 1;
    unsigned long long seed = 1;
    if (!args.integer("--episodes", episodes, 1, 1000000, err) || !args.unsignedInt("--seed", seed, err)) return usageError("simulate", err);
    const std::string policyName = args.value("--policy").value_or("random");
    if (policyName != "random" && policyName != "dijkstra")
        return usageError("simulate", "unknown policy '" + policyName + "' (available: random, dijkstra)");
    auto r = loadScenarioFile(args.positional()[0]);
    if (reportFailure(r)) return kExitFailure;
    if (refusesTeam("simulate", *r.value)) return kExitFailure;
    Environment env(*r.value);
    auto policyPtr = makePlanner(policyName, env);
    Policy& policy = *policyPtr;
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    const bool json = args.has("--json");
    EpisodeTrace first;
    for (long long k = 0; k < episodes; ++k) {
        const EpisodeOutcome o = runEpisode(env, policy, seed + uint64_t(k), k == 0 ? &first : nullptr);
        if (json) {
            all.push_back(outcomeJson(o));
        } else {
            std::cout << "episode " << k << " seed " << o.seed << ": visited " << o.visited << "/" << o.targets << " in " << o.steps
                      << " steps, path " << std::fixed << std::setprecision(2) << o.distance << ", hits " << o.obstacleHits << ", return "
                      << std::setprecision(1) << o.returnSum << std::defaultfloat << "\n";
        }
    }
    if (json) {
        nlohmann::ordered_json j;
        j["scenario"] = args.positional()[0];
        j["policy"] = policy.name();
        j["seed"] = seed;
        j["episodes"] = all;
        std::cout << j.dump(2) << "\n";
    }
    if (auto svg = args.value("--svg")) {
        if (Status st = writeFileAtomic(*svg, renderScenarioSvg(*r.value, traceSvg(first))); !st) {
            return fail("simulate", *svg, ": ", st.error);
        }
    }
    return kExitOk;
}

}  // namespace seeker::cli
