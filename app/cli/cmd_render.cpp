#include <algorithm>
#include <iostream>
#include <map>

#include "agent/session.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "env/environment.h"
#include "eval/evaluate.h"
#include "render/svg.h"
#include "eval/trajectories.h"
#include "scenario_io/scenario_io.h"

namespace seeker::cli {

namespace {
const char* kRenderHelp = R"(Usage: seeker-cli render FILE -o OUT.svg [--seed S] [--no-routes]
                         [--trajectories T.json [--episode K|all]]
                         [--belief STEP [--policy PLANNER|CHECKPOINT]]

Draws the scenario FILE as SVG: obstacles, the targets' prior area, the goal (its 3-sigma disc
or its area), the UAV's start (or start area) with its field of observation, and the targets'
first routes for episode seed S (default 0).
With --trajectories, draws the flown paths of episode K (default 0) of every planner in T.json
instead of the routes: the UAV's path per planner, the targets' trails, obstacle hits as crosses.
With --belief STEP, flies episode seed S with the policy (default random) up to STEP and draws
the belief over the unvisited targets at that step as a heat map, the UAV's path so far and
the targets' true positions.
)";

const char* kPlannerColors[] = {"#d62728", "#2ca02c", "#ff7f0e", "#8c564b", "#e377c2"};
const char* kPlannerColorNames[] = {"red", "green", "orange", "brown", "pink"};

// Flies episode `seed` with the policy up to `step` and puts the belief, the path so far and
// the targets' true positions into opt.
bool drawBeliefAt(const Scenario& s, uint64_t seed, int step, const std::string& policyName, SvgOptions& opt, std::string& err) {
    Environment env(s);
    const bool known = policyName == "random" || makePlanner(policyName, env) != nullptr || isLearnedPlanner(policyName);
    Status opened;
    auto policy = plannerFor(policyName, known ? std::string() : policyName, env, opened);
    err = opened.error;
    if (!policy) return false;
    env.reset(seed);
    policy->beginEpisode(seed);
    SvgPath path;
    path.points.push_back(env.uav());
    path.label = policyName + " seed " + std::to_string(seed);
    while (env.t() < step && !env.done()) {
        env.step(policy->act(env.observation()));
        path.points.push_back(env.uav());
    }
    const Belief* b = env.belief();
    const BeliefModel* m = env.mission()->belief();
    opt.heat = b->combined();
    opt.heatNx = m->nx();
    opt.heatNy = m->ny();
    opt.heatCell = m->cell();
    opt.showRoutes = false;
    opt.uavStarts.push_back(env.uavStart());
    opt.paths.push_back(path);
    for (size_t i = 0; i < env.targetCount(); ++i) {
        SvgPath t;
        t.points = {env.target(i), env.target(i)};
        t.color = env.visited(i) ? "#7f7f7f" : (i == 0 ? "#1f77b4" : "#17becf");
        t.label = "target " + std::to_string(i) + (env.visited(i) ? " (visited)" : "");
        opt.paths.push_back(t);
    }
    opt.caption = "belief at step " + std::to_string(env.t()) + " of seed " + std::to_string(seed) + " (" + policyName + "), " +
                  std::to_string(env.visitedCount()) + " of " + std::to_string(env.targetCount()) + " targets visited";
    return true;
}
}  // namespace

namespace {

// --trajectories FILE [--episode K|all]: the flown paths of the episodes chosen, the targets'
// trails and the hits into opt, read one episode at a time; -1 when drawn, else the exit status.
int drawTrajectories(const Args& args, const std::string& tfile, const Scenario& scenario, const std::string& scenarioFile, SvgOptions& opt) {
    std::string err;
    const std::string which = args.value("--episode").value_or("0");
    long long episode = which == "all" ? -1 : 0;
    if (which != "all" && !args.integer("--episode", episode, 0, 1000000, err)) return usageError("render", err);
    // Read episode by episode: only the episodes drawn are kept.
    opt.showRoutes = false;
    std::vector<std::string> planners;
    std::map<std::string, int> seen;
    bool drewTargets = false;
    auto draw = [&](size_t, TrajectoryEpisode&& e) {
        const int k = seen[e.planner]++;
        if (episode >= 0 && k != episode) return true;
        if (std::find(planners.begin(), planners.end(), e.planner) == planners.end()) planners.push_back(e.planner);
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
        p.points = std::move(e.uav);
        p.color = kPlannerColors[pi % 5];
        p.label = e.planner + " seed " + std::to_string(e.seed);
        for (int h : e.hitSteps)
            if (h >= 0 && size_t(h) < p.points.size()) opt.marks.push_back(p.points[size_t(h)]);
        opt.paths.push_back(std::move(p));
        return true;
    };
    auto sameScenario = [&](const Scenario& flown) {
        if (scenarioHash(flown) != scenarioHash(scenario))
            std::cerr << "seeker-cli render: warning: " << tfile << " was flown on a different scenario than " << scenarioFile << "\n";
    };
    auto t = streamTrajectoriesFile(tfile, sameScenario, draw);
    if (!t.ok()) {
        for (const auto& d : t.errors) std::cerr << d.str() << "\n";
        return kExitFailure;
    }
    if (opt.paths.empty()) {
        return fail("render", tfile, " has no episode ", which);
    }
    std::string legend;
    for (size_t i = 0; i < planners.size(); ++i) legend += (i ? ", " : "") + planners[i] + " (" + kPlannerColorNames[i % 5] + ")";
    opt.caption = "flown paths, " + (episode < 0 ? std::string("all episodes") : "episode " + std::to_string(episode)) + ": " + legend;
    return -1;
}

}  // namespace

int cmdRender(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "render", kRenderHelp,
                                {{"--output", "-o", true},
                                 {"--seed", "", true},
                                 {"--no-routes", "", false},
                                 {"--trajectories", "", true},
                                 {"--episode", "", true},
                                 {"--belief", "", true},
                                 {"--policy", "", true}},
                                args))
        return *done;
    if (args.has("--belief") && args.has("--trajectories")) return usageError("render", "give --belief or --trajectories, not both");
    if (args.has("--policy") && !args.has("--belief")) return usageError("render", "--policy goes with --belief STEP");
    if (args.positional().size() != 1) return usageError("render", "give exactly one scenario FILE");
    if (!args.has("--output")) return usageError("render", "-o OUT.svg is required");
    unsigned long long seed = 0;
    if (!args.unsignedInt("--seed", seed, err)) return usageError("render", err);
    auto r = loadScenarioFile(args.positional()[0]);
    if (reportFailure(r)) return kExitFailure;
    SvgOptions opt;
    opt.routeSeed = seed;
    opt.showRoutes = !args.has("--no-routes");
    if (args.has("--belief")) {
        long long step = 0;
        if (!args.integer("--belief", step, 0, r.value->episode.maxSteps, err)) return usageError("render", err);
        if (!drawBeliefAt(*r.value, seed, int(step), args.value("--policy").value_or("random"), opt, err)) {
            return fail("render", err);
        }
    } else {
        Environment env(*r.value, MissionOptions{false});
        env.reset(seed);
        opt.uavStarts.push_back(env.uavStart());
    }
    if (auto tfile = args.value("--trajectories"))
        if (const int status = drawTrajectories(args, *tfile, *r.value, args.positional()[0], opt); status >= 0) return status;
    const std::string out = *args.value("--output");
    if (Status st = writeFileAtomic(out, renderScenarioSvg(*r.value, opt)); !st) {
        return fail("render", out, ": ", st.error);
    }
    if (out != "-") std::cout << "wrote " << out << "\n";
    return kExitOk;
}

}  // namespace seeker::cli
