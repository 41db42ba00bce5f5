#include "agent/checkpoint.h"
#include "agent/generalist.h"

#include <cstring>
#include <mutex>

#include "agent/session.h"
#include "agent/trainer.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/blob_file.h"
#include "scenario/scenario_io.h"
#include "seeker_version.h"

namespace seeker {

namespace {

constexpr size_t kMaxCheckpointBytes = size_t(1) << 30;
constexpr const char* kCheckpointMagic = "SEEKCKPT";
constexpr float kMaxPolicyWeight = 1e4f;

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

// Reads and checks the container and its header's format and version.
bool openCheckpointBytes(const std::string& bytes, const std::string& path, BlobFile& file, nlohmann::json& meta, std::string& error) {
    if (bytes.compare(0, 4, "PK\x03\x04") == 0) {
        // LibTorch/PyTorch archives, including an early development build's checkpoints, are
        // refused unread: their loader compiles code from the file and crashes on bad input.
        error = path + ": not a Seeker checkpoint (a LibTorch/PyTorch archive; Seeker reads only its own checkpoint format)";
        return false;
    }
    std::string why;
    if (bytes.compare(0, 8, kCheckpointMagic) != 0) {
        error = path + ": not a Seeker checkpoint";
        return false;
    }
    if (!file.parse(bytes, kCheckpointMagic, why)) {
        error = path + ": damaged checkpoint: " + why;
        return false;
    }
    meta = file.header();
    const auto format = meta.find("format");
    if (format == meta.end() || !format->is_string() || *format != kCheckpointFormat) {
        error = path + ": not a Seeker checkpoint (the header does not say \"" + std::string(kCheckpointFormat) + "\")";
        return false;
    }
    const auto version = meta.find("version");
    if (version == meta.end() || !version->is_number_integer()) {
        error = path + ": damaged checkpoint: its header has no version";
        return false;
    }
    const int64_t v = version->get<int64_t>();
    if (v > kCheckpointVersion) {
        error = path + ": checkpoint version " + std::to_string(v) + " is newer than this Seeker reads (up to " +
                std::to_string(kCheckpointVersion) + ")";
        return false;
    }
    if (v != kCheckpointVersion) {
        error = path + ": checkpoint version " + std::to_string(v) + " is not read by this Seeker (it reads version " +
                std::to_string(kCheckpointVersion) + ")";
        return false;
    }
    return true;
}

bool openCheckpoint(const std::string& path, BlobFile& file, std::string& bytes, nlohmann::json& meta, std::string& error) {
    std::string err;
    if (!readFileLimited(path, kMaxCheckpointBytes, bytes, err)) {
        error = path + ": " + err;
        return false;
    }
    return openCheckpointBytes(bytes, path, file, meta, error);
}

// A header field of the wrong type (a crafted file) makes nlohmann::json throw; the caller
// hears a sentence instead.
bool malformedHeader(const std::string& path, const nlohmann::json::exception& e, std::string& error) {
    std::string what = e.what();
    error = path + ": damaged checkpoint: its header is malformed (" + what.substr(0, 120) + ")";
    return false;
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

}  // namespace

std::string fileSha256(const std::string& path) {
    std::string bytes, err;
    if (!readFileLimited(path, kMaxCheckpointBytes, bytes, err)) return "";
    return sha256Hex(bytes);
}

struct CheckpointIo {
    // Every float array of a checkpoint, named as in the file, with where it lives in the
    // trainer: the writer and the reader walk the same list. The tensors are flat and contiguous.
    struct FloatArray {
        const char* name;
        float* data;
        size_t count;
    };
    static std::vector<FloatArray> floatArrays(Trainer& t, torch::Tensor& policy) {
        DdpgAgent& a = *t.agent_;
        auto tensor = [](const char* name, torch::Tensor& x) { return FloatArray{name, x.data_ptr<float>(), size_t(x.numel())}; };
        auto vector = [](const char* name, std::vector<float>& v) { return FloatArray{name, v.data(), v.size()}; };
        std::vector<FloatArray> out = {
            tensor("actor", a.actor().flat()), tensor("actor_target", a.actorTarget().flat()), tensor("critic", a.critic().flat()),
            tensor("critic_target", a.criticTarget().flat()), tensor("adam.actor.m", a.actorOptimizer().expAvg()),
            tensor("adam.actor.v", a.actorOptimizer().expAvgSq()), tensor("adam.critic.m", a.criticOptimizer().expAvg()),
            tensor("adam.critic.v", a.criticOptimizer().expAvgSq())};
        if (a.twin())
            out.insert(out.end(), {tensor("critic2", a.critic2().flat()), tensor("critic2_target", a.critic2Target().flat()),
                                   tensor("adam.critic2.m", a.critic2Optimizer().expAvg()),
                                   tensor("adam.critic2.v", a.critic2Optimizer().expAvgSq())});
        out.insert(out.end(), {tensor("policy", policy), vector("buffer.obs", t.buffer_->obs()), vector("buffer.act", t.buffer_->act()),
                               vector("buffer.rew", t.buffer_->rew()), vector("buffer.next", t.buffer_->next()),
                               vector("buffer.not_done", t.buffer_->notDone())});
        return out;
    }

    static bool write(Trainer& t, const std::string& path, std::string& error) {
        DdpgAgent& a = *t.agent_;
        nlohmann::json meta;
        meta["format"] = kCheckpointFormat;
        meta["version"] = kCheckpointVersion;
        meta["program_version"] = SEEKER_VERSION;
        meta["train_config"] = nlohmann::json::parse(trainConfigToJson(t.cfg_).dump());
        meta["scenario_hash"] = scenarioHash(t.scenario_);
        meta["scenario_name"] = t.scenario_.name;
        meta["observation_signature"] = t.env_->layout().signature();
        meta["observation_size"] = t.env_->layout().size();
        meta["action_size"] = DdpgAgent::kActionSize;
        meta["episode"] = t.episode_;
        meta["total_steps"] = t.totalSteps_;
        meta["updates"] = a.updates();
        meta["adam_steps"] = {a.actorOptimizer().steps(), a.criticOptimizer().steps(), a.twin() ? a.critic2Optimizer().steps() : 0};
        meta["best_eval_success"] = t.bestEvalSuccess_;
        meta["best_eval_steps"] = t.bestEvalSteps_ < 1e299 ? t.bestEvalSteps_ : -1.0;
        meta["best_episode"] = t.bestEpisode_;
        meta["sampler_rng"] = rngJson(t.samplerRng_);
        meta["explore_rng"] = rngJson(t.exploreRng_);
        meta["buffer"] = {{"size", t.buffer_->size()}, {"head", t.buffer_->head()}, {"added", t.buffer_->added()}};
        BlobFileWriter w;
        torch::Tensor policy = (t.bestActor_.empty() ? a.actor().flat() : t.bestActor_[0]).contiguous();
        for (const FloatArray& f : floatArrays(t, policy)) w.addF32(f.name, f.data, f.count);
        {
            at::Generator gen = at::detail::getDefaultCPUGenerator();
            std::lock_guard<std::mutex> lock(gen.mutex());
            const torch::Tensor state = gen.get_state().contiguous();
            w.addU8("torch_rng", state.data_ptr<uint8_t>(), size_t(state.numel()));
        }
        const std::string bytes = w.finish(kCheckpointMagic, meta);
        if (!writeFileAtomic(path, bytes, error)) {
            error = path + ": " + error;
            return false;
        }
        return true;
    }

    static bool read(Trainer& t, const std::string& path, std::string& error) {
        BlobFile file;
        std::string bytes;
        nlohmann::json meta;
        if (!openCheckpoint(path, file, bytes, meta, error)) return false;
        std::string why;
        TrainConfig cfg;
        if (!configFromMeta(meta, cfg, why)) {
            error = path + ": " + why;
            return false;
        }
        const std::string sig = meta.value("observation_signature", "");
        if (sig != t.env_->layout().signature()) {
            error = path + ": trained with observation layout '" + sig + "', but this scenario's is '" + t.env_->layout().signature() + "'";
            return false;
        }
        if (cfg.seed != t.cfg_.seed) {
            error = path + ": trained with seed " + std::to_string(cfg.seed) + ", and a resumed run keeps its seed (this one was given " +
                    std::to_string(t.cfg_.seed) + ")";
            return false;
        }
        if (cfg.algorithm != t.cfg_.algorithm || cfg.hiddenLayers != t.cfg_.hiddenLayers || cfg.hiddenUnits != t.cfg_.hiddenUnits ||
            cfg.bufferSize != t.cfg_.bufferSize) {
            error = path + ": its networks or buffer (algorithm, hidden layers and units, buffer size) differ from this configuration's";
            return false;
        }
        // Everything is checked before anything is copied: a refused file leaves the trainer as it was.
        DdpgAgent& a = *t.agent_;
        torch::Tensor policy = torch::empty_like(a.actor().flat());
        const std::vector<FloatArray> arrays = floatArrays(t, policy);
        std::string_view view;
        bool ok = true;
        for (const FloatArray& f : arrays) ok = ok && file.get(f.name, BlobType::F32, f.count, view, why);
        at::Generator gen = at::detail::getDefaultCPUGenerator();
        torch::Tensor rngState;
        {
            std::lock_guard<std::mutex> lock(gen.mutex());
            rngState = gen.get_state().contiguous().clone();
        }
        ok = ok && file.get("torch_rng", BlobType::U8, size_t(rngState.numel()), view, why);
        if (!ok) {
            error = path + ": damaged checkpoint: " + why;
            return false;
        }
        std::memcpy(rngState.data_ptr<uint8_t>(), view.data(), view.size());
        const auto& b = meta["buffer"];
        const int size = b.value("size", -1), head = b.value("head", -1);
        Rng sampler, explore;
        if (size < 0 || size > t.buffer_->capacity() || head < 0 || head >= t.buffer_->capacity() || !rngFromJson(meta["sampler_rng"], sampler) ||
            !rngFromJson(meta["explore_rng"], explore)) {
            error = path + ": damaged checkpoint: its counters are out of range";
            return false;
        }
        // Every header field read (a wrong type throws here, before anything changed).
        const int64_t added = b.value("added", int64_t(size)), updates = meta.value("updates", int64_t(0));
        const auto steps = meta.value("adam_steps", std::vector<int64_t>{0, 0, 0});
        const int episode = meta.value("episode", 0), bestEpisode = meta.value("best_episode", -1);
        const int64_t totalSteps = meta.value("total_steps", int64_t(0));
        const double bestSuccess = meta.value("best_eval_success", -1.0), bestSteps = meta.value("best_eval_steps", -1.0);
        try {
            std::lock_guard<std::mutex> lock(gen.mutex());
            gen.set_state(rngState);
        } catch (const std::exception&) {
            error = path + ": damaged checkpoint: its random generator state cannot be restored";
            return false;
        }
        for (const FloatArray& f : arrays) {
            file.get(f.name, BlobType::F32, f.count, view, why);
            std::memcpy(f.data, view.data(), view.size());
        }
        t.samplerRng_ = sampler;
        t.exploreRng_ = explore;
        t.buffer_->restore(size, head, added);
        a.setUpdates(updates);
        a.actorOptimizer().setSteps(steps.size() > 0 ? steps[0] : 0);
        a.criticOptimizer().setSteps(steps.size() > 1 ? steps[1] : 0);
        if (a.twin()) a.critic2Optimizer().setSteps(steps.size() > 2 ? steps[2] : 0);
        t.episode_ = episode;
        t.totalSteps_ = totalSteps;
        t.bestEvalSuccess_ = bestSuccess;
        t.bestEvalSteps_ = bestSteps < 0 ? 1e300 : bestSteps;
        t.bestEpisode_ = bestEpisode;
        t.bestActor_ = {policy};
        // The run goes on to this configuration's episode count (it may extend the old one).
        return true;
    }
};

bool writeCheckpoint(Trainer& t, const std::string& path, std::string& error) { return CheckpointIo::write(t, path, error); }
bool readCheckpointInto(Trainer& t, const std::string& path, std::string& error) {
    try {
        return CheckpointIo::read(t, path, error);
    } catch (const nlohmann::json::exception& e) {
        return malformedHeader(path, e, error);
    }
}

std::optional<LoadedPolicy> loadPolicyFile(const std::string& path, std::string& error) {
    std::string bytes, err;
    if (!readFileLimited(path, kMaxCheckpointBytes, bytes, err)) {
        error = path + ": " + err;
        return std::nullopt;
    }
    return loadPolicyBytes(bytes, path, error);
}

namespace {
std::optional<LoadedPolicy> loadPolicyChecked(const std::string& bytes, const std::string& path, std::string& error) {
    BlobFile file;
    nlohmann::json meta;
    if (!openCheckpointBytes(bytes, path, file, meta, error)) return std::nullopt;
    LoadedPolicy p;
    std::string why;
    if (!configFromMeta(meta, p.config, why)) {
        error = path + ": " + why;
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
        error = path + ": damaged checkpoint: observation size " + std::to_string(p.observationSize);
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
        error = path + ": damaged checkpoint: " + why;
        return std::nullopt;
    }
    p.actor = Mlp(p.observationSize, 2, p.config.hiddenLayers, p.config.hiddenUnits, true);
    std::memcpy(p.actor.flat().data_ptr<float>(), weights.data(), weights.size());
    if (!torch::isfinite(p.actor.flat()).all().item<bool>()) {
        error = path + ": damaged checkpoint: the policy's weights are not finite";
        return std::nullopt;
    }
    // Trained weights stay far below this; larger ones mean a damaged or crafted file.
    if (const float biggest = p.actor.flat().abs().max().item<float>(); biggest > kMaxPolicyWeight) {
        error = path + ": damaged checkpoint: a policy weight of magnitude " + std::to_string(biggest) + " (over " +
                std::to_string(int(kMaxPolicyWeight)) + ")";
        return std::nullopt;
    }
    return p;
}
}  // namespace

std::optional<LoadedPolicy> loadPolicyBytes(const std::string& bytes, const std::string& path, std::string& error) {
    try {
        return loadPolicyChecked(bytes, path, error);
    } catch (const nlohmann::json::exception& e) {
        malformedHeader(path, e, error);
        return std::nullopt;
    }
}

bool policyFits(const LoadedPolicy& p, const Environment& env, std::string& error) {
    if (p.observationSignature != env.layout().signature()) {
        error = "the policy was trained with observation layout '" + p.observationSignature + "' but scenario '" + env.scenario().name +
                "' has '" + env.layout().signature() + "': a policy only flies scenarios with the same number of targets and rays";
        return false;
    }
    return true;
}

}  // namespace seeker

namespace seeker {
std::unique_ptr<Policy> makeTrainedPolicy(const std::string& path, const Environment& env, std::string& error) {
    // The generalist flies any map; a per-map policy only the layout it was trained on.
    if (isGeneralistFile(path)) {
        auto g = makeGeneralistPolicy(path, env, error);
        if (!g) error = path + ": " + error;
        return g;
    }
    auto p = loadPolicyFile(path, error);
    if (!p) return nullptr;
    if (!policyFits(*p, env, error)) {
        error = path + ": " + error;
        return nullptr;
    }
    return std::make_unique<ActorPolicy>(p->actor, env.scenario().uav.maxStep, p->config.algorithm == Algorithm::Td3 ? "td3" : "ddpg");
}
}  // namespace seeker
