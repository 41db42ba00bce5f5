#include "agent/checkpoint.h"

#include <cctype>
#include <cstring>
#include <mutex>
#include <set>
#include <sstream>

#include "agent/session.h"
#include "agent/trainer.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/zip_check.h"
#include "scenario/scenario_io.h"
#include "seeker_version.h"

namespace seeker {

namespace {

constexpr size_t kMaxCheckpointBytes = size_t(1) << 30;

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

torch::Tensor vectorTensor(std::vector<float>& v) { return torch::from_blob(v.data(), {int64_t(v.size())}).clone(); }

// Reads a 1-D float tensor of exactly `numel` values; false with a reason otherwise.
bool readFlat(torch::serialize::InputArchive& ar, const std::string& key, int64_t numel, torch::Tensor& out, std::string& why) {
    torch::Tensor t;
    try {
        if (!ar.try_read(key, t)) {
            why = "it has no \"" + key + "\"";
            return false;
        }
    } catch (const std::exception&) {
        why = "its \"" + key + "\" cannot be read";
        return false;
    }
    if (t.scalar_type() != torch::kFloat || t.dim() != 1 || t.numel() != numel) {
        why = "its \"" + key + "\" has " + std::to_string(t.numel()) + " values where " + std::to_string(numel) + " belong";
        return false;
    }
    out = t.contiguous();
    return true;
}

// What LibTorch's archive reader insists on in its constructor, where a refusal leaks its zip
// state (found by fuzzing): one top folder, no name twice, a version record holding a number it reads, a
// data.pkl and a constants.pkl. Checked here so that such files never reach it.
bool looksLikeLibTorchArchive(const std::string& bytes, const std::vector<ZipEntry>& entries, std::string& why) {
    const size_t slash = entries.front().name.find('/');
    if (slash == std::string::npos || slash == 0) return why = "its first entry is not in a folder", false;
    const std::string top = entries.front().name.substr(0, slash + 1);
    const ZipEntry* version = nullptr;
    bool pickle = false, constants = false;
    // LibTorch looks names up ignoring case, and reads .data/version before version.
    auto lower = [](std::string t) {
        for (char& c : t) c = char(std::tolower(static_cast<unsigned char>(c)));
        return t;
    };
    const std::string lowTop = lower(top);
    std::set<std::string> names;
    const ZipEntry* plainVersion = nullptr;
    for (const ZipEntry& e : entries) {
        const std::string name = lower(e.name);
        if (name.compare(0, lowTop.size(), lowTop) != 0) return why = "entry '" + e.name + "' lies outside " + top, false;
        if (!names.insert(name).second) return why = "entry '" + e.name + "' appears twice", false;
        if (name == lowTop + ".data/version") version = &e;
        if (name == lowTop + "version") plainVersion = &e;
        if (name == lowTop + "data.pkl") pickle = e.stored;
        if (name == lowTop + "constants.pkl") constants = e.stored;
    }
    if (!version) version = plainVersion;
    if (!version || !version->stored || version->size == 0 || version->size > 8) return why = "it has no readable version record", false;
    const std::string text = bytes.substr(version->dataOffset, version->size);
    size_t digits = 0;
    while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
    if (digits == 0 || text.find_first_not_of("\r\n", digits) != std::string::npos) return why = "its version record is not a number", false;
    const int v = std::stoi(text.substr(0, digits));
    if (v < 1 || v > 10) return why = "its archive version " + std::to_string(v) + " is not one LibTorch 1.13 reads", false;
    if (!pickle || !constants) return why = "it has no data.pkl or no constants.pkl", false;
    return true;
}

bool openArchiveBytes(const std::string& bytes, const std::string& path, torch::serialize::InputArchive& ar, nlohmann::json& meta,
                      std::string& error) {
    // A LibTorch archive is a zip file: refuse anything else before LibTorch sees it.
    if (bytes.size() < 64 || bytes.compare(0, 4, "PK\x03\x04") != 0) {
        error = path + ": not a Seeker checkpoint (not a LibTorch archive)";
        return false;
    }
    std::vector<ZipEntry> entries;
    if (std::string why; !checkStoredZip(bytes, why, &entries)) {
        error = path + ": damaged checkpoint: " + why;
        return false;
    }
    if (std::string why; !looksLikeLibTorchArchive(bytes, entries, why)) {
        error = path + ": not a Seeker checkpoint (a zip archive, but " + why + ")";
        return false;
    }
    try {
        ar.load_from(bytes.data(), bytes.size());
    } catch (const std::exception& e) {
        std::string what = e.what();
        what = what.substr(0, what.find('\n'));
        error = path + ": not a readable checkpoint (damaged archive: " + what.substr(0, 160) + ")";
        return false;
    }
    c10::IValue header;
    try {
        if (!ar.try_read("meta", header) || !header.isString()) {
            error = path + ": not a Seeker checkpoint (no header)";
            return false;
        }
    } catch (const std::exception&) {
        error = path + ": not a Seeker checkpoint (unreadable header)";
        return false;
    }
    meta = nlohmann::json::parse(header.toStringRef(), nullptr, false);
    if (!meta.is_object() || meta.value("format", "") != kCheckpointFormat) {
        error = path + ": not a Seeker checkpoint (the header does not say \"" + std::string(kCheckpointFormat) + "\")";
        return false;
    }
    const int v = meta.value("version", 0);
    if (v > kCheckpointVersion) {
        error = path + ": checkpoint version " + std::to_string(v) + " is newer than this Seeker reads (up to " +
                std::to_string(kCheckpointVersion) + ")";
        return false;
    }
    if (v != kCheckpointVersion) {
        error = path + ": unknown checkpoint version " + std::to_string(v);
        return false;
    }
    return true;
}

bool openArchive(const std::string& path, torch::serialize::InputArchive& ar, nlohmann::json& meta, std::string& error) {
    std::string bytes, err;
    if (!readFileLimited(path, kMaxCheckpointBytes, bytes, err)) {
        error = path + ": " + err;
        return false;
    }
    return openArchiveBytes(bytes, path, ar, meta, error);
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
        torch::serialize::OutputArchive ar;
        ar.write("meta", c10::IValue(meta.dump()));
        ar.write("actor", a.actor().flat());
        ar.write("actor_target", a.actorTarget().flat());
        ar.write("critic", a.critic().flat());
        ar.write("critic_target", a.criticTarget().flat());
        ar.write("adam.actor.m", a.actorOptimizer().expAvg());
        ar.write("adam.actor.v", a.actorOptimizer().expAvgSq());
        ar.write("adam.critic.m", a.criticOptimizer().expAvg());
        ar.write("adam.critic.v", a.criticOptimizer().expAvgSq());
        if (a.twin()) {
            ar.write("critic2", a.critic2().flat());
            ar.write("critic2_target", a.critic2Target().flat());
            ar.write("adam.critic2.m", a.critic2Optimizer().expAvg());
            ar.write("adam.critic2.v", a.critic2Optimizer().expAvgSq());
        }
        ar.write("policy", t.bestActor_.empty() ? a.actor().flat() : t.bestActor_[0]);
        {
            at::Generator gen = at::detail::getDefaultCPUGenerator();
            std::lock_guard<std::mutex> lock(gen.mutex());
            ar.write("torch_rng", gen.get_state());
        }
        ar.write("buffer.obs", vectorTensor(t.buffer_->obs()));
        ar.write("buffer.act", vectorTensor(t.buffer_->act()));
        ar.write("buffer.rew", vectorTensor(t.buffer_->rew()));
        ar.write("buffer.next", vectorTensor(t.buffer_->next()));
        ar.write("buffer.not_done", vectorTensor(t.buffer_->notDone()));
        std::ostringstream os;
        try {
            ar.save_to(os);
        } catch (const std::exception& e) {
            error = path + ": cannot serialise the checkpoint: " + e.what();
            return false;
        }
        if (!writeFileAtomic(path, os.str(), error)) {
            error = path + ": " + error;
            return false;
        }
        return true;
    }

    static bool read(Trainer& t, const std::string& path, std::string& error) {
        torch::serialize::InputArchive ar;
        nlohmann::json meta;
        if (!openArchive(path, ar, meta, error)) return false;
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
        if (cfg.algorithm != t.cfg_.algorithm || cfg.hiddenLayers != t.cfg_.hiddenLayers || cfg.hiddenUnits != t.cfg_.hiddenUnits ||
            cfg.bufferSize != t.cfg_.bufferSize) {
            error = path + ": its networks or buffer (algorithm, hidden layers and units, buffer size) differ from this configuration's";
            return false;
        }
        DdpgAgent& a = *t.agent_;
        torch::Tensor v;
        auto take = [&](const std::string& key, torch::Tensor& into) {
            if (!readFlat(ar, key, into.numel(), v, why)) return false;
            into.copy_(v);
            return true;
        };
        const bool nets = take("actor", a.actor().flat()) && take("actor_target", a.actorTarget().flat()) &&
                          take("critic", a.critic().flat()) && take("critic_target", a.criticTarget().flat()) &&
                          take("adam.actor.m", a.actorOptimizer().expAvg()) && take("adam.actor.v", a.actorOptimizer().expAvgSq()) &&
                          take("adam.critic.m", a.criticOptimizer().expAvg()) && take("adam.critic.v", a.criticOptimizer().expAvgSq()) &&
                          (!a.twin() || (take("critic2", a.critic2().flat()) && take("critic2_target", a.critic2Target().flat()) &&
                                         take("adam.critic2.m", a.critic2Optimizer().expAvg()) &&
                                         take("adam.critic2.v", a.critic2Optimizer().expAvgSq())));
        auto takeVec = [&](const std::string& key, std::vector<float>& into) {
            if (!readFlat(ar, key, int64_t(into.size()), v, why)) return false;
            std::memcpy(into.data(), v.data_ptr<float>(), sizeof(float) * into.size());
            return true;
        };
        const bool buf = nets && takeVec("buffer.obs", t.buffer_->obs()) && takeVec("buffer.act", t.buffer_->act()) &&
                         takeVec("buffer.rew", t.buffer_->rew()) && takeVec("buffer.next", t.buffer_->next()) &&
                         takeVec("buffer.not_done", t.buffer_->notDone());
        torch::Tensor policy = torch::empty_like(a.actor().flat());
        if (!buf || !take("policy", policy)) {
            error = path + ": damaged checkpoint: " + why;
            return false;
        }
        try {
            torch::Tensor rng;
            ar.read("torch_rng", rng);
            at::Generator gen = at::detail::getDefaultCPUGenerator();
            std::lock_guard<std::mutex> lock(gen.mutex());
            gen.set_state(rng);
        } catch (const std::exception&) {
            error = path + ": damaged checkpoint: its random generator state cannot be restored";
            return false;
        }
        const auto& b = meta["buffer"];
        const int size = b.value("size", -1), head = b.value("head", -1);
        if (size < 0 || size > t.buffer_->capacity() || head < 0 || head >= t.buffer_->capacity() ||
            !rngFromJson(meta["sampler_rng"], t.samplerRng_) || !rngFromJson(meta["explore_rng"], t.exploreRng_)) {
            error = path + ": damaged checkpoint: its counters are out of range";
            return false;
        }
        t.buffer_->restore(size, head, b.value("added", int64_t(size)));
        a.setUpdates(meta.value("updates", int64_t(0)));
        const auto steps = meta.value("adam_steps", std::vector<int64_t>{0, 0, 0});
        a.actorOptimizer().setSteps(steps.size() > 0 ? steps[0] : 0);
        a.criticOptimizer().setSteps(steps.size() > 1 ? steps[1] : 0);
        if (a.twin()) a.critic2Optimizer().setSteps(steps.size() > 2 ? steps[2] : 0);
        t.episode_ = meta.value("episode", 0);
        t.totalSteps_ = meta.value("total_steps", int64_t(0));
        t.bestEvalSuccess_ = meta.value("best_eval_success", -1.0);
        const double bs = meta.value("best_eval_steps", -1.0);
        t.bestEvalSteps_ = bs < 0 ? 1e300 : bs;
        t.bestEpisode_ = meta.value("best_episode", -1);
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
    torch::serialize::InputArchive ar;
    nlohmann::json meta;
    if (!openArchiveBytes(bytes, path, ar, meta, error)) return std::nullopt;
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
    p.episodes = meta.value("episode", 0);
    p.bestEvalSuccess = meta.value("best_eval_success", -1.0);
    p.meta = meta;
    if (p.observationSize <= 0 || p.observationSize > 100000) {
        error = path + ": damaged checkpoint: observation size " + std::to_string(p.observationSize);
        return std::nullopt;
    }
    p.actor = Mlp(p.observationSize, 2, p.config.hiddenLayers, p.config.hiddenUnits, true);
    torch::Tensor v;
    if (!readFlat(ar, "policy", p.actor.flat().numel(), v, why)) {
        error = path + ": damaged checkpoint: " + why;
        return std::nullopt;
    }
    p.actor.flat().copy_(v);
    if (!torch::isfinite(p.actor.flat()).all().item<bool>()) {
        error = path + ": damaged checkpoint: the policy's weights are not finite";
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
    auto p = loadPolicyFile(path, error);
    if (!p) return nullptr;
    if (!policyFits(*p, env, error)) {
        error = path + ": " + error;
        return nullptr;
    }
    return std::make_unique<ActorPolicy>(p->actor, env.scenario().uav.maxStep, p->config.algorithm == Algorithm::Td3 ? "td3" : "ddpg");
}
}  // namespace seeker
