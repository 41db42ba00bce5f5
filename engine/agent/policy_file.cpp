#include "agent/policy_file.h"

#include <algorithm>

#include "agent/trainer.h"
#include "core/file_io.h"
#include "planners/belief_lookahead.h"
#include "planners/endurance_guard.h"

namespace seeker {

std::unique_ptr<PolicyFile> readPolicyFile(const std::string& path, Status& error) {
    InputFile in;
    if (error = in.open(path, std::max(kMaxCheckpointBytes, kMaxGeneralistFileBytes)).at(path); !error) return nullptr;
    std::string bytes;
    if (error = in.readAt(0, 8, bytes).at(path); !error) return nullptr;
    auto out = std::make_unique<PolicyFile>();
    if (hasGeneralistMagic(bytes)) {
        if (in.size() > kMaxGeneralistFileBytes)
            return error =
                       Status::failure(path + ": larger than a generalist file can be (" + std::to_string(kMaxGeneralistFileBytes >> 20) + " MiB)",
                                       ErrorKind::BadInput),
                   nullptr;
        if (error = in.readAt(0, size_t(in.size()), bytes).at(path); !error) return nullptr;
        out->kind = PolicyFileKind::Generalist;
        out->generalist = GeneralistFile::parse(std::move(bytes), error);
        if (!out->generalist) return error = error.at(path), nullptr;
        return out;
    }
    // Neither kind (a LibTorch archive is named by the checkpoint's reader).
    if (bytes.compare(0, 8, kCheckpointMagic) != 0 && bytes.compare(0, 4, kTorchArchiveMagic) != 0)
        return error = Status::failure(path + ": not a Seeker policy file (neither a per-map checkpoint nor a generalist file)", ErrorKind::BadInput),
               nullptr;
    // A per-map checkpoint: only its header and the policy are read (not the replay buffer).
    out->perMap = loadPolicyFile(in, path, error);  // its messages name the path
    if (!out->perMap) return nullptr;
    return out;
}

std::unique_ptr<Policy> makePolicy(const PolicyFile& file, const std::string& path, const Environment& env, Status& error, int uav) {
    if (file.kind == PolicyFileKind::Generalist) {
        auto g = makeGeneralistPolicy(*file.generalist, env, error, uav);
        if (!g) error = error.at(path);
        return withEndurance(std::move(g), env, uav);
    }
    if (env.teamSize() > 1)
        return error = Status::failure(path + ": a policy for one map flies one UAV; a team flies a generalist file", ErrorKind::BadInput), nullptr;
    const LoadedPolicy& p = *file.perMap;
    if (error = policyFits(p, env).at(path); !error) return nullptr;
    return withEndurance(std::make_unique<ActorPolicy>(p.actor, env.scenario().uav.maxStep, p.config.algorithm == Algorithm::Td3 ? "td3" : "ddpg"),
                         env);
}

std::unique_ptr<Policy> makeGuidedSearch(const PolicyFile& file, const std::string& path, const Environment& env, Status& error, int uav) {
    if (file.kind != PolicyFileKind::Generalist)
        return error = Status::failure(path + ": a policy for one map cannot guide the search; give a generalist file", ErrorKind::BadInput), nullptr;
    auto prior = makeGeneralistPolicy(*file.generalist, env, error, uav, ActorFlight::raw());  // its heading alone
    if (!prior) return error = error.at(path), nullptr;
    auto search = std::make_unique<BeliefLookaheadPlanner>(UavKnowledge(env, uav), BeliefLookaheadPlanner::Config{}, std::move(prior));
    return withEndurance(std::move(search), env, uav);
}

}  // namespace seeker
