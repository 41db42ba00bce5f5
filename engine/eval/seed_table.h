#pragma once
// A stored run seen across training seeds: for a run merged from a sweep (its parameter
// origin = "sweep NAME cell KEY", docs/sweeps.md), the same sweep's runs of the same kind and
// scenario whose training configuration is the same but for the seed, and per planner the
// statistics over those seeds. What the report shows beside a single run's table.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eval/statistics.h"

namespace seeker {

class Store;

struct StoredSeedRow {
    std::string planner;
    SeedStatistics foundAll, success, steps, path;
};
struct StoredSeedTable {
    std::string sweep;
    int seeds = 0;
    std::vector<StoredSeedRow> rows;
};

// nullopt when the run did not come from a sweep.
std::optional<StoredSeedTable> seedTableForRun(const Store& store, int64_t runId);

}  // namespace seeker
