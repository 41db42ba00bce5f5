#pragma once
// The oracle (SEARCH.md, "Planners"): perfect knowledge and the fewest steps to visit every
// target. It knows the map, every target's whole trajectory (TargetOracle) and, under
// probabilistic detection, every detection draw of the episode.
//
// Method: reachable sets in time. Free space (obstacles inflated by the body radius) is a grid
// of cells (0.25 units, coarser on very large worlds); for every step t and every set m of
// targets visited so far, R[t][m] holds the cells the UAV can occupy at step t having visited
// exactly m. One step dilates each set by a disk of radius L (centre distances, so a plan is a
// sequence of moves of at most L) intersected with a geodesic dilation of the same reach (which
// removes what lies behind obstacles); a cell whose centre visits more targets at t + 1 (the
// environment's own sensing rule, occlusion and draws included) moves to the larger set. The
// first step with the full set reached is the answer; the plan is read back step by step,
// preferring the shortest straight, obstacle-free move (ties broken by path length, greedily).
// Every visit set is kept up to 8 targets, so the search is exact over visiting orders, meeting
// points and simultaneous visits at the grid's resolution; above 8 targets at most 64 sets are
// kept per step (those with the most targets visited): a heuristic, and said so by exact().
// For every step before the grid's answer, a straight dash at an even pace that visits every
// remaining target in that step is tried from the exact start (the grid's cell centres can miss the thin slivers
// where a full-speed dash just reaches them all).
// The UAV flies the plan and plans again from where it is whenever the flight leaves the plan.
// Budgets: the grid covers the whole world when it fits maxCells at the base cell, else the box
// around the start and every target position, coarsened to fit; a plan stops when a move would
// span fewer than two cells, the reachable sets kept exceed memoryBudget, or it has taken
// planSeconds (withinBudget false). Only an exact plan on the fine grid is a lower bound
// (isLowerBound). Where the first plan is not one, or does not visit every target, the oracle
// flies every planner of its portfolio (dijkstra, lawnmower, expanding-square, belief-greedy,
// belief-lookahead) on a copy of the episode and flies the best flight found (its plan's too,
// when complete): so it is never worse than a planner that does not know everything. When a
// replan finds nothing, it flies on with dijkstra rather than stop.
#include <cstdint>
#include <memory>
#include <vector>

#include "oracle/oracle.h"
#include "env/rollout.h"

namespace seeker {

struct OracleConfig {
    double cell = 0.125;  // grid cell; coarsened so the grid holds at most maxCells
    long maxCells = 1L << 20;
    int exactTargets = 8;                     // every visit set is kept up to this many targets
    int beamSets = 64;                        // beyond: visit sets kept per step
    size_t memoryBudget = size_t(768) << 20;  // bytes of reachable sets kept for reading the plan back
    double planSeconds = 2.0;                 // a plan taking longer is abandoned (the termination predicate)
    bool portfolio = true;                    // fly the best of the other planners where the plan is not to be trusted
};

struct OraclePlan {
    int startStep = 0;
    int steps = -1;               // step at which every target is visited; -1 when not within T
    int bound = -1;               // the first step with every target visited in the reachable sets:
                                  // no flight does better (steps may exceed it where straight
                                  // moves cannot follow the sets round obstacles)
    uint64_t visited = 0;         // targets visited when the plan ends
    std::vector<Vec2> waypoints;  // UAV position after steps startStep + 1, startStep + 2, ...
    std::vector<uint64_t> masks;  // targets visited after each of those steps
    bool exact = true;            // every visit set was kept (no beam)
    bool withinBudget = true;     // false: the grid or the memory budget was too small, or the time ran out
    bool coarse = false;          // planned on cells coarser than OracleConfig::cell (a large world)
    bool timedOut = false;        // abandoned after OracleConfig::planSeconds
    // The plan's steps bound every planner from below: exact, fine, within budget, complete.
    bool isLowerBound() const { return exact && !coarse && withinBudget && bound >= 0; }
};

class TimeOptimalPlanner : public Policy {
public:
    // Flies UAV 1 (of a team, `uav`: its step and body, for earliestVisits; the flight itself is UAV 1's).
    explicit TimeOptimalPlanner(const Environment& env, OracleConfig cfg = {}, int uav = 0);
    ~TimeOptimalPlanner() override;
    std::string name() const override { return "oracle"; }
    void beginEpisode(uint64_t seed) override;
    Action act(const std::vector<float>& observation) override;
    double planningSeconds() const override { return planningSeconds_; }
    std::string notice() const override;

    // The fewest-steps plan from the UAV at `from` at step t0 with `visited` already visited
    // (bit i = target i), for the episode begun last. Exposed for tests and the bench.
    OraclePlan plan(const Vec2& from, int t0, uint64_t visited);
    // For every visit set m (bit i = target i; up to exactTargets targets), the first step at
    // which the UAV at `from` at step t0 with `visited` visited can have visited every target of
    // m (-1: not by T). bound is true when every one is a lower bound (exact, the fine grid,
    // within the time budget). Call after beginEpisode or prepare.
    std::vector<int> earliestVisits(const Vec2& from, int t0, uint64_t visited, bool& bound);
    // The episode's perfect knowledge read without planning a flight (for earliestVisits).
    void prepare();
    // The first plan of the episode: its steps are the episode's lower bound.
    const OraclePlan& firstPlan() const { return first_; }
    int replans() const { return replans_; }
    // Which flight the oracle flies this episode: its own plan, or (where the plan is not a
    // lower bound or does not visit every target) the best of the portfolio's simulated flights.
    const std::string& flying() const { return flying_; }

private:
    struct Impl;
    bool onPlan() const;
    Action fallback();
    void replan();
    void choosePortfolio(uint64_t seed);

    const Environment& env_;
    OracleConfig cfg_;
    std::unique_ptr<Impl> impl_;
    OraclePlan plan_;
    OraclePlan first_;
    bool exhausted_ = false;
    int replans_ = 0;
    double planningSeconds_ = 0;
    std::unique_ptr<Policy> backup_;  // dijkstra: flies from anywhere when no plan is left
    std::vector<Action> script_;      // the chosen portfolio flight, from step 0
    std::string flying_ = "plan";
};

}  // namespace seeker
