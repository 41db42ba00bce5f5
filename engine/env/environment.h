#pragma once
// The mission as an RL environment: reset(seed), step(action) (MODEL.md, UAV to Reward).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "belief/belief.h"
#include "core/rng.h"
#include "core/vec.h"
#include "env/team_comms.h"
#include "mission/mission.h"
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
    int version = 1;  // 1: the paper's (Environment::observation); 2: search (env/search_observation.h)
    int perTarget = kPerTarget;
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
    double distance = 0.0;       // flown this step
    bool separationHit = false;  // a team: closer to another UAV than their separation during the move
};

struct StepResult {
    double reward = 0.0;
    RewardTerms terms;
    bool terminated = false;       // every target visited (and, with uav.return, the UAV home)
    bool truncated = false;        // time limit T reached, or the endurance flown
    StepInfo info;                 // UAV 1's move (newlyVisited: the team's)
    std::vector<StepInfo> others;  // a team: UAVs 2..N's moves; empty for a team of one
};

// Where the UAV takes off in episode `seed`: uav.start, or a free point of uav.start's area
// drawn from the seed's own stream (what Environment::reset does; the editor shows the preview
// episode's, never the area's reference point, which may lie in an obstacle).
Vec2 uavStartFor(const Scenario& s, const World& world, uint64_t seed);
// Every UAV's take-off point in episode `seed` (UAV 1's is uavStartFor's): a UAV drawing from an
// area draws from its own stream until it stands its separation clear of the UAVs before it.
std::vector<Vec2> teamStartsFor(const Scenario& s, const World& world, uint64_t seed);
// The least distance between two UAVs moving at once in straight lines from a0 to a1 and b0 to b1.
double closestApproach(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

// One episode of a mission (MuJoCo's mjData beside the mission's mjModel): reset(seed) and
// step(action). Copying an environment copies the episode and shares the mission.
class Environment {
public:
    explicit Environment(std::shared_ptr<const Mission> mission);
    // The scenario must be valid (validateScenario); builds a mission of its own.
    explicit Environment(Scenario scenario, MissionOptions options = {});
    Environment(const Environment& other);
    Environment& operator=(const Environment&) = delete;

    const std::shared_ptr<const Mission>& mission() const { return mission_; }
    const Scenario& scenario() const { return mission_->scenario(); }
    const World& world() const { return mission_->world(); }
    const Detector& detector() const { return mission_->detector(); }
    const ObservationLayout& layout() const { return layout_; }

    void reset(uint64_t seed);
    // With the sensor off the UAV sees nothing: no sighting, no visit, while the belief still
    // learns that nothing was seen where it looked. A planner then flies its search plan to the
    // end, as it would fly it up to its first sighting (tools/open_loop_headroom.py).
    void setSensorOff(bool off) { sensorOff_ = off; }
    bool sensorOff() const { return sensorOff_; }
    StepResult step(const Action& a);  // a team of one; a team's other UAVs hold still
    // A team's step: one action per UAV, all moving at once (SCALE.md, "Teams"). Missing actions
    // hold still.
    StepResult step(const std::vector<Action>& actions);
    const std::vector<float>& observation() const { return obs_; }

    // State, for recording and drawing.
    int t() const { return t_; }
    uint64_t seed() const { return seed_; }
    const Vec2& uav(int k = 0) const { return uavs_[size_t(k)]; }
    const Vec2& uavStart(int k = 0) const { return starts_[size_t(k)]; }  // this episode's start (drawn from an area or fixed)
    int teamSize() const { return scenario().teamSize(); }
    size_t targetCount() const { return motion_.count(); }
    Vec2 target(size_t i) const { return motion_.position(i); }
    bool visited(size_t i) const { return visitedStep_[i] >= 0; }
    int visitedStep(size_t i) const { return visitedStep_[i]; }
    const std::vector<int>& visitedSteps() const { return visitedStep_; }
    int visitedCount() const;
    double confidence(size_t i) const { return conf_[i]; }
    bool seen(size_t i) const { return conf_[i] > 0; }  // sensed at this step
    int lastSeenStep(size_t i) const { return lastSeenStep_[i]; }
    const Vec2& lastSeenPosition(size_t i) const { return lastSeenPos_[i]; }
    bool done() const { return done_; }
    int obstacleHits() const { return hits_; }  // the team's hits (obstacles and separation; a collision of two counts two)
    int uavHits(int k) const { return uavHits_[size_t(k)]; }
    int separationHits() const { return separationHits_; }  // pairs of UAVs that came too close, step by step
    // Endurance and return to launch (SCALE.md): the path flown so far, what is left of the
    // endurance (infinity without one), whether the UAV is within the return radius of its
    // take-off point, and whether the episode ended with a return required and the UAV not home.
    double pathFlown(int k = 0) const { return paths_[size_t(k)]; }
    // UAV k's displacement over the last step (zero at the start of an episode): the move as
    // flown, after any obstacle or edge stopped it.
    const Vec2& lastMove(int k = 0) const { return lastMoves_[size_t(k)]; }
    double enduranceLeft(int k = 0) const { return scenario().uavAt(k).endurance - paths_[size_t(k)]; }
    bool home(int k = 0) const { return (uavs_[size_t(k)] - starts_[size_t(k)]).norm() <= scenario().uavAt(k).homeRadius(); }
    bool lost(int k) const { return done_ && scenario().uavAt(k).mustReturn() && !home(k); }
    bool lost() const;  // any UAV of the team
    // UAV k's view of the mission (Scenario::memberView): what a planner flying it reads.
    const Scenario& memberScenario(int k) const { return mission_->memberScenario(k); }
    // The belief over the unvisited targets (null when the mission was built without it).
    const Belief* belief() const { return mission_->belief() ? &belief_ : nullptr; }

    // A team with comms (Scenario::comms; env/team_comms.h): UAV k's group this step (the
    // smallest index in it; 0 for everyone without comms) and what k knows: its group's belief,
    // sightings now and last sightings. Without comms, the team's (the accessors above).
    bool commsLimited() const { return comms_.active(); }
    int commsGroup(int k) const { return comms_.active() ? comms_.group(k) : 0; }
    bool linked(int a, int b) const { return commsGroup(a) == commsGroup(b); }
    int commsMerges() const { return comms_.active() ? comms_.groupsMet() : 0; }
    const Belief* belief(int k) const { return comms_.active() && mission_->belief() ? &comms_.of(k).belief : belief(); }
    double confidence(size_t i, int k) const { return comms_.active() ? comms_.of(k).conf[i] : conf_[i]; }
    bool seen(size_t i, int k) const { return confidence(i, k) > 0; }
    int lastSeenStep(size_t i, int k) const { return comms_.active() ? comms_.of(k).lastSeenStep[i] : lastSeenStep_[i]; }
    const Vec2& lastSeenPosition(size_t i, int k) const { return comms_.active() ? comms_.of(k).lastSeenPos[i] : lastSeenPos_[i]; }

    // The targets' whole future: for oracles (the benchmark) and drawing. A learning policy
    // must never be given this.
    const TargetPlan& targetPlanForOracle() const { return plan_; }
    const TargetMotion& targetMotionForOracle() const { return motion_; }
    // The uniform draw of each target at each step 0..T ([t * H + i]) under probabilistic
    // detection, empty under deterministic detection: for oracles.
    std::vector<double> detectionDrawsForOracle() const;
    // D as sensed from uav for a target at p with this step's draw (ignored when deterministic):
    // the one rule sense() and the oracle apply.
    static double sensedConfidence(const Mission& m, const Vec2& uav, const Vec2& p, double draw);
    TargetPlanner& targetPlanner() { return planner_; }

private:
    void buildLayout();
    // The phases of one step, in order.
    StepInfo moveUav(int k, const Action& a);
    void checkSeparation(const std::vector<Vec2>& before, StepResult& r);
    void moveTargets();
    void sense();
    void recordVisits(StepInfo& info);
    void updateBelief(bool predict);
    TeamComms::Sensed sensed() const { return {&uavConf_, &targetPos_, &visitedStep_, t_}; }
    RewardTerms reward(const StepInfo& info);
    void buildObservation();
    // Every target visited and, with a return required, the UAV home: the episode's success end.
    bool finished() const;

    std::shared_ptr<const Mission> mission_;
    TargetPlanner planner_;
    ObservationLayout layout_;
    double dMax_;

    uint64_t seed_ = 0;
    TargetPlan plan_;
    TargetMotion motion_;
    Rng detectionRng_;
    Belief belief_;
    std::vector<Vec2> uavs_{Vec2(0, 0)};
    std::vector<Vec2> starts_{Vec2(0, 0)};
    std::vector<double> paths_{0.0};
    std::vector<Vec2> lastMoves_{Vec2(0, 0)};
    std::vector<int> uavHits_{0};
    int t_ = 0;
    bool done_ = true;
    bool sensorOff_ = false;
    int hits_ = 0;
    int separationHits_ = 0;
    std::vector<double> conf_;
    std::vector<int> visitedStep_;
    std::vector<int> lastSeenStep_;
    std::vector<Vec2> lastSeenPos_;
    std::vector<double> prevSeenDist_;
    std::vector<Sighting> sightings_;
    TeamComms comms_;
    std::vector<double> uavConf_;  // with comms: D of target i from UAV k at [k * targets + i]
    std::vector<Vec2> targetPos_;  // with comms: where each target was at sensing
    std::vector<float> obs_;
};

}  // namespace seeker
