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

const char* kDemoHelp = R"(Usage: seeker-cli demo [--scenario FILE] [-o OUT.svg] [--seed S] [--policy dijkstra|random]

Simulates one episode of the shipped env1 scenario (or FILE) headless, flown by the Dijkstra
benchmark (or --policy), and writes its picture (default out/demo-env1.svg): the map, the
UAV's path and the targets' trails.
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

}  // namespace

std::string scenarioDirectory() { return shippedDirectory(ShippedData::Scenarios); }

int cmdSimulate(const Argv& a) {
    if (wantsHelp(a)) {
        std::cout << kSimulateHelp;
        return kExitOk;
    }
    Args args;
    std::string err;
    if (!args.parse(a, {{"--policy", "", true}, {"--episodes", "-n", true}, {"--seed", "", true}, {"--json", "", false}, {"--svg", "", true}},
                    err))
        return usageError("simulate", err);
    if (args.positional().size() != 1) return usageError("simulate", "give exactly one scenario FILE");
    long long episodes = 1;
    unsigned long long seed = 1;
    if (!args.integer("--episodes", episodes, 1, 1000000, err) || !args.unsignedInt("--seed", seed, err))
        return usageError("simulate", err);
    const std::string policyName = args.value("--policy").value_or("random");
    if (policyName != "random" && policyName != "dijkstra")
        return usageError("simulate", "unknown policy '" + policyName + "' (available: random, dijkstra)");
    auto r = loadScenarioFile(args.positional()[0]);
    if (reportFailure(r)) return kExitFailure;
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
                      << " steps, path " << std::fixed << std::setprecision(2) << o.distance << ", hits " << o.obstacleHits
                      << ", return " << std::setprecision(1) << o.returnSum << std::defaultfloat << "\n";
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
        if (!writeFileAtomic(*svg, renderScenarioSvg(*r.value, traceSvg(first)), err)) {
            std::cerr << "seeker-cli simulate: error: " << *svg << ": " << err << "\n";
            return kExitFailure;
        }
    }
    return kExitOk;
}

int cmdDemo(const Argv& a) {
    if (wantsHelp(a)) {
        std::cout << kDemoHelp;
        return kExitOk;
    }
    Args args;
    std::string err;
    if (!args.parse(a, {{"--scenario", "", true}, {"--output", "-o", true}, {"--seed", "", true}, {"--policy", "", true}}, err))
        return usageError("demo", err);
    const std::string policyName = args.value("--policy").value_or("dijkstra");
    if (policyName != "random" && policyName != "dijkstra")
        return usageError("demo", "unknown policy '" + policyName + "' (available: dijkstra, random)");
    unsigned long long seed = 1;
    if (!args.unsignedInt("--seed", seed, err)) return usageError("demo", err);
    const std::string file = args.value("--scenario").value_or(scenarioDirectory() + "/env1.json");
    const std::string out = args.value("--output").value_or("out/demo-env1.svg");
    auto r = loadScenarioFile(file);
    if (reportFailure(r)) return kExitFailure;
    Environment env(*r.value);
    auto policyPtr = makePlanner(policyName, env);
    Policy& policy = *policyPtr;
    EpisodeTrace trace;
    const EpisodeOutcome o = runEpisode(env, policy, seed, &trace);
    std::cout << "Seeker demo: " << r.value->name << " (" << r.value->obstacles.size() << " obstacles, " << o.targets
              << " targets), policy " << policy.name() << ", seed " << seed << "\n"
              << "  visited " << o.visited << "/" << o.targets << " targets in " << o.steps << " steps, flew " << std::fixed
              << std::setprecision(2) << o.distance << " units, " << o.obstacleHits << " obstacle hits\n";
    const auto slash = out.rfind('/');
    if (slash != std::string::npos) {
        std::string dir = out.substr(0, slash);
        std::string cmd;
        for (size_t i = 0; i <= dir.size(); ++i)
            if (i == dir.size() || dir[i] == '/') {
                std::string part = dir.substr(0, i);
                if (!part.empty()) ::mkdir(part.c_str(), 0755);
            }
    }
    if (!writeFileAtomic(out, renderScenarioSvg(*r.value, traceSvg(trace)), err)) {
        std::cerr << "seeker-cli demo: error: " << out << ": " << err << "\n";
        return kExitFailure;
    }
    std::cout << "  picture: " << out << "\n";
    return kExitOk;
}

}  // namespace seeker::cli
