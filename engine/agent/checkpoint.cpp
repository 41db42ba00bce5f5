#include "agent/checkpoint.h"

#include <cstring>
#include <mutex>

#include "core/file_io.h"
#include "core/hash.h"
#include "core/blob_file.h"
#include "scenario_io/scenario_io.h"
#include "seeker_version.h"

namespace seeker {

namespace {
constexpr float kMaxPolicyWeight = 1e4f;
}  // namespace

nlohmann::json rngJson(const Rng& r) {
    const Rng::State s = r.state();
    return {{"s", {s.s[0], s.s[1], s.s[2], s.s[3]}}, {"has_spare", s.hasSpare}, {"spare", s.spare}};
}

bool rngFromJson(const nlohmann::json& j, Rng& r) {
    if (!j.is_object() || !j.contains("s") || !j["s"].is_array() || j["s"].size() != 4) return false;
    Rng::State s{};
    for (int k = 0; k < 4; ++k) {
        if (!j["s"][size_t(k)].is_number_unsigned() && !j["s"][size_t(k)].is_number_integer()) return false;
        s.s[k] = j["s"][size_t(k)].get<uint64_t>();
    }
    s.hasSpare = j.value("has_spare", false);
    s.spare = j.value("spare", 0.0);
    r.setState(s);
    return true;
}

namespace {
// A LibTorch archive or a file of another kind, told by its first bytes.
Status checkLeadingBytes(std::string_view first, const std::string& path) {
    if (first.substr(0, 4) == kTorchArchiveMagic) {
        // LibTorch/PyTorch archives, including an early development build's checkpoints, are
        // refused unread: their loader compiles code from the file and crashes on bad input.
        return Status::failure(path + ": not a Seeker checkpoint (a LibTorch/PyTorch archive; Seeker reads only its own checkpoint format)",
                               ErrorKind::BadInput);
    }
    if (first.substr(0, 8) != kCheckpointMagic) return Status::failure(path + ": not a Seeker checkpoint", ErrorKind::BadInput);
    return {};
}

// The header's format and version.
Status checkHeaderFields(const std::string& path, const BlobFile& file, nlohmann::json& meta) {
    meta = file.header();
    const auto format = meta.find("format");
    if (format == meta.end() || !format->is_string() || *format != kCheckpointFormat) {
        return Status::failure(path + ": not a Seeker checkpoint (the header does not say \"" + std::string(kCheckpointFormat) + "\")",
                               ErrorKind::BadInput);
    }
    const auto version = meta.find("version");
    if (version == meta.end() || !version->is_number_integer()) {
        return Status::failure(path + ": damaged checkpoint: its header has no version", ErrorKind::Damaged);
    }
    const int64_t v = version->get<int64_t>();
    if (v > kCheckpointVersion) {
        return Status::failure(path + ": checkpoint version " + std::to_string(v) + " is newer than this Seeker reads (up to " +
                                   std::to_string(kCheckpointVersion) + ")",
                               ErrorKind::Unsupported);
    }
    if (v != kCheckpointVersion) {
        return Status::failure(path + ": checkpoint version " + std::to_string(v) + " is not read by this Seeker (it reads version " +
                                   std::to_string(kCheckpointVersion) + ")",
                               ErrorKind::Unsupported);
    }
    return {};
}

}  // namespace

// Reads and checks the container and its header's format and version.
Status openCheckpointBytes(const std::string& bytes, const std::string& path, BlobFile& file, nlohmann::json& meta) {
    if (Status st = checkLeadingBytes(bytes, path); !st) return st;
    std::string why;
    if (!file.parse(bytes, kCheckpointMagic, why)) return Status::failure(path + ": damaged checkpoint: " + why, ErrorKind::Damaged);
    return checkHeaderFields(path, file, meta);
}

Status openCheckpointHeader(const InputFile& in, const std::string& path, BlobFile& file, nlohmann::json& meta) {
    std::string first;
    if (Status st = in.readAt(0, 8, first); !st) return st.at(path);
    if (Status st = checkLeadingBytes(first, path); !st) return st;
    std::string why;
    if (!file.parseHeaderOf(in, kCheckpointMagic, why)) return Status::failure(path + ": damaged checkpoint: " + why, ErrorKind::Damaged);
    return checkHeaderFields(path, file, meta);
}

Status openCheckpoint(const std::string& path, BlobFile& file, std::string& bytes, nlohmann::json& meta) {
    if (Status st = readFileLimited(path, kMaxCheckpointBytes, bytes); !st) return st.at(path);
    return openCheckpointBytes(bytes, path, file, meta);
}

// A header field of the wrong type (a crafted file) makes nlohmann::json throw; the caller
// hears a sentence instead.
Status malformedHeader(const std::string& path, const nlohmann::json::exception& e) {
    std::string what = e.what();
    return Status::failure(path + ": damaged checkpoint: its header is malformed (" + what.substr(0, 120) + ")", ErrorKind::Damaged);
}

bool configFromMeta(const nlohmann::json& meta, TrainConfig& cfg, std::string& why) {
    if (!meta.contains("train_config")) {
        why = "it has no training configuration";
        return false;
    }
    auto c = parseTrainConfig(meta["train_config"].dump(), "train_config");
    if (!c.ok()) {
        why = "its training configuration is invalid (" + c.errors.front().str() + ")";
        return false;
    }
    cfg = *c.value;
    return true;
}

std::string fileSha256(const std::string& path) {
    std::string bytes;
    if (!readFileLimited(path, kMaxCheckpointBytes, bytes)) return "";
    return sha256Hex(bytes);
}

namespace {
// The policy of an opened checkpoint: its configuration, observation and actor.
std::optional<LoadedPolicy> loadPolicyChecked(const BlobFile& file, const nlohmann::json& meta, const std::string& path, Status& error) {
    LoadedPolicy p;
    std::string why;
    if (!configFromMeta(meta, p.config, why)) {
        error = Status::failure(path + ": " + why, ErrorKind::Damaged);
        return std::nullopt;
    }
    p.observationSize = meta.value("observation_size", 0);
    p.observationSignature = meta.value("observation_signature", "");
    p.scenarioHash = meta.value("scenario_hash", "");
    p.scenarioName = meta.value("scenario_name", "");
    p.programVersion = meta.value("program_version", "");
    p.episodes = meta.value("episode", 0);
    p.bestEvalSuccess = meta.value("best_eval_success", -1.0);
    p.meta = meta;
    if (p.observationSize <= 0 || p.observationSize > 100000) {
        error = Status::failure(path + ": damaged checkpoint: observation size " + std::to_string(p.observationSize), ErrorKind::Damaged);
        return std::nullopt;
    }
    // The policy's size follows from the header; it must match the array before anything is
    // allocated, so a crafted header cannot ask for gigabytes.
    uint64_t params = 0, in = uint64_t(p.observationSize);
    for (int l = 0; l <= p.config.hiddenLayers; ++l) {
        const uint64_t out = l == p.config.hiddenLayers ? 2 : uint64_t(p.config.hiddenUnits);
        params += in * out + out;
        in = out;
    }
    std::string_view weights;
    if (!file.get("policy", BlobType::F32, size_t(params), weights, why)) {
        error = Status::failure(path + ": damaged checkpoint: " + why, ErrorKind::Damaged);
        return std::nullopt;
    }
    p.actor = Mlp(p.observationSize, 2, p.config.hiddenLayers, p.config.hiddenUnits, true);
    std::memcpy(p.actor.flat().data_ptr<float>(), weights.data(), weights.size());
    if (!torch::isfinite(p.actor.flat()).all().item<bool>()) {
        error = Status::failure(path + ": damaged checkpoint: the policy's weights are not finite", ErrorKind::Damaged);
        return std::nullopt;
    }
    // Trained weights stay far below this; larger ones mean a damaged or crafted file.
    if (const float biggest = p.actor.flat().abs().max().item<float>(); biggest > kMaxPolicyWeight) {
        error = Status::failure(path + ": damaged checkpoint: a policy weight of magnitude " + std::to_string(biggest) + " (over " +
                                    std::to_string(int(kMaxPolicyWeight)) + ")",
                                ErrorKind::Damaged);
        return std::nullopt;
    }
    return p;
}

// The policy of a checkpoint opened by `open` (its bytes in memory, or its header from a file);
// a header field of the wrong type is refused with a sentence, not thrown.
template <class Open> std::optional<LoadedPolicy> loadPolicyWith(const std::string& path, Status& error, Open open) {
    try {
        BlobFile file;
        nlohmann::json meta;
        if (error = open(file, meta); !error) return std::nullopt;
        return loadPolicyChecked(file, meta, path, error);
    } catch (const nlohmann::json::exception& e) {
        error = malformedHeader(path, e);
        return std::nullopt;
    }
}
}  // namespace

std::optional<LoadedPolicy> loadPolicyBytes(const std::string& bytes, const std::string& path, Status& error) {
    return loadPolicyWith(path, error, [&](BlobFile& f, nlohmann::json& meta) { return openCheckpointBytes(bytes, path, f, meta); });
}

std::optional<LoadedPolicy> loadPolicyFile(const InputFile& in, const std::string& path, Status& error) {
    return loadPolicyWith(path, error, [&](BlobFile& f, nlohmann::json& meta) { return openCheckpointHeader(in, path, f, meta); });
}

Status policyFits(const LoadedPolicy& p, const Environment& env) {
    if (p.observationSignature != env.layout().signature()) {
        return Status::failure("the policy was trained with observation layout '" + p.observationSignature + "' but scenario '" +
                                   env.scenario().name + "' has '" + env.layout().signature() +
                                   "': a policy only flies scenarios with the same number of targets and rays",
                               ErrorKind::BadInput);
    }
    return {};
}

}  // namespace seeker
