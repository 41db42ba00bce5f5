#include "eval/stored_run.h"

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

namespace seeker {

const StoredPlanner* StoredEvaluation::find(const std::string& planner) const {
    for (const auto& p : planners)
        if (p.planner == planner) return &p;
    return nullptr;
}

BenchmarkTable StoredEvaluation::table() const {
    BenchmarkTable t;
    t.scenario = run.scenarioName;
    t.seed = uint64_t(run.seed);
    std::vector<std::pair<std::string, std::vector<EpisodeMetrics>>> rows;
    for (const auto& p : planners) {
        rows.emplace_back(p.planner, p.episodes);
        t.episodes = std::max(t.episodes, int(p.episodes.size()));
    }
    summarizeRows(rows, t.rows, t.best);
    return t;
}

std::optional<StoredEvaluation> loadStoredEvaluation(const Store& store, int64_t runId, Status& error) {
    error = {};
    auto run = store.run(runId, &error);
    if (!run) {
        if (error) error = Status::failure("there is no run " + std::to_string(runId), ErrorKind::NotFound);
        return std::nullopt;
    }
    StoredEvaluation out;
    out.run = *run;
    // The store lists episodes by planner and index; the planners' recorded order is that of
    // their first episode's row id.
    std::map<std::string, size_t> slot;
    std::map<std::string, int64_t> firstId;
    const auto rows = store.episodes(runId);
    for (const auto& e : rows) {
        auto it = firstId.find(e.planner);
        if (it == firstId.end() || e.id < it->second) firstId[e.planner] = e.id;
    }
    std::vector<std::pair<int64_t, std::string>> order;
    for (const auto& [planner, id] : firstId) order.emplace_back(id, planner);
    std::sort(order.begin(), order.end());
    for (const auto& [id, planner] : order) {
        slot[planner] = out.planners.size();
        out.planners.push_back({planner, {}, {}});
    }
    for (const auto& e : rows) {
        EpisodeMetrics m;
        std::string why;
        if (!EpisodeMetrics::fromJson(nlohmann::json::parse(e.metrics, nullptr, false), m, why)) {
            if (!out.unreadable++) out.firstProblem = "episode " + std::to_string(e.index) + " of " + e.planner + ": " + why;
            continue;
        }
        StoredPlanner& p = out.planners[slot[e.planner]];
        p.episodes.push_back(m);
        p.episodeIds.push_back(e.id);
    }
    return out;
}

}  // namespace seeker
