#include "geo/flown_episode.h"

#include <cmath>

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

double waypointAltitude(const FlownEpisode& e, size_t k, double fallback) {
    return k < e.altitude.size() && std::isfinite(e.altitude[k]) ? e.altitude[k] : fallback;
}

double legSpeed(const FlownEpisode& e, size_t k, double fallback) { return k < e.speed.size() && std::isfinite(e.speed[k]) ? e.speed[k] : fallback; }

namespace {

// After an edit: per-waypoint values kept in step with the path, the simulated hits dropped
// (their steps are no longer the plan's legs; the checks test every leg), the distance the plan's.
void edited(FlownEpisode& e) {
    ++e.edits;
    e.hitSteps.clear();
    e.flown = 0.0;
    for (size_t k = 1; k < e.path.size(); ++k) e.flown += (e.path[k] - e.path[k - 1]).norm();
}

void sized(FlownEpisode& e) {
    e.altitude.resize(e.path.size(), std::nan(""));
    e.speed.resize(e.path.size(), std::nan(""));
}

}  // namespace

bool moveWaypoint(FlownEpisode& e, size_t k, const Vec2& to) {
    if (k == 0 || k >= e.path.size() || !std::isfinite(to.x()) || !std::isfinite(to.y())) return false;
    e.path[k] = to;
    edited(e);
    return true;
}

bool insertWaypoint(FlownEpisode& e, size_t k, const Vec2& at) {
    if (k == 0 || k > e.path.size() || !std::isfinite(at.x()) || !std::isfinite(at.y())) return false;
    sized(e);
    e.path.insert(e.path.begin() + std::ptrdiff_t(k), at);
    // The new waypoint flies as the leg it splits: that leg's altitude and speed.
    const size_t from = k < e.altitude.size() ? k : k - 1;
    e.altitude.insert(e.altitude.begin() + std::ptrdiff_t(k), e.altitude[from]);
    e.speed.insert(e.speed.begin() + std::ptrdiff_t(k), e.speed[from]);
    edited(e);
    return true;
}

bool deleteWaypoint(FlownEpisode& e, size_t k) {
    if (k == 0 || k >= e.path.size() || e.path.size() <= 2) return false;
    sized(e);
    e.path.erase(e.path.begin() + std::ptrdiff_t(k));
    e.altitude.erase(e.altitude.begin() + std::ptrdiff_t(k));
    e.speed.erase(e.speed.begin() + std::ptrdiff_t(k));
    edited(e);
    return true;
}

bool setWaypointLeg(FlownEpisode& e, size_t k, double altitude, double speed) {
    if (k >= e.path.size()) return false;
    sized(e);
    e.altitude[k] = altitude;
    e.speed[k] = speed;
    ++e.edits;
    return true;
}

}  // namespace seeker
