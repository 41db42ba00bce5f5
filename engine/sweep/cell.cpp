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

// Earlier attempts' temporary folders of this cell are removed. Called with the cell's lock
// held: their owners held it too, so they are gone (killed tasks).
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
Status compareCell(const SweepSpec& spec, const SweepCell& cell, const std::string& work, Store& store, ojson& planners) {
    const Scenario& s = spec.scenarios[cell.scenario];
    Environment env(s);
    Status st;
    auto policy = makeTrainedPolicy(work + "/policy.ckpt", env, st);
    if (!policy) return st;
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
    return recordEvaluation(store, s, RunKind::Compare, ec.seed, config.dump(), results, runId);
}

// A cell folder whose done.json is damaged (`why`: a disk that filled, a hand edit) is moved
// aside so the cell can run again; what it held stays for inspection.
Status setAsideDamaged(const SweepSpec& spec, const SweepCell& cell, const Status& why) {
    const std::string dir = cellDirectory(spec, cell);
    std::error_code ec;
    for (int n = 1; n < 1000; ++n) {
        const std::string aside = dir + ".damaged-" + std::to_string(n);
        if (fs::exists(aside, ec)) continue;
        fs::rename(dir, aside, ec);
        if (ec) return Status::failure(dir + ": cannot move the damaged cell aside: " + ec.message(), errnoKind(ec.value()));
        std::ofstream(cellAttemptsFile(spec, cell), std::ios::app) << isoNow() << " moved aside to " << aside << ": " << why.error << "\n";
        return {};
    }
    return Status::failure(dir + ": 999 damaged copies are already set aside", ErrorKind::NoSpace);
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

Status runSweepCell(const SweepSpec& spec, const SweepCell& cell, const std::function<bool()>& cancel) {
    if (cellFinished(spec, cell)) return {};
    std::error_code ec;
    fs::create_directories(spec.resultsDir + "/cells", ec);
    if (ec) return Status::failure(spec.resultsDir + "/cells: " + ec.message(), errnoKind(ec.value()));
    FileLock lock;
    if (Status st = lock.acquire(cellLockFile(spec, cell), "cell " + cell.key); !st) return st;
    // Read once under the lock: finished by the process that held it, damaged, or still to run.
    CellResult finished;
    const Status read = readCellResult(spec, cell, finished);
    if (read) return {};
    if (read.kind == ErrorKind::Damaged)
        if (Status st = setAsideDamaged(spec, cell, read); !st) return st;
    noteAttempt(spec, cell);
    removeStaleWork(spec, cell);
    const std::string work = spec.resultsDir + "/cells/.tmp-" + cell.key + "-" + std::to_string(getpid());
    fs::create_directories(work, ec);
    if (ec) return Status::failure(work + ": " + ec.message(), errnoKind(ec.value()));
    const auto t0 = std::chrono::steady_clock::now();
    ojson planners;
    double trainSeconds = 0;
    {
        Status opened;
        auto store = Store::open(work + "/cell.db", Store::Mode::ReadWrite, opened);
        if (!store) return opened;
        TrainingSession trainer(spec.scenarios[cell.scenario], cell.train, work + "/policy.ckpt", store.get());
        TrainHooks hooks;
        hooks.cancel = cancel;
        const TrainOutcome o = trainer.run(hooks);
        if (o.status != TrainStatus::Completed)
            return Status::failure(std::string("training ") + trainStatusName(o.status) + ": " + o.message,
                                   o.status == TrainStatus::Cancelled  ? ErrorKind::Cancelled
                                   : o.status == TrainStatus::Diverged ? ErrorKind::BadInput  // the configuration diverges
                                                                       : ErrorKind::Io);      // its checkpoint or database
        trainSeconds = o.wallSeconds;
        if (Status st = compareCell(spec, cell, work, *store, planners); !st) return st;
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
    if (Status st = writeFileAtomic(work + "/done.json", done.dump(1) + "\n"); !st) return st.at(work + "/done.json");
    // The cell appears whole or not at all.
    fs::rename(work, dir, ec);
    if (ec) {
        fs::remove_all(work);
        return Status::failure(dir + ": " + ec.message(), errnoKind(ec.value()));
    }
    return {};
}

}  // namespace seeker
