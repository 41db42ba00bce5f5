#include "agent/session.h"
#include "scenario/describe.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "agent/generalist_trainer.h"
#include "agent/policy_file.h"
#include "agent/trainer.h"
#include "core/install_paths.h"
#include "eval/evaluate.h"
#include "planners/team_planners.h"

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

const std::vector<std::string>& learnedPlannerNames() {
    static const std::vector<std::string> names{"generalist", "generalist-lookahead"};
    return names;
}

bool isLearnedPlanner(const std::string& name) {
    const auto& n = learnedPlannerNames();
    return std::find(n.begin(), n.end(), name) != n.end();
}

bool fliesGeneralistFile(const std::vector<std::string>& planners) { return std::any_of(planners.begin(), planners.end(), isLearnedPlanner); }

std::unique_ptr<Policy> makeLearnedPlanner(const std::string& name, const Environment& env, const std::string& policyFile, Status& error, int uav) {
    if (!isLearnedPlanner(name)) return error = Status::failure("'" + name + "' is not a learned planner", ErrorKind::BadInput), nullptr;
    const std::string path = policyFile.empty() ? shippedGeneralistPolicy() : policyFile;
    auto f = readPolicyFile(path, error);
    if (!f) return nullptr;
    if (name == "generalist" && f->kind != PolicyFileKind::Generalist)  // it would fly under the generalist's name
        return error = Status::failure(path + ": a policy for one map, not a generalist file; fly it as a trained policy", ErrorKind::BadInput),
               nullptr;
    if (name == "generalist") return makePolicy(*f, path, env, error, uav);
    return makeGuidedSearch(*f, path, env, error, uav);
}

std::optional<PlannerChoice> recommendedPlanner(const Scenario& s, Status& error) {
    const PlannerMeasurements* m = shippedPlannerMeasurements(&error);
    if (!m) return std::nullopt;
    const bool learned = std::filesystem::is_regular_file(shippedGeneralistPolicy());
    const auto& classical = plannerNames();
    auto c = choosePlanner(*m, s, [&](const std::string& name) {
        return isLearnedPlanner(name) ? learned : std::find(classical.begin(), classical.end(), name) != classical.end();
    });
    if (!c) error = Status::failure("no planner measured on " + missionScaleWords(missionScaleOf(s)) + " can fly here", ErrorKind::NotFound);
    return c;
}

std::unique_ptr<Policy> makeAnyPlanner(const std::string& name, const Environment& env, Status& error, const std::string& generalistFile) {
    // A planner for one UAV on a team mission would fly UAV 1 with the rest standing still.
    if (env.teamSize() > 1)
        return error = Status::failure(
                   oneUavRefusal(env.scenario(), "'" + name + "'", "a team planner flies it; seeker-cli export writes one plan per vehicle"),
                   ErrorKind::BadInput),
               nullptr;
    if (isLearnedPlanner(name)) return makeLearnedPlanner(name, env, generalistFile, error);
    auto p = makePlanner(name, env);
    if (!p) {
        std::string learned;
        for (const std::string& n : learnedPlannerNames()) learned += ", " + n;
        error = Status::failure("unknown planner '" + name + "' (available: " + plannerNameList() + learned + ")", ErrorKind::BadInput);
    }
    return p;
}

std::vector<std::string> teamPlannerNames() {
    std::vector<std::string> names{"lawnmower", "expanding-square", "belief-greedy", "belief-lookahead", "random"};
    for (const std::string& n : learnedPlannerNames()) names.push_back(n);
    return names;
}

std::unique_ptr<TeamPolicy> makeAnyTeamPlanner(const std::string& name, const Environment& env, Status& error, const std::string& generalistFile) {
    const auto& names = teamPlannerNames();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::string list;
        for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
        const bool perfect = name == "oracle" || name.rfind("dijkstra", 0) == 0;
        error = Status::failure("'" + name + "' " +
                                    (perfect ? "knows everything and flies one UAV; a team is measured against its lower bound instead"
                                             : "is not a planner a team flies") +
                                    " (a team flies " + list + ")",
                                ErrorKind::BadInput);
        return nullptr;
    }
    MemberFactory member;
    if (isLearnedPlanner(name)) member = [&](const Environment& e, int uav) { return makeLearnedPlanner(name, e, generalistFile, error, uav); };
    auto team = makeTeamPlanner(name, env, member);
    if (!team && error) error = Status::failure("'" + name + "' needs the belief, and this mission was built without it", ErrorKind::BadInput);
    return team;
}

}  // namespace seeker
