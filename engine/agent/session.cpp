#include "agent/session.h"

#include <cstdlib>
#include <filesystem>

#include "agent/checkpoint.h"
#include "agent/generalist.h"
#include "agent/trainer.h"

#include <torch/version.h>

namespace seeker {

TrainingSession::TrainingSession(const Scenario& scenario, const TrainConfig& cfg, const std::string& checkpointPath, Store* store)
    : trainer_(std::make_unique<Trainer>(scenario, cfg, checkpointPath, store)) {}
TrainingSession::~TrainingSession() = default;
bool TrainingSession::resume(const std::string& checkpoint, std::string& error) { return trainer_->resume(checkpoint, error); }
TrainOutcome TrainingSession::run(const TrainHooks& hooks) { return trainer_->run(hooks); }
int TrainingSession::episodesDone() const { return trainer_->episodesDone(); }
void TrainingSession::setEpisodes(int episodes) { trainer_->setEpisodes(episodes); }

std::string torchVersion() { return TORCH_VERSION; }

TrainOutcome trainGeneralist(const GeneralistConfig& cfg, const std::string& out, const std::string& checkpoint, bool resume,
                             const std::string& command, const std::function<void(const GeneralistProgress&)>& progress,
                             const std::function<bool()>& cancel, std::string& error) {
    GeneralistHooks hooks;
    hooks.progress = progress;
    hooks.cancel = cancel;
    return trainGeneralist(cfg, out, checkpoint, resume, command, hooks, error);
}

TrainOutcome trainGeneralist(const GeneralistConfig& cfg, const std::string& out, const std::string& checkpoint, bool resume,
                             const std::string& command, const GeneralistHooks& hooks, std::string& error) {
    GeneralistTrainer t(cfg, out, checkpoint, command);
    if (resume && !t.resume(error)) {
        TrainOutcome o;
        o.status = TrainStatus::Failed;
        o.message = error;
        return o;
    }
    return t.run(hooks);
}

std::string defaultGeneralistCheckpoint(const std::string& policy) {
    const char* home = std::getenv("HOME");
    const std::string dir = std::string(home && *home ? home : "/tmp") + "/.cache/seeker-train";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    return dir + "/" + std::filesystem::path(policy).stem().string() + ".gckpt";
}

bool readGeneralistInfo(const std::string& path, GeneralistInfo& info, std::string& error) {
    GeneralistFileHeader h;
    if (!readGeneralistHeader(path, h, error)) return false;
    info.kind = h.kind;
    info.observation = h.observation;
    info.programVersion = h.programVersion;
    info.command = h.command;
    info.steps = h.steps;
    info.updates = h.updates;
    info.episodes = h.episodes;
    info.validationFoundAll = h.validationFoundAll;
    info.validationMedianSteps = h.validationMedianSteps;
    info.config = h.config;
    return true;
}

bool readPolicyInfo(const std::string& path, PolicyInfo& info, std::string& error) {
    auto p = loadPolicyFile(path, error);
    if (!p) return false;
    info.scenarioName = p->scenarioName;
    info.scenarioHash = p->scenarioHash;
    info.observationSignature = p->observationSignature;
    info.programVersion = p->programVersion;
    info.episodes = p->episodes;
    info.bestEvalSuccess = p->bestEvalSuccess;
    info.config = p->config;
    return true;
}

}  // namespace seeker
