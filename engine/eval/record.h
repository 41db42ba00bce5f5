#pragma once
// Records finished evaluations in the store: the scenario, one run, every planner's episodes
// with their metrics and trajectories. On a failed write the run is marked failed (best effort).
#include <cstdint>
#include <string>
#include <vector>

#include "eval/evaluate.h"

namespace seeker {

class Store;

bool recordEvaluation(Store& store, const Scenario& s, const std::string& kind, uint64_t seed, const std::string& configJson,
                      const std::vector<EvalResult>& results, int64_t& runId, std::string& error);

}  // namespace seeker
