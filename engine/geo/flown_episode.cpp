#include "geo/flown_episode.h"

namespace seeker {

FlownEpisode flyEpisode(Environment& env, Policy& policy, uint64_t seed) {
    EpisodeTrace trace;
    const EpisodeOutcome o = runEpisode(env, policy, seed, &trace);
    return {policy.name(), seed, std::move(trace.uav), o.targets, o.visited, o.obstacleHits, o.distance, o.lost, std::move(trace.hitSteps)};
}

}  // namespace seeker
