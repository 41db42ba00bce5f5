#pragma once
// The mission: everything about a scenario that does not change during an episode, built once
// and shared (MuJoCo's mjModel): the scenario, the Box2D world, the targets' route grid, the
// sensor, the belief's grids and line-of-sight grid, the observation's ray directions.
// Environments (the episode state, MuJoCo's mjData) hold a shared pointer to one.
#include <memory>
#include <vector>

#include "belief/belief.h"
#include "grid/grid.h"
#include "scenario/scenario.h"
#include "sensing/detection.h"
#include "world/world.h"

namespace seeker {

struct MissionOptions {
    bool belief = true;  // build the belief model and update the belief every step
};

class Mission {
public:
    // The scenario must be valid (validateScenario).
    static std::shared_ptr<const Mission> build(Scenario s, MissionOptions options = {});

    const Scenario& scenario() const { return s_; }
    // UAV k's view (Scenario::memberView); the scenario itself for a team of one.
    const Scenario& memberScenario(int k) const { return members_.empty() ? s_ : members_[size_t(k)]; }
    const World& world() const { return *world_; }
    const std::shared_ptr<const OccupancyGrid>& routeGrid() const { return routeGrid_; }
    const Detector& detector() const { return detector_; }
    const BeliefModel* belief() const { return belief_.get(); }  // null when off
    const std::vector<Vec2>& rayDirections() const { return rayDirs_; }
    const MissionOptions& options() const { return options_; }

    Mission(const Mission&) = delete;
    Mission& operator=(const Mission&) = delete;

private:
    Mission(Scenario s, MissionOptions options);
    Scenario s_;
    std::vector<Scenario> members_;  // a team: each UAV's view; empty for a team of one
    MissionOptions options_;
    std::unique_ptr<World> world_;
    std::shared_ptr<const OccupancyGrid> routeGrid_;
    Detector detector_;
    std::unique_ptr<BeliefModel> belief_;
    std::vector<Vec2> rayDirs_;
};

}  // namespace seeker
