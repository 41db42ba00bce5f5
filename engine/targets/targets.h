#pragma once
// Where the targets start, where they go, and how they move there (MODEL.md, "Targets";
// SEARCH.md for priors, formations, goal areas and roaming).
#include <cstdint>
#include <memory>
#include <vector>

#include "core/rng.h"
#include "grid/grid.h"
#include "scenario/scenario.h"
#include "targets/route.h"
#include "world/world.h"

namespace seeker {

struct TargetPlan {
    std::vector<Vec2> starts;
    std::vector<Vec2> ends;
    std::vector<Route> routes;  // [0] is the leader's
    Rng roam;                   // draws the next end points of a roaming formation
};

// Builds per-episode target plans for one scenario. Shares the route grid (built once per
// mission); its search buffers make it not thread-safe: each environment owns its own.
class TargetPlanner {
public:
    TargetPlanner(const Scenario& s, const World& world);  // builds its own route grid
    TargetPlanner(const Scenario& s, const World& world, std::shared_ptr<const OccupancyGrid> grid);

    TargetPlan plan(uint64_t episodeSeed);
    // The shortest smoothed route between two points, false when none exists.
    bool route(const Vec2& from, const Vec2& to, Route& out);
    // A new end point for the leader (drawn from the goal) and its followers, in the
    // components of the given positions.
    std::vector<Vec2> drawEnds(Rng& rng, const std::vector<Vec2>& from);

    const OccupancyGrid& grid() const { return *grid_; }
    const Scenario& scenario() const { return s_; }

private:
    Vec2 sampleStart(Rng& rng, const std::vector<Vec2>& taken);
    std::vector<Vec2> sampleFormationStarts(Rng& rng);
    Vec2 snapEnd(const Vec2& p, int component) const;
    Vec2 snapFree(const Vec2& p, int component) const;

    const Scenario& s_;
    const World& world_;
    std::shared_ptr<const OccupancyGrid> grid_;
    GridSearch search_;
    std::vector<int> cells_;
};

// Leader-follower motion by arc length: the leader closes a share alpha of its remaining
// route per step, followers track the leader's progress with gain beta, and every step is
// capped at max_speed. A roaming formation gets new routes once the leader is within 1 unit
// of its end point. The state is a value: copy it to replay the future (the oracle does).
class TargetMotion {
public:
    static constexpr double kRoamArrival = 1.0;  // the leader re-plans once this close to its end point
    void reset(const TargetPlan& plan, const MotionConfig& m);
    // planner: needed for roaming (new routes); may be null when the mode is goal.
    void step(TargetPlanner* planner = nullptr);
    size_t count() const { return s_.size(); }
    Vec2 position(size_t i) const { return routes_[i].at(s_[i]); }
    double arc(size_t i) const { return s_[i]; }
    const Route& route(size_t i) const { return routes_[i]; }
    int legs() const { return legs_; }  // routes flown so far (1 + times the formation re-planned)

private:
    void roam(TargetPlanner& planner);
    std::vector<Route> routes_;
    MotionConfig m_;
    std::vector<double> s_;
    Rng rng_;
    int legs_ = 1;
};

}  // namespace seeker
