#pragma once
// A stored run read back as typed records, once: each planner's episodes as EpisodeMetrics (the
// metrics JSON parsed here and nowhere else), in the order they were recorded, and the same
// benchmark rows and best planner the live run printed (eval/benchmark.h summarises both).
// The report, the seed table, the desktop and the CLI read stored results through this.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "eval/benchmark.h"
#include "store/store.h"

namespace seeker {

struct StoredPlanner {
    std::string planner;
    std::vector<EpisodeMetrics> episodes;  // by episode index
    std::vector<int64_t> episodeIds;       // the store's ids of those episodes (their trajectories)
};

struct StoredEvaluation {
    RunRecord run;
    std::vector<StoredPlanner> planners;  // in the order the run recorded them
    int unreadable = 0;                   // episodes whose metrics could not be read (skipped)
    std::string firstProblem;             // "episode 3 of lawnmower: the metric steps is missing"

    const StoredPlanner* find(const std::string& planner) const;
    // The rows and best row as the live benchmark computes them (summarizeRows).
    BenchmarkTable table() const;
};

// nullopt with the failure (not-found: no such run; io: the store cannot be read).
std::optional<StoredEvaluation> loadStoredEvaluation(const Store& store, int64_t runId, Status& error);

}  // namespace seeker
