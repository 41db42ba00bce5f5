#pragma once
// The benchmark: Dijkstra with perfect knowledge (MODEL.md, "Benchmark"). It knows every
// obstacle and, through TargetOracle, every target's future. For the next target it finds the
// earliest step at which the UAV can be within visit range of that target's position at that
// step; targets are taken greedily by earliest intercept, or in the best order found by dynamic
// programming over visit sets (H <= 8). Legs are grid shortest paths over obstacles inflated by
// the body radius plus a safety margin, string-pulled, flown at up to L per step.
#include <memory>
#include <optional>
#include <vector>

#include "oracle/oracle.h"
#include "env/rollout.h"
#include "grid/grid.h"

namespace seeker {

struct DijkstraConfig {
    double gridCell = 0.5;
    double safetyMargin = 0.4;  // added to the body radius; > half a cell diagonal keeps grid legs clear
    double rangeSlack = 0.05;   // aim this much inside the visit distance
    bool exactOrder = false;    // dynamic programming over visit orders (H <= maxExactTargets)
    int maxExactTargets = 8;
    // The grid's budget: on worlds where gridCell would give more cells, the cell grows to fit
    // (and the margin with it); 4 million cells of 0.5 units cover 1 000 x 1 000.
    static constexpr double kMaxCells = 4.0e6;
    // The exact order's budget: its dynamic programme runs up to H 2^H grid searches, so H is
    // lowered until H 2^H x cells fits (on 0.5-unit cells: 8 targets up to 120 x 120 units, 7 on
    // a 165 x 165 field, 4 on 500 x 500); beyond, the order is greedy and the name says so.
    static constexpr double kMaxExactWork = 1.25e8;
};

// Earliest intercept of one target from a start: step and the cell to be at.
struct Intercept {
    int step = -1;  // absolute episode step; -1 when none within T
    int cell = -1;
    double pathLength = 0;  // grid path length from the start
};

class DijkstraPlanner : public Policy {
public:
    DijkstraPlanner(const Environment& env, DijkstraConfig cfg = {});
    // dijkstra-exact plans the best visiting order up to maxExactTargets targets; beyond, it
    // orders them greedily as dijkstra does, and says so in its name.
    std::string name() const override;
    void beginEpisode(uint64_t seed) override;
    Action act(const std::vector<float>& observation) override;

    // Planning time spent in this episode so far.
    double planningSeconds() const override { return planningSeconds_; }
    std::string notice() const override;
    const OccupancyGrid& grid() const { return grid_; }

    // Earliest step >= fromStep + 1 at which a UAV at `from` (at step fromStep) can be within
    // range of target i, given distances from `from` (Dijkstra field). Exposed for tests.
    Intercept earliestIntercept(const TargetOracle& o, size_t i, int fromStep, const Vec2& from, const std::vector<double>& field) const;
    int sourceCell(const Vec2& p) const;

private:
    void plan();
    std::vector<size_t> bestOrder(const TargetOracle& o, const std::vector<size_t>& todo);
    void buildLeg(const Vec2& from, int cell);

    const Environment& env_;
    DijkstraConfig cfg_;
    OccupancyGrid grid_;
    GridSearch search_;
    double range_;
    std::unique_ptr<TargetOracle> oracle_;

    std::vector<double> field_;
    std::vector<int> cells_;
    std::vector<Vec2> leg_;  // polyline being flown
    size_t legIndex_ = 0;    // next vertex of leg_
    int legTarget_ = -1;
    int legDeadline_ = -1;  // step by which the target should be in range
    int visitedAtPlan_ = -1;
    std::vector<size_t> order_;  // remaining planned order (exact mode)
    double planningSeconds_ = 0;
};

}  // namespace seeker
