#pragma once
// Records finished evaluations in the store: the scenario, one run, every planner's episodes
// with their metrics, and the trajectories that were kept (EvalConfig::tracesKept) of at most
// kMaxStoredTrajectorySteps steps: what the database keeps per run is bounded by the episodes'
// count, not by their length. On a failed write the run is marked failed (best effort).
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "eval/evaluate.h"
#include "store/records.h"

namespace seeker {

class Store;

constexpr int kStoredTrajectoriesPerPlanner = 20;  // the first episodes of each planner
constexpr size_t kMaxStoredTrajectorySteps = 20000;

// failure: why the evaluation did not finish (e.g. its trajectory file could not be written);
// the run is then stored as failed with it. The store's failure when a write fails.
Status recordEvaluation(Store& store, const Scenario& s, RunKind kind, uint64_t seed, const std::string& configJson,
                        const std::vector<EvalResult>& results, int64_t& runId, const std::string& failure = {});

}  // namespace seeker
