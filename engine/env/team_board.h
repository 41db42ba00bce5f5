#pragma once
// Sequential allocation within a team (SCALE.md, "Teams"): each step the UAVs choose in order,
// and each sees what the ones before it have claimed. belief-greedy reads the team's belief
// less what earlier UAVs' chosen moves will see; belief-lookahead discounts what earlier UAVs'
// tours will look at (viewpoints and the steps they reach them). One board per team, shared by
// its members' planners; a planner without a board flies alone, exactly as before.
#include <vector>

#include "belief/belief.h"
#include "core/vec.h"

namespace seeker {

class TeamBoard {
public:
    struct Look {
        Vec2 at{0, 0};
        double steps = 0.0;  // from now
    };

    // The team's belief this step, less what earlier UAVs claimed (the first caller of a step
    // takes the belief as it is).
    const std::vector<float>& map(int t, const Belief& b) {
        if (t != step_) begin(t, b);
        return map_;
    }
    // What the earlier UAVs' tours look at this step.
    const std::vector<Look>& looks(int t) {
        if (t != step_) {
            step_ = t;
            map_.clear();
            looks_.clear();
        }
        return looks_;
    }
    std::vector<float>& mutableMap() { return map_; }
    void claim(const Look& l) { looks_.push_back(l); }

private:
    void begin(int t, const Belief& b) {
        step_ = t;
        map_ = b.combined();
        looks_.clear();
    }
    int step_ = -1;
    std::vector<float> map_;
    std::vector<Look> looks_;
};

}  // namespace seeker
