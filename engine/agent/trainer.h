#pragma once
// Training: runs in any thread, cancellable at any step (a termination predicate), pausable,
// reporting progress through a callback. Periodic evaluation on fixed seeds keeps the best
// policy; metric series and the run go to the store as training goes; checkpoints are written
// atomically so a killed run can resume.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agent/ddpg.h"
#include "agent/replay_buffer.h"
#include "agent/train_config.h"
#include "env/environment.h"
#include "eval/evaluate.h"

namespace seeker {

class Store;

struct TrainProgress {
    int episode = 0;  // episodes finished
    int episodes = 0;
    int64_t totalSteps = 0;
    int64_t updates = 0;
    double episodeReward = 0;  // unscaled
    RewardTerms rewardTerms;
    int visited = 0, targets = 0;
    int steps = 0;
    double criticLoss = 0, actorLoss = 0;
    double epsilon = 1;
    bool evaluated = false;           // an evaluation ran after this episode
    double evalSuccess = -1;          // last evaluation's success rate (%), -1 before the first
    double evalEpisodeSuccess = -1;   // last evaluation's share of episodes with every target (%)
    double bestEvalSuccess = -1;
    double stepsPerSecond = 0;
    double etaSeconds = 0;
    double elapsedSeconds = 0;
    std::vector<Vec2> trajectory;     // this episode's UAV path (for live views)
};

struct TrainHooks {
    std::function<bool()> cancel;                       // polled every step
    std::function<bool()> paused;                       // polled every step; training waits while true
    std::function<void(const TrainProgress&)> progress; // after every episode
    bool keepTrajectories = false;                      // fill TrainProgress::trajectory
};

enum class TrainStatus { Completed, Cancelled, Diverged, Failed };
const char* trainStatusName(TrainStatus s);

struct TrainOutcome {
    TrainStatus status = TrainStatus::Completed;
    std::string message;
    int episodes = 0;
    int64_t steps = 0;
    double bestEvalSuccess = -1;
    int bestEpisode = -1;
    double wallSeconds = 0;
    int64_t runId = 0;
};

class Trainer {
public:
    // The scenario must be valid. Checkpoints go to checkpointPath (atomic); store may be null.
    Trainer(const Scenario& scenario, const TrainConfig& cfg, std::string checkpointPath, Store* store = nullptr);
    ~Trainer();

    // Continues a run from a checkpoint (same scenario layout). False with a reason otherwise.
    bool resume(const std::string& checkpoint, std::string& error);

    TrainOutcome run(const TrainHooks& hooks = {});

    DdpgAgent& agent() { return *agent_; }
    const Scenario& trainingScenario() const { return scenario_; }
    int episodesDone() const { return episode_; }
    // Greedy evaluation of the current actor: success % and the full result.
    EvalResult evaluatePolicy(int episodes, uint64_t seed);
    // Writes the checkpoint now (also done periodically and at the end).
    bool saveCheckpoint(std::string& error);

private:
    friend struct CheckpointIo;
    double epsilonAt(int episode) const;

    Scenario scenario_;
    TrainConfig cfg_;
    std::string checkpointPath_;
    Store* store_;
    std::unique_ptr<Environment> env_, evalEnv_;
    std::unique_ptr<DdpgAgent> agent_;
    std::unique_ptr<ReplayBuffer> buffer_;
    Rng samplerRng_, exploreRng_;
    uint64_t trainSeedBase_;
    int episode_ = 0;
    int64_t totalSteps_ = 0;
    double bestEvalSuccess_ = -1;
    double bestEvalSteps_ = 1e300;
    int bestEpisode_ = -1;
    std::vector<torch::Tensor> bestActor_;  // flat actor weights of the best evaluation
    int64_t runId_ = 0;
};

// A trained policy as a Policy: the actor, greedy, mapped through actionFromUnit.
class ActorPolicy : public Policy {
public:
    ActorPolicy(Mlp actor, double maxStep, std::string label = "ddpg") : actor_(std::move(actor)), maxStep_(maxStep), label_(std::move(label)) {
        in_ = torch::empty({1, actor_.inputs()});
    }
    std::string name() const override { return label_; }
    Action act(const std::vector<float>& obs) override;

private:
    Mlp actor_;
    Mlp::Cache cache_;
    torch::Tensor in_;
    double maxStep_;
    std::string label_;
};

}  // namespace seeker
