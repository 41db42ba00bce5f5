#include "agent/session.h"

#include <cstdlib>
#include <filesystem>

#include "agent/generalist_trainer.h"
#include "agent/policy_file.h"
#include "agent/trainer.h"
#include "core/install_paths.h"

#include <torch/version.h>

namespace seeker {

TrainingSession::TrainingSession(const Scenario& scenario, const TrainConfig& cfg, const std::string& checkpointPath, Store* store)
    : trainer_(std::make_unique<Trainer>(scenario, cfg, checkpointPath, store)) {}
TrainingSession::~TrainingSession() = default;
Status TrainingSession::resume(const std::string& checkpoint) { return trainer_->resume(checkpoint); }
TrainOutcome TrainingSession::run(const TrainHooks& hooks) { return trainer_->run(hooks); }
int TrainingSession::episodesDone() const { return trainer_->episodesDone(); }
void TrainingSession::setEpisodes(int episodes) { trainer_->setEpisodes(episodes); }

std::string torchVersion() { return TORCH_VERSION; }

TrainOutcome trainGeneralist(const GeneralistConfig& cfg, const std::string& out, const std::string& checkpoint, bool resume,
                             const std::string& command, const std::function<void(const GeneralistProgress&)>& progress,
                             const std::function<bool()>& cancel) {
    GeneralistHooks hooks;
    hooks.progress = progress;
    hooks.cancel = cancel;
    return trainGeneralist(cfg, out, checkpoint, resume, command, hooks);
}

TrainOutcome trainGeneralist(const GeneralistConfig& cfg, const std::string& out, const std::string& checkpoint, bool resume,
                             const std::string& command, const GeneralistHooks& hooks) {
    GeneralistTrainer t(cfg, out, checkpoint, command);
    if (Status st = resume ? t.resume() : Status{}; !st) {
        TrainOutcome o;
        o.status = TrainStatus::Failed;
        o.message = st.error;
        return o;
    }
    return t.run(hooks);
}

std::string defaultGeneralistCheckpoint(const std::string& policy) {
    const std::string dir = userFolder(UserFolder::TrainingCache);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return dir + "/" + std::filesystem::path(policy).stem().string() + ".gckpt";
}

Status readGeneralistInfo(const std::string& path, GeneralistFileHeader& info) {
    Status error;
    auto f = readPolicyFile(path, error);
    if (!f) return error;
    if (f->kind != PolicyFileKind::Generalist) return Status::failure(path + ": a per-map policy, not a generalist file", ErrorKind::BadInput);
    info = f->generalist->header();
    return {};
}

Status readPolicyInfo(const std::string& path, PolicyInfo& info) {
    Status error;
    auto f = readPolicyFile(path, error);
    if (!f) return error;
    if (f->kind != PolicyFileKind::PerMap) return Status::failure(path + ": the generalist, not a per-map policy", ErrorKind::BadInput);
    const LoadedPolicy& p = *f->perMap;
    info.scenarioName = p.scenarioName;
    info.scenarioHash = p.scenarioHash;
    info.observationSignature = p.observationSignature;
    info.programVersion = p.programVersion;
    info.episodes = p.episodes;
    info.bestEvalSuccess = p.bestEvalSuccess;
    info.config = p.config;
    return {};
}

std::unique_ptr<Policy> makeTrainedPolicy(const std::string& path, const Environment& env, Status& error) {
    auto f = readPolicyFile(path, error);
    return f ? makePolicy(*f, path, env, error) : nullptr;
}

}  // namespace seeker
