#pragma once
// Trajectory files ("format": "seeker-trajectories", "version": 1): everything a third party
// needs to recompute path length, visits and collisions from scratch. See docs/trajectories.md.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/diagnostic.h"
#include "eval/evaluate.h"
#include "scenario/scenario.h"

namespace seeker {

constexpr const char* kTrajectoriesFormat = "seeker-trajectories";
constexpr int kTrajectoriesVersion = 1;
constexpr size_t kMaxTrajectoryFileBytes = 512u << 20;

struct TrajectoryEpisode {
    std::string planner;
    uint64_t seed = 0;
    std::vector<Vec2> uav;                   // one point per step, start included
    std::vector<std::vector<Vec2>> targets;  // [step][target]
    std::vector<int> visitedStep;            // -1 for never
    std::vector<Action> actions;             // [step-1], as applied
    std::vector<int> hitSteps;
    int obstacleHits = 0;
    nlohmann::json metrics;
};

struct TrajectoryFile {
    Scenario scenario;
    std::vector<TrajectoryEpisode> episodes;
};

TrajectoryEpisode trajectoryFromEpisode(const std::string& planner, const EvaluatedEpisode& e);
nlohmann::ordered_json trajectoryEpisodeJson(const TrajectoryEpisode& e);
std::string trajectoriesToText(const Scenario& s, const std::vector<TrajectoryEpisode>& episodes);

Loaded<TrajectoryFile> parseTrajectories(std::string_view text, const std::string& label);
Loaded<TrajectoryFile> loadTrajectoriesFile(const std::string& path);

}  // namespace seeker
