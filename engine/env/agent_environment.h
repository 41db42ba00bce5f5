#pragma once
// One mission as a learning agent outside the engine sees it (the Python module's SearchEnv and
// VectorEnv, docs/python.md): a chosen observation ("seeker-obs/1", the paper's, or
// "seeker-obs/2", the search one), a chosen action form (the network's unit square or the
// model's step length and heading), the episode's outcome kept as it is flown, and missions
// that are either one fixed mission or a new random mission for every episode.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "env/rollout.h"
#include "env/search_observation.h"
#include "gen/mission_generator.h"

namespace seeker {

// The observations on offer, with their names (as MuJoCo's enum tables: mjtTimer, mjTIMERSTRING).
// The paper's (version 1), the search observation of round 2 (2), the scale-free one (3), it
// with the motion law's forecast (4) and that with the UAV's last move (5): kind k is version k + 1.
enum class ObservationKind { Paper, Search, ScaleFree, Forecast, LastMove, Count };
constexpr std::array<const char*, size_t(ObservationKind::Count)> kObservationKindNames{"seeker-obs/1", "seeker-obs/2", "seeker-obs/3",
                                                                                        "seeker-obs/4", "seeker-obs/5"};
std::optional<ObservationKind> observationKindFromName(const std::string& name);

// Unit: u in [-1, 1]^2 mapped by actionFromUnit (what the engine's networks output).
// Paper: (l, theta) as MODEL.md states it, l in [0, L], theta in [-pi, 2 pi] (the model's
// [0, 2 pi) and atan2's [-pi, pi] both, so that a planner's own heading passes unchanged).
enum class ActionKind { Unit, Paper, Count };
constexpr std::array<const char*, size_t(ActionKind::Count)> kActionKindNames{"unit", "paper"};
std::optional<ActionKind> actionKindFromName(const std::string& name);

// A family of random missions (gen/mission_generator.h), one drawn for every episode from the
// episode's seed; only training mission seeds (below kFirstEvaluationMissionSeed) are drawn, so
// no evaluation mission is ever flown by a learner that uses this.
struct RandomMissionFamily {
    int levelMin = 1, levelMax = 4;
    int targetsMin = 1, targetsMax = 3;
    double worldMin = 55.0, worldMax = 55.0;
    // The mission seed (1 .. kFirstEvaluationMissionSeed - 1) and the settings for an episode seed.
    MissionConfig configFor(uint64_t episodeSeed) const;
    // Empty when the ranges are usable, else the sentence saying which is not.
    std::string problem() const;
};

// Where each episode's mission comes from.
struct MissionSource {
    std::shared_ptr<const Mission> fixed;       // one mission for every episode, or
    std::optional<RandomMissionFamily> random;  // a new one per episode
    MissionOptions options;                     // for the random missions' builds
};

// The per-element bounds of an observation kind, for spaces (infinite where not bounded).
struct ObservationBounds {
    std::vector<float> low, high;
};

class AgentEnvironment {
public:
    // The first mission is made at once (a random source: from seed 0's), so the sizes are known.
    AgentEnvironment(MissionSource source, ObservationKind obs, ActionKind act);
    AgentEnvironment(const AgentEnvironment&) = delete;
    AgentEnvironment& operator=(const AgentEnvironment&) = delete;

    ObservationKind observationKind() const { return obsKind_; }
    ActionKind actionKind() const { return actKind_; }
    int observationSize() const { return obsSize_; }
    ObservationBounds observationBounds() const;
    // The action's bounds: [-1, 1]^2, or [0, L] x [-pi, 2 pi] for the current mission's L.
    std::array<double, 2> actionLow() const;
    std::array<double, 2> actionHigh() const;
    std::string observationSignature() const;

    // A new episode; for a random source first a new mission from the seed. A bad-input failure
    // with the reason when no mission could be made or its observation is not of this size.
    Status reset(uint64_t seed);
    // One step with the action in this environment's form; both values must be finite (the
    // caller checks: see actionProblem). Only while an episode runs (!done()).
    const StepResult& step(double a0, double a1);
    // Empty when (a0, a1) may be stepped, else why not ("action[1] is NaN").
    static std::string actionProblem(double a0, double a1);
    // The action in this environment's form that applies a (its inverse on the same mission).
    std::array<double, 2> toActionForm(const Action& a) const;

    const std::vector<float>& observation() const { return *obs_; }
    // The combined belief now (row-major cells of the mission's belief model), as the search
    // observation read it when that is the observation, else combined anew; empty without one.
    std::vector<float> combinedBelief() const;
    // True before the first reset, after a reset that failed, and once the episode has ended.
    bool done() const { return !ready_ || env_->done(); }
    int episodes() const { return episodes_; }  // resets so far: a planner knows a new episode by it
    // Times a new mission (a new Environment) was bound: a random source makes one per episode,
    // and whatever was made for the previous environment (a planner) must be made again.
    int missions() const { return missions_; }
    uint64_t seed() const { return env_->seed(); }
    Environment& environment() { return *env_; }
    const Environment& environment() const { return *env_; }
    const Scenario& scenario() const { return env_->scenario(); }
    // The outcome so far (whole once done()); the trace when keepTrace.
    const EpisodeOutcome& outcome() { return recorder_.finish(*env_); }
    void setKeepTrace(bool keep) { keepTrace_ = keep; }
    const EpisodeTrace& trace() const { return trace_; }

private:
    void bind(std::shared_ptr<const Mission> m);
    void buildObservation();

    MissionSource source_;
    int searchVersion() const;  // the search observation's version (a known one: env/search_observation.h)
    ObservationKind obsKind_;
    ActionKind actKind_;
    std::unique_ptr<Environment> env_;
    std::unique_ptr<SearchObservation> search_;
    const std::vector<float>* obs_ = nullptr;
    int obsSize_ = 0;
    bool ready_ = false;
    int episodes_ = 0;
    int missions_ = 0;
    EpisodeRecorder recorder_;
    bool keepTrace_ = false;
    EpisodeTrace trace_;
    StepResult last_;
};

}  // namespace seeker
