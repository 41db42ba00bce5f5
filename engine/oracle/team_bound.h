#pragma once
// The team lower bound (SCALE.md, "Teams"): no team, however it flies, visits every target in
// fewer steps. Exact over assignments of targets to UAVs where tractable: each UAV's first step
// for every set of targets it might visit (the oracle's reachable sets, TimeOptimalPlanner::
// earliestVisits), then the assignment of sets to UAVs that covers every target soonest (a
// dynamic programme over subsets, the team finishing when its last UAV does). UAV-UAV
// separation is not counted (a relaxation: a bound still). Beyond the oracle's exact reach (more
// than 8 targets, a coarse grid, the time budget), a documented relaxation: every target must be
// reached by some UAV, each no faster than a straight flight at its top speed, so the bound is
// the latest target's earliest straight-line reach by its nearest UAV.
#include <vector>

#include "env/environment.h"
#include "oracle/time_optimal.h"

namespace seeker {

struct TeamBound {
    int steps = -1;      // no team visits every target before this step; -1: not within T
    bool exact = false;  // from the reachable sets (else the straight-line relaxation)
    int relaxed = -1;    // the relaxation's figure, always computed
};

// For the episode the environment was last reset to, from its start.
TeamBound teamLowerBound(const Environment& env, OracleConfig cfg = {});

// The subset programme alone: earliest[k][m] is UAV k's first step for visit set m (-1: never);
// the least over assignments of every target to some UAV of the latest UAV's step (-1: none).
int combineTeamVisits(const std::vector<std::vector<int>>& earliest, int targets);

}  // namespace seeker
