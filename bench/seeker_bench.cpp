// seeker-bench: performance figures as JSON, measured in one run (never timed asserts in tests).
//   seeker-bench env [--scenario FILE] [--seconds S]   environment steps per second, random policy
#include <chrono>
#include <cstring>
#include <iostream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>

#include "eval/consistency.h"
#include "oracle/time_optimal.h"
#include "oracle/dijkstra_planner.h"
#include "env/rollout.h"
#include "env/vector_environment.h"
#include "eval/evaluate.h"
#include "scenario_io/scenario_io.h"

using namespace seeker;
using clock_type = std::chrono::steady_clock;

namespace {

// Steps/s of a random policy and the cost of a reset, with the belief updated every step or not.
bool benchEnvOne(const std::string& file, double seconds, bool belief, double required, nlohmann::ordered_json& j) {
    auto r = loadScenarioFile(file);
    if (!r.ok()) {
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
        return false;
    }
    Environment env(*r.value, MissionOptions{belief});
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
    j["scenario"] = file;
    j["policy"] = "random";
    j["belief"] = belief;
    j["threads"] = 1;
    j["episodes"] = episodes;
    j["steps"] = steps;
    j["seconds"] = elapsed;
    j["steps_per_second"] = double(steps) / elapsed;
    j["requirement_steps_per_second"] = required;
    j["ratio_to_requirement"] = double(steps) / elapsed / required;
    j["reset_ms"] = resetSec * 1e3;
    j["checksum"] = checksum;
    return true;
}

// Without --scenario: env4 (version 1, belief off, >= 100 000 steps/s) and search4 (belief on,
// >= 20 000 steps/s, reset <= 2 ms), in one run.
int benchEnv(const std::string& file, double seconds, int belief) {
    nlohmann::ordered_json out;
    out["benchmark"] = "env";
    out["runs"] = nlohmann::ordered_json::array();
    const std::string dir = SEEKER_SCENARIO_DIR;
    struct Case {
        std::string file;
        bool belief;
        double required;
    };
    std::vector<Case> cases;
    if (file.empty())
        cases = {{dir + "/env4.json", belief == 1, 100000}, {dir + "/search4.json", belief != 0, 20000}};
    else
        cases = {{file, belief != 0, belief != 0 ? 20000.0 : 100000.0}};
    for (const auto& c : cases) {
        nlohmann::ordered_json j;
        if (!benchEnvOne(c.file, seconds, c.belief, c.required, j)) return 1;
        if (c.belief) {
            j["requirement_reset_ms"] = 2.0;
            j["reset_ratio_to_requirement"] = j["reset_ms"].get<double>() / 2.0;
        }
        out["runs"].push_back(j);
    }
    std::cout << out.dump(2) << "\n";
    return 0;
}

// Planning time per episode of the paper's benchmark on the 12-target scenario, and the wall time
// of a whole 20-episode evaluation on env4.
int benchDijkstra(const std::string& file, int episodes) {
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
    j["benchmark"] = "dijkstra";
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
    j["eval_env4_success_rate"] = ev.summary().successRate.mean;
    std::cout << j.dump(2) << "\n";
    return 0;
}

// The belief's consistency (SEARCH.md) on every shipped search scenario: seeds 1..N flown by a
// searcher that chases the belief's peak, so the filter sees both sightings and empty views.
int benchBelief(int episodes) {
    const std::string dir = SEEKER_SCENARIO_DIR;
    nlohmann::ordered_json out;
    out["benchmark"] = "belief";
    out["episodes_per_scenario"] = episodes;
    out["policy"] = "belief-peak";
    out["scenarios"] = nlohmann::ordered_json::array();
    for (const char* name :
         {"search1", "search2", "search3", "search4", "search3-targets-5", "search3-targets-8", "search3-targets-12", "search3-noisy"}) {
        auto r = loadScenarioFile(dir + "/" + name + ".json");
        if (!r.ok()) {
            for (const auto& d : r.errors) std::cerr << d.str() << "\n";
            return 1;
        }
        Environment env(*r.value);
        BeliefPeakPolicy policy(env);
        const auto t0 = clock_type::now();
        const BeliefConsistency c = measureBeliefConsistency(env, policy, 1, episodes);
        nlohmann::ordered_json j;
        j["scenario"] = name;
        j["samples"] = c.samples;
        j["truth_in_support_percent"] = 100.0 * c.supportShare();
        j["truth_in_own_cell_percent"] = 100.0 * c.cellShare();
        j["mean_log_likelihood"] = c.meanLogLikelihood();
        j["mean_log_likelihood_uniform"] = c.meanLogUniform();
        j["grid_resets"] = c.resets;
        j["seconds"] = std::chrono::duration<double>(clock_type::now() - t0).count();
        out["scenarios"].push_back(j);
    }
    std::cout << out.dump(2) << "\n";
    return 0;
}

// Decision time per step of every planner on one scenario (median, p99), episodes 1..N, and the
// bar a planner has there (belief-greedy 1 ms on search4; belief-lookahead 50 ms on the largest
// field, issue 24).
nlohmann::ordered_json benchPlannersOn(const std::string& name, int episodes, const std::vector<std::string>& planners,
                                       const std::map<std::string, double>& bars) {
    const std::string file = std::string(SEEKER_SCENARIO_DIR) + "/" + name;
    auto r = loadScenarioFile(file);
    if (!r.ok()) {
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
        return {};
    }
    Environment env(*r.value);
    nlohmann::ordered_json out;
    out["scenario"] = file;
    out["episodes"] = episodes;
    out["planners"] = nlohmann::ordered_json::array();
    for (const std::string& planner : planners) {
        auto p = makePlanner(planner, env);
        const DecisionTimes d = timeDecisions(env, *p, episodes);
        nlohmann::ordered_json j;
        j["planner"] = planner;
        j["decisions"] = d.ms.size();
        j["median_ms"] = d.quantile(0.5);
        j["mean_ms"] = d.mean();
        j["p99_ms"] = d.quantile(0.99);
        j["planning_ms_per_episode"] = d.planningMsPerEpisode;  // planners that plan ahead (oracle, dijkstra)
        if (auto bar = bars.find(planner); bar != bars.end()) {
            j["requirement_median_ms"] = bar->second;
            j["ratio_to_requirement"] = j["median_ms"].get<double>() / bar->second;
        }
        out["planners"].push_back(j);
    }
    return out;
}

int benchPlanners(int episodes) {
    nlohmann::ordered_json out;
    out["benchmark"] = "planners";
    const auto search = benchPlannersOn("search4.json", episodes,
                                        {"oracle", "dijkstra", "lawnmower", "expanding-square", "belief-greedy", "belief-lookahead", "random"},
                                        {{"belief-greedy", 1.0}});
    const auto field = benchPlannersOn("field-large.json", std::max(1, episodes / 10), {"lawnmower", "belief-greedy", "belief-lookahead"},
                                       {{"belief-lookahead", 50.0}});
    if (search.is_null() || field.is_null()) return 1;
    out["scenarios"] = {search, field};
    std::cout << out.dump(2) << "\n";
    return 0;
}

// The time-optimal oracle's planning time per episode (every replan included) with 3 and with 8
// targets, and how often its flight needed no replan (flown steps equal to its first plan's).
bool benchOracleOne(const std::string& file, int episodes, double requiredMs, nlohmann::ordered_json& out) {
    auto r = loadScenarioFile(file);
    if (!r.ok()) {
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
        return false;
    }
    Environment env(*r.value);
    TimeOptimalPlanner oracle(env);
    std::vector<double> planning;
    int allFound = 0, asPlanned = 0, replans = 0;
    for (int k = 0; k < episodes; ++k) {
        const EpisodeOutcome o = runEpisode(env, oracle, uint64_t(1 + k));
        planning.push_back(o.planningSeconds * 1e3);
        allFound += o.success;
        asPlanned += oracle.firstPlan().steps >= 0 && o.success && o.steps == oracle.firstPlan().steps;
        replans += oracle.replans() - 1;
    }
    std::sort(planning.begin(), planning.end());
    nlohmann::ordered_json j;
    j["scenario"] = file;
    j["targets"] = r.value->targets.count;
    j["episodes"] = episodes;
    j["planning_ms_median"] = planning[planning.size() / 2];
    j["planning_ms_p90"] = planning[std::min(planning.size() - 1, size_t(double(planning.size()) * 0.9))];
    j["planning_ms_max"] = planning.back();
    j["requirement_planning_ms_median"] = requiredMs;
    j["ratio_requirement_to_median"] = requiredMs / std::max(1e-9, planning[planning.size() / 2]);
    j["episodes_all_found"] = allFound;
    j["episodes_flown_as_first_planned"] = asPlanned;
    j["replans"] = replans;
    out["scenarios"].push_back(j);
    return true;
}

int benchOracle(const std::string& file, int episodes) {
    nlohmann::ordered_json out;
    out["benchmark"] = "oracle";
    out["threads"] = 1;
    out["scenarios"] = nlohmann::ordered_json::array();
    const std::string dir = SEEKER_SCENARIO_DIR;
    std::vector<std::pair<std::string, double>> cases{{dir + "/search3.json", 50.0}, {dir + "/search3-targets-8.json", 200.0}};
    if (!file.empty()) cases = {{file, 200.0}};
    for (const auto& [f, ms] : cases)
        if (!benchOracleOne(f, episodes, ms, out)) return 1;
    std::cout << out.dump(2) << "\n";
    return 0;
}

const char* kHelp = R"(Usage: seeker-bench BENCHMARK [options]

Benchmarks (JSON on stdout):
  vector [--scenario FILE] [--seconds S] [--episodes N]
                                        the vector environment of N sub-environments (default 16,
                                        search4) stepped on one thread and on every core
  env [--scenario FILE] [--seconds S] [--belief on|off]
                                        environment steps/s with a random policy on one core and
                                        the reset time (default: env4 without the belief, then
                                        search4 with it, 3 s each)
  planners [--episodes N]               decision time per step of each planner on search4, and
                                        of the searchers on field-large (N / 10 episodes)
                                        (median and p99, default 50 episodes)
  belief [--episodes N]                 the belief's consistency on every search scenario
                                        (default 200 seeds each)
  oracle [--scenario FILE] [--episodes N] the time-optimal oracle's planning time per episode
                                        (default search3 and search3-targets-8, 20 episodes each)
  dijkstra [--scenario FILE] [--episodes N]
                                        the paper's benchmark planning time per episode (default
                                        env3-targets-12.json, 20 episodes) and the wall time of a
                                        20-episode evaluation on env4
)";

// The vector environment (env/vector_environment.h) on one thread and on every core: random unit
// actions in batches of n, steps/s and the scaling per core used (the Python module's VectorEnv
// steps the same engine, bench/python_env.py compares the two).
int benchVector(const std::string& file, double seconds, int n) {
    auto r = loadScenarioFile(file.empty() ? std::string(SEEKER_SCENARIO_DIR) + "/search4.json" : file);
    if (!r.ok()) {
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
        return 1;
    }
    nlohmann::ordered_json out;
    out["benchmark"] = "vector";
    out["scenario"] = r.value->name;
    out["envs"] = n;
    out["runs"] = nlohmann::ordered_json::array();
    double oneThread = 0;
    const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    for (int threads : {1, cores}) {
        MissionSource src;
        src.fixed = Mission::build(*r.value);
        VectorEnvironment v(std::vector<MissionSource>(size_t(n), src), ObservationKind::Paper, ActionKind::Unit, threads);
        std::vector<uint64_t> seeds;
        for (int i = 0; i < n; ++i) seeds.push_back(uint64_t(1 + i));
        if (Status st = v.reset(seeds); !st) {
            std::cerr << st.error << "\n";
            return 1;
        }
        Rng rng(1);
        std::vector<double> actions(size_t(2 * n * 64));
        for (double& a : actions) a = rng.uniform(-1, 1);
        long long calls = 0;
        const auto t0 = clock_type::now();
        double elapsed = 0;
        while (elapsed < seconds) {
            for (int k = 0; k < 50; ++k) v.step(actions.data() + size_t(2 * n) * size_t((calls + k) & 63));
            calls += 50;
            elapsed = std::chrono::duration<double>(clock_type::now() - t0).count();
        }
        const double rate = double(calls) * n / elapsed;
        if (threads == 1) oneThread = rate;
        nlohmann::ordered_json j;
        j["threads"] = v.threads();
        j["steps_per_second"] = rate;
        j["per_thread_ratio_to_one_thread"] = rate / v.threads() / oneThread;
        out["runs"].push_back(j);
        if (cores == 1) break;
    }
    std::cout << out.dump(2) << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::cout << kHelp;
        return argc < 2 ? 2 : 0;
    }
    std::string which = argv[1];
    std::string scenario = which == "dijkstra" ? std::string(SEEKER_SCENARIO_DIR) + "/env3-targets-12.json" : std::string();
    int belief = -1;  // -1: the default per scenario
    double seconds = 3.0;
    int episodes = 20;
    bool episodesGiven = false;
    for (int i = 2; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--scenario" && i + 1 < argc)
            scenario = argv[++i];
        else if (a == "--seconds" && i + 1 < argc)
            seconds = std::atof(argv[++i]);
        else if (a == "--episodes" && i + 1 < argc)
            episodes = std::max(1, std::atoi(argv[++i])), episodesGiven = true;
        else if (a == "--belief" && i + 1 < argc) {
            const std::string v = argv[++i];
            if (v != "on" && v != "off") {
                std::cerr << "seeker-bench: error: --belief takes on or off\n";
                return 2;
            }
            belief = v == "on" ? 1 : 0;
        } else {
            std::cerr << "seeker-bench: error: unknown argument " << a << "\n";
            return 2;
        }
    }
    if (which == "env") return benchEnv(scenario, seconds, belief);
    if (which == "vector") return benchVector(scenario, seconds, episodesGiven ? episodes : 16);
    if (which == "oracle") return benchOracle(scenario, episodes);
    if (which == "dijkstra") return benchDijkstra(scenario, episodes);
    if (which == "belief") return benchBelief(episodesGiven ? episodes : 200);
    if (which == "planners") return benchPlanners(episodesGiven ? episodes : 50);
    std::cerr << "seeker-bench: error: unknown benchmark '" << which << "'\n" << kHelp;
    return 2;
}
