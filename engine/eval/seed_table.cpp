#include "eval/seed_table.h"

#include <map>

#include <nlohmann/json.hpp>

#include "eval/stored_run.h"
#include "store/store.h"

namespace seeker {

namespace {

const std::string kPrefix = "sweep ";

std::string sweepOf(const std::string& origin) {
    if (origin.rfind(kPrefix, 0) != 0) return "";
    const size_t cell = origin.rfind(" cell ");
    return cell == std::string::npos ? "" : origin.substr(kPrefix.size(), cell - kPrefix.size());
}

// The training configuration of a cell, its seed left out: cells that differ only by seed match.
std::string configOf(const Store& store, const std::vector<RunRecord>& runs, const std::string& origin) {
    for (const auto& r : runs) {
        if (!r.is(RunKind::Train)) continue;
        const auto p = store.params(r.id);
        const auto it = p.find("origin");
        if (it == p.end() || it->second != origin) continue;
        auto j = nlohmann::json::parse(r.config, nullptr, false);
        if (j.is_object()) j.erase("seed");
        return j.dump();
    }
    return "";
}

}  // namespace

std::optional<StoredSeedTable> seedTableForRun(const Store& store, int64_t runId) {
    const auto params = store.params(runId);
    const auto origin = params.find("origin");
    if (origin == params.end()) return std::nullopt;
    const std::string sweep = sweepOf(origin->second);
    const auto me = store.run(runId);
    if (sweep.empty() || !me) return std::nullopt;
    const auto runs = store.runs();
    const std::string config = configOf(store, runs, origin->second);
    // Per planner, per run: the means over the run's episodes.
    std::map<std::string, std::vector<std::vector<double>>> byPlanner;  // planner -> [found-all, success, steps, path] per run
    std::vector<std::string> order;
    StoredSeedTable t;
    t.sweep = sweep;
    for (const auto& r : runs) {
        if (r.kind != me->kind || r.scenarioId != me->scenarioId) continue;
        const auto p = store.params(r.id);
        const auto o = p.find("origin");
        if (o == p.end() || sweepOf(o->second) != sweep || configOf(store, runs, o->second) != config) continue;
        ++t.seeds;
        Status err;
        const auto stored = loadStoredEvaluation(store, r.id, err);
        if (!stored) continue;
        for (const StoredPlanner& sp : stored->planners) {
            if (sp.episodes.empty()) continue;
            std::vector<double> m(4, 0.0);
            for (const EpisodeMetrics& e : sp.episodes) {
                m[0] += 100.0 * e.episodeSuccess;
                m[1] += e.successRate;
                m[2] += e.steps;
                m[3] += e.pathLength;
            }
            for (double& v : m) v /= double(sp.episodes.size());
            if (!byPlanner.count(sp.planner)) order.push_back(sp.planner);
            byPlanner[sp.planner].push_back(m);
        }
    }
    for (const auto& planner : order) {
        std::vector<double> cols[4];
        for (const auto& v : byPlanner[planner])
            for (int k = 0; k < 4; ++k) cols[k].push_back(v[size_t(k)]);
        t.rows.push_back({planner, seedStatistics(cols[0]), seedStatistics(cols[1]), seedStatistics(cols[2]), seedStatistics(cols[3])});
    }
    return t;
}

}  // namespace seeker
