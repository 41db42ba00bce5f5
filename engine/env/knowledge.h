#pragma once
// What the UAV may know (SEARCH.md): the map, the mission's areas and laws, and what it has
// sensed so far. Search planners are given this view of an episode, never the environment
// itself, so they cannot read the targets' true state.
#include "env/environment.h"

namespace seeker {

class UavKnowledge {
public:
    explicit UavKnowledge(const Environment& env) : env_(env) {}

    const Scenario& scenario() const { return env_.scenario(); }
    const Mission& mission() const { return *env_.mission(); }
    const World& world() const { return env_.world(); }
    const Detector& detector() const { return env_.detector(); }
    const Belief* belief() const { return env_.belief(); }

    int t() const { return env_.t(); }
    const Vec2& uav() const { return env_.uav(); }
    const Vec2& launch() const { return env_.uavStart(); }  // where it took off
    double pathFlown() const { return env_.pathFlown(); }
    double enduranceLeft() const { return env_.enduranceLeft(); }
    bool allVisited() const { return env_.visitedCount() == int(targetCount()); }
    size_t targetCount() const { return size_t(env_.scenario().targets.count); }
    bool visited(size_t i) const { return env_.visited(i); }
    bool seenNow(size_t i) const { return env_.seen(i); }
    double confidence(size_t i) const { return env_.confidence(i); }
    int lastSeenStep(size_t i) const { return env_.lastSeenStep(i); }
    const Vec2& lastSeenPosition(size_t i) const { return env_.lastSeenPosition(i); }

private:
    const Environment& env_;
};

}  // namespace seeker
