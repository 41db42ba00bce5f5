#include "eval/evaluate.h"

#include "core/format.h"
#include "planners/search_planners.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "oracle/dijkstra_planner.h"
#include "oracle/time_optimal.h"
#include "planners/endurance_guard.h"

namespace seeker {

Stat summarize(const std::vector<double>& v) {
    Stat s;
    s.n = int(v.size());
    if (v.empty()) return s;
    double sum = 0;
    for (double x : v) sum += x;
    s.mean = sum / double(v.size());
    double sq = 0;
    for (double x : v) sq += (x - s.mean) * (x - s.mean);
    s.stddev = v.size() > 1 ? std::sqrt(sq / double(v.size() - 1)) : 0.0;  // sample spread
    s.min = *std::min_element(v.begin(), v.end());
    s.max = *std::max_element(v.begin(), v.end());
    return s;
}

const char* const kMetricNames[kMetricCount] = {
    "success_rate",     "episode_success", "path_length", "steps",  "obstacle_hits",       "hit_percent_steps", "decision_ms_per_step",
    "planning_ms",      "distance_total",  "steps_total", "return", "first_sighting_step", "discounted_score",  "lost",
    "endurance_margin", "separation_hits"};

const char* metricName(Metric m) { return kMetricNames[int(m)]; }

double discountedScore(const std::vector<int>& visitSteps, int horizon) {
    if (visitSteps.empty() || horizon <= 0) return 0.0;
    double sum = 0;
    for (int t : visitSteps)
        if (t >= 0) sum += std::max(0.0, 1.0 - double(t) / horizon);
    return sum / double(visitSteps.size());
}

double& EpisodeMetrics::operator[](Metric m) {
    switch (m) {
        case Metric::SuccessRate: return successRate;
        case Metric::EpisodeSuccess: return episodeSuccess;
        case Metric::PathLength: return pathLength;
        case Metric::Steps: return steps;
        case Metric::ObstacleHits: return obstacleHits;
        case Metric::HitPercentSteps: return hitPercentSteps;
        case Metric::DecisionMsPerStep: return decisionMsPerStep;
        case Metric::PlanningMs: return planningMs;
        case Metric::DistanceTotal: return distanceTotal;
        case Metric::StepsTotal: return stepsTotal;
        case Metric::Return: return returnSum;
        case Metric::FirstSightingStep: return firstSightingStep;
        case Metric::DiscountedScore: return discountedScore;
        case Metric::Lost: return lost;
        case Metric::SeparationHits: return separationHits;
        default: return enduranceMargin;
    }
}

EpisodeMetrics EpisodeMetrics::from(const EpisodeOutcome& o) {
    EpisodeMetrics m;
    m.successRate = o.targets > 0 ? 100.0 * o.visited / o.targets : 0.0;
    m.episodeSuccess = o.success ? 1.0 : 0.0;
    m.pathLength = o.pathToLastVisit;
    m.steps = o.stepsToLastVisit;
    m.obstacleHits = o.obstacleHits;
    m.hitPercentSteps = o.steps > 0 ? 100.0 * o.obstacleHits / (double(o.steps) * std::max(1, o.uavs)) : 0.0;  // of UAV-steps
    m.decisionMsPerStep = o.steps > 0 ? 1e3 * o.decisionSeconds / o.steps : 0.0;
    m.planningMs = 1e3 * o.planningSeconds;
    m.distanceTotal = o.distance;
    m.stepsTotal = o.steps;
    m.returnSum = o.returnSum;
    m.firstSightingStep = o.firstSightingStep;
    m.visitSteps = o.visitedStep;
    m.discountedScore = seeker::discountedScore(o.visitedStep, o.horizon);
    m.lost = o.lost ? 1.0 : 0.0;
    m.enduranceMargin = o.enduranceMargin;
    m.separationHits = o.separationHits;
    return m;
}

nlohmann::ordered_json EpisodeMetrics::json() const {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    // Non-finite values as the strings fromJson reads ("inf": no endurance), never JSON's null.
    for (int k = 0; k < kMetricCount; ++k) {
        const double v = (*this)[Metric(k)];
        if (std::isfinite(v))
            j[kMetricNames[k]] = v;
        else
            j[kMetricNames[k]] = nonFiniteWord(v);
    }
    j["visit_steps"] = visitSteps;
    return j;
}

bool EpisodeMetrics::fromJson(const nlohmann::json& j, EpisodeMetrics& out, std::string& why) {
    if (!j.is_object()) return why = "the metrics are not a JSON object", false;
    EpisodeMetrics m;
    for (int k = 0; k < kMetricCount; ++k) {
        const Metric metric = Metric(k);
        const bool needed = k <= int(Metric::ObstacleHits);
        const auto it = j.find(kMetricNames[k]);
        if (it == j.end()) {
            if (needed) return why = std::string("the metric ") + kMetricNames[k] + " is missing", false;
            continue;
        }
        if (it->is_number())
            m[metric] = it->get<double>();
        else if (it->is_string() && (*it == "nan" || *it == "inf" || *it == "-inf"))
            m[metric] = *it == "nan" ? std::nan("") : *it == "inf" ? HUGE_VAL : -HUGE_VAL;
        else
            return why = std::string("the metric ") + kMetricNames[k] + " is not a number", false;
    }
    if (const auto it = j.find("visit_steps"); it != j.end()) {
        if (!it->is_array()) return why = "the visit steps are not an array", false;
        for (const auto& v : *it) {
            if (!v.is_number_integer() || v.get<int64_t>() < -1 || v.get<int64_t>() > ScenarioLimits::maxSteps)
                return why = "a visit step is not an integer from -1 to " + std::to_string(ScenarioLimits::maxSteps), false;
            m.visitSteps.push_back(v.get<int>());
        }
    }
    out = m;
    return true;
}

EvalSummary EvalResult::summary() const {
    auto column = [&](auto get) {
        std::vector<double> v;
        v.reserve(episodes.size());
        for (const auto& e : episodes) v.push_back(get(e.metrics));
        return summarize(v);
    };
    EvalSummary s;
    s.successRate = column([](const EpisodeMetrics& m) { return m.successRate; });
    s.episodeSuccessRate = column([](const EpisodeMetrics& m) { return 100.0 * m.episodeSuccess; });
    s.pathLength = column([](const EpisodeMetrics& m) { return m.pathLength; });
    s.steps = column([](const EpisodeMetrics& m) { return m.steps; });
    s.obstacleHits = column([](const EpisodeMetrics& m) { return m.obstacleHits; });
    s.hitPercentSteps = column([](const EpisodeMetrics& m) { return m.hitPercentSteps; });
    s.decisionMsPerStep = column([](const EpisodeMetrics& m) { return m.decisionMsPerStep; });
    s.planningMs = column([](const EpisodeMetrics& m) { return m.planningMs; });
    return s;
}

nlohmann::ordered_json EvalResult::json() const {
    nlohmann::ordered_json j;
    j["planner"] = planner;
    j["seed"] = seed;
    j["episodes_run"] = episodes.size();
    j["cancelled"] = cancelled;
    const EvalSummary s = summary();
    j["success_rate"] = s.successRate.mean;
    j["episode_success_rate"] = s.episodeSuccessRate.mean;
    j["path_length"] = s.pathLength.mean;
    j["steps"] = s.steps.mean;
    j["obstacle_hits_per_episode"] = s.obstacleHits.mean;
    nlohmann::ordered_json spread;
    s.forEach([&](const char* k, const Stat& st) { spread[k] = {{"mean", st.mean}, {"std", st.stddev}, {"min", st.min}, {"max", st.max}}; });
    j["summary"] = spread;
    j["wall_seconds"] = wallSeconds;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (size_t k = 0; k < episodes.size(); ++k) {
        nlohmann::ordered_json r;
        r["episode"] = k;
        r["seed"] = episodes[k].outcome.seed;
        r["visited"] = episodes[k].outcome.visited;
        r["targets"] = episodes[k].outcome.targets;
        const nlohmann::ordered_json m = episodes[k].metrics.json();  // items() must not outlive it
        for (auto it = m.begin(); it != m.end(); ++it) r[it.key()] = *it;
        rows.push_back(r);
    }
    j["episodes"] = rows;
    return j;
}

namespace {
using FlyEpisode = std::function<EpisodeOutcome(uint64_t seed, EpisodeTrace* trace)>;

EvalResult evaluateWith(const std::string& planner, const FlyEpisode& fly, const EvalConfig& cfg, const CancelPredicate& cancel,
                        const EvalProgress& progress) {
    const auto t0 = std::chrono::steady_clock::now();
    EvalResult r;
    r.planner = planner;
    r.seed = cfg.seed;
    for (int k = 0; k < cfg.episodes; ++k) {
        if (cancel && cancel()) {
            r.cancelled = true;
            break;
        }
        EvaluatedEpisode e;
        const bool kept = cfg.keepTraces || k < cfg.tracesKept;
        const bool trace = kept || cfg.onEpisode;
        e.outcome = fly(cfg.seed + uint64_t(k), trace ? &e.trace : nullptr);
        e.metrics = EpisodeMetrics::from(e.outcome);
        if (cfg.onEpisode && !cfg.onEpisode(r.planner, e)) {
            r.cancelled = true;
            break;
        }
        if (!cfg.keepTraces && (!kept || e.trace.uav.size() > cfg.tracesKeptMaxSteps + 1)) e.trace = EpisodeTrace{};
        r.episodes.push_back(std::move(e));
        if (progress) progress(k + 1, cfg.episodes);
    }
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}
}  // namespace

EvalResult evaluate(Environment& env, Policy& policy, const EvalConfig& cfg, const CancelPredicate& cancel, const EvalProgress& progress) {
    return evaluateWith(
        policy.name(), [&](uint64_t seed, EpisodeTrace* trace) { return runEpisode(env, policy, seed, trace); }, cfg, cancel, progress);
}

EvalResult evaluate(Environment& env, TeamPolicy& team, const EvalConfig& cfg, const CancelPredicate& cancel, const EvalProgress& progress) {
    return evaluateWith(
        team.name(), [&](uint64_t seed, EpisodeTrace* trace) { return runTeamEpisode(env, team, seed, trace); }, cfg, cancel, progress);
}

double DecisionTimes::quantile(double q) const {
    return ms.empty() ? 0.0 : ms[std::min(ms.size() - 1, size_t(double(ms.size()) * std::clamp(q, 0.0, 1.0)))];
}

double DecisionTimes::mean() const {
    double sum = 0;
    for (const double v : ms) sum += v;
    return ms.empty() ? 0.0 : sum / double(ms.size());
}

DecisionTimes timeDecisions(Environment& env, Policy& policy, int episodes, uint64_t firstSeed) {
    using clock = std::chrono::steady_clock;
    DecisionTimes out;
    double planning = 0;
    for (int k = 0; k < episodes; ++k) {
        const uint64_t seed = firstSeed + uint64_t(k);
        env.reset(seed);
        policy.beginEpisode(seed);
        while (!env.done()) {
            const auto t0 = clock::now();
            const Action a = policy.act(env.observation());
            out.ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
            env.step(a);
        }
        planning += policy.planningSeconds() * 1e3;
    }
    std::sort(out.ms.begin(), out.ms.end());
    out.planningMsPerEpisode = episodes > 0 ? planning / episodes : 0.0;
    return out;
}

const std::vector<std::string>& plannerNames() {
    static const std::vector<std::string> names{"oracle",           "dijkstra",      "dijkstra-exact",   "lawnmower",
                                                "expanding-square", "belief-greedy", "belief-lookahead", "random"};
    return names;
}

std::string plannerNameList() {
    std::string out;
    for (const auto& n : plannerNames()) out += (out.empty() ? "" : ", ") + n;
    return out;
}

namespace {
std::unique_ptr<Policy> makeNamedPlanner(const std::string& name, const Environment& env) {
    if (name == "oracle") return std::make_unique<TimeOptimalPlanner>(env);
    if (name == "dijkstra") return std::make_unique<DijkstraPlanner>(env);
    if (name == "dijkstra-exact") {
        DijkstraConfig c;
        c.exactOrder = true;
        return std::make_unique<DijkstraPlanner>(env, c);
    }
    if (name == "random") return std::make_unique<RandomPolicy>(env.scenario().uav.maxStep);
    return makeSearchPlanner(name, env);
}
}  // namespace

// Every planner respects the endurance and the return to launch (SCALE.md).
std::unique_ptr<Policy> makePlanner(const std::string& name, const Environment& env) { return withEndurance(makeNamedPlanner(name, env), env); }

}  // namespace seeker
