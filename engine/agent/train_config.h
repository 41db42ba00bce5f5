#pragma once
// Training configuration (MODEL.md "DDPG", Table I). Fields with in-class defaults, listed
// once in fields(): the config file reader and writer, the store's params and the GUI use it.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/diagnostic.h"
#include "scenario/scenario.h"

namespace seeker {

enum class Algorithm { Ddpg, Td3 };
enum class RewardChoice { Scenario, Paper, Shaped };

struct TrainConfig {
    Algorithm algorithm = Algorithm::Ddpg;
    int episodes = 1500;
    uint64_t seed = 1;
    int hiddenLayers = 2;
    int hiddenUnits = 256;
    double actorLr = 1e-4;
    double criticLr = 1e-3;
    double gamma = 0.99;
    double tau = 0.005;
    int bufferSize = 20000;
    int batchSize = 64;
    int warmupSteps = 1000;  // uniform random actions fill the buffer first
    double epsilonStart = 1.0;
    double epsilonMin = 0.05;
    double epsilonDecayFraction = 0.6;  // epsilon reaches its minimum at this share of the episodes
    double rewardScale = 0.01;
    RewardChoice reward = RewardChoice::Scenario;
    int updatesPerStep = 1;
    int evalEvery = 50;  // episodes between evaluations
    int evalEpisodes = 20;
    int evalSeed = 1000000;     // evaluation seeds are disjoint from training seeds
    int checkpointEvery = 100;  // episodes between checkpoints
    double maxLoss = 1e8;       // a loss above this (or not finite) is divergence
    // TD3 only
    int policyDelay = 2;
    double targetNoise = 0.2;
    double noiseClip = 0.5;

    template <class V> void fields(V& v) {
        v.choice("algorithm", algorithm, {{"ddpg", Algorithm::Ddpg}, {"td3", Algorithm::Td3}}, "DDPG (the paper) or TD3");
        v.integer("episodes", episodes, 1, 10000000, "training episodes");
        v.integer("hidden_layers", hiddenLayers, 1, 8, "hidden layers of actor and critic");
        v.integer("hidden_units", hiddenUnits, 1, 4096, "units per hidden layer");
        v.num("actor_lr", actorLr, Range::positive(1.0), "actor learning rate (Adam)");
        v.num("critic_lr", criticLr, Range::positive(1.0), "critic learning rate (Adam)");
        v.num("gamma", gamma, Range::closed(0.0, 1.0), "discount factor");
        v.num("tau", tau, Range{0.0, 1.0, true}, "soft target update rate");
        v.integer("buffer_size", bufferSize, 1, 10000000, "replay buffer capacity (transitions)");
        v.integer("batch_size", batchSize, 1, 65536, "minibatch size");
        v.integer("warmup_steps", warmupSteps, 0, 100000000, "random steps before learning starts");
        v.num("epsilon_start", epsilonStart, Range::closed(0.0, 1.0), "initial random-action probability");
        v.num("epsilon_min", epsilonMin, Range::closed(0.0, 1.0), "final random-action probability");
        v.num("epsilon_decay_fraction", epsilonDecayFraction, Range{0.0, 1.0, true}, "share of episodes over which epsilon decays");
        v.num("reward_scale", rewardScale, Range::positive(), "factor applied to rewards for learning");
        v.choice("reward", reward, {{"scenario", RewardChoice::Scenario}, {"paper", RewardChoice::Paper}, {"shaped", RewardChoice::Shaped}},
                 "reward variant: the scenario's, or forced paper/shaped");
        v.integer("updates_per_step", updatesPerStep, 0, 64, "gradient updates per environment step");
        v.integer("eval_every", evalEvery, 1, 1000000, "episodes between evaluations");
        v.integer("eval_episodes", evalEpisodes, 1, 100000, "episodes per evaluation");
        v.integer("eval_seed", evalSeed, 0, 2000000000, "first seed of the evaluation episodes");
        v.integer("checkpoint_every", checkpointEvery, 1, 1000000, "episodes between checkpoints");
        v.num("max_loss", maxLoss, Range::positive(), "loss above which training counts as diverged");
        v.integer("policy_delay", policyDelay, 1, 100, "TD3: critic updates per actor update");
        v.num("target_noise", targetNoise, Range::nonNegative(10), "TD3: target policy smoothing noise");
        v.num("noise_clip", noiseClip, Range::nonNegative(10), "TD3: clip of the smoothing noise");
    }
};

// "seeker-train-config" version 1; omitted fields keep their defaults.
Loaded<TrainConfig> parseTrainConfig(std::string_view text, const std::string& label);
Loaded<TrainConfig> loadTrainConfigFile(const std::string& path);
std::string trainConfigToText(const TrainConfig& c);
nlohmann::ordered_json trainConfigToJson(const TrainConfig& c);
std::vector<Diagnostic> validateTrainConfig(const TrainConfig& c);

}  // namespace seeker
