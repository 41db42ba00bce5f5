#include "agent/session.h"

#include "agent/checkpoint.h"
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
