#pragma once
// The benchmark table (SEARCH.md, "Metrics"): every planner on the same seeds of a scenario,
// summarised in one typed row each, and the cumulative found-all curve search people read.
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "eval/evaluate.h"

namespace seeker {

struct PlannerSummary {
    std::string planner;
    int episodes = 0;
    double foundAllPercent = 0;  // episodes with every target visited
    double successPercent = 0;   // targets visited / targets
    double medianSteps = 0;      // steps to the last visit (T when not all), median over seeds
    double p90Steps = 0;
    double meanPath = 0;  // path to the last visit (or T)
    double hitsPerEpisode = 0;
    double firstSightingMedian = std::numeric_limits<double>::quiet_NaN();  // over episodes with a sighting
    double medianRatioToOracle = std::numeric_limits<double>::quiet_NaN();  // when an oracle ran
    double decisionMsPerStep = 0;
    double discountedScore = 0;  // mean over seeds of SCALE.md's time-discounted score (0..1)
    double lostPercent = 0;      // episodes where a required return to launch failed
    // A team (SCALE.md, "Teams"): episodes without a UAV-UAV separation hit, the first UAV
    // alone's median steps over the team's with the same planner on the same seeds (addSpeedUps),
    // and the median over seeds of the steps over the team lower bound (addTeamBounds).
    double separationFreePercent = 100.0;
    double speedUp = std::numeric_limits<double>::quiet_NaN();
    double medianRatioToBound = std::numeric_limits<double>::quiet_NaN();
    std::vector<int> stepsToAll;               // per seed: step of the last visit, -1 when not all within T
    std::vector<std::vector<int>> visitSteps;  // per seed (when stored): each target's visit step, -1 never
};

// A is better than B: found-all higher, or as high with median steps lower (SEARCH.md); equal on
// both, the lower p90 steps, then fewer hits, then the shorter path.
bool betterPlanner(const PlannerSummary& a, const PlannerSummary& b);

struct BenchmarkTable {
    std::string scenario;
    uint64_t seed = 1;
    int episodes = 0;
    int maxSteps = 0;
    std::vector<PlannerSummary> rows;
    std::vector<EvalResult> results;  // the episodes behind the rows (for the store and trajectories)
    int best = -1;                    // the best row that is not a perfect-knowledge planner; -1 when none found all on any seed
    double wallSeconds = 0;
    int uavs = 1;                // the team's size
    std::vector<int> teamBound;  // a team, per seed: no team visits every target sooner (-1: not within T)
    int exactBounds = 0;         // seeds whose bound is exact over assignments (the rest: the straight-line relaxation)
};

// One planner's row from its episodes' metrics, in seed order (the live benchmark and a stored
// run's report both summarise here): medians and the 90th percentile interpolated between
// order statistics; the per-seed ratio to the oracle's steps when oracle is given.
PlannerSummary summarizePlanner(const std::string& planner, const std::vector<EpisodeMetrics>& episodes, const PlannerSummary* oracle = nullptr);
PlannerSummary summarizePlanner(const EvalResult& r, const PlannerSummary* oracle = nullptr);
// Every planner's row (with the ratio to "oracle" when it is among them) and the best row that
// is not a perfect-knowledge planner (-1 when none found all on any seed).
void summarizeRows(const std::vector<std::pair<std::string, std::vector<EpisodeMetrics>>>& planners, std::vector<PlannerSummary>& rows, int& best);
bool isPerfectKnowledge(const std::string& planner);  // "oracle", "dijkstra", "dijkstra-exact"

// Every policy on the same seeds cfg.seed, cfg.seed + 1, ...: one row each (with the per-seed
// ratio to the oracle's steps when "oracle" is among them), the best planner that is not a
// perfect-knowledge one marked. Progress names the policy flying.
using BenchmarkProgress = std::function<void(const std::string& planner, int done, int total)>;
BenchmarkTable runBenchmark(const Scenario& s, Environment& env, const std::vector<Policy*>& policies, const EvalConfig& cfg,
                            const CancelPredicate& cancel = {}, const BenchmarkProgress& progress = {});
// A team's planners on the same seeds (a team mission: TeamPolicy, runTeamEpisode).
BenchmarkTable runTeamBenchmark(const Scenario& s, Environment& env, const std::vector<TeamPolicy*>& teams, const EvalConfig& cfg,
                                const CancelPredicate& cancel = {}, const BenchmarkProgress& progress = {});
// The team lower bound (oracle/team_bound.h) on each seed of the table, and each row's median
// ratio of its steps to it over the seeds where it found every target.
void addTeamBounds(BenchmarkTable& t, const Scenario& s, const CancelPredicate& cancel = {});
// Each row's speed-up over the row of the same planner in `solo` (the first UAV alone).
void addSpeedUps(BenchmarkTable& team, const BenchmarkTable& solo);
// Rows and the best row from t.results (runBenchmark calls it; exposed for stored results).
void summarizeTable(BenchmarkTable& t);

// One row as JSON, named as `benchmark --json` and `--csv` print it (NaN as null); best marks
// the table's best row.
// A team's row adds separation_free_percent, speed_up and median_ratio_to_bound.
nlohmann::ordered_json plannerSummaryJson(const PlannerSummary& s, bool best, bool team = false);

// Share of episodes with all targets found by each step 0..T (the cumulative curve): P(all
// found by t), in percent.
std::vector<double> foundAllCurve(const PlannerSummary& s, int maxSteps);
// SCALE.md's POS(t): the mean share of targets found by each step 0..T, in percent, over the
// episodes that recorded their visit steps (empty when none did).
std::vector<double> posCurve(const PlannerSummary& s, int maxSteps);

}  // namespace seeker
