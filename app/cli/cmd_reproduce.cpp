// seeker-cli reproduce: the paper's tables II and III trained, compared and written beside ours.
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

const char* kReproduceHelp = R"(Usage: seeker-cli reproduce table2|table3 [--out DIR] [--episodes N] [--seed S]
                            [--eval-episodes N] [--no-shaped] [--db PATH] [--no-store]
                            [--seeds N [--jobs J | --slurm [--partition P --time T --mem M]]]

Reproduces the paper's Table II (env1..env4, 3 targets) or Table III (env3 with 3, 5, 8, 12
targets): for each scenario, trains DDPG with the paper's reward (and, unless --no-shaped,
with the shaped reward too), compares each policy with the Dijkstra benchmark on the same
20 seeds, and writes DIR/tableN.md and DIR/tableN.csv with the paper's numbers beside ours
(default DIR: out/reproduce). Policies are kept in DIR.

With --seeds N the tables are made over N training seeds (S, S+1, ...) through a sweep
(DIR/tableN-seeds.json, docs/sweeps.md): each scenario and reward is trained N times, on this
machine J at a time (default: one per core) or as a Slurm job array (--slurm, waiting for it);
finished cells are reused, so an interrupted run resumes. The results are merged into the
database and DIR/tableN-seeds.md shows mean, median, IQM and 95 % bootstrap intervals over the
seeds and the probability that DDPG beats the benchmark.
)";

struct Row {
    std::string scenario, reward;
    EvalResult ddpg, bench;
    double trainSeconds = 0;
    int trainEpisodes = 0;
    double bestEval = -1;
    std::optional<PaperRow> paper;  // the paper's row when the map is the paper's, unedited
};

std::string num(double v, int p) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(p) << v;
    return os.str();
}

}  // namespace

namespace {

// One row of the reproduced table: a policy trained on the scenario with the reward, then flown
// against the benchmark on the evaluation seeds (the comparison stored as a run). False (the
// reason on stderr) when training or loading fails.
bool reproduceRow(const Scenario& scenario, const std::string& name, RewardChoice rc, long long episodes, uint64_t seed, long long evalEpisodes,
                  const std::string& dir, const std::string& table, Store* store, Row& row) {
    std::string err;
    row.scenario = name;
    row.reward = rc == RewardChoice::Paper ? "paper" : "shaped";
    TrainConfig cfg;
    cfg.episodes = int(episodes);
    cfg.seed = seed;
    cfg.reward = rc;
    const std::string policy = dir + "/" + name + "-" + row.reward + ".ckpt";
    std::cerr << "== " << name << ", " << row.reward << " reward: training " << episodes << " episodes\n";
    TrainingSession trainer(scenario, cfg, policy, store);
    const TrainOutcome o = trainer.run();
    if (o.status != TrainStatus::Completed) {
        std::cerr << "seeker-cli reproduce: error: training on " << name << " " << trainStatusName(o.status) << ": " << o.message << "\n";
        return false;
    }
    row.trainSeconds = o.wallSeconds;
    row.trainEpisodes = o.episodes;
    row.bestEval = o.bestEvalSuccess;
    // Both planners are judged on the scenario as shipped (the paper's reward only shapes learning).
    Environment env(scenario);
    Status opened;
    auto ddpg = makeTrainedPolicy(policy, env, opened);
    if (!ddpg) {
        std::cerr << "seeker-cli reproduce: error: " << opened.error << "\n";
        return false;
    }
    auto bench = makePlanner("dijkstra", env);
    EvalConfig ec;
    ec.episodes = int(evalEpisodes);
    ec.seed = 1;
    ec.keepTraces = true;
    Comparison c = compareOnSameSeeds(scenario, env, *ddpg, *bench, ec);
    row.ddpg = std::move(c.first);
    row.bench = std::move(c.second);
    row.paper = c.paper;
    if (store) {
        int64_t runId = 0;
        nlohmann::ordered_json config = {{"policy", policy}, {"episodes", evalEpisodes}, {"seed", 1}, {"reproduce", table}, {"reward", row.reward}};
        if (Status st = recordEvaluation(*store, scenario, RunKind::Compare, 1, config.dump(), {row.ddpg, row.bench}, runId); !st)
            std::cerr << "seeker-cli reproduce: warning: " << st.error << "\n";
    }
    const auto sd = row.ddpg.summary(), sb = row.bench.summary();
    std::cerr << "   DDPG " << num(sd.successRate.mean, 1) << "% success, path " << num(sd.pathLength.mean, 2) << ", hits "
              << num(sd.obstacleHits.mean, 2) << "; benchmark " << num(sb.successRate.mean, 1) << "%, path " << num(sb.pathLength.mean, 2)
              << " (trained in " << num(o.wallSeconds, 0) << " s)\n";
    return true;
}

// The reproduced table as Markdown (ours (paper) in each cell) and CSV.
void reproduceTables(const std::vector<Row>& rows, const std::string& table, long long episodes, uint64_t seed, long long evalEpisodes, double wall,
                     std::ostringstream& md, std::ostringstream& csv) {
    md << "# Table " << (table == "table2" ? "II" : "III") << ", reproduced\n\n"
       << "Command: `seeker-cli reproduce " << table << " --episodes " << episodes << " --seed " << seed << "` (Seeker " << SEEKER_VERSION
       << "); training seed " << seed << ", evaluation seeds 1.." << evalEpisodes << " shared by both planners; wall time " << num(wall / 60.0, 1)
       << " min on this machine.\n\n"
       << "Each cell: ours (paper). Success: targets visited %; path: distance flown until the last visit; steps: until the last visit; "
          "hits: obstacle hits per episode.\n\n"
       << "| scenario | reward | success DDPG | success bench | path DDPG | path bench | path ratio | steps DDPG | steps bench | hits DDPG | hits "
          "bench | train |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    csv << "scenario,reward,success_ddpg,success_bench,path_ddpg,path_bench,steps_ddpg,steps_bench,hits_ddpg,hits_bench,"
           "paper_success_ddpg,paper_success_bench,paper_path_ddpg,paper_path_bench,paper_steps_ddpg,paper_steps_bench,paper_hits_ddpg,"
           "paper_hits_bench,train_episodes,train_seconds\n";
    for (const auto& r : rows) {
        const auto d = r.ddpg.summary(), b = r.bench.summary();
        const PaperRow none{"", "", "", "", NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};
        const PaperRow* p = r.paper ? &*r.paper : &none;  // an edited map has no paper row: "(-)"
        auto cellp = [&](double ours, double paper, int prec) {
            return num(ours, prec) + " (" + (std::isnan(paper) ? std::string("-") : num(paper, prec)) + ")";
        };
        md << "| " << r.scenario << " | " << r.reward << " | " << cellp(d.successRate.mean, p->successDdpg, 1) << " | "
           << cellp(b.successRate.mean, p->successBench, 1) << " | " << cellp(d.pathLength.mean, p->pathDdpg, 2) << " | "
           << cellp(b.pathLength.mean, p->pathBench, 2) << " | " << num(d.pathLength.mean / b.pathLength.mean, 2) << " | "
           << cellp(d.steps.mean, p->stepsDdpg, 1) << " | " << cellp(b.steps.mean, p->stepsBench, 1) << " | "
           << cellp(d.obstacleHits.mean, p->hitsDdpg, 2) << " | " << cellp(b.obstacleHits.mean, p->hitsBench, 2) << " | " << r.trainEpisodes
           << " ep, " << num(r.trainSeconds, 0) << " s |\n";
        csv << r.scenario << "," << r.reward << "," << d.successRate.mean << "," << b.successRate.mean << "," << d.pathLength.mean << ","
            << b.pathLength.mean << "," << d.steps.mean << "," << b.steps.mean << "," << d.obstacleHits.mean << "," << b.obstacleHits.mean << ","
            << p->successDdpg << "," << p->successBench << "," << p->pathDdpg << "," << p->pathBench << "," << p->stepsDdpg << "," << p->stepsBench
            << "," << p->hitsDdpg << "," << p->hitsBench << "," << r.trainEpisodes << "," << r.trainSeconds << "\n";
    }
}

// The tables over training seeds: a sweep written to DIR, run (or submitted and waited for),
// collected, and reported with intervals.
int reproduceOverSeeds(const Args& args, const std::string& table, long long episodes, unsigned long long seed, long long evalEpisodes,
                       long long seeds, const std::string& dir, const std::string& scenDir, Store* store) {
    const std::vector<std::string> names = table == "table2"
                                               ? std::vector<std::string>{"env1", "env2", "env3", "env4"}
                                               : std::vector<std::string>{"env3-targets-3", "env3-targets-5", "env3-targets-8", "env3-targets-12"};
    nlohmann::ordered_json j = {{"format", kSweepFormat}, {"version", 1}, {"name", table + "-seeds"}};
    j["scenarios"] = nlohmann::ordered_json::array();
    for (const auto& n : names) j["scenarios"].push_back(std::filesystem::absolute(scenDir + "/" + n + ".json").lexically_normal().string());
    j["training_seeds"] = {{"first", seed}, {"count", seeds}};
    j["train"] = {{"episodes", episodes}};
    j["grid"] = {{"reward", args.has("--no-shaped") ? nlohmann::ordered_json::array({"paper"}) : nlohmann::ordered_json::array({"paper", "shaped"})}};
    j["evaluation"] = {{"episodes", evalEpisodes}, {"seed", 1}, {"planners", {"dijkstra"}}};
    j["results"] = table + "-seeds.results";
    const std::string file = dir + "/" + table + "-seeds.json";
    std::string err;
    if (Status st = writeFileAtomic(file, j.dump(2) + "\n"); !st) {
        return fail("reproduce", file, ": ", st.error);
    }
    auto loaded = loadSweepFile(file);
    if (reportFailure(loaded)) return kExitFailure;
    const SweepSpec& spec = *loaded.value;
    const auto cells = planSweep(spec);
    const std::string self = selfExecutable();
    bool ran = true;
    if (args.has("--slurm")) {
        std::vector<std::string> jobs;
        SlurmOptions o{args.value("--partition").value_or(""), args.value("--time").value_or(""), args.value("--mem").value_or("")};
        ran = submitToSlurm(spec, cells, o, self, jobs, err) && (jobs.empty() || waitForSlurm(jobs, 1e9, err));
        if (!ran) std::cerr << "seeker-cli reproduce: error: " << err << "\n";
    } else {
        long long jobs = std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
        if (!args.integer("--jobs", jobs, 1, 1024, err)) return usageError("reproduce", err);
        ran = runLocally(spec, cells, int(jobs), self);
    }
    if (store) collectCells(spec, cells, *store);
    const SweepReport rep = sweepReport(spec, cells);
    const std::string md = "# Table " + std::string(table == "table2" ? "II" : "III") + " over " + std::to_string(seeds) +
                           " training seeds\n\nCommand: `seeker-cli reproduce " + table + " --seeds " + std::to_string(seeds) + " --episodes " +
                           std::to_string(episodes) + " --seed " + std::to_string(seed) + "` (Seeker " + SEEKER_VERSION + ").\n\n" +
                           sweepReportMarkdown(rep);
    const std::string out = dir + "/" + table + "-seeds.md";
    if (Status st = writeFileAtomic(out, md); !st) std::cerr << "seeker-cli reproduce: error: " << out << ": " << st.error << "\n";
    std::cout << md;
    return ran && rep.cellsDone == rep.cellsTotal ? kExitOk : kExitFailure;
}

}  // namespace

int cmdReproduce(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "reproduce", kReproduceHelp,
                                {{"--out", "", true},
                                 {"--episodes", "-n", true},
                                 {"--seed", "", true},
                                 {"--eval-episodes", "", true},
                                 {"--no-shaped", "", false},
                                 {"--db", "", true},
                                 {"--no-store", "", false},
                                 {"--scenarios", "", true},
                                 {"--seeds", "", true},
                                 {"--jobs", "-j", true},
                                 {"--slurm", "", false},
                                 {"--partition", "", true},
                                 {"--time", "", true},
                                 {"--mem", "", true}},
                                args))
        return *done;
    if (args.positional().size() != 1 || (args.positional()[0] != "table2" && args.positional()[0] != "table3"))
        return usageError("reproduce", "say which table: table2 or table3");
    const std::string table = args.positional()[0];
    long long episodes = 1500, evalEpisodes = 20;
    unsigned long long seed = 1;
    if (!args.integer("--episodes", episodes, 1, 10000000, err) || !args.unsignedInt("--seed", seed, err) ||
        !args.integer("--eval-episodes", evalEpisodes, 1, 100000, err))
        return usageError("reproduce", err);
    const std::string dir = args.value("--out").value_or("out/reproduce");
    const std::string scenDir = args.value("--scenarios").value_or(scenarioDirectory());
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        return fail("reproduce", dir, ": ", ec.message());
    }
    std::unique_ptr<Store> store;
    if (!openStoreUnlessNoStore(args, "reproduce", store)) return kExitFailure;
    if (args.has("--seeds")) {
        long long seeds = 10;
        if (!args.integer("--seeds", seeds, 1, 10000, err)) return usageError("reproduce", err);
        return reproduceOverSeeds(args, table, episodes, seed, evalEpisodes, seeds, dir, scenDir, store.get());
    }
    if (args.has("--slurm") || args.has("--jobs")) return usageError("reproduce", "--jobs and --slurm go with --seeds N");
    const std::vector<std::string> names = table == "table2"
                                               ? std::vector<std::string>{"env1", "env2", "env3", "env4"}
                                               : std::vector<std::string>{"env3-targets-3", "env3-targets-5", "env3-targets-8", "env3-targets-12"};
    std::vector<RewardChoice> rewards = {RewardChoice::Paper};
    if (!args.has("--no-shaped")) rewards.push_back(RewardChoice::Shaped);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Row> rows;
    for (const auto& name : names) {
        auto loaded = loadScenarioFile(scenDir + "/" + name + ".json");
        if (!loaded.ok()) {
            for (const auto& d : loaded.errors) std::cerr << d.str() << "\n";
            return kExitFailure;
        }
        for (RewardChoice rc : rewards) {
            Row row;
            if (!reproduceRow(*loaded.value, name, rc, episodes, seed, evalEpisodes, dir, table, store.get(), row)) return kExitFailure;
            rows.push_back(std::move(row));
        }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream md, csv;
    reproduceTables(rows, table, episodes, seed, evalEpisodes, wall, md, csv);
    const std::string mdPath = dir + "/" + table + ".md", csvPath = dir + "/" + table + ".csv";
    Status st = writeFileAtomic(mdPath, md.str()).at(mdPath);
    if (st) st = writeFileAtomic(csvPath, csv.str()).at(csvPath);
    if (!st) {
        return fail("reproduce", st.error);
    }
    std::cout << md.str() << "\nwrote " << mdPath << " and " << csvPath << "\n";
    return kExitOk;
}

}  // namespace seeker::cli
