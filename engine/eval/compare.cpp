#include "eval/compare.h"

#include <cmath>
#include <cstdio>

#include "eval/statistics.h"
#include "scenario_io/scenario_io.h"

namespace seeker {

namespace {
std::string fmt(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}
}  // namespace

Verdict judge(const PlannerSummary& a, const PlannerSummary& b) {
    Verdict v;
    const bool ab = betterPlanner(a, b), ba = betterPlanner(b, a);
    if (!ab && !ba) {
        v.sentence = "Neither did better: " + a.planner + " and " + b.planner + " found all targets in " + fmt(a.foundAllPercent, 0) +
                     " % of episodes, with the same median steps, hits and path.";
        return v;
    }
    v.better = ab ? 0 : 1;
    const PlannerSummary& w = ab ? a : b;
    const PlannerSummary& l = ab ? b : a;
    std::string why;
    if (w.foundAllPercent != l.foundAllPercent)
        why = "it found all targets in " + fmt(w.foundAllPercent, 0) + " % of episodes against " + fmt(l.foundAllPercent, 0) + " %";
    else if (w.medianSteps != l.medianSteps)
        why = "as often (" + fmt(w.foundAllPercent, 0) + " % of episodes) and faster: median " + fmt(w.medianSteps, 1) + " steps against " +
              fmt(l.medianSteps, 1);
    else if (w.p90Steps != l.p90Steps)
        why = "the same found-all rate and median steps, and fewer slow episodes: 90th percentile " + fmt(w.p90Steps, 1) + " steps against " +
              fmt(l.p90Steps, 1);
    else if (w.hitsPerEpisode != l.hitsPerEpisode)
        why = "equal on found-all and steps, with fewer obstacle hits: " + fmt(w.hitsPerEpisode, 2) + " per episode against " +
              fmt(l.hitsPerEpisode, 2);
    else
        why = "equal on found-all, steps and hits, with a shorter path: " + fmt(w.meanPath, 1) + " against " + fmt(l.meanPath, 1);
    v.sentence = w.planner + " did better than " + l.planner + ": " + why + ".";
    return v;
}

std::optional<PaperRow> paperRowFor(const Scenario& s) {
    auto row = paperRowNamed(s.name);
    if (!row || scenarioHash(s) != row->hash) return std::nullopt;
    return row;
}

namespace {
// The clause from the paired differences in steps (a minus b), seed by seed.
std::string seedNoiseText(const std::string& a, const std::string& b, const std::vector<double>& d) {
    const size_t n = d.size();
    if (n < 2) return {};
    const SeedStatistics st = seedStatistics(d);
    char buf[256];
    const bool beyond = st.meanCi.lo > 0 || st.meanCi.hi < 0;
    std::snprintf(buf, sizeof buf, " Per seed, %s takes %+.1f steps to the last visit against %s (95 %% interval %+.1f to %+.1f over %zu seeds): %s.",
                  a.c_str(), st.mean, b.c_str(), st.meanCi.lo, st.meanCi.hi, n,
                  beyond ? "beyond seed noise" : "within seed noise, not a difference these seeds can tell");
    return buf;
}
}  // namespace

std::string seedNoiseClause(const EvalResult& a, const EvalResult& b) {
    // Paired by seed: the same target trajectories for both.
    std::vector<double> d;
    for (size_t k = 0; k < std::min(a.episodes.size(), b.episodes.size()); ++k)
        d.push_back(double(a.episodes[k].outcome.stepsToLastVisit - b.episodes[k].outcome.stepsToLastVisit));
    return seedNoiseText(a.planner, b.planner, d);
}

std::string seedNoiseClause(const std::string& a, const std::vector<EpisodeMetrics>& ea, const std::string& b,
                            const std::vector<EpisodeMetrics>& eb) {
    std::vector<double> d;
    for (size_t k = 0; k < std::min(ea.size(), eb.size()); ++k) d.push_back(ea[k].steps - eb[k].steps);
    return seedNoiseText(a, b, d);
}

Comparison compareOnSameSeeds(const Scenario& s, Environment& env, Policy& first, Policy& second, const EvalConfig& cfg,
                              const CancelPredicate& cancel, const EvalProgress& progress) {
    Comparison c;
    c.scenario = s.name;
    auto half = [&](int base) {
        return [&progress, base, &cfg](int done, int) {
            if (progress) progress(base + done, 2 * cfg.episodes);
        };
    };
    c.first = evaluate(env, first, cfg, cancel, half(0));
    c.second = evaluate(env, second, cfg, cancel, half(cfg.episodes));
    const size_t n = std::min(c.first.episodes.size(), c.second.episodes.size());
    c.first.episodes.resize(n);
    c.second.episodes.resize(n);
    c.firstSummary = summarizePlanner(c.first);
    c.secondSummary = summarizePlanner(c.second);
    if (c.second.planner == "dijkstra") c.paper = paperRowFor(s);
    c.verdict = judge(c.firstSummary, c.secondSummary);
    c.verdict.sentence += seedNoiseClause(c.first, c.second);
    return c;
}

}  // namespace seeker
