#pragma once
// Soft actor-critic (Haarnoja et al. 2018, with the entropy temperature tuned to a target entropy)
// for the search observation (env/search_observation.h): each network reads the egocentric crop
// with a small convolutional encoder (two 3 x 3 convolutions, 16 and 32 channels, the second with
// stride 2, then 128 units), concatenated with the coarse belief map and the vector, into two
// hidden layers. Autograd does the shape work here (hand-written passes pay for the MLPs of
// ddpg.h, not for convolutions). Actions are tanh-squashed Gaussians in [-1, 1]^2 (actionFromUnit).
#include <torch/torch.h>

#include <array>

#include "agent/generalist_config.h"
#include "core/blob_file.h"

namespace seeker {

// For the search observation of that version (env/search_observation.h): its image through the
// convolutions, its flat rest beside them.
struct EncoderImpl : torch::nn::Module {
    explicit EncoderImpl(int observation);
    torch::Tensor forward(const torch::Tensor& obs);  // [B, obs] -> [B, features()]
    int features() const;
    int inputs() const;  // the observation's size
    int observation, channels, cells, image, rest, convOut;
    torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
    torch::nn::Linear fc{nullptr};
};
TORCH_MODULE(Encoder);

struct SacActorImpl : torch::nn::Module {
    SacActorImpl(int hidden, int observation);
    // Mean and log standard deviation (clamped to [-5, 2]) of the pre-tanh Gaussian.
    std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& obs);
    Encoder enc{nullptr};
    torch::nn::Linear l1{nullptr}, l2{nullptr}, out{nullptr};
};
TORCH_MODULE(SacActor);

struct SacCriticImpl : torch::nn::Module {
    SacCriticImpl(int hidden, int observation);
    torch::Tensor forward(const torch::Tensor& obs, const torch::Tensor& act);  // [B, 1]
    Encoder enc{nullptr};
    torch::nn::Linear l1{nullptr}, l2{nullptr}, out{nullptr};
};
TORCH_MODULE(SacCritic);

struct SacLosses {
    double critic = 0, actor = 0, alpha = 0, entropy = 0, cloning = 0;
};

class SacAgent {
public:
    // Initialises from torch's generator: seed it (torch::manual_seed) first.
    SacAgent(const SacConfig& c, int observation);

    // u in [-1, 1]^2: the mean's tanh (deterministic) or a sample.
    std::array<float, 2> act(const float* obs, bool deterministic);
    // One gradient step on a batch (rewards and not-done as [B, 1] columns).
    // With demonstrations (demoObs defined), the actor's loss is rlWeight x SAC's over the batch's
    // mean |Q| plus bcWeight x the mean squared distance of its deterministic action to the
    // demonstrated one.
    // tuneTemperature false holds the temperature (a critic warm-up: the actor imitates only);
    // with rlWeight 0 and no labels the actor takes no step.
    SacLosses update(const torch::Tensor& obs, const torch::Tensor& act, const torch::Tensor& rew, const torch::Tensor& next,
                     const torch::Tensor& notDone, const torch::Tensor& demoObs = {}, const torch::Tensor& demoAct = {}, double bcWeight = 0.0,
                     double rlWeight = 1.0, bool tuneTemperature = true);
    // Imitation only: one step of the actor's deterministic action toward the demonstrated one
    // (mean squared distance); the critics and the temperature rest. Returns the loss.
    double imitate(const torch::Tensor& demoObs, const torch::Tensor& demoAct);
    int64_t updates() const { return updates_; }
    double alpha() const { return logAlpha_.exp().item<double>(); }

    SacActor& actor() { return actor_; }
    // Everything a resumed training needs (networks, targets, Adam's moments, the temperature) as
    // named float arrays of Seeker's own container (core/blob_file.h: no LibTorch archive is ever
    // read), and the actor alone. Reading checks every array's presence and size.
    void writeBlobs(BlobFileWriter& w, int64_t& updates, nlohmann::json& adamSteps);
    bool readBlobs(const BlobFile& f, int64_t updates, const nlohmann::json& adamSteps, std::string& why);
    static void writeModule(BlobFileWriter& w, const std::string& prefix, torch::nn::Module& m);
    static bool readModule(const BlobFile& f, const std::string& prefix, torch::nn::Module& m, std::string& why);

private:
    // A reparameterised sample and its log-probability under the squashed Gaussian.
    std::pair<torch::Tensor, torch::Tensor> sample(SacActor& net, const torch::Tensor& obs);
    SacConfig cfg_;
    SacActor actor_;
    SacCritic q1_, q2_, q1t_, q2t_;
    torch::Tensor logAlpha_;
    std::unique_ptr<torch::optim::Adam> actorOpt_, criticOpt_, alphaOpt_;
    int64_t updates_ = 0;
    torch::Tensor in1_;
};

}  // namespace seeker
