// The per-map trainer's checkpoint (agent/checkpoint.h's format): every float array and counter
// of a Trainer written to one file and read back into it.
#include <cstring>
#include <mutex>

#include "agent/checkpoint.h"
#include "agent/trainer.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "scenario_io/scenario_io.h"
#include "seeker_version.h"

namespace seeker {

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
        std::vector<FloatArray> out = {tensor("actor", a.actor().flat()),
                                       tensor("actor_target", a.actorTarget().flat()),
                                       tensor("critic", a.critic().flat()),
                                       tensor("critic_target", a.criticTarget().flat()),
                                       tensor("adam.actor.m", a.actorOptimizer().expAvg()),
                                       tensor("adam.actor.v", a.actorOptimizer().expAvgSq()),
                                       tensor("adam.critic.m", a.criticOptimizer().expAvg()),
                                       tensor("adam.critic.v", a.criticOptimizer().expAvgSq())};
        if (a.twin())
            out.insert(out.end(),
                       {tensor("critic2", a.critic2().flat()), tensor("critic2_target", a.critic2Target().flat()),
                        tensor("adam.critic2.m", a.critic2Optimizer().expAvg()), tensor("adam.critic2.v", a.critic2Optimizer().expAvgSq())});
        out.insert(out.end(), {tensor("policy", policy), vector("buffer.obs", t.buffer_->obs()), vector("buffer.act", t.buffer_->act()),
                               vector("buffer.rew", t.buffer_->rew()), vector("buffer.next", t.buffer_->next()),
                               vector("buffer.not_done", t.buffer_->notDone())});
        return out;
    }

    static Status write(Trainer& t, const std::string& path) {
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
        return writeFileAtomic(path, bytes).at(path);
    }

    // Whether the file continues this trainer's run: the same observation, map, seed and networks.
    static Status compatible(const Trainer& t, const nlohmann::json& meta, const std::string& path) {
        std::string why;
        TrainConfig cfg;
        if (!configFromMeta(meta, cfg, why)) return Status::failure(path + ": " + why, ErrorKind::Damaged);
        const std::string sig = meta.value("observation_signature", "");
        if (sig != t.env_->layout().signature()) {
            return Status::failure(
                path + ": trained with observation layout '" + sig + "', but this scenario's is '" + t.env_->layout().signature() + "'",
                ErrorKind::BadInput);
        }
        if (meta.value("scenario_hash", "") != scenarioHash(t.scenario_))
            return Status::failure(path + ": trained on scenario '" + meta.value("scenario_name", std::string("?")) +
                                       "', and a resumed run continues on its own map (this one is '" + t.scenario_.name +
                                       "', or an edited copy): train anew on it",
                                   ErrorKind::BadInput);
        if (cfg.seed != t.cfg_.seed) {
            return Status::failure(path + ": trained with seed " + std::to_string(cfg.seed) +
                                       ", and a resumed run keeps its seed (this one was given " + std::to_string(t.cfg_.seed) + ")",
                                   ErrorKind::BadInput);
        }
        if (cfg.algorithm != t.cfg_.algorithm || cfg.hiddenLayers != t.cfg_.hiddenLayers || cfg.hiddenUnits != t.cfg_.hiddenUnits ||
            cfg.bufferSize != t.cfg_.bufferSize) {
            return Status::failure(
                path + ": its networks or buffer (algorithm, hidden layers and units, buffer size) differ from this configuration's",
                ErrorKind::BadInput);
        }
        return {};
    }

    static Status read(Trainer& t, const std::string& path) {
        BlobFile file;
        std::string bytes;
        nlohmann::json meta;
        if (Status st = openCheckpoint(path, file, bytes, meta); !st) return st;
        if (Status st = compatible(t, meta, path); !st) return st;
        std::string why;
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
            return Status::failure(path + ": damaged checkpoint: " + why, ErrorKind::Damaged);
        }
        std::memcpy(rngState.data_ptr<uint8_t>(), view.data(), view.size());
        const auto& b = meta["buffer"];
        const int size = b.value("size", -1), head = b.value("head", -1);
        Rng sampler, explore;
        if (size < 0 || size > t.buffer_->capacity() || head < 0 || head >= t.buffer_->capacity() || !rngFromJson(meta["sampler_rng"], sampler) ||
            !rngFromJson(meta["explore_rng"], explore)) {
            return Status::failure(path + ": damaged checkpoint: its counters are out of range", ErrorKind::Damaged);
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
            return Status::failure(path + ": damaged checkpoint: its random generator state cannot be restored", ErrorKind::Damaged);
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
        return {};
    }
};

Status writeCheckpoint(Trainer& t, const std::string& path) { return CheckpointIo::write(t, path); }
Status readCheckpointInto(Trainer& t, const std::string& path) {
    try {
        return CheckpointIo::read(t, path);
    } catch (const nlohmann::json::exception& e) {
        return malformedHeader(path, e);
    }
}

}  // namespace seeker
