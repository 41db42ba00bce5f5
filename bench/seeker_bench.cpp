// seeker-bench: performance figures as JSON, measured in one run (never timed asserts in tests).
//   seeker-bench env [--scenario FILE] [--seconds S]   environment steps per second, random policy
#include <chrono>
#include <cstring>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include <algorithm>

#include "bench/dijkstra_planner.h"
#include "env/rollout.h"
#include "eval/evaluate.h"
#include "scenario/scenario_io.h"

using namespace seeker;
using clock_type = std::chrono::steady_clock;

namespace {

int benchEnv(const std::string& file, double seconds) {
    auto r = loadScenarioFile(file);
    if (!r.ok()) {
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
        return 1;
    }
    Environment env(*r.value);
    RandomPolicy policy(r.value->uav.maxStep);
    // Warm up caches and the allocator before timing.
    for (int k = 0; k < 20; ++k) runEpisode(env, policy, 1000 + uint64_t(k));
    long long steps = 0, episodes = 0, resets = 0;
    double checksum = 0;
    const auto t0 = clock_type::now();
    double elapsed = 0;
    uint64_t seed = 1;
    while (elapsed < seconds) {
        env.reset(seed);
        policy.beginEpisode(seed);
        ++seed;
        ++resets;
        while (!env.done()) {
            const StepResult s = env.step(policy.act(env.observation()));
            checksum += s.reward;
            ++steps;
        }
        ++episodes;
        elapsed = std::chrono::duration<double>(clock_type::now() - t0).count();
    }
    // Reset alone, to show what an episode's start (target routes) costs.
    const auto r0 = clock_type::now();
    const int resetRuns = 200;
    for (int k = 0; k < resetRuns; ++k) env.reset(uint64_t(5000 + k));
    const double resetSec = std::chrono::duration<double>(clock_type::now() - r0).count() / resetRuns;
    nlohmann::ordered_json j;
    j["benchmark"] = "env";
    j["scenario"] = file;
    j["policy"] = "random";
    j["threads"] = 1;
    j["episodes"] = episodes;
    j["steps"] = steps;
    j["seconds"] = elapsed;
    j["steps_per_second"] = double(steps) / elapsed;
    j["reset_ms"] = resetSec * 1e3;
    j["requirement_steps_per_second"] = 50000;
    j["ratio_to_requirement"] = double(steps) / elapsed / 50000.0;
    j["checksum"] = checksum;
    std::cout << j.dump(2) << "\n";
    return 0;
}

// Planning time per episode of the benchmark on the 12-target scenario, and the wall time of a
// whole 20-episode evaluation on env4.
int benchOracle(const std::string& file, int episodes) {
    auto r = loadScenarioFile(file);
    if (!r.ok()) {
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
        return 1;
    }
    Environment env(*r.value);
    DijkstraPlanner planner(env);
    std::vector<double> planning;
    int perfect = 0;
    for (int k = 0; k < episodes; ++k) {
        const EpisodeOutcome o = runEpisode(env, planner, uint64_t(1 + k));
        planning.push_back(o.planningSeconds * 1e3);
        perfect += o.success && o.obstacleHits == 0;
    }
    std::vector<double> sorted = planning;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    auto r4 = loadScenarioFile(std::string(SEEKER_SCENARIO_DIR) + "/env4.json");
    Environment env4(*r4.value);
    auto p4 = makePlanner("dijkstra", env4);
    EvalConfig cfg;
    cfg.episodes = 20;
    const auto t0 = clock_type::now();
    const EvalResult ev = evaluate(env4, *p4, cfg);
    const double evalSec = std::chrono::duration<double>(clock_type::now() - t0).count();
    nlohmann::ordered_json j;
    j["benchmark"] = "oracle";
    j["scenario"] = file;
    j["episodes"] = episodes;
    j["threads"] = 1;
    j["planning_ms_median"] = median;
    j["planning_ms_max"] = sorted.back();
    j["planning_ms_min"] = sorted.front();
    j["requirement_planning_ms_median"] = 50.0;
    j["ratio_requirement_to_median"] = 50.0 / median;
    j["episodes_perfect"] = perfect;
    j["eval_env4_20_episodes_seconds"] = evalSec;
    j["requirement_eval_seconds"] = 2.0;
    j["ratio_requirement_to_eval"] = 2.0 / evalSec;
    j["eval_env4_success_rate"] = ev.summary().at("success_rate").mean;
    std::cout << j.dump(2) << "\n";
    return 0;
}

const char* kHelp = R"(Usage: seeker-bench BENCHMARK [options]

Benchmarks (JSON on stdout):
  env [--scenario FILE] [--seconds S]   environment steps/s with a random policy on one core
                                        (default scenarios/env4.json, 3 s)
  oracle [--scenario FILE] [--episodes N] the benchmark planner's planning time per episode
                                        (default env3-targets-12.json, 20 episodes) and the wall
                                        time of a 20-episode evaluation on env4
)";

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::cout << kHelp;
        return argc < 2 ? 2 : 0;
    }
    std::string which = argv[1];
    std::string scenario = std::string(SEEKER_SCENARIO_DIR) + (which == "oracle" ? "/env3-targets-12.json" : "/env4.json");
    double seconds = 3.0;
    int episodes = 20;
    for (int i = 2; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--scenario" && i + 1 < argc) scenario = argv[++i];
        else if (a == "--seconds" && i + 1 < argc) seconds = std::atof(argv[++i]);
        else if (a == "--episodes" && i + 1 < argc) episodes = std::max(1, std::atoi(argv[++i]));
        else {
            std::cerr << "seeker-bench: error: unknown argument " << a << "\n";
            return 2;
        }
    }
    if (which == "env") return benchEnv(scenario, seconds);
    if (which == "oracle") return benchOracle(scenario, episodes);
    std::cerr << "seeker-bench: error: unknown benchmark '" << which << "'\n" << kHelp;
    return 2;
}
