#include <algorithm>
#include <iostream>
#include <map>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "render/svg.h"
#include "eval/trajectories.h"
#include "scenario/scenario_io.h"

namespace seeker::cli {

namespace {
const char* kRenderHelp = R"(Usage: seeker-cli render FILE -o OUT.svg [--seed S] [--no-routes]
                         [--trajectories T.json [--episode K|all]]

Draws the scenario FILE as SVG: obstacles, start zone S0, goal area, UAV start with its
field of observation, and the targets' routes for episode seed S (default 0).
With --trajectories, draws the flown paths of episode K (default 0) of every planner in T.json
instead of the routes: the UAV's path per planner, the targets' trails, obstacle hits as crosses.
)";

const char* kPlannerColors[] = {"#d62728", "#2ca02c", "#ff7f0e", "#8c564b", "#e377c2"};
const char* kPlannerColorNames[] = {"red", "green", "orange", "brown", "pink"};
}

int cmdRender(const Argv& a) {
    if (wantsHelp(a)) {
        std::cout << kRenderHelp;
        return kExitOk;
    }
    Args args;
    std::string err;
    if (!args.parse(a, {{"--output", "-o", true}, {"--seed", "", true}, {"--no-routes", "", false}, {"--trajectories", "", true}, {"--episode", "", true}}, err))
        return usageError("render", err);
    if (args.positional().size() != 1) return usageError("render", "give exactly one scenario FILE");
    if (!args.has("--output")) return usageError("render", "-o OUT.svg is required");
    unsigned long long seed = 0;
    if (!args.unsignedInt("--seed", seed, err)) return usageError("render", err);
    auto r = loadScenarioFile(args.positional()[0]);
    if (reportFailure(r)) return kExitFailure;
    SvgOptions opt;
    opt.routeSeed = seed;
    opt.showRoutes = !args.has("--no-routes");
    if (auto tfile = args.value("--trajectories")) {
        const std::string which = args.value("--episode").value_or("0");
        long long episode = which == "all" ? -1 : 0;
        if (which != "all" && !args.integer("--episode", episode, 0, 1000000, err)) return usageError("render", err);
        auto t = loadTrajectoriesFile(*tfile);
        if (!t.ok()) {
            for (const auto& d : t.errors) std::cerr << d.str() << "\n";
            return kExitFailure;
        }
        if (scenarioHash(t.value->scenario) != scenarioHash(*r.value))
            std::cerr << "seeker-cli render: warning: " << *tfile << " was flown on a different scenario than " << args.positional()[0]
                      << "\n";
        opt.showRoutes = false;
        std::vector<std::string> planners;
        std::map<std::string, int> seen;
        bool drewTargets = false;
        for (const auto& e : t.value->episodes) {
            const int k = seen[e.planner]++;
            if (episode >= 0 && k != episode) continue;
            auto it = std::find(planners.begin(), planners.end(), e.planner);
            if (it == planners.end()) planners.push_back(e.planner);
            const size_t pi = size_t(std::find(planners.begin(), planners.end(), e.planner) - planners.begin());
            if (!drewTargets || episode < 0) {
                for (size_t i = 0; !e.targets.empty() && i < e.targets[0].size() && !drewTargets; ++i) {
                    SvgPath tp;
                    for (const auto& step : e.targets) tp.points.push_back(step[i]);
                    tp.color = i == 0 ? "#1f77b4" : "#17becf";
                    tp.width = 0.15;
                    tp.label = "target " + std::to_string(i);
                    opt.paths.push_back(tp);
                }
                drewTargets = episode >= 0;
            }
            SvgPath p;
            p.points = e.uav;
            p.color = kPlannerColors[pi % 5];
            p.label = e.planner + " seed " + std::to_string(e.seed);
            opt.paths.push_back(p);
            for (int h : e.hitSteps)
                if (h >= 0 && size_t(h) < e.uav.size()) opt.marks.push_back(e.uav[size_t(h)]);
        }
        if (opt.paths.empty()) {
            std::cerr << "seeker-cli render: error: " << *tfile << " has no episode " << which << "\n";
            return kExitFailure;
        }
        std::string legend;
        for (size_t i = 0; i < planners.size(); ++i) legend += (i ? ", " : "") + planners[i] + " (" + kPlannerColorNames[i % 5] + ")";
        opt.caption = "flown paths, " + (episode < 0 ? std::string("all episodes") : "episode " + std::to_string(episode)) + ": " + legend;
    }
    const std::string out = *args.value("--output");
    if (!writeFileAtomic(out, renderScenarioSvg(*r.value, opt), err)) {
        std::cerr << "seeker-cli render: error: " << out << ": " << err << "\n";
        return kExitFailure;
    }
    std::cout << "wrote " << out << "\n";
    return kExitOk;
}

}  // namespace seeker::cli
