#pragma once
// Training: runs in any thread, cancellable at any step (a termination predicate), pausable,
// reporting progress through a callback. Periodic evaluation on fixed seeds keeps the best
// policy; metric series and the run go to the store as training goes; checkpoints are written
// atomically so a killed run can resume.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agent/ddpg.h"
#include "agent/replay_buffer.h"
#include "agent/train_config.h"
#include "core/error.h"
#include "core/file_io.h"
#include "agent/train_types.h"
#include "env/environment.h"
#include "eval/evaluate.h"

namespace seeker {

class Store;

// Whether a training episode's metrics go into the database's series (a bound per run).
bool keptInSeries(int episode);

class Trainer {
public:
    // The scenario must be valid. Checkpoints go to checkpointPath (atomic); store may be null.
    Trainer(const Scenario& scenario, const TrainConfig& cfg, std::string checkpointPath, Store* store = nullptr);
    ~Trainer();

    // Continues a run from a checkpoint (same scenario layout). False with a reason otherwise.
    Status resume(const std::string& checkpoint);

    TrainOutcome run(const TrainHooks& hooks = {});
    // Changes the episode total (after resume: train on to it); epsilon's schedule stretches with it.
    void setEpisodes(int episodes) { cfg_.episodes = episodes; }

    DdpgAgent& agent() { return *agent_; }
    const ReplayBuffer& buffer() const { return *buffer_; }
    int64_t totalSteps() const { return totalSteps_; }
    const Scenario& trainingScenario() const { return scenario_; }
    int episodesDone() const { return episode_; }
    // Greedy evaluation of the current actor: success % and the full result.
    EvalResult evaluatePolicy(int episodes, uint64_t seed);
    // Writes the checkpoint now (also done periodically and at the end).
    Status saveCheckpoint();

private:
    friend struct CheckpointIo;
    double epsilonAt(int episode) const;
    // run()'s phases (trainer.cpp).
    struct RunState;
    struct Losses {
        double critic = 0, actor = 0;
        int nCritic = 0, nActor = 0;
    };
    bool beginRun(RunState& st);
    // Flies one episode, learning after each step; a reason to stop (cancelled, diverged) or none.
    std::optional<std::pair<TrainStatus, std::string>> trainEpisode(const TrainHooks& hooks, RunState& st, TrainProgress& p);
    std::optional<std::string> learn(Losses& losses);  // the updates owed after a step; why it diverged, if it did
    void evaluateAfterEpisode(RunState& st, TrainProgress& p);
    void recordEpisode(RunState& st, TrainProgress& p, std::chrono::steady_clock::time_point episodeStart);
    bool flushMetrics(RunState& st);
    TrainOutcome finishRun(RunState& st, TrainStatus status, const std::string& message);

    Scenario scenario_;
    TrainConfig cfg_;
    std::string checkpointPath_;
    FileLock lock_;  // on checkpointPath_ while a run writes it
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
    int lastGoodEpisode_ = -1;              // episode of the last checkpoint written (-1: none yet)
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

// The trainer's whole state to a checkpoint file (atomically) and back (agent/checkpoint.h's
// format; trainer_checkpoint.cpp). A damaged or foreign file is refused with a reason.
Status writeCheckpoint(Trainer& t, const std::string& path);
Status readCheckpointInto(Trainer& t, const std::string& path);

}  // namespace seeker
