#include "planners/endurance_guard.h"

#include <cmath>

namespace seeker {

EnduranceGuard::EnduranceGuard(std::unique_ptr<Policy> inner, UavKnowledge k) : inner_(std::move(inner)), k_(k), flight_(k.scenario(), k.world()) {}

void EnduranceGuard::beginEpisode(uint64_t seed) {
    inner_->beginEpisode(seed);
    returning_ = false;
    flight_.buildField(k_.launch());
}

// True when one more step of the planner's own could leave too little to get home: in path
// (the endurance) or in steps (T).
bool EnduranceGuard::timeToReturn() const {
    const UavConfig& u = k_.scenario().uav;
    const double L = u.maxStep;
    const double home = std::max(0.0, flight_.fieldDistance(k_.uav()) - u.homeRadius());
    if (!std::isfinite(home)) return false;  // no way home at all: nothing to turn back for
    const double need = home + reserve(home, L);
    if (k_.enduranceLeft() - L < need) return true;
    const int stepsLeft = k_.scenario().episode.maxSteps - k_.t();
    return double(stepsLeft - 1) * L < need;
}

Action EnduranceGuard::act(const std::vector<float>& observation) {
    if (!returning_ && (k_.allVisited() || timeToReturn())) returning_ = true;
    if (!returning_) return inner_->act(observation);
    return flight_.toward(k_.uav(), k_.launch());
}

std::unique_ptr<Policy> withEndurance(std::unique_ptr<Policy> policy, const Environment& env, int uav) {
    if (!policy || !env.memberScenario(uav).uav.mustReturn()) return policy;
    return std::make_unique<EnduranceGuard>(std::move(policy), UavKnowledge(env, uav));
}

}  // namespace seeker
