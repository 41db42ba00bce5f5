// One sweep cell: train, compare, record, and put the folder in place.
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "agent/session.h"
#include "core/file_io.h"
#include "eval/evaluate.h"
#include "eval/record.h"
#include "store/store.h"
#include "sweep/sweep.h"

namespace seeker {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

namespace {

std::string isoNow() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return buf;
}

// One line per attempt, beside the cell's folder: when, which process, which Slurm task.
void noteAttempt(const SweepSpec& spec, const SweepCell& cell) {
    char host[256] = "?";
    gethostname(host, sizeof host - 1);
    const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
    const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
    std::ofstream(cellAttemptsFile(spec, cell), std::ios::app)
        << isoNow() << " pid " << getpid() << " host " << host << (job ? std::string(" slurm ") + job + "_" + (task ? task : "") : "") << "\n";
}

// Earlier attempts' temporary folders of this cell (killed tasks) are removed.
void removeStaleWork(const SweepSpec& spec, const SweepCell& cell) {
    std::error_code ec;
    const std::string prefix = ".tmp-" + cell.key + "-";
    for (const auto& e : fs::directory_iterator(spec.resultsDir + "/cells", ec))
        if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path(), ec);
}

ojson metricsJson(const EvalResult& r) {
    const EvalSummary s = r.summary();
    return {{"planner", r.planner},          {"found_all", s.episodeSuccessRate.mean},
            {"success", s.successRate.mean}, {"steps", s.steps.mean},
            {"path", s.pathLength.mean},     {"hits", s.obstacleHits.mean}};
}

// The trained policy and the sweep's planners on the same evaluation seeds, recorded as one run.
bool compareCell(const SweepSpec& spec, const SweepCell& cell, const std::string& work, Store& store, ojson& planners, std::string& error) {
    const Scenario& s = spec.scenarios[cell.scenario];
    Environment env(s);
    auto policy = makeTrainedPolicy(work + "/policy.ckpt", env, error);
    if (!policy) return false;
    EvalConfig ec;
    ec.episodes = spec.evaluation.episodes;
    ec.seed = spec.evaluation.seed;
    ec.tracesKept = kStoredTrajectoriesPerPlanner;
    ec.tracesKeptMaxSteps = kMaxStoredTrajectorySteps;
    std::vector<EvalResult> results{evaluate(env, *policy, ec)};
    for (const auto& name : spec.evaluation.planners) {
        auto p = makePlanner(name, env);
        results.push_back(evaluate(env, *p, ec));
    }
    planners = ojson::array();
    for (const auto& r : results) planners.push_back(metricsJson(r));
    const ojson config = {{"sweep", spec.name}, {"cell", cell.key}, {"episodes", ec.episodes}, {"seed", ec.seed}};
    int64_t runId = 0;
    return recordEvaluation(store, s, RunKind::Compare, ec.seed, config.dump(), results, runId, error);
}

// The database's record of where the checkpoint is follows the folder to its final name.
void retargetPaths(const std::string& db, const std::string& from, const std::string& to) {
    sqlite3* h = nullptr;
    if (sqlite3_open(db.c_str(), &h) == SQLITE_OK) {
        sqlite3_stmt* st = nullptr;
        for (const char* sql :
             {"UPDATE params SET value = replace(value, ?1, ?2) WHERE key = 'checkpoint'", "UPDATE artifacts SET path = replace(path, ?1, ?2)"}) {
            if (sqlite3_prepare_v2(h, sql, -1, &st, nullptr) != SQLITE_OK) continue;
            sqlite3_bind_text(st, 1, from.c_str(), -1, SQLITE_TRANSIENT);
            sqlite3_bind_text(st, 2, to.c_str(), -1, SQLITE_TRANSIENT);
            sqlite3_step(st);
            sqlite3_finalize(st);
        }
    }
    sqlite3_close(h);
}

}  // namespace

bool runSweepCell(const SweepSpec& spec, const SweepCell& cell, std::string& error, const std::function<bool()>& cancel) {
    if (cellFinished(spec, cell)) return true;
    std::error_code ec;
    fs::create_directories(spec.resultsDir + "/cells", ec);
    if (ec) return error = spec.resultsDir + "/cells: " + ec.message(), false;
    noteAttempt(spec, cell);
    removeStaleWork(spec, cell);
    const std::string work = spec.resultsDir + "/cells/.tmp-" + cell.key + "-" + std::to_string(getpid());
    fs::create_directories(work, ec);
    if (ec) return error = work + ": " + ec.message(), false;
    const auto t0 = std::chrono::steady_clock::now();
    ojson planners;
    double trainSeconds = 0;
    {
        auto store = Store::open(work + "/cell.db", Store::Mode::ReadWrite, error);
        if (!store) return false;
        TrainingSession trainer(spec.scenarios[cell.scenario], cell.train, work + "/policy.ckpt", store.get());
        TrainHooks hooks;
        hooks.cancel = cancel;
        const TrainOutcome o = trainer.run(hooks);
        if (o.status != TrainStatus::Completed) return error = std::string("training ") + trainStatusName(o.status) + ": " + o.message, false;
        trainSeconds = o.wallSeconds;
        if (!compareCell(spec, cell, work, *store, planners, error)) return false;
    }
    const double evalSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - trainSeconds;
    const std::string dir = cellDirectory(spec, cell);
    retargetPaths(work + "/cell.db", work, dir);
    const ojson done = {{"format", "seeker-sweep-cell"},
                        {"version", 1},
                        {"key", cell.key},
                        {"sweep", spec.name},
                        {"scenario", spec.scenarios[cell.scenario].name},
                        {"seed", cell.seed},
                        {"overrides", spec.configs[cell.config]},
                        {"train_seconds", trainSeconds},
                        {"eval_seconds", evalSeconds},
                        {"planners", planners}};
    if (!writeFileAtomic(work + "/done.json", done.dump(1) + "\n", error)) return false;
    // The cell appears whole or not at all; a cell finished meanwhile by another attempt stays.
    fs::rename(work, dir, ec);
    if (ec) {
        fs::remove_all(work);
        if (cellFinished(spec, cell)) return true;
        return error = dir + ": " + ec.message(), false;
    }
    return true;
}

}  // namespace seeker
