#pragma once
// DDPG (and TD3 as an option): actor and critic MLPs, target networks with soft updates,
// Adam (MODEL.md "DDPG", eq. 7-10), on LibTorch tensors with hand-written backward passes.
#include <torch/torch.h>

#include <array>
#include <vector>

#include "agent/mlp.h"
#include "agent/replay_buffer.h"
#include "agent/train_config.h"

namespace seeker {

struct UpdateLosses {
    double critic = 0;
    double actor = 0;
    bool actorUpdated = false;
};

class DdpgAgent {
public:
    static constexpr int kActionSize = 2;

    // Initialises every network from torch's generator: seed it (torch::manual_seed) first.
    DdpgAgent(int obsSize, const TrainConfig& cfg);

    // The deterministic policy: raw action u in [-1, 1]^2 (tanh output).
    std::array<float, 2> act(const float* obs);

    // One gradient step on a batch sampled from the buffer with rng.
    UpdateLosses update(const ReplayBuffer& buffer, Rng& rng);
    // The same step on a given batch (rewards and not-done as columns), for tests.
    UpdateLosses updateOn(const torch::Tensor& obs, const torch::Tensor& act, const torch::Tensor& rew, const torch::Tensor& next,
                          const torch::Tensor& notDone);

    int obsSize() const { return obsSize_; }
    int64_t updates() const { return updates_; }
    void setUpdates(int64_t n) { updates_ = n; }
    const TrainConfig& config() const { return cfg_; }

    Mlp& actor() { return actor_; }
    Mlp& critic() { return critic_; }
    Mlp& actorTarget() { return actorTarget_; }
    Mlp& criticTarget() { return criticTarget_; }
    bool twin() const { return cfg_.algorithm == Algorithm::Td3; }
    Mlp& critic2() { return critic2_; }
    Mlp& critic2Target() { return critic2Target_; }
    FlatAdam& actorOptimizer() { return actorOpt_; }
    FlatAdam& criticOptimizer() { return criticOpt_; }
    FlatAdam& critic2Optimizer() { return critic2Opt_; }

    // target <- tau * source + (1 - tau) * target (eq. 9, 10).
    static void softUpdate(torch::Tensor& target, const torch::Tensor& source, double tau);

private:
    TrainConfig cfg_;
    int obsSize_;
    Mlp actor_, actorTarget_, critic_, criticTarget_, critic2_, critic2Target_;
    FlatAdam actorOpt_, criticOpt_, critic2Opt_;
    int64_t updates_ = 0;

    std::vector<int> idx_;
    torch::Tensor bObs_, bAct_, bRew_, bNext_, bNotDone_;
    torch::Tensor criticIn_, nextIn_, y_, dQ_, actorGradOut_;
    Mlp::Grad gradActor_, gradCritic_, gradCritic2_;
    Mlp::Cache cActorT_, cCriticT_, cCritic2T_, cCritic_, cCritic2_, cActor_, cCriticA_, cAct1_;
    torch::Tensor act1In_;
};

}  // namespace seeker
