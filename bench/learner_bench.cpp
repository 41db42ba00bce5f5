// seeker-bench-learner [SECONDS]: DDPG updates per second (batch 64, 2 x 256, one thread) and the
// share of the machine's GEMM throughput that the update reaches.
// seeker-bench-learner sac [SECONDS]: the generalist's SAC update (convolutional encoder, batch
// 128) likewise, beside the same update in PyTorch from Python, and the generalist's training
// throughput in environment steps per second with one and with two threads, in one run.
// seeker-bench-learner decide [EPISODES] [GENERALIST]: the decision time per step of the learned
// planners (the shipped generalist, or that file, alone and guiding the search) beside
// belief-lookahead's on the same seeds of search4, field1 and field-large, and the generalist's
// ratio to it (issue 25's bar: at most 1/10).
// JSON on stdout.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "agent/ddpg.h"
#include "agent/generalist_trainer.h"
#include "agent/session.h"
#include "agent/torch_setup.h"
#include "eval/evaluate.h"
#include "scenario_io/scenario_io.h"

using namespace seeker;
using clock_type = std::chrono::steady_clock;

namespace {

// Calls f in rounds of `round` until `seconds` have passed: the calls made and the time taken.
template <class F> std::pair<int, double> timed(double seconds, int round, F&& f) {
    int calls = 0;
    const auto t0 = clock_type::now();
    double el = 0;
    while (el < seconds) {
        for (int k = 0; k < round; ++k) f();
        calls += round;
        el = std::chrono::duration<double>(clock_type::now() - t0).count();
    }
    return {calls, el};
}

// The Python twin's figures beside ours: the ratio, or the reason there is none.
void putPython(nlohmann::ordered_json& j, const nlohmann::json& py, const std::string& pyError, double ups) {
    if (py.is_object()) {
        j["python_updates_per_second"] = py["updates_per_second"];
        j["ratio_to_python"] = ups / py["updates_per_second"].get<double>();
    } else {
        j["python_updates_per_second"] = nullptr;
        j["python_error"] = pyError;
    }
}

// The PyTorch-from-Python twin of an update, timed in this run; null with a reason when absent.
nlohmann::json pythonUpdates(const std::string& script, double seconds, std::string& error) {
    const std::string cmd =
        "OPENBLAS_NUM_THREADS=1 /usr/bin/python3 " + std::string(SEEKER_BENCH_DIR) + "/" + script + " " + std::to_string(seconds) + " 2>&1";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    std::string text;
    char buf[4096];
    while (pipe && fgets(buf, sizeof buf, pipe.get())) text += buf;
    const auto brace = text.rfind('{');
    nlohmann::json py = brace == std::string::npos ? nlohmann::json(nullptr) : nlohmann::json::parse(text.substr(brace), nullptr, false);
    if (py.is_object()) return py;
    error = "python3-torch not available: " + text.substr(0, 200);
    return nullptr;
}

// Environment steps per second of the generalist's training (learning included) for seconds.
double trainingStepsPerSecond(int threads, double seconds) {
    GeneralistConfig c;
    c.threads = threads;
    c.steps = 100000000;
    c.maxHours = seconds / 3600.0;
    c.warmup = 1000;
    c.evalEvery = 1000000000;
    c.evalMissions = 1;
    const std::string dir = "/tmp/seeker-bench-generalist-" + std::to_string(threads);
    const TrainOutcome o = trainGeneralist(c, dir + ".policy", dir + ".gckpt", false, "bench", {}, {});
    std::remove((dir + ".policy").c_str());
    std::remove((dir + ".gckpt").c_str());
    return o.wallSeconds > 0 ? double(o.steps) / o.wallSeconds : 0.0;
}

int sacBench(double seconds) {
    SacConfig cfg;
    torch::manual_seed(1);
    SacAgent agent(cfg, 2);  // seeker-obs/2: the shapes bench/sac_update.py builds in PyTorch
    const int B = 128, D = SearchObservationLayout::kSize;
    auto obs = torch::rand({B, D}), next = torch::rand({B, D}), act = torch::rand({B, 2}) * 2 - 1, rew = torch::rand({B, 1}) - 0.5,
         nd = torch::ones({B, 1});
    for (int k = 0; k < 10; ++k) agent.update(obs, act, rew, next, nd);
    const auto [updates, el] = timed(seconds, 5, [&] { agent.update(obs, act, rew, next, nd); });
    const double ups = updates / el;
    // The shipped method's update: imitation alone (the actor fitted to the teacher's labels).
    const auto [imitations, el1] = timed(seconds, 5, [&] { agent.imitate(obs, act); });
    std::string pyError;
    const nlohmann::json py = pythonUpdates("sac_update.py", seconds, pyError);
    const double one = trainingStepsPerSecond(1, 4 * seconds), two = trainingStepsPerSecond(2, 4 * seconds);
    nlohmann::ordered_json j;
    j["benchmark"] = "learner";
    j["algorithm"] = "sac";
    j["observation"] = SearchObservationLayout::layout().signature();
    j["batch"] = B;
    j["threads"] = 1;
    j["updates"] = updates;
    j["seconds"] = el;
    j["updates_per_second"] = ups;
    j["imitation_updates_per_second"] = imitations / el1;
    putPython(j, py, pyError, ups);
    j["training_steps_per_second_one_thread"] = one;
    j["training_steps_per_second_two_threads"] = two;
    j["two_thread_speedup"] = one > 0 ? two / one : 0.0;
    std::cout << j.dump(2) << "\n";
    return 0;
}

// The per-map DDPG update (batch 64, 2 x 256) and its share of the machine's GEMM throughput.
int ddpgBench(double seconds) {
    const int obs = 46;
    TrainConfig cfg;
    torch::manual_seed(1);
    DdpgAgent agent(obs, cfg);
    ReplayBuffer buf(cfg.bufferSize, obs, 2);
    Rng rng(1);
    std::vector<float> o(obs), n(obs), a(2);
    for (int k = 0; k < cfg.bufferSize; ++k) {
        for (auto& v : o) v = float(rng.uniform(-1, 1));
        for (auto& v : n) v = float(rng.uniform(-1, 1));
        a = {float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))};
        buf.add(o.data(), a.data(), float(rng.uniform(-3, 0)), n.data(), rng.uniform() < 0.01);
    }
    for (int k = 0; k < 50; ++k) agent.update(buf, rng);
    const auto [updates, el] = timed(seconds, 20, [&] { agent.update(buf, rng); });
    const double ups = updates / el;
    // GEMM throughput at the update's own shapes.
    torch::Tensor A = torch::randn({64, 256}), B = torch::randn({256, 256});
    const auto [mm, gel] = timed(1.0, 100, [&] { torch::mm(A, B); });
    const double gflops = 2.0 * 64 * 256 * 256 * mm / gel / 1e9;
    // Multiply-adds of one update, counted layer by layer (forward, and backward at 2x).
    auto mlp = [&](int in, int out) {
        double m = double(in) * cfg.hiddenUnits;
        for (int k = 1; k < cfg.hiddenLayers; ++k) m += double(cfg.hiddenUnits) * cfg.hiddenUnits;
        return m + double(cfg.hiddenUnits) * out;
    };
    const double actorM = mlp(obs, 2), criticM = mlp(obs + 2, 1);
    // target actor + target critic (forward), critic (forward + backward), actor update:
    // actor forward + critic forward + backward through both (critic: input grads only, ~1x).
    const double macs = cfg.batchSize * (actorM + criticM + 3 * criticM + actorM + criticM + criticM + 2 * actorM);
    const double updateGflops = 2.0 * macs * ups / 1e9;
    // The same update in PyTorch from Python (Debian's python3-torch), timed in this run.
    std::string pyError;
    const nlohmann::json py = pythonUpdates("ddpg_update.py", seconds, pyError);
    nlohmann::ordered_json j;
    j["benchmark"] = "learner";
    j["algorithm"] = "ddpg";
    j["batch"] = cfg.batchSize;
    j["hidden"] = {cfg.hiddenUnits, cfg.hiddenUnits};
    j["threads"] = 1;
    j["updates"] = updates;
    j["seconds"] = el;
    j["updates_per_second"] = ups;
    j["requirement_updates_per_second"] = 700;
    j["ratio_to_requirement"] = ups / 700.0;
    j["gemm_gflops_64x256x256"] = gflops;
    j["update_gflops"] = updateGflops;
    j["share_of_gemm_throughput"] = updateGflops / gflops;
    putPython(j, py, pyError, ups);
    if (py.is_object()) j["requirement_ratio_to_python"] = 1.5;
    std::cout << j.dump(2) << "\n";
    return 0;
}

// Median and p99 decision time of belief-lookahead and the two learned planners on one map,
// episodes seeded 1..N, and the generalist's median (and mean) over belief-lookahead's.
bool decideOn(const std::string& name, int episodes, const std::string& generalist, nlohmann::ordered_json& out) {
    auto r = loadScenarioFile(std::string(SEEKER_SCENARIO_DIR) + "/" + name);
    if (!r.ok()) {
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
        return false;
    }
    Environment env(*r.value);
    out["scenario"] = name;
    out["episodes"] = episodes;
    std::map<std::string, double> median, mean;
    for (const char* planner : {"belief-lookahead", "generalist", "generalist-lookahead"}) {
        Status error;
        auto p = makeAnyPlanner(planner, env, error, generalist);
        if (!p) {
            std::cerr << planner << ": " << error << "\n";
            return false;
        }
        const DecisionTimes d = timeDecisions(env, *p, episodes);
        median[planner] = d.quantile(0.5), mean[planner] = d.mean();
        out["planners"].push_back({{"planner", planner},
                                   {"decisions", d.ms.size()},
                                   {"median_ms", d.quantile(0.5)},
                                   {"mean_ms", mean[planner]},
                                   {"p99_ms", d.quantile(0.99)}});
    }
    out["generalist_over_lookahead"] = median["generalist"] / std::max(1e-9, median["belief-lookahead"]);
    out["generalist_over_lookahead_mean"] = mean["generalist"] / std::max(1e-9, mean["belief-lookahead"]);
    out["requirement_generalist_over_lookahead"] = 0.1;
    return true;
}

int decideBench(int episodes, const std::string& generalist) {
    nlohmann::ordered_json j;
    j["benchmark"] = "learned-planner-decisions";
    j["generalist"] = generalist.empty() ? "shipped" : generalist;
    for (const char* map : {"search4.json", "field1.json", "field-large.json"}) {
        nlohmann::ordered_json m;
        if (!decideOn(map, std::string(map) == "field-large.json" ? std::max(1, episodes / 4) : episodes, generalist, m)) return 1;
        j["scenarios"].push_back(m);
    }
    std::cout << j.dump(2) << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    useSingleThreadedMath();
    if (argc > 1 && std::string(argv[1]) == "decide") return decideBench(argc > 2 ? std::max(1, std::atoi(argv[2])) : 8, argc > 3 ? argv[3] : "");
    if (argc > 1 && std::string(argv[1]) == "sac") return sacBench(argc > 2 ? std::atof(argv[2]) : 3.0);
    return ddpgBench(argc > 1 ? std::atof(argv[1]) : 3.0);
}
