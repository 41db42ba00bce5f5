#pragma once
// Sequential allocation within a team (SCALE.md, "Teams"): each step the UAVs choose in order,
// and each sees what the ones before it have claimed. belief-greedy reads the team's belief
// less what earlier UAVs' chosen moves will see; belief-lookahead discounts what earlier UAVs'
// tours will look at (viewpoints and the steps they reach them). One board per team, shared by
// its members' planners; a planner without a board flies alone, exactly as before.
#include <memory>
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

    // With comms (env/team_comms.h) a group only hears its own members: one page per group,
    // by the group's number (UavKnowledge::group(); 0 for the whole team without comms).
    // The group's belief this step, less what earlier UAVs claimed (the first caller of a step
    // takes the belief as it is).
    const std::vector<float>& map(int t, const Belief& b, int group = 0) {
        Page& p = page(group);
        if (t != p.step) p.begin(t), p.map = b.combined();
        return p.map;
    }
    // What the earlier UAVs' tours look at this step.
    const std::vector<Look>& looks(int t, int group = 0) {
        Page& p = page(group);
        if (t != p.step) p.begin(t);
        return p.looks;
    }
    std::vector<float>& mutableMap(int group = 0) { return page(group).map; }
    void claim(const Look& l, int group = 0) { page(group).looks.push_back(l); }
    // What one group's planners compute once a step and share (the look-ahead's particles and
    // forecast), kept here for them and opaque to the board: one type per board, made on first use.
    template <class T> T& shared(int group = 0) {
        Page& p = page(group);
        if (!p.shared) p.shared = std::make_shared<T>();
        return *std::static_pointer_cast<T>(p.shared);
    }

private:
    struct Page {
        int step = -1;
        std::vector<float> map;
        std::vector<Look> looks;
        std::shared_ptr<void> shared;
        void begin(int t) {
            step = t;
            map.clear();
            looks.clear();
        }
    };
    Page& page(int group) {
        if (size_t(group) >= pages_.size()) pages_.resize(size_t(group) + 1);
        return pages_[size_t(group)];
    }
    std::vector<Page> pages_;
};

}  // namespace seeker
