#pragma once
// The agent's face for programs that should not compile LibTorch's headers (the CLI, the
// GUI): a training session and trained policies behind opaque pointers.
#include <functional>
#include <memory>
#include <string>

#include "agent/generalist_config.h"
#include "agent/train_config.h"
#include "agent/train_types.h"
#include "core/error.h"
#include "eval/planner_choice.h"
#include "env/rollout.h"

namespace seeker {

class Store;
class Trainer;

class TrainingSession {
public:
    TrainingSession(const Scenario& scenario, const TrainConfig& cfg, const std::string& checkpointPath, Store* store = nullptr);
    ~TrainingSession();
    TrainingSession(const TrainingSession&) = delete;
    TrainingSession& operator=(const TrainingSession&) = delete;

    // The failure's kind: the file's (not-found, ...), damaged, unsupported, or bad-input when the
    // checkpoint is of another layout, seed or network.
    Status resume(const std::string& checkpoint);
    TrainOutcome run(const TrainHooks& hooks = {});
    int episodesDone() const;
    void setEpisodes(int episodes);

private:
    std::unique_ptr<Trainer> trainer_;
};

// What a checkpoint says about itself (without loading its networks).
struct PolicyInfo {
    std::string scenarioName, scenarioHash, observationSignature, programVersion;
    int episodes = 0;
    double bestEvalSuccess = -1;
    TrainConfig config;
};
Status readPolicyInfo(const std::string& path, PolicyInfo& info);

// The generalist (docs/agent.md): trains to out (the best validated policy) with its checkpoint
// beside; resume continues from the checkpoint. progress after every 1000 steps and evaluation.
// Every failure (a checkpoint that cannot be resumed included) is the outcome's Failed status
// with its message.
TrainOutcome trainGeneralist(const GeneralistConfig& cfg, const std::string& out, const std::string& checkpoint, bool resume,
                             const std::string& command, const std::function<void(const GeneralistProgress&)>& progress,
                             const std::function<bool()>& cancel);
TrainOutcome trainGeneralist(const GeneralistConfig& cfg, const std::string& out, const std::string& checkpoint, bool resume,
                             const std::string& command, const GeneralistHooks& hooks);
// Where a generalist's checkpoint goes by default: <policy's stem>.gckpt in
// userFolder(UserFolder::TrainingCache), $XDG_CACHE_HOME/seeker-train or ~/.cache/seeker-train
// (the folder made), outside any repository or shared folder.
std::string defaultGeneralistCheckpoint(const std::string& policy);
// What a generalist file says of itself (its header); a failure when path is not one (or is damaged).
Status readGeneralistInfo(const std::string& path, GeneralistFileHeader& info);

// "1.13.1": the LibTorch this build links.
std::string torchVersion();

// A Policy flying the trained actor of a checkpoint or generalist file; null, with the failure
// (agent/policy_file.h's kinds) in error, when it cannot be read or its layout does not fit env.
std::unique_ptr<Policy> makeTrainedPolicy(const std::string& path, const Environment& env, Status& error);

// The learned planners by name, beside the classical ones (eval/evaluate.h, makePlanner):
// "generalist" (a generalist file's policy alone) and "generalist-lookahead" (the look-ahead
// planner guided by it: the policy's heading adds root candidates and weighs the root tours,
// planners/belief_lookahead.h). policyFile empty: the shipped generalist.
const std::vector<std::string>& learnedPlannerNames();
bool isLearnedPlanner(const std::string& name);
// Whether a generalist file given beside these planners is flown: some of them is a learned
// planner (the CLI's --generalist, Python's generalist= and the desktop's setting are refused or
// left out otherwise).
bool fliesGeneralistFile(const std::vector<std::string>& planners);
// Null with the reason when the name is not a learned planner or its file cannot fly env.
std::unique_ptr<Policy> makeLearnedPlanner(const std::string& name, const Environment& env, const std::string& policyFile, Status& error,
                                           int uav = 0);
// The best measured planner for the mission's scale (eval/planner_choice.h) among those this
// installation can fly (the learned ones need the shipped generalist); nullopt with the reason.
std::optional<PlannerChoice> recommendedPlanner(const Scenario& s, Status& error);

// A classical planner or a learned one (flying generalistFile, empty: the shipped generalist);
// null with the reason.
std::unique_ptr<Policy> makeAnyPlanner(const std::string& name, const Environment& env, Status& error, const std::string& generalistFile = "");
// A team's planner of that name (planners/team_planners.h), the learned ones flown per UAV on
// each UAV's own observation; null with the reason in error. Perfect-knowledge planners fly one
// UAV: a team is measured against its lower bound (oracle/team_bound.h) instead.
std::unique_ptr<TeamPolicy> makeAnyTeamPlanner(const std::string& name, const Environment& env, Status& error,
                                               const std::string& generalistFile = "");
// The planners a team flies: lawnmower, expanding-square, belief-greedy, belief-lookahead,
// random, then the learned ones.
std::vector<std::string> teamPlannerNames();

}  // namespace seeker
