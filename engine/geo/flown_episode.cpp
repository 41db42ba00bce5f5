#include "geo/flown_episode.h"

namespace seeker {

FlownEpisode flyEpisode(Environment& env, Policy& policy, uint64_t seed) {
    EpisodeTrace trace;
    const EpisodeOutcome o = runEpisode(env, policy, seed, &trace);
    return {policy.name(), seed, std::move(trace.uav), o.targets, o.visited, o.obstacleHits, o.distance, o.lost, std::move(trace.hitSteps)};
}

std::vector<FlownEpisode> flyTeamEpisode(Environment& env, TeamPolicy& team, uint64_t seed) {
    EpisodeTrace trace;
    const EpisodeOutcome o = runTeamEpisode(env, team, seed, &trace);
    std::vector<FlownEpisode> out;
    for (int k = 0; k < env.teamSize(); ++k) {
        FlownEpisode e{team.name(), seed, {}, o.targets, o.visited, o.obstacleHits, o.uavDistance[size_t(k)], env.lost(k), trace.hitSteps};
        if (trace.team.empty())
            e.path = trace.uav;
        else
            for (const auto& at : trace.team) e.path.push_back(at[size_t(k)]);
        out.push_back(std::move(e));
    }
    return out;
}

}  // namespace seeker
