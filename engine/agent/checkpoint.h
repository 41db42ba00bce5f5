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
#include "core/blob_file.h"
#include "core/error.h"
#include "core/rng.h"
#include "agent/train_config.h"
#include "env/environment.h"

namespace seeker {

constexpr const char* kCheckpointFormat = "seeker-checkpoint";
constexpr const char* kCheckpointMagic = "SEEKCKPT";
constexpr const char* kTorchArchiveMagic = "PK\x03\x04";  // a LibTorch/PyTorch archive (a zip)
// Version 1, a LibTorch archive, was never released: its loader (LibTorch's) compiles code
// from the file and crashed under fuzzing, so such files are refused unread.
constexpr int kCheckpointVersion = 2;
// A checkpoint holds the replay buffer, so it may be large; larger files are refused unread.
constexpr size_t kMaxCheckpointBytes = size_t(1) << 30;

// The container read and checked: its magic, checksums, format and version (a LibTorch archive
// is refused unread). openCheckpoint reads the file first (within kMaxCheckpointBytes).
Status openCheckpointBytes(const std::string& bytes, const std::string& path, BlobFile& file, nlohmann::json& meta);
Status openCheckpoint(const std::string& path, BlobFile& file, std::string& bytes, nlohmann::json& meta);
// The same checks of an open file's header, its arrays left on disk until BlobFile::get reads them.
Status openCheckpointHeader(const InputFile& in, const std::string& path, BlobFile& file, nlohmann::json& meta);
// A header field of the wrong type (a crafted file) makes nlohmann::json throw; the caller
// hears "PATH: damaged checkpoint: ..." (kind damaged) instead.
Status malformedHeader(const std::string& path, const nlohmann::json::exception& e);
// The header's training configuration, checked as a config file is.
bool configFromMeta(const nlohmann::json& meta, TrainConfig& cfg, std::string& why);
nlohmann::json rngJson(const Rng& r);
bool rngFromJson(const nlohmann::json& j, Rng& r);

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

// The policy of a checkpoint's bytes (agent/policy_file.h reads them); `path` only names them in
// messages. The fuzzer's entry.
std::optional<LoadedPolicy> loadPolicyBytes(const std::string& bytes, const std::string& path, Status& error);
// The same from an open file, reading only its header and the policy's array (a checkpoint
// also holds the critic, optimizers and replay buffer, up to kMaxCheckpointBytes).
std::optional<LoadedPolicy> loadPolicyFile(const InputFile& in, const std::string& path, Status& error);
// A failure (bad-input) saying why when the policy cannot fly this environment.
Status policyFits(const LoadedPolicy& p, const Environment& env);

std::string fileSha256(const std::string& path);

}  // namespace seeker
