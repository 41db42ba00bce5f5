#include "mission/mission.h"

#include <cmath>

namespace seeker {

Mission::Mission(Scenario s, MissionOptions options)
    : s_(std::move(s)),
      options_(options),
      world_(std::make_unique<World>(s_)),
      routeGrid_(std::make_shared<OccupancyGrid>(*world_, s_.targets.route.gridCell, s_.targets.route.clearance)),
      detector_(s_.sensing) {
    if (options_.belief) belief_ = std::make_unique<BeliefModel>(s_, *world_);
    if (!s_.otherUavs.empty())
        for (int k = 0; k < s_.teamSize(); ++k) members_.push_back(s_.memberView(k));
    for (int k = 0; k < detector_.rays(); ++k) {
        const double ang = 2.0 * kPi * double(k) / double(detector_.rays());
        rayDirs_.emplace_back(std::cos(ang), std::sin(ang));
    }
}

std::shared_ptr<const Mission> Mission::build(Scenario s, MissionOptions options) {
    return std::shared_ptr<const Mission>(new Mission(std::move(s), options));
}

}  // namespace seeker
