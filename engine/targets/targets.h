#pragma once
// Where the targets start, where they go, and how they move there (MODEL.md, "Targets").
#include <cstdint>
#include <memory>
#include <vector>

#include "planning/grid.h"
#include "scenario/scenario.h"
#include "targets/route.h"
#include "world/world.h"

namespace seeker {

struct TargetPlan {
    std::vector<Vec2> starts;
    std::vector<Vec2> ends;
    std::vector<Route> routes;  // [0] is the leader's
};

// Builds per-episode target plans for one scenario. Holds the route grid; not thread-safe
// (each thread or environment owns its own).
class TargetPlanner {
public:
    TargetPlanner(const Scenario& s, const World& world);

    TargetPlan plan(uint64_t episodeSeed);
    // The shortest smoothed route between two points, false when none exists.
    bool route(const Vec2& from, const Vec2& to, Route& out);

    const OccupancyGrid& grid() const { return grid_; }

private:
    Vec2 sampleStart(Rng& rng, const std::vector<Vec2>& taken);
    Vec2 snapEnd(const Vec2& p, int component) const;

    const Scenario& s_;
    const World& world_;
    OccupancyGrid grid_;
    GridSearch search_;
    std::vector<int> cells_;
};

// Leader-follower motion by arc length: the leader closes a share alpha of its remaining
// route per step (capped at max_speed); followers track the leader's progress with gain beta.
class TargetMotion {
public:
    void reset(const TargetPlan* plan, const MotionConfig& m);
    void step();
    size_t count() const { return s_.size(); }
    Vec2 position(size_t i) const { return plan_->routes[i].at(s_[i]); }
    double arc(size_t i) const { return s_[i]; }

private:
    const TargetPlan* plan_ = nullptr;
    MotionConfig m_;
    std::vector<double> s_;
};

}  // namespace seeker
