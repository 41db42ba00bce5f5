#pragma once
// Anything that flies (random, scripted, the benchmark, a trained policy) behind one interface,
// and the loop that runs one episode of it.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"
#include "env/environment.h"
#include "env/team_board.h"

namespace seeker {

class Policy {
public:
    virtual ~Policy() = default;
    virtual std::string name() const = 0;
    // Called after env.reset(seed), before the first act().
    virtual void beginEpisode(uint64_t seed) { (void)seed; }
    // Decides from the observation only; oracles get what else they need at construction.
    virtual Action act(const std::vector<float>& observation) = 0;
    // Time spent planning in the current episode (planners that plan ahead report it).
    virtual double planningSeconds() const { return 0.0; }
    // What a user should know about how it flies this mission (e.g. a grid coarsened to stay in
    // its memory budget on a large world); empty when nothing.
    virtual std::string notice() const { return {}; }
    // Flying one UAV of a team with sequential allocation (env/team_board.h): planners that
    // allocate read and write the board; the rest ignore it.
    virtual void joinTeam(const std::shared_ptr<TeamBoard>& board) { (void)board; }
};

// Uniform random actions: l in [0, L], theta in [0, 2 pi).
class RandomPolicy : public Policy {
public:
    explicit RandomPolicy(double maxStep, uint64_t salt = 0) : maxStep_(maxStep), salt_(salt) {}
    std::string name() const override { return "random"; }
    void beginEpisode(uint64_t seed) override { rng_ = Rng::derived(seed, 77 + salt_); }
    Action act(const std::vector<float>&) override {
        Action a;
        a.length = rng_.uniform(0.0, maxStep_);
        a.heading = rng_.uniform(0.0, 2 * kPi);
        return a;
    }

private:
    double maxStep_;
    uint64_t salt_;
    Rng rng_;
};

// Plays a fixed list of actions, then stays in place: for tests and hand-made demonstrations.
class ScriptedPolicy : public Policy {
public:
    explicit ScriptedPolicy(std::vector<Action> script) : script_(std::move(script)) {}
    std::string name() const override { return "scripted"; }
    void beginEpisode(uint64_t) override { next_ = 0; }
    Action act(const std::vector<float>&) override { return next_ < script_.size() ? script_[next_++] : Action{0.0, 0.0}; }

private:
    std::vector<Action> script_;
    size_t next_ = 0;
};

// Everything that happened in one episode, step by step (index 0 = the start).
struct EpisodeTrace {
    std::vector<Vec2> uav;
    std::vector<std::vector<Vec2>> targets;  // [step][target]
    std::vector<double> rewards;             // [step-1]
    std::vector<Action> actions;             // [step-1], as applied
    std::vector<int> hitSteps;               // steps whose move hit an obstacle (or, in a team, another UAV)
    // A team: every UAV's position [step][UAV] and applied move [step-1][UAV] (uav and actions
    // hold UAV 1's); empty for a team of one.
    std::vector<std::vector<Vec2>> team;
    std::vector<std::vector<Action>> teamActions;
    std::vector<std::pair<int, int>> teamHits;  // (step, UAV) of every hit of a team's UAV
};

struct EpisodeOutcome {
    uint64_t seed = 0;
    int steps = 0;  // steps taken
    int targets = 0;
    int visited = 0;
    bool success = false;  // every target visited
    bool terminated = false;
    bool truncated = false;
    int obstacleHits = 0;
    int boundarySteps = 0;
    double distance = 0.0;     // whole flown path (a team: every UAV's, summed)
    int stepsToLastVisit = 0;  // MODEL.md's "time steps": until the last visit, or T
    double pathToLastVisit = 0.0;
    double returnSum = 0.0;
    RewardTerms returnTerms;
    std::vector<int> visitedStep;                                      // -1 where never visited
    int horizon = 0;                                                   // T, the episode's step limit
    bool lost = false;                                                 // a return to launch was required and the UAV did not make it
    double enduranceMargin = std::numeric_limits<double>::infinity();  // endurance left at the end (infinity: none)
    int firstSightingStep = -1;                                        // first step at which any target was sensed; -1 if none was
    double decisionSeconds = 0.0;                                      // total time inside Policy::act
    double planningSeconds = 0.0;                                      // as the policy reports it
    // A team (SCALE.md, "Teams"): its size, each UAV's path, and the steps at which two UAVs came
    // closer than their separation (each such pair also counts a hit for both in obstacleHits).
    int uavs = 1;
    std::vector<double> uavDistance;
    int separationHits = 0;
};

// The bookkeeping of one episode's outcome as it is flown: runEpisode's, and that of any loop
// that steps an environment itself (the Python module's environments). begin after the reset,
// step after each env.step, finish once the episode is done (or to read it so far).
class EpisodeRecorder {
public:
    void begin(const Environment& env, uint64_t seed, EpisodeTrace* trace = nullptr);
    void step(const Environment& env, const StepResult& r);
    // The outcome (decisionSeconds left to the caller, who times the decisions).
    const EpisodeOutcome& finish(const Environment& env, double planningSeconds = 0.0);

private:
    void record(const Environment& env);
    void sighting(const Environment& env);
    EpisodeOutcome out_;
    EpisodeTrace* trace_ = nullptr;
    int lastVisit_ = 0;
    double pathAtLastVisit_ = 0.0;
};

EpisodeOutcome runEpisode(Environment& env, Policy& policy, uint64_t seed, EpisodeTrace* trace = nullptr);

// A team's planner: one move per UAV each step, all flown at once (SCALE.md, "Teams").
class TeamPolicy {
public:
    virtual ~TeamPolicy() = default;
    virtual std::string name() const = 0;
    virtual void beginEpisode(uint64_t seed) { (void)seed; }
    // One action per UAV of the team, in order; `actions` is sized to the team.
    virtual void act(const Environment& env, std::vector<Action>& actions) = 0;
    virtual double planningSeconds() const { return 0.0; }
    virtual std::string notice() const { return {}; }
};

// Each UAV flown by a single-UAV policy of its own, in order (decentralised execution): the
// policies read their own UAV's knowledge (UavKnowledge(env, k)); the observation passed is the
// environment's, which is UAV 1's.
class MemberTeam : public TeamPolicy {
public:
    MemberTeam(std::string name, std::vector<std::unique_ptr<Policy>> members);
    std::string name() const override { return name_; }
    void beginEpisode(uint64_t seed) override;
    void act(const Environment& env, std::vector<Action>& actions) override;
    double planningSeconds() const override;
    std::string notice() const override;
    Policy& member(int k) { return *members_[size_t(k)]; }

private:
    std::string name_;
    std::vector<std::unique_ptr<Policy>> members_;
};

// An episode flown by a team's planner: the outcome (with the team's size, per-UAV paths and
// separation hits) and, when asked, the trace with every UAV's positions.
EpisodeOutcome runTeamEpisode(Environment& env, TeamPolicy& team, uint64_t seed, EpisodeTrace* trace = nullptr);

// The belief over the targets, step by step, of a recorded episode: the episode flown again
// from its seed with its applied actions (the environment is deterministic), the combined map
// kept after the reset and after each step. Empty frames when the mission has no belief.
struct BeliefFrames {
    int nx = 0, ny = 0;
    double cell = 1.0;
    std::vector<std::vector<float>> frames;  // [step][cell j * nx + i], cell centre ((i + 0.5) cell, (j + 0.5) cell)
};
BeliefFrames beliefFrames(const Scenario& s, uint64_t seed, const std::vector<Action>& actions);

// A recorded episode (its seed and the moves as applied) flown again: its trace and outcome, and
// the belief at every step when the mission has one (a live view of training draws it).
struct ReplayedEpisode {
    EpisodeOutcome outcome;
    EpisodeTrace trace;
    BeliefFrames belief;
};
ReplayedEpisode replayEpisode(const Scenario& s, uint64_t seed, const std::vector<Action>& actions);
// A recorded team episode flown again from its seed and its applied moves ([step][UAV]).
ReplayedEpisode replayTeamEpisode(const Scenario& s, uint64_t seed, const std::vector<std::vector<Action>>& actions);

}  // namespace seeker
