#pragma once
// What the UAV may know (SEARCH.md): the map, the mission's areas and laws, and what it has
// sensed so far. Search planners are given this view of an episode, never the environment
// itself, so they cannot read the targets' true state.
#include "env/environment.h"

namespace seeker {

class UavKnowledge {
public:
    // UAV k of the team (0: the first, or the only one). Sightings are the team's: one shared
    // belief, every UAV's sensing (SCALE.md, "Teams"); with comms, those of k's group, which
    // it shares with the teammates linked to it now.
    explicit UavKnowledge(const Environment& env, int k = 0) : env_(env), k_(k) {}

    // UAV k's view: its own start, step, body and endurance as `uav` (Scenario::memberView).
    const Scenario& scenario() const { return env_.memberScenario(k_); }
    int index() const { return k_; }
    int teamSize() const { return env_.teamSize(); }
    const Vec2& teammate(int j) const { return env_.uav(j); }  // where UAV j is now
    bool linked(int j) const { return env_.linked(k_, j); }    // in k's comms group now (always, without comms)
    int group() const { return env_.commsGroup(k_); }          // k's comms group (0 without comms)
    int commsMerges() const { return env_.commsMerges(); }     // times comms groups met so far
    const Mission& mission() const { return *env_.mission(); }
    const World& world() const { return env_.world(); }
    const Detector& detector() const { return env_.detector(); }
    const Belief* belief() const { return env_.belief(k_); }

    int t() const { return env_.t(); }
    uint64_t episodeSeed() const { return env_.seed(); }  // what the episode was reset with (for a planner's own draws)
    const Vec2& uav() const { return env_.uav(k_); }
    const Vec2& launch() const { return env_.uavStart(k_); }  // where it took off
    double pathFlown() const { return env_.pathFlown(k_); }
    const Vec2& lastMove() const { return env_.lastMove(k_); }  // its displacement over the last step
    double enduranceLeft() const { return env_.enduranceLeft(k_); }
    bool allVisited() const { return env_.visitedCount() == int(targetCount()); }
    size_t targetCount() const { return size_t(env_.scenario().targets.count); }
    bool visited(size_t i) const { return env_.visited(i); }
    bool seenNow(size_t i) const { return env_.seen(i, k_); }
    double confidence(size_t i) const { return env_.confidence(i, k_); }
    int lastSeenStep(size_t i) const { return env_.lastSeenStep(i, k_); }
    const Vec2& lastSeenPosition(size_t i) const { return env_.lastSeenPosition(i, k_); }

private:
    const Environment& env_;
    int k_ = 0;
};

}  // namespace seeker
