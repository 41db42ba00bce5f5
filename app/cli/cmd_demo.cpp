// seeker-cli demo: the headless main job, a simulated flight of a shipped scenario as a picture.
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

const char* kDemoHelp = R"(Usage: seeker-cli demo [--scenario FILE] [-o OUT.svg] [--seed S] [--policy dijkstra|random]

Simulates one episode of the shipped env1 scenario (or FILE) headless, flown by the Dijkstra
benchmark (or --policy), and writes its picture (default out/demo-env1.svg): the map, the
UAV's path and the targets' trails.
)";

}  // namespace

int cmdDemo(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "demo", kDemoHelp,
                                {{"--scenario", "", true}, {"--output", "-o", true}, {"--seed", "", true}, {"--policy", "", true}}, args))
        return *done;
    const std::string policyName = args.value("--policy").value_or("dijkstra");
    if (policyName != "random" && policyName != "dijkstra")
        return usageError("demo", "unknown policy '" + policyName + "' (available: dijkstra, random)");
    unsigned long long seed = 1;
    if (!args.unsignedInt("--seed", seed, err)) return usageError("demo", err);
    const std::string file = args.value("--scenario").value_or(scenarioDirectory() + "/env1.json");
    const std::string out = args.value("--output").value_or("out/demo-env1.svg");
    auto r = loadScenarioFile(file);
    if (reportFailure(r)) return kExitFailure;
    if (refusesTeam("demo", *r.value)) return kExitFailure;
    Environment env(*r.value);
    auto policyPtr = makePlanner(policyName, env);
    Policy& policy = *policyPtr;
    EpisodeTrace trace;
    const EpisodeOutcome o = runEpisode(env, policy, seed, &trace);
    std::cout << "Seeker demo: " << r.value->name << " (" << r.value->obstacles.size() << " obstacles, " << o.targets << " targets), policy "
              << policy.name() << ", seed " << seed << "\n"
              << "  visited " << o.visited << "/" << o.targets << " targets in " << o.steps << " steps, flew " << std::fixed << std::setprecision(2)
              << o.distance << " units, " << o.obstacleHits << " obstacle hits\n";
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
    if (Status st = writeFileAtomic(out, renderScenarioSvg(*r.value, traceSvg(trace))); !st) {
        return fail("demo", out, ": ", st.error);
    }
    std::cout << "  picture: " << out << "\n";
    return kExitOk;
}

}  // namespace seeker::cli
