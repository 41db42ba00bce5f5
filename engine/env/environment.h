#pragma once
// The mission as an RL environment: reset(seed), step(action) (MODEL.md, UAV to Reward).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/vec.h"
#include "scenario/scenario.h"
#include "sensing/detection.h"
#include "targets/targets.h"
#include "world/world.h"

namespace seeker {

// One action as the model states it: a step length l in [0, L] and a heading theta.
struct Action {
    double length = 0.0;
    double heading = 0.0;
};

// The policy network's raw output u in [-1, 1]^2 mapped continuously onto an action:
// l = L * min(1, |u|), theta = atan2(u_y, u_x). (An output of theta itself would wrap.)
Action actionFromUnit(double ux, double uy, double maxStep);

// The observation vector's layout: named blocks in order. A policy saved with one layout
// refuses an environment whose signature differs.
struct ObservationBlock {
    std::string name;
    int size;
    std::string meaning;
};
struct ObservationLayout {
    std::vector<ObservationBlock> blocks;
    int size() const;
    int offset(const std::string& name) const;  // -1 if absent
    std::string signature() const;              // e.g. "seeker-obs/1 uav_position:2 time:1 targets:3x9 rays:16"
    static constexpr int kPerTarget = 9;
};

struct RewardTerms {
    double target = 0.0;    // eq. 11: -sum over unvisited (D_max - D)
    double obstacle = 0.0;  // -chi on a hit
    double boundary = 0.0;  // -2 chi near an edge
    double progress = 0.0;  // shaped only
    double visit = 0.0;     // shaped only
    double total() const { return target + obstacle + boundary + progress + visit; }
    RewardTerms& operator+=(const RewardTerms& o) {
        target += o.target;
        obstacle += o.obstacle;
        boundary += o.boundary;
        progress += o.progress;
        visit += o.visit;
        return *this;
    }
};

struct StepInfo {
    Action applied;  // the action after clamping (l into [0, L], non-finite values to 0)
    bool obstacleHit = false;
    int obstacle = -1;
    bool nearBoundary = false;
    bool clampedAtEdge = false;
    std::vector<int> newlyVisited;
    double distance = 0.0;  // flown this step
};

struct StepResult {
    double reward = 0.0;
    RewardTerms terms;
    bool terminated = false;  // every target visited
    bool truncated = false;   // time limit T reached
    StepInfo info;
};

class Environment {
public:
    // The scenario must be valid (validateScenario); the environment keeps its own copy.
    explicit Environment(Scenario scenario);
    Environment(const Environment&) = delete;
    Environment& operator=(const Environment&) = delete;

    const Scenario& scenario() const { return s_; }
    const World& world() const { return *world_; }
    const Detector& detector() const { return detector_; }
    const ObservationLayout& layout() const { return layout_; }

    void reset(uint64_t seed);
    StepResult step(const Action& a);
    const std::vector<float>& observation() const { return obs_; }

    // State, for recording and drawing.
    int t() const { return t_; }
    uint64_t seed() const { return seed_; }
    const Vec2& uav() const { return uav_; }
    size_t targetCount() const { return motion_.count(); }
    Vec2 target(size_t i) const { return motion_.position(i); }
    bool visited(size_t i) const { return visitedStep_[i] >= 0; }
    int visitedStep(size_t i) const { return visitedStep_[i]; }
    int visitedCount() const;
    double confidence(size_t i) const { return conf_[i]; }
    bool done() const { return done_; }
    int obstacleHits() const { return hits_; }

    // The targets' whole future: for oracles (the benchmark) and drawing. A learning policy
    // must never be given this.
    const TargetPlan& targetPlanForOracle() const { return plan_; }
    TargetPlanner& targetPlanner() { return *planner_; }

private:
    void sense();
    void buildObservation();

    Scenario s_;
    std::unique_ptr<World> world_;
    std::unique_ptr<TargetPlanner> planner_;
    Detector detector_;
    ObservationLayout layout_;
    double dMax_;

    uint64_t seed_ = 0;
    TargetPlan plan_;
    TargetMotion motion_;
    Vec2 uav_{0, 0};
    int t_ = 0;
    bool done_ = true;
    int hits_ = 0;
    std::vector<double> conf_;
    std::vector<int> visitedStep_;
    std::vector<int> lastSeenStep_;
    std::vector<Vec2> lastSeenPos_;
    std::vector<double> prevSeenDist_;
    std::vector<float> obs_;
    std::vector<Vec2> rayDirs_;
};

}  // namespace seeker
