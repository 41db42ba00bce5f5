#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "oracle/dijkstra_planner.h"
#include "eval/benchmark.h"
#include "eval/compare.h"
#include "eval/evaluate.h"
#include "eval/record.h"
#include "eval/stored_run.h"
#include "store/store.h"
#include "eval/trajectories.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

// One still target near (40, 10); the UAV starts at (27, 10).
Scenario stillTarget() {
    Scenario s;
    s.targets.count = 1;
    s.targets.prior.min = Vec2(39.9, 9.9);
    s.targets.prior.max = Vec2(40.1, 10.1);
    s.targets.motion.maxSpeed = 1e-9;
    return s;
}

}  // namespace

TEST(Metrics, HandComputedEpisode) {
    Environment env(stillTarget());
    // Two moves of 5 east: (32, 10) is 8 from the target, (37, 10) about 3: visited at step 2.
    ScriptedPolicy p({{5.0, 0.0}, {5.0, 0.0}, {5.0, 0.0}});
    const EpisodeOutcome o = runEpisode(env, p, 1);
    const EpisodeMetrics m = EpisodeMetrics::from(o);
    EXPECT_EQ(o.steps, 2);
    EXPECT_DOUBLE_EQ(m.successRate, 100.0);
    EXPECT_DOUBLE_EQ(m.episodeSuccess, 1.0);
    EXPECT_DOUBLE_EQ(m.steps, 2.0);
    EXPECT_NEAR(m.pathLength, 10.0, 1e-12);
    EXPECT_DOUBLE_EQ(m.obstacleHits, 0.0);
    EXPECT_DOUBLE_EQ(m.hitPercentSteps, 0.0);
}

TEST(Metrics, HitsAndFailureUseTheWholeEpisode) {
    Scenario s = stillTarget();
    s.obstacles.push_back(CircleObstacle{Vec2(31, 10), 1.0});
    s.episode.maxSteps = 4;
    Environment env(s);
    // East into the circle every step: stopped at x = 29.7, a hit each step, never visiting.
    ScriptedPolicy p({{5.0, 0.0}, {5.0, 0.0}, {5.0, 0.0}, {5.0, 0.0}});
    const EpisodeOutcome o = runEpisode(env, p, 1);
    const EpisodeMetrics m = EpisodeMetrics::from(o);
    EXPECT_EQ(o.obstacleHits, 4);
    EXPECT_DOUBLE_EQ(m.hitPercentSteps, 100.0);
    EXPECT_DOUBLE_EQ(m.successRate, 0.0);
    EXPECT_DOUBLE_EQ(m.steps, 4.0);                      // T, since not every target was visited
    EXPECT_NEAR(m.pathLength, 31 - 1 - 0.3 - 27, 1e-5);  // the flown distance, all of it
}

TEST(Metrics, SummaryStatistics) {
    const Stat s = summarize({1, 2, 3, 4});
    EXPECT_DOUBLE_EQ(s.mean, 2.5);
    EXPECT_NEAR(s.stddev, std::sqrt(5.0 / 3.0), 1e-12);
    EXPECT_EQ(s.min, 1);
    EXPECT_EQ(s.max, 4);
    EXPECT_EQ(summarize({}).n, 0);
}

TEST(Evaluate, SharedSeedsGiveSameTargetsToEveryPlanner) {
    Environment env(loadShipped("env2.json"));
    auto a = makePlanner("dijkstra", env);
    auto b = makePlanner("random", env);
    EvalConfig cfg;
    cfg.episodes = 4;
    cfg.seed = 11;
    cfg.keepTraces = true;
    const EvalResult ra = evaluate(env, *a, cfg), rb = evaluate(env, *b, cfg);
    ASSERT_EQ(ra.episodes.size(), 4u);
    for (size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(ra.episodes[k].outcome.seed, 11 + k);
        EXPECT_EQ(ra.episodes[k].trace.targets[0], rb.episodes[k].trace.targets[0]);
    }
    const auto s = ra.summary();
    EXPECT_DOUBLE_EQ(s.successRate.mean, 100.0);
    EXPECT_DOUBLE_EQ(s.obstacleHits.mean, 0.0);
    const auto j = ra.json();
    for (const char* k : {"success_rate", "episode_success_rate", "path_length", "steps", "obstacle_hits_per_episode"})
        EXPECT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j["episodes"].size(), 4u);
}

TEST(Evaluate, EveryPlannerNameMakesAPlanner) {
    Environment env(loadShipped("search2.json"));
    for (const std::string& n : plannerNames()) EXPECT_TRUE(makePlanner(n, env)) << n;
    EXPECT_FALSE(makePlanner("psychic", env));
    EXPECT_NE(plannerNameList().find("oracle, dijkstra"), std::string::npos);
}

TEST(Evaluate, CancelStopsBetweenEpisodes) {
    Environment env(loadShipped("env1.json"));
    auto p = makePlanner("dijkstra", env);
    EvalConfig cfg;
    cfg.episodes = 20;
    int calls = 0;
    const EvalResult r = evaluate(env, *p, cfg, [&] { return ++calls > 3; });
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.episodes.size(), 3u);
}

TEST(Evaluate, DecisionTimesSummarizeEveryDecision) {
    DecisionTimes none;
    EXPECT_EQ(none.quantile(0.5), 0.0);
    EXPECT_EQ(none.mean(), 0.0);
    DecisionTimes d;
    d.ms = {1.0, 2.0, 3.0, 10.0};  // sorted, as timeDecisions leaves them
    EXPECT_DOUBLE_EQ(d.mean(), 4.0);
    EXPECT_DOUBLE_EQ(d.quantile(0.0), 1.0);
    EXPECT_DOUBLE_EQ(d.quantile(0.5), 3.0);
    EXPECT_DOUBLE_EQ(d.quantile(1.0), 10.0);
    // One time per decision of every episode, as many as the episodes' steps.
    Environment env(loadShipped("search2.json"));
    auto p = makePlanner("belief-greedy", env);
    EvalConfig cfg;
    cfg.episodes = 3;
    const EvalResult r = evaluate(env, *p, cfg);
    double steps = 0;
    for (const auto& e : r.episodes) steps += e.outcome.steps;
    const DecisionTimes t = timeDecisions(env, *p, 3);
    EXPECT_EQ(double(t.ms.size()), steps);
    EXPECT_TRUE(std::is_sorted(t.ms.begin(), t.ms.end()));
    EXPECT_GE(t.ms.front(), 0.0);
    EXPECT_GE(t.mean(), t.ms.front());
    EXPECT_LE(t.mean(), t.ms.back());
}

// A reader of the file alone (JSON and the model's formulas, no engine code) gets our numbers.
TEST(Trajectories, RoundTripAndIndependentRecomputation) {
    const Scenario s = loadShipped("env3.json");
    Environment env(s);
    std::vector<TrajectoryEpisode> eps;
    for (const char* name : {"oracle", "dijkstra", "dijkstra-exact", "lawnmower", "expanding-square", "belief-greedy", "random"}) {
        auto p = makePlanner(name, env);
        EvalConfig cfg;
        cfg.episodes = 3;
        cfg.keepTraces = true;
        for (const auto& e : evaluate(env, *p, cfg).episodes) eps.push_back(trajectoryFromEpisode(name, e));
    }
    const std::string text = trajectoriesToText(s, eps);
    auto back = parseTrajectories(text, "t.json");
    ASSERT_TRUE(back.ok()) << back.errors.front().str();
    EXPECT_EQ(back.value->scenario, s);
    ASSERT_EQ(back.value->episodes.size(), eps.size());
    for (size_t k = 0; k < eps.size(); ++k) {
        EXPECT_EQ(back.value->episodes[k].uav, eps[k].uav);
        EXPECT_EQ(back.value->episodes[k].targets, eps[k].targets);
    }

    const nlohmann::json j = nlohmann::json::parse(text);
    const auto& sc = j["scenario"];
    const double k = sc["sensing"]["k"], d0 = sc["sensing"]["d0"], r = sc["sensing"]["fo_radius"], dmin = sc["sensing"]["d_min"];
    const double X = sc["world"]["width"], Y = sc["world"]["height"];
    for (const auto& e : j["episodes"]) {
        const auto& uav = e["uav"];
        const auto& tg = e["targets"];
        const size_t h = tg[0].size();
        std::vector<int> visited(h, -1);
        for (size_t t = 0; t < uav.size(); ++t)
            for (size_t i = 0; i < h; ++i) {
                const double dx = double(tg[t][i][0]) - double(uav[t][0]), dy = double(tg[t][i][1]) - double(uav[t][1]);
                const double d = std::sqrt(dx * dx + dy * dy);
                const double D = d <= r ? k / std::pow(std::max(d, d0), 4) : 0.0;
                if (visited[i] < 0 && D >= dmin) visited[i] = int(t);
            }
        int last = 0;
        bool all = true;
        for (size_t i = 0; i < h; ++i) {
            EXPECT_EQ(e["visited_step"][i].is_null() ? -1 : e["visited_step"][i].get<int>(), visited[i]);
            all = all && visited[i] >= 0;
            last = std::max(last, visited[i]);
        }
        const int until = all ? last : int(uav.size()) - 1;
        double path = 0;
        int hits = 0;
        for (int t = 0; t < until; ++t) {
            const double dx = double(uav[t + 1][0]) - double(uav[t][0]), dy = double(uav[t + 1][1]) - double(uav[t][1]);
            path += std::sqrt(dx * dx + dy * dy);
        }
        for (size_t t = 0; t + 1 < uav.size(); ++t) {
            // A hit: the move came up short of the requested length without reaching an edge.
            const double dx = double(uav[t + 1][0]) - double(uav[t][0]), dy = double(uav[t + 1][1]) - double(uav[t][1]);
            const double flown = std::sqrt(dx * dx + dy * dy), asked = e["actions"][t][0];
            const double x = uav[t + 1][0], y = uav[t + 1][1];
            const bool atEdge = x <= 1e-9 || y <= 1e-9 || x >= X - 1e-9 || y >= Y - 1e-9;
            if (flown < asked - 1e-7 && !atEdge) ++hits;
        }
        EXPECT_NEAR(path, double(e["metrics"]["path_length"]), 1e-6);
        EXPECT_EQ(double(until), double(e["metrics"]["steps"]));
        EXPECT_EQ(hits, e["obstacle_hits"].get<int>());
        EXPECT_EQ(double(hits), double(e["metrics"]["obstacle_hits"]));
    }
}

TEST(Trajectories, DamagedFilesAreRefusedWithAPlace) {
    auto r = parseTrajectories(R"({"format": "seeker-trajectories", "version": 3})", "t.json");
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.errors[0].str().find("newer"), std::string::npos);
    auto r2 = parseTrajectories(R"({"format": "seeker-trajectories", "version": 1, "scenario": {"format": "seeker-scenario", "version": 1},
        "episodes": [{"planner": "x", "seed": 1, "uav": [[1, 2], [3]], "targets": [], "visited_step": []}]})",
                                "t.json");
    ASSERT_FALSE(r2.ok());
    EXPECT_NE(r2.errors[0].str().find("episodes[0].uav[1]: must be a point"), std::string::npos) << r2.errors[0].str();
    auto r3 = parseTrajectories("{\"format\": \"seeker-trajectories\", \"version\": 1, \"episodes\": [", "cut.json");
    ASSERT_FALSE(r3.ok());
}

TEST(DijkstraIntercept, MatchesBruteForceOverEveryCell) {
    for (const char* name : {"env1.json", "env4.json", "env3-targets-5.json"}) {
        Environment env(loadShipped(name));
        DijkstraPlanner planner(env);
        const OccupancyGrid& g = planner.grid();
        GridSearch search;
        for (uint64_t seed = 1; seed <= 5; ++seed) {
            env.reset(seed);
            TargetOracle oracle(env);
            Rng rng(seed);
            for (int trial = 0; trial < 4; ++trial) {
                const int src = g.nearestFree(Vec2(rng.uniform(0, 55), rng.uniform(0, 55)));
                const Vec2 from = g.center(src);
                const int fromStep = int(rng.below(30));
                std::vector<double> field;
                search.distances(g, src, field);
                for (size_t i = 0; i < oracle.count(); ++i) {
                    const Intercept ic = planner.earliestIntercept(oracle, i, fromStep, from, field);
                    // Brute force: every step, every free cell, no pruning.
                    int bruteStep = -1;
                    double brutePath = 0;
                    const double range = env.detector().visitDistance() - DijkstraConfig{}.rangeSlack;
                    for (int t = fromStep + 1; t <= oracle.horizon() && bruteStep < 0; ++t) {
                        double best = INFINITY;
                        for (int c = 0; c < int(g.size()); ++c)
                            if (!g.blocked(c) && (g.center(c) - oracle.position(i, t)).norm() <= range) best = std::min(best, field[size_t(c)]);
                        if (best <= env.scenario().uav.maxStep * (t - fromStep)) {
                            bruteStep = t;
                            brutePath = best;
                        }
                    }
                    ASSERT_EQ(ic.step, bruteStep) << name << " seed " << seed << " target " << i;
                    if (bruteStep >= 0) EXPECT_NEAR(ic.pathLength, brutePath, 1e-9);
                }
            }
        }
    }
}

TEST(DijkstraIntercept, FlownLegsReachTheTargetByThePlannedStep) {
    Environment env(loadShipped("env4.json"));
    DijkstraPlanner p(env);
    GridSearch search;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
        env.reset(seed);
        TargetOracle oracle(env);
        std::vector<double> field;
        search.distances(p.grid(), p.sourceCell(env.uav()), field);
        int planned = INT32_MAX;
        for (size_t i = 0; i < oracle.count(); ++i) {
            const Intercept ic = p.earliestIntercept(oracle, i, 0, env.uav(), field);
            if (ic.step >= 0) planned = std::min(planned, ic.step);
        }
        const EpisodeOutcome o = runEpisode(env, p, seed);
        const int firstVisit = *std::min_element(o.visitedStep.begin(), o.visitedStep.end());
        EXPECT_LE(firstVisit, planned) << "seed " << seed;
    }
}

TEST(DijkstraOrder, ExactOrderIsNeverSlowerThanGreedyOnAverage) {
    Environment env(loadShipped("env3-targets-5.json"));
    DijkstraConfig exact;
    exact.exactOrder = true;
    DijkstraPlanner greedy(env), best(env, exact);
    double g = 0, b = 0;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
        const EpisodeOutcome og = runEpisode(env, greedy, seed), ob = runEpisode(env, best, seed);
        EXPECT_EQ(ob.visited, ob.targets);
        EXPECT_EQ(ob.obstacleHits, 0);
        g += og.stepsToLastVisit;
        b += ob.stepsToLastVisit;
    }
    EXPECT_LE(b, g);
}

// Trajectories go to disk one episode at a time and come back the same way (issue 16).
TEST(Trajectories, StreamedEpisodeByEpisode) {
    const Scenario s = loadShipped("env2.json");
    Environment env(s);
    auto p = makePlanner("random", env);
    TempDir d;
    const std::string path = d.path + "/t.json";
    TrajectoryWriter w;
    Status err;
    ASSERT_TRUE((err = w.open(path, s))) << err;
    EvalConfig cfg;
    cfg.episodes = 5;
    std::vector<TrajectoryEpisode> written;
    cfg.onEpisode = [&](const std::string& planner, const EvaluatedEpisode& e) {
        written.push_back(trajectoryFromEpisode(planner, e));
        return bool(err = w.add(written.back()));
    };
    const EvalResult r = evaluate(env, *p, cfg);
    ASSERT_TRUE((err = w.commit())) << err;
    ASSERT_EQ(r.episodes.size(), 5u);
    for (const auto& e : r.episodes) EXPECT_TRUE(e.trace.uav.empty()) << "a streamed trace stayed in memory";
    // Read back one episode at a time: the same episodes as a whole read, and a stop stops.
    std::vector<TrajectoryEpisode> back;
    Scenario flown;
    auto st = streamTrajectoriesFile(
        path, [&](const Scenario& sc) { flown = sc; },
        [&](size_t, TrajectoryEpisode&& e) {
            back.push_back(std::move(e));
            return true;
        });
    ASSERT_TRUE(st.ok()) << st.errors.front().str();
    EXPECT_EQ(flown, s);
    ASSERT_EQ(back.size(), written.size());
    for (size_t k = 0; k < back.size(); ++k) EXPECT_EQ(back[k].uav, written[k].uav);
    auto whole = loadTrajectoriesFile(path);
    ASSERT_TRUE(whole.ok());
    EXPECT_EQ(whole.value->episodes.size(), 5u);
    size_t calls = 0;
    streamTrajectoriesFile(
        path, [](const Scenario&) {}, [&](size_t, TrajectoryEpisode&&) { return ++calls < 2; });
    EXPECT_EQ(calls, 2u);
    // A damaged episode is named with the file's own line (the header is line 1, episode k line k + 2).
    std::string text;
    {
        std::ifstream in(path);
        std::stringstream ss;
        ss << in.rdbuf();
        text = ss.str();
    }
    size_t line3 = 0;
    for (int n = 0; n < 3; ++n) line3 = text.find('\n', line3) + 1;
    const size_t at = text.find("\"visited_step\":[", line3);
    text.replace(at, 16, "\"visited_step\":[\"x\",");
    {
        std::ofstream out(d.path + "/bad.json");
        out << text;
    }
    auto bad = streamTrajectoriesFile(
        d.path + "/bad.json", [](const Scenario&) {}, [](size_t, TrajectoryEpisode&&) { return true; });
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.errors.front().line, 4) << bad.errors.front().str();
    EXPECT_NE(bad.errors.front().path.find("episodes[2].visited_step"), std::string::npos) << bad.errors.front().str();
    // The same JSON laid out otherwise (pretty-printed) is read whole.
    {
        std::ofstream out(d.path + "/pretty.json");
        out << nlohmann::json::parse(trajectoriesToText(s, written)).dump(2);
    }
    size_t pretty = 0;
    auto pr = streamTrajectoriesFile(
        d.path + "/pretty.json", [](const Scenario&) {}, [&](size_t, TrajectoryEpisode&&) { return ++pretty > 0; });
    ASSERT_TRUE(pr.ok()) << pr.errors.front().str();
    EXPECT_EQ(pretty, 5u);
    // Cut short: said so.
    {
        std::ofstream out(d.path + "/cut.json");
        out << text.substr(0, line3);
    }
    auto cut = streamTrajectoriesFile(
        d.path + "/cut.json", [](const Scenario&) {}, [](size_t, TrajectoryEpisode&&) { return true; });
    ASSERT_FALSE(cut.ok());
    EXPECT_NE(cut.errors.front().message.find("cut short"), std::string::npos) << cut.errors.front().str();
}

// The best planner is the best searcher by found-all, then steps; where no searcher found every
// target on any seed they all tie at 0 % and none is marked (the table once starred random).
TEST(Benchmark, NoBestWhereEverySearcherTiesAtZero) {
    Scenario s = test::loadShipped("search1.json");
    s.episode.maxSteps = 1;  // too short for anyone to find all three
    Environment env(s);
    auto random = makePlanner("random", env), lawn = makePlanner("lawnmower", env);
    EvalConfig cfg;
    cfg.episodes = 3;
    BenchmarkTable t = runBenchmark(s, env, {random.get(), lawn.get()}, cfg);
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[0].foundAllPercent, 0.0);
    EXPECT_EQ(t.rows[1].foundAllPercent, 0.0);
    EXPECT_EQ(t.best, -1);
    Scenario full = test::loadShipped("search1.json");
    Environment env2(full);
    auto greedy = makePlanner("belief-greedy", env2), random2 = makePlanner("random", env2);
    BenchmarkTable u = runBenchmark(full, env2, {random2.get(), greedy.get()}, cfg);
    ASSERT_GT(u.rows[1].foundAllPercent, 0.0);
    EXPECT_EQ(u.best, 1);
}

namespace {
void expectSameRow(const PlannerSummary& a, const PlannerSummary& b) {
    SCOPED_TRACE(a.planner);
    EXPECT_EQ(a.planner, b.planner);
    EXPECT_EQ(a.episodes, b.episodes);
    EXPECT_EQ(a.foundAllPercent, b.foundAllPercent);
    EXPECT_EQ(a.successPercent, b.successPercent);
    EXPECT_EQ(a.medianSteps, b.medianSteps);
    EXPECT_EQ(a.p90Steps, b.p90Steps);
    EXPECT_EQ(a.meanPath, b.meanPath);
    EXPECT_EQ(a.hitsPerEpisode, b.hitsPerEpisode);
    EXPECT_TRUE(a.firstSightingMedian == b.firstSightingMedian || (std::isnan(a.firstSightingMedian) && std::isnan(b.firstSightingMedian)));
    EXPECT_TRUE(a.medianRatioToOracle == b.medianRatioToOracle || (std::isnan(a.medianRatioToOracle) && std::isnan(b.medianRatioToOracle)));
    EXPECT_DOUBLE_EQ(a.decisionMsPerStep, b.decisionMsPerStep);
    EXPECT_EQ(a.stepsToAll, b.stepsToAll);
}
}  // namespace

// The live benchmark's rows and verdict, and those of the same run read back from the store
// (what the report shows), are the same figures: one summary for both (eval/stored_run.h).
TEST(Benchmark, StoredRunGivesTheLiveRowsAndVerdict) {
    Scenario s = test::loadShipped("search2.json");
    Environment env(s);
    auto lawn = makePlanner("lawnmower", env), greedy = makePlanner("belief-greedy", env), oracle = makePlanner("oracle", env),
         square = makePlanner("expanding-square", env);
    EvalConfig cfg;
    cfg.episodes = 12;  // the median and the 90th percentile both between order statistics (5.5, 9.9)
    cfg.seed = 7;
    const BenchmarkTable live = runBenchmark(s, env, {greedy.get(), lawn.get(), oracle.get(), square.get()}, cfg);
    TempDir d;
    Status err;
    auto store = Store::open(d.path + "/s.db", Store::Mode::ReadWrite, err);
    ASSERT_TRUE(store) << err;
    int64_t runId = 0;
    ASSERT_TRUE((err = recordEvaluation(*store, s, RunKind::Benchmark, cfg.seed, "{}", live.results, runId))) << err;
    const auto stored = loadStoredEvaluation(*store, runId, err);
    ASSERT_TRUE(stored) << err;
    EXPECT_EQ(stored->unreadable, 0);
    const BenchmarkTable back = stored->table();
    ASSERT_EQ(back.rows.size(), live.rows.size());
    for (size_t k = 0; k < live.rows.size(); ++k) expectSameRow(live.rows[k], back.rows[k]);
    EXPECT_EQ(back.best, live.best);
    ASSERT_GE(live.best, 0);
    EXPECT_EQ(judge(live.rows[0], live.rows[1]).sentence, judge(back.rows[0], back.rows[1]).sentence);
    EXPECT_FALSE(std::isnan(back.rows[0].medianRatioToOracle));  // the oracle's per-seed steps came back too
    // The medians interpolate between order statistics, as the live table always did.
    std::vector<double> steps;
    for (const auto& e : live.results[0].episodes) steps.push_back(e.metrics.steps);
    std::sort(steps.begin(), steps.end());
    EXPECT_DOUBLE_EQ(back.rows[0].p90Steps, steps[9] + 0.9 * (steps[10] - steps[9]));
    EXPECT_DOUBLE_EQ(back.rows[0].medianSteps, 0.5 * (steps[5] + steps[6]));
}

TEST(Metrics, StoredJsonReadsBackAndNamesWhatIsWrong) {
    EpisodeMetrics m;
    m.successRate = 50;
    m.steps = 12;
    m.firstSightingStep = 3;
    m.returnSum = std::nan("");
    EpisodeMetrics back;
    std::string why;
    auto j = nlohmann::json::parse(m.json().dump());
    j["return"] = "nan";  // as the store writes a non-finite value
    ASSERT_TRUE(EpisodeMetrics::fromJson(j, back, why)) << why;
    EXPECT_EQ(back.successRate, 50);
    EXPECT_EQ(back.steps, 12);
    EXPECT_EQ(back.firstSightingStep, 3);
    EXPECT_TRUE(std::isnan(back.returnSum));
    for (int k = 0; k < kMetricCount; ++k) EXPECT_TRUE(j.contains(kMetricNames[k])) << k;
    j.erase("first_sighting_step");  // a row written before it existed
    ASSERT_TRUE(EpisodeMetrics::fromJson(j, back, why));
    EXPECT_EQ(back.firstSightingStep, -1);
    j.erase("steps");
    EXPECT_FALSE(EpisodeMetrics::fromJson(j, back, why));
    EXPECT_EQ(why, "the metric steps is missing");
    j["steps"] = "twelve";
    EXPECT_FALSE(EpisodeMetrics::fromJson(j, back, why));
    EXPECT_EQ(why, "the metric steps is not a number");
    EXPECT_FALSE(EpisodeMetrics::fromJson(nlohmann::json::array(), back, why));
}
