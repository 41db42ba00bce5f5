#pragma once
// A team's radio (Scenario::comms; SCALE.md, "Teams"). UAVs within the comms range of each
// other, directly or through teammates in range, form a group for the step; a group shares what
// its UAVs sense and keeps its own knowledge: a belief, what it senses now and where it last saw
// each target. When groups meet, their knowledge merges (Belief::merge); when a group splits,
// each part keeps a copy. Visits are mission progress every UAV is told of.
#include <vector>

#include "belief/belief.h"
#include "core/vec.h"
#include "mission/mission.h"

namespace seeker {

class TeamComms {
public:
    struct Knowledge {
        Belief belief;
        std::vector<double> conf;       // what the group senses at this step, per target (0: not seen)
        std::vector<int> lastSeenStep;  // -1: never
        std::vector<Vec2> lastSeenPos;
    };
    // What one step's sensing gave: D of target i from UAV k at [k * targets + i], and where
    // each target was.
    struct Sensed {
        const std::vector<double>* conf = nullptr;
        const std::vector<Vec2>* targets = nullptr;
        const std::vector<int>* visitedStep = nullptr;
        int t = 0;
    };

    // Off (every accessor below then unused) unless the mission is a team with comms.
    bool active() const { return !leader_.empty(); }
    void reset(const Mission& m, const std::vector<Vec2>& uavs, const Sensed& s);
    void step(const Mission& m, const std::vector<Vec2>& uavs, const Sensed& s);

    // The smallest index of UAV k's group this step: what the group is known by.
    int group(int k) const { return leader_[size_t(k)]; }
    const Knowledge& of(int k) const { return views_[size_t(group(k))]; }
    int groupsMet() const { return merges_; }  // times groups met and merged this episode

private:
    // leader_ from the UAVs' positions: connected components of "within range".
    void regroup(const std::vector<Vec2>& uavs, double range);
    // Each new group's knowledge from its members' old groups: moved, copied or merged.
    void mergeGroups(const Mission& m, const std::vector<int>& oldLeader);
    // Each group senses with all its members.
    void observe(const Mission& m, const std::vector<Vec2>& uavs, const Sensed& s);

    std::vector<int> leader_;
    std::vector<Knowledge> views_;  // by group leader; other slots unused
    std::vector<Sighting> seen_;
    int merges_ = 0;
};

}  // namespace seeker
