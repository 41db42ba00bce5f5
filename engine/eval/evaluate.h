#pragma once
// Evaluation over N episodes with shared seeds (episode k uses seed + k), so every planner
// faces the same target trajectories; the paper's metrics per episode and aggregated.
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "env/rollout.h"

namespace seeker {

struct Stat {
    double mean = 0, stddev = 0, min = 0, max = 0;
    int n = 0;
};
Stat summarize(const std::vector<double>& values);

// Per-episode metrics: one enum value each with its name in the JSON and the database
// (kMetricNames, as MuJoCo's mjtTimer / mjTIMERSTRING), one typed field each.
enum class Metric : int {
    SuccessRate,     // % of targets visited
    EpisodeSuccess,  // 1 if all were visited
    PathLength,      // flown until the last visit (or T)
    Steps,           // until the last visit (or T)
    ObstacleHits,
    HitPercentSteps,  // % of steps with a hit (of UAV-steps, for a team)
    DecisionMsPerStep,
    PlanningMs,
    DistanceTotal,
    StepsTotal,
    Return,
    FirstSightingStep,  // the first step any target was sensed; -1 when none was
    DiscountedScore,    // the mean over targets of 1 - t_found / T (0 when not found), SCALE.md
    Lost,               // 1 when a return to launch was required and the UAV did not make it
    EnduranceMargin,    // endurance left at the end (infinity without one)
    SeparationHits,     // a team: steps at which two UAVs came closer than their separation (pairs counted)
    Count
};
constexpr int kMetricCount = int(Metric::Count);
extern const char* const kMetricNames[kMetricCount];
const char* metricName(Metric m);
// SCALE.md's time-discounted score of one episode: the mean over targets of 1 - t_found / T.
double discountedScore(const std::vector<int>& visitSteps, int horizon);

struct EpisodeMetrics {
    double successRate = 0;
    double episodeSuccess = 0;
    double pathLength = 0;
    double steps = 0;
    double obstacleHits = 0;
    double hitPercentSteps = 0;
    double decisionMsPerStep = 0;
    double planningMs = 0;
    double distanceTotal = 0;
    double stepsTotal = 0;
    double returnSum = 0;
    double firstSightingStep = -1;
    double discountedScore = 0;
    double lost = 0;
    double enduranceMargin = std::numeric_limits<double>::infinity();
    double separationHits = 0;
    // Not a number: the step each target was visited at (-1: never), for POS(t) curves; empty in
    // rows stored before it existed. Stored as "visit_steps".
    std::vector<int> visitSteps;
    double& operator[](Metric m);
    double operator[](Metric m) const { return const_cast<EpisodeMetrics&>(*this)[m]; }
    static EpisodeMetrics from(const EpisodeOutcome& o);
    nlohmann::ordered_json json() const;
    // A stored row's metrics (numbers, or "nan", "inf", "-inf" as the store writes non-finite
    // ones): false with the first problem when one of the five the summaries need (success_rate,
    // episode_success, path_length, steps, obstacle_hits) is missing or not a number; the others
    // keep their defaults when absent (rows written before they existed).
    static bool fromJson(const nlohmann::json& j, EpisodeMetrics& out, std::string& why);
};

// The aggregates over an evaluation's episodes: one typed field per metric.
struct EvalSummary {
    Stat successRate;         // % of targets visited
    Stat episodeSuccessRate;  // % of episodes with every target visited
    Stat pathLength;          // flown until the last visit (or T)
    Stat steps;               // until the last visit (or T)
    Stat obstacleHits;        // per episode
    Stat hitPercentSteps;     // % of steps with a hit (of UAV-steps, for a team)
    Stat decisionMsPerStep;
    Stat planningMs;  // per episode
    // Each metric with the name it has in JSON and the database.
    template <class F> void forEach(F&& f) const {
        f("success_rate", successRate);
        f("episode_success_rate", episodeSuccessRate);
        f("path_length", pathLength);
        f("steps", steps);
        f("obstacle_hits_per_episode", obstacleHits);
        f("hit_percent_steps", hitPercentSteps);
        f("decision_ms_per_step", decisionMsPerStep);
        f("planning_ms_per_episode", planningMs);
    }
};

struct EvaluatedEpisode;
// Handed each episode as it ends, its trace recorded (e.g. to stream it to a file); false stops
// the evaluation (the result is then marked cancelled).
using EpisodeSink = std::function<bool(const std::string& planner, const EvaluatedEpisode& e)>;

struct EvalConfig {
    int episodes = 20;
    uint64_t seed = 1;
    bool keepTraces = false;                 // keep every episode's trace in the result (memory grows with them)
    int tracesKept = 0;                      // without keepTraces: the traces of the first this many episodes,
    size_t tracesKeptMaxSteps = size_t(-1);  // of at most this many steps
    EpisodeSink onEpisode;                   // traces go here one episode at a time, whether kept or not
};

struct EvaluatedEpisode {
    EpisodeOutcome outcome;
    EpisodeMetrics metrics;
    EpisodeTrace trace;  // filled when keepTraces
};

struct EvalResult {
    std::string planner;
    uint64_t seed = 1;
    bool cancelled = false;
    std::vector<EvaluatedEpisode> episodes;
    double wallSeconds = 0;

    EvalSummary summary() const;
    nlohmann::ordered_json json() const;
};

using CancelPredicate = std::function<bool()>;
using EvalProgress = std::function<void(int done, int total)>;

EvalResult evaluate(Environment& env, Policy& policy, const EvalConfig& cfg, const CancelPredicate& cancel = {}, const EvalProgress& progress = {});
// The same for a team's planner on a team mission (runTeamEpisode per seed).
EvalResult evaluate(Environment& env, TeamPolicy& team, const EvalConfig& cfg, const CancelPredicate& cancel = {}, const EvalProgress& progress = {});

// Every decision's wall time (act() alone, in ms, sorted) over episodes seeded firstSeed..
// firstSeed + episodes - 1, and the planning time per episode (planners that plan ahead): what
// the benchmarks (bench/) report of a planner's speed.
struct DecisionTimes {
    std::vector<double> ms;
    double planningMsPerEpisode = 0;
    double quantile(double q) const;  // 0 when there was no decision
    double mean() const;              // 0 when there was no decision
};
DecisionTimes timeDecisions(Environment& env, Policy& policy, int episodes, uint64_t firstSeed = 1);

// The planners available by name (plannerNames()); nullptr for an unknown name.
std::unique_ptr<Policy> makePlanner(const std::string& name, const Environment& env);
// Every name makePlanner knows, and the same as one line for messages ("oracle, dijkstra, ...").
const std::vector<std::string>& plannerNames();
std::string plannerNameList();

}  // namespace seeker
