#include "oracle/oracle.h"

#include <algorithm>

namespace seeker {

TargetOracle::TargetOracle(const Environment& env) : horizon_(env.scenario().episode.maxSteps) {
    // Replays the episode's motion from its start, roaming re-plans included.
    TargetMotion m;
    m.reset(env.targetPlanForOracle(), env.scenario().targets.motion);
    TargetPlanner planner(env.scenario(), env.world(), env.mission()->routeGrid());
    positions_.resize(size_t(horizon_) + 1);
    for (int t = 0; t <= horizon_; ++t) {
        auto& row = positions_[size_t(t)];
        row.resize(m.count());
        for (size_t i = 0; i < m.count(); ++i) row[i] = m.position(i);
        m.step(&planner);
    }
}

const Vec2& TargetOracle::position(size_t i, int t) const { return positions_[size_t(std::clamp(t, 0, horizon_))][i]; }

}  // namespace seeker
