#pragma once
// One comparison, used by seeker-cli compare and reproduce, the desktop's comparison and the
// reports: a policy and a planner flown on the same seeds, summarised in typed rows, with a
// verdict by the rule of SEARCH.md ("Metrics") and, for the paper's benchmark on the paper's own
// maps as shipped, the paper's published row.
#include <optional>
#include <string>

#include "eval/benchmark.h"
#include "eval/paper_results.h"

namespace seeker {

struct Verdict {
    int better = -1;       // 0: the first planner did better, 1: the second, -1: neither
    std::string sentence;  // says who did better, on what and by how much
};

// A better than B by betterPlanner, told in a sentence with the measure that decided it.
Verdict judge(const PlannerSummary& a, const PlannerSummary& b);

struct Comparison {
    std::string scenario;
    EvalResult first, second;  // e.g. the trained policy, then the planner
    PlannerSummary firstSummary, secondSummary;
    std::optional<PaperRow> paper;  // when the second is the paper's benchmark on its map
    Verdict verdict;
};

// Both on the same seeds cfg.seed, cfg.seed + 1, ... in whatever thread calls it. Cancelled
// evaluations (cancel returns true) end both early; the comparison then covers the episodes both flew.
Comparison compareOnSameSeeds(const Scenario& s, Environment& env, Policy& first, Policy& second, const EvalConfig& cfg,
                              const CancelPredicate& cancel = {}, const EvalProgress& progress = {});

// " Per seed, A takes -1.2 steps ... (95 % interval -2.0 to -0.4 over 20 seeds): beyond seed
// noise.": the paired difference in steps to the last visit with its bootstrap interval
// (eval/statistics.h); empty with fewer than two seeds.
std::string seedNoiseClause(const EvalResult& a, const EvalResult& b);
// The same from the episodes' metrics by seed (a stored run's, as the report reads them).
std::string seedNoiseClause(const std::string& a, const std::vector<EpisodeMetrics>& ea, const std::string& b, const std::vector<EpisodeMetrics>& eb);

// The paper's row for a scenario: only for the paper's own maps, unedited (same content hash).
std::optional<PaperRow> paperRowFor(const Scenario& s);

}  // namespace seeker
