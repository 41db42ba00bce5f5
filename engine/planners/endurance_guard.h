#pragma once
// Endurance and return to launch for any planner (SCALE.md): the planner flies as it would until
// what is left of the endurance (or of the episode's steps, when a return is required) is only
// just enough for the shortest free path home; from then on, and once every target is visited
// with a return required, the UAV flies home along that path. Wraps every named planner and
// every trained policy (makePlanner, makePolicy) on missions that require a return to launch
// (uav.return); an endurance alone needs no guard: the environment ends the flight where it ends.
#include <memory>

#include "env/knowledge.h"
#include "env/rollout.h"
#include "planners/flight.h"

namespace seeker {

class EnduranceGuard : public Policy {
public:
    EnduranceGuard(std::unique_ptr<Policy> inner, UavKnowledge k);
    std::string name() const override { return inner_->name(); }
    void beginEpisode(uint64_t seed) override;
    Action act(const std::vector<float>& observation) override;
    double planningSeconds() const override { return inner_->planningSeconds(); }
    std::string notice() const override { return inner_->notice(); }
    void joinTeam(const std::shared_ptr<TeamBoard>& board) override { inner_->joinTeam(board); }
    bool returning() const { return returning_; }
    // The slack kept on top of the path home: two steps and 5 % of the way (the flown path
    // follows the grid's, and the last step may fall short of the return radius).
    static double reserve(double home, double maxStep) { return 2.0 * maxStep + 0.05 * home; }

private:
    bool timeToReturn() const;
    std::unique_ptr<Policy> inner_;
    UavKnowledge k_;
    FlightPlanner flight_;
    bool returning_ = false;
};

// The policy itself when the mission requires no return to launch; else the policy guarded
// (for UAV `uav` of a team).
std::unique_ptr<Policy> withEndurance(std::unique_ptr<Policy> policy, const Environment& env, int uav = 0);

}  // namespace seeker
