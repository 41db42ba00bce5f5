#pragma once
// Checkpoint files: one file holds the actor, critic, their targets, both optimizers, the
// replay buffer, the training config, the scenario's hash, the observation layout, counters
// and RNG states ("seeker-checkpoint" version 2: Seeker's own checksummed container,
// core/blob_file.h, with the JSON header and the flat float arrays; LibTorch never parses it).
// Written atomically; read defensively (a damaged or foreign file is refused with a reason).
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "agent/mlp.h"
#include "agent/train_config.h"
#include "env/environment.h"

namespace seeker {

class Trainer;

constexpr const char* kCheckpointFormat = "seeker-checkpoint";
// Version 1, a LibTorch archive, was never released: its loader (LibTorch's) compiles code
// from the file and crashed under fuzzing, so such files are refused unread.
constexpr int kCheckpointVersion = 2;

bool writeCheckpoint(Trainer& t, const std::string& path, std::string& error);
bool readCheckpointInto(Trainer& t, const std::string& path, std::string& error);

// A policy for inference: the best actor the training kept (or its last one).
struct LoadedPolicy {
    Mlp actor;
    TrainConfig config;
    std::string observationSignature;
    int observationSize = 0;
    std::string scenarioHash;
    std::string scenarioName;
    std::string programVersion;
    int episodes = 0;
    double bestEvalSuccess = -1;
    nlohmann::json meta;
};

std::optional<LoadedPolicy> loadPolicyFile(const std::string& path, std::string& error);
// The same from bytes already read; `path` only names them in messages (the fuzzer's entry).
std::optional<LoadedPolicy> loadPolicyBytes(const std::string& bytes, const std::string& path, std::string& error);
// False, with a sentence saying why, when the policy cannot fly this environment.
bool policyFits(const LoadedPolicy& p, const Environment& env, std::string& error);

std::string fileSha256(const std::string& path);

}  // namespace seeker

