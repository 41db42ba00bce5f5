#pragma once
// Trajectory files ("format": "seeker-trajectories", version 1, or 2 for a team's episodes):
// everything a third party needs to recompute path length, visits and collisions from scratch.
// See docs/trajectories.md.
#include <functional>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/diagnostic.h"
#include "core/file_io.h"
#include "eval/evaluate.h"
#include "scenario/scenario.h"

namespace seeker {

constexpr const char* kTrajectoriesFormat = "seeker-trajectories";
constexpr int kTrajectoriesVersion = 2;                           // the newest read; a team of one's files are written as version 1
constexpr size_t kMaxTrajectoryFileBytes = 512u << 20;            // read whole; and one episode's line
constexpr size_t kMaxStreamedTrajectoryBytes = size_t(64) << 30;  // read episode by episode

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
    // Version 2, a team: every UAV's position per step ("team", [step][UAV], UAV 1's being `uav`)
    // and applied move per step taken ("team_actions").
    std::vector<std::vector<Vec2>> team;
    std::vector<std::vector<Action>> teamActions;
};

struct TrajectoryFile {
    Scenario scenario;
    std::vector<TrajectoryEpisode> episodes;
};

TrajectoryEpisode trajectoryFromEpisode(const std::string& planner, const EvaluatedEpisode& e);
nlohmann::ordered_json trajectoryEpisodeJson(const TrajectoryEpisode& e);
std::string trajectoriesToText(const Scenario& s, const std::vector<TrajectoryEpisode>& episodes);

// Seeker writes the header on the first line and one episode per line after it, so a file can be
// written and read back one episode at a time; any other layout of the same JSON reads whole.
class TrajectoryWriter {
public:
    // Checks the output (core/file_io.h) and writes the header; nothing replaces path before commit.
    Status open(const std::string& path, const Scenario& s);
    Status add(const TrajectoryEpisode& e);
    Status commit();
    size_t episodes() const { return count_; }

private:
    AtomicFile file_;
    size_t count_ = 0;
};

Loaded<TrajectoryFile> parseTrajectories(std::string_view text, const std::string& label);
Loaded<TrajectoryFile> loadTrajectoriesFile(const std::string& path);
// Reads a file episode by episode: onScenario once, then onEpisode for each (return false to
// stop early); the errors, if any, in the result (value empty: episodes go to the callbacks).
// Memory: one episode's line, for the files Seeker writes.
using TrajectoryScenarioSink = std::function<void(const Scenario&)>;
using TrajectoryEpisodeSink = std::function<bool(size_t index, TrajectoryEpisode&& e)>;
Loaded<bool> streamTrajectoriesFile(const std::string& path, const TrajectoryScenarioSink& onScenario, const TrajectoryEpisodeSink& onEpisode);
// The same over any stream, for text in Seeker's own layout only (false value and an error otherwise).
Loaded<bool> streamTrajectories(std::istream& in, const std::string& label, const TrajectoryScenarioSink& onScenario,
                                const TrajectoryEpisodeSink& onEpisode);

}  // namespace seeker
