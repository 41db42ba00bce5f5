#pragma once
// Sweeps (`"format": "seeker-sweep"`, docs/sweeps.md): scenarios x training seeds x training
// configurations (a grid or a list of overrides), each cell one training followed by one
// comparison of the trained policy with planners on evaluation seeds. The plan is a pure
// function of the file; each cell's results live in a folder of its own named by the cell's
// key (a hash of what it computes), so a finished cell is recognised whatever runs it, and an
// edited sweep reuses the cells it still contains.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/train_config.h"
#include "core/diagnostic.h"
#include "core/file_io.h"
#include "scenario/scenario.h"

namespace seeker {

constexpr const char* kSweepFormat = "seeker-sweep";
constexpr size_t kMaxSweepCells = 100000;

struct SweepEvaluation {
    int episodes = 20;
    uint64_t seed = 1;
    std::vector<std::string> planners{"dijkstra"};
};

struct SweepSpec {
    std::string file;  // the sweep file as given
    std::string name;
    std::vector<std::string> scenarioFiles;  // resolved against the sweep file's folder
    std::vector<Scenario> scenarios;
    std::vector<uint64_t> trainingSeeds;
    nlohmann::ordered_json train = nlohmann::ordered_json::object();  // overrides for every cell
    std::vector<nlohmann::ordered_json> configs;                      // one override set per configuration (grid expanded)
    std::vector<TrainConfig> trainConfigs;                            // the same, read as the training reads them
    SweepEvaluation evaluation;
    std::string resultsDir;  // absolute or relative to the working directory
};

struct SweepCell {
    int index = 0;    // position in the plan
    std::string key;  // 16 hex digits: what the cell computes
    size_t scenario = 0, config = 0;
    uint64_t seed = 0;
    TrainConfig train;
    std::string label() const;  // "env1, seed 3, reward=shaped"
    std::string overrides;      // "reward=shaped" (empty: the base configuration)
};

// Reads and checks a sweep file: every scenario loads, every override is a known training
// setting with a valid value, the grid has no empty list, the cells are at most kMaxSweepCells.
Loaded<SweepSpec> loadSweepFile(const std::string& path);
// The same from a file's text; path names it in messages and is where relative scenario paths
// and the results folder are resolved from.
Loaded<SweepSpec> parseSweep(std::string_view text, const std::string& path);
std::vector<SweepCell> planSweep(const SweepSpec& spec);

// Where a cell's results go, and the files in it.
std::string cellDirectory(const SweepSpec& spec, const SweepCell& cell);
std::string cellDoneFile(const SweepSpec& spec, const SweepCell& cell);      // <dir>/done.json
std::string cellDatabase(const SweepSpec& spec, const SweepCell& cell);      // <dir>/cell.db
std::string cellAttemptsFile(const SweepSpec& spec, const SweepCell& cell);  // beside the folder: one line per attempt
std::string cellLockFile(const SweepSpec& spec, const SweepCell& cell);      // beside the folder: held while a process runs it
bool cellFinished(const SweepSpec& spec, const SweepCell& cell);

// One cell run to its end: the training (its checkpoint and database in a temporary folder),
// the comparison on the evaluation seeds, done.json, then the folder renamed into place.
// The cell's lock is held throughout, so no two processes run one cell and an earlier attempt's
// temporary folder is removed only when its owner is gone; a cell another process is running
// now is refused with kind busy. A folder left damaged (its done.json unreadable) is moved aside
// to KEY.damaged-N, kept for inspection, and the cell runs again. On failure the reason, and
// the cell's folder is not there: the cell is pending again.
Status runSweepCell(const SweepSpec& spec, const SweepCell& cell, const std::function<bool()>& cancel = {});
// The results folder's lock (RESULTS/.sweep-run.lock) for one local runner at a time: busy
// when another `sweep run` uses the folder (a cluster's array tasks take only their cells' locks).
Status lockSweepResults(const SweepSpec& spec, FileLock& lock);

// The metrics a finished cell reports per planner ("ddpg" for the trained policy).
struct CellMetrics {
    std::string planner;
    double foundAll = 0, success = 0, steps = 0, path = 0, hits = 0;
};
struct CellResult {
    std::string key;
    double trainSeconds = 0, evalSeconds = 0;
    std::vector<CellMetrics> planners;
};
// The finished cell's result: not-found while it has not finished; damaged, naming its done.json
// and what is wrong (not JSON, another cell's, a metric that is not a finite number).
Status readCellResult(const SweepSpec& spec, const SweepCell& cell, CellResult& out);
// done.json's text checked as readCellResult checks it (file names it in the sentence).
Status parseCellResult(std::string_view text, const std::string& file, const std::string& cellKey, CellResult& out);

}  // namespace seeker

#include "eval/statistics.h"

namespace seeker {

// The sweep's results over training seeds: for each scenario, configuration and planner, the
// statistics of each metric over the finished cells' seeds; and the trained policy's
// probability of improvement over each planner (found-all: higher is better; steps: fewer).
struct SweepRow {
    std::string scenario, overrides, planner;
    SeedStatistics foundAll, success, steps, path, hits;
};
struct SweepImprovement {
    std::string scenario, overrides, policy, over;
    Improvement foundAll, steps;
};
struct SweepReport {
    std::string name;
    int cellsDone = 0, cellsTotal = 0;
    double trainSecondsMean = 0, cellSecondsMean = 0;
    std::vector<SweepRow> rows;
    std::vector<SweepImprovement> improvements;
    std::vector<std::string> damaged;  // "FILE: what is wrong", one per damaged cell (skipped)
};
SweepReport sweepReport(const SweepSpec& spec, const std::vector<SweepCell>& cells);
// The report as Markdown tables (mean [95 % CI], median, IQM per metric), with how it was made.
std::string sweepReportMarkdown(const SweepReport& r);
// The same report as JSON (`sweep stats --json`): every statistic as a number, the intervals as
// [lo, hi]; non-finite numbers as null.
nlohmann::ordered_json sweepReportJson(const SweepReport& r);

}  // namespace seeker
