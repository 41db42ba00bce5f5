#include "eval/benchmark.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "oracle/team_bound.h"

namespace seeker {

namespace {
double quantile(std::vector<double> v, double q) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const double pos = q * double(v.size() - 1);
    const size_t lo = size_t(std::floor(pos)), hi = size_t(std::ceil(pos));
    return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
}
}  // namespace

bool isPerfectKnowledge(const std::string& p) { return p == "oracle" || p.rfind("dijkstra", 0) == 0; }

bool betterPlanner(const PlannerSummary& a, const PlannerSummary& b) {
    if (a.foundAllPercent != b.foundAllPercent) return a.foundAllPercent > b.foundAllPercent;
    if (a.medianSteps != b.medianSteps) return a.medianSteps < b.medianSteps;
    if (a.p90Steps != b.p90Steps) return a.p90Steps < b.p90Steps;
    if (a.hitsPerEpisode != b.hitsPerEpisode) return a.hitsPerEpisode < b.hitsPerEpisode;
    return a.meanPath < b.meanPath;
}

PlannerSummary summarizePlanner(const std::string& planner, const std::vector<EpisodeMetrics>& episodes, const PlannerSummary* oracle) {
    PlannerSummary s;
    s.planner = planner;
    s.episodes = int(episodes.size());
    if (episodes.empty()) return s;
    std::vector<double> steps, sightings, ratios;
    double found = 0, success = 0, path = 0, hits = 0, decisionMs = 0, decisions = 0, score = 0, lost = 0, apart = 0;
    for (size_t k = 0; k < episodes.size(); ++k) {
        const EpisodeMetrics& m = episodes[k];
        const bool all = m.episodeSuccess > 0.5;
        found += all ? 1 : 0;
        success += m.successRate;
        path += m.pathLength;
        hits += m.obstacleHits;
        decisionMs += m.decisionMsPerStep * m.stepsTotal;
        decisions += m.stepsTotal;
        score += m.discountedScore;
        lost += m.lost > 0.5 ? 1 : 0;
        apart += m.separationHits > 0 ? 0 : 1;
        steps.push_back(m.steps);
        s.stepsToAll.push_back(all ? int(m.steps) : -1);
        if (!m.visitSteps.empty()) s.visitSteps.push_back(m.visitSteps);
        if (m.firstSightingStep >= 0) sightings.push_back(m.firstSightingStep);
        if (oracle && k < oracle->stepsToAll.size() && oracle->stepsToAll[k] > 0) ratios.push_back(m.steps / double(oracle->stepsToAll[k]));
    }
    const double n = double(episodes.size());
    s.foundAllPercent = 100.0 * found / n;
    s.successPercent = success / n;
    s.medianSteps = quantile(steps, 0.5);
    s.p90Steps = quantile(steps, 0.9);
    s.meanPath = path / n;
    s.hitsPerEpisode = hits / n;
    s.firstSightingMedian = quantile(sightings, 0.5);
    if (!ratios.empty()) s.medianRatioToOracle = quantile(ratios, 0.5);
    s.decisionMsPerStep = decisions > 0 ? decisionMs / decisions : 0;
    s.discountedScore = score / n;
    s.lostPercent = 100.0 * lost / n;
    s.separationFreePercent = 100.0 * apart / n;
    return s;
}

namespace {
std::vector<EpisodeMetrics> metricsOf(const EvalResult& r) {
    std::vector<EpisodeMetrics> m;
    m.reserve(r.episodes.size());
    for (const auto& e : r.episodes) m.push_back(e.metrics);
    return m;
}
}  // namespace

PlannerSummary summarizePlanner(const EvalResult& r, const PlannerSummary* oracle) { return summarizePlanner(r.planner, metricsOf(r), oracle); }

void summarizeRows(const std::vector<std::pair<std::string, std::vector<EpisodeMetrics>>>& planners, std::vector<PlannerSummary>& rows, int& best) {
    rows.clear();
    best = -1;
    std::optional<PlannerSummary> oracle;
    for (const auto& [name, eps] : planners)
        if (name == "oracle") oracle = summarizePlanner(name, eps);
    for (const auto& [name, eps] : planners) rows.push_back(summarizePlanner(name, eps, oracle ? &*oracle : nullptr));
    for (size_t k = 0; k < rows.size(); ++k)
        if (!isPerfectKnowledge(rows[k].planner) && (best < 0 || betterPlanner(rows[k], rows[size_t(best)]))) best = int(k);
    // Where no searcher found every target on any seed they all tie at 0 %: none is the best.
    if (best >= 0 && !(rows[size_t(best)].foundAllPercent > 0)) best = -1;
}

nlohmann::ordered_json plannerSummaryJson(const PlannerSummary& r, bool best, bool team) {
    auto n = [](double v) { return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v); };
    nlohmann::ordered_json j = {{"planner", r.planner},
                                {"perfect_knowledge", isPerfectKnowledge(r.planner)},
                                {"best", best},
                                {"episodes", r.episodes},
                                {"found_all_percent", r.foundAllPercent},
                                {"success_percent", r.successPercent},
                                {"median_steps", r.medianSteps},
                                {"p90_steps", r.p90Steps},
                                {"mean_path", r.meanPath},
                                {"hits_per_episode", r.hitsPerEpisode},
                                {"first_sighting_median", n(r.firstSightingMedian)},
                                {"median_ratio_to_oracle", n(r.medianRatioToOracle)},
                                {"decision_ms_per_step", r.decisionMsPerStep},
                                {"discounted_score", r.discountedScore},
                                {"lost_percent", r.lostPercent}};
    if (!team) return j;
    j["separation_free_percent"] = r.separationFreePercent;
    j["speed_up"] = n(r.speedUp);
    j["median_ratio_to_bound"] = n(r.medianRatioToBound);
    return j;
}

void summarizeTable(BenchmarkTable& t) {
    std::vector<std::pair<std::string, std::vector<EpisodeMetrics>>> planners;
    for (const EvalResult& r : t.results) planners.emplace_back(r.planner, metricsOf(r));
    summarizeRows(planners, t.rows, t.best);
}

namespace {
template <class P> BenchmarkTable benchmarkOf(const Scenario& s, Environment& env, const std::vector<P*>& policies, const EvalConfig& cfg,
                                              const CancelPredicate& cancel, const BenchmarkProgress& progress) {
    BenchmarkTable t;
    t.scenario = s.name;
    t.seed = cfg.seed;
    t.episodes = cfg.episodes;
    t.maxSteps = s.episode.maxSteps;
    t.uavs = s.teamSize();
    for (P* p : policies) {
        const std::string name = p->name();
        t.results.push_back(evaluate(env, *p, cfg, cancel, [&](int done, int total) {
            if (progress) progress(name, done, total);
        }));
        t.wallSeconds += t.results.back().wallSeconds;
        if (t.results.back().cancelled) break;
    }
    summarizeTable(t);
    return t;
}
}  // namespace

BenchmarkTable runBenchmark(const Scenario& s, Environment& env, const std::vector<Policy*>& policies, const EvalConfig& cfg,
                            const CancelPredicate& cancel, const BenchmarkProgress& progress) {
    return benchmarkOf(s, env, policies, cfg, cancel, progress);
}

BenchmarkTable runTeamBenchmark(const Scenario& s, Environment& env, const std::vector<TeamPolicy*>& teams, const EvalConfig& cfg,
                                const CancelPredicate& cancel, const BenchmarkProgress& progress) {
    return benchmarkOf(s, env, teams, cfg, cancel, progress);
}

void addTeamBounds(BenchmarkTable& t, const Scenario& s, const CancelPredicate& cancel) {
    Environment env(s, MissionOptions{false});
    t.teamBound.clear();
    t.exactBounds = 0;
    for (int k = 0; k < t.episodes; ++k) {
        if (cancel && cancel()) break;
        env.reset(t.seed + uint64_t(k));
        const TeamBound b = teamLowerBound(env);
        t.teamBound.push_back(b.steps);
        t.exactBounds += b.exact ? 1 : 0;
    }
    for (size_t r = 0; r < t.rows.size() && r < t.results.size(); ++r) {
        std::vector<double> ratios;
        const auto& eps = t.results[r].episodes;
        for (size_t k = 0; k < eps.size() && k < t.teamBound.size(); ++k)
            if (eps[k].outcome.success && t.teamBound[k] > 0) ratios.push_back(eps[k].metrics.steps / double(t.teamBound[k]));
        t.rows[r].medianRatioToBound = quantile(ratios, 0.5);
    }
}

void addSpeedUps(BenchmarkTable& team, const BenchmarkTable& solo) {
    for (PlannerSummary& row : team.rows)
        for (const PlannerSummary& one : solo.rows)
            if (one.planner == row.planner && row.medianSteps > 0) row.speedUp = one.medianSteps / row.medianSteps;
}

std::vector<double> foundAllCurve(const PlannerSummary& s, int maxSteps) {
    std::vector<double> curve(size_t(maxSteps) + 1, 0.0);
    if (s.stepsToAll.empty()) return curve;
    for (int k : s.stepsToAll)
        if (k >= 0)
            for (int t = k; t <= maxSteps; ++t) curve[size_t(t)] += 1.0;
    for (double& v : curve) v = 100.0 * v / double(s.stepsToAll.size());
    return curve;
}

std::vector<double> posCurve(const PlannerSummary& s, int maxSteps) {
    if (s.visitSteps.empty()) return {};
    std::vector<double> curve(size_t(maxSteps) + 1, 0.0);
    for (const auto& episode : s.visitSteps) {
        if (episode.empty()) continue;
        const double share = 1.0 / double(episode.size());
        for (int k : episode)
            if (k >= 0 && k <= maxSteps) curve[size_t(k)] += share;
    }
    double sum = 0;
    for (double& v : curve) {
        sum += v;
        v = 100.0 * sum / double(s.visitSteps.size());
    }
    return curve;
}

}  // namespace seeker
