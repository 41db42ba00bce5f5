// Team search (SCALE.md, "Teams"): the "uavs" list in files, a team's step (simultaneous moves,
// shared sensing, UAV-UAV separation), the team planners and the team lower bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "eval/benchmark.h"
#include "eval/trajectories.h"
#include "oracle/team_bound.h"
#include "oracle/time_optimal.h"
#include "planners/search_planners.h"
#include "planners/team_planners.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

Scenario teamOf(Scenario s, int n) {
    s.otherUavs.assign(size_t(n - 1), s.uav);
    return s;
}

bool hasErrorAt(const std::vector<Diagnostic>& errs, const std::string& path) {
    for (const auto& d : errs)
        if (d.path == path) return true;
    return false;
}

std::string withTeam(const std::string& team) {
    return R"({"format": "seeker-scenario", "version": 2, "name": "t", "world": {"width": 40, "height": 40},
               "goal": {"type": "rect", "min": [30, 30], "max": [38, 38]},
               "targets": {"count": 2, "prior": {"type": "rect", "min": [20, 20], "max": [30, 30]}},
               )" +
           team + "}";
}

}  // namespace

TEST(TeamFile, AListOfUavsReadsBackAndATeamOfOneKeepsItsText) {
    auto one = loadShipped("search1.json");
    EXPECT_EQ(one.teamSize(), 1);
    EXPECT_EQ(scenarioToJson(one).count("uavs"), 0u);
    const Scenario team = teamOf(one, 3);
    const auto j = scenarioToJson(team);
    ASSERT_EQ(j.count("uav"), 0u);
    ASSERT_EQ(j["uavs"].size(), 3u);
    auto back = parseScenario(j.dump(), "team.json");
    ASSERT_TRUE(back.ok()) << back.errors.front().str();
    EXPECT_EQ(back.value->teamSize(), 3);
    EXPECT_EQ(scenarioHash(*back.value), scenarioHash(team));
    EXPECT_TRUE(validateScenario(*back.value).empty());
}

TEST(TeamFile, TheReaderAndValidatorSayWhatIsWrongAndWhere) {
    auto both = parseScenario(withTeam(R"("uav": {"start": [5, 5]}, "uavs": [{"start": [5, 5]}])"), "t.json");
    EXPECT_FALSE(both.ok());
    EXPECT_TRUE(hasErrorAt(both.errors, "uavs"));
    std::string nine = R"("uavs": [)";
    for (int k = 0; k < 9; ++k) nine += std::string(k ? ", " : "") + "{\"start\": [" + std::to_string(2 + 4 * k) + ", 3]}";
    auto many = parseScenario(withTeam(nine + "]"), "t.json");
    EXPECT_FALSE(many.ok());
    EXPECT_TRUE(hasErrorAt(many.errors, "uavs"));
    auto range = parseScenario(withTeam(R"("uavs": [{"start": [5, 5]}, {"start": [10, 5], "max_step": -1}])"), "t.json");
    EXPECT_FALSE(range.ok());
    EXPECT_TRUE(hasErrorAt(range.errors, "uavs[1].max_step"));
    auto close = parseScenario(withTeam(R"("uavs": [{"start": [5, 5]}, {"start": [5.5, 5]}])"), "t.json");
    EXPECT_FALSE(close.ok());
    EXPECT_TRUE(hasErrorAt(close.errors, "uavs[1].start"));
    auto apart = parseScenario(withTeam(R"("uavs": [{"start": [5, 5]}, {"start": [8, 5]}])"), "t.json");
    ASSERT_TRUE(apart.ok());
    EXPECT_TRUE(validateScenario(*apart.value).empty());
}

TEST(TeamEnvironment, UavsMoveAtOnceSenseTogetherAndCollideAsTwoHits) {
    EXPECT_NEAR(closestApproach({0, 0}, {4, 0}, {4, 0}, {0, 0}), 0.0, 1e-12);  // head on: they cross
    EXPECT_NEAR(closestApproach({0, 0}, {0, 0}, {3, 4}, {3, 4}), 5.0, 1e-12);
    Scenario s = loadShipped("search1.json");
    s.uav.startArea.reset();
    s.uav.start = Vec2(10, 10);
    s = teamOf(s, 2);
    s.otherUavs[0].start = Vec2(20, 10);
    ASSERT_TRUE(validateScenario(s).empty());
    Environment env(s);
    env.reset(3);
    ASSERT_EQ(env.teamSize(), 2);
    EXPECT_EQ(env.uav(1), Vec2(20, 10));
    // Toward each other, 6 apart after the first step; they cross in the second: a hit each.
    EXPECT_FALSE(env.step(std::vector<Action>{{2.0, 0.0}, {2.0, kPi}}).info.separationHit);
    EXPECT_EQ(env.separationHits(), 0);
    const StepResult r = env.step(std::vector<Action>{{5.0, 0.0}, {5.0, kPi}});
    EXPECT_TRUE(r.info.separationHit);
    ASSERT_EQ(r.others.size(), 1u);
    EXPECT_TRUE(r.others[0].separationHit);
    EXPECT_EQ(env.separationHits(), 1);
    EXPECT_EQ(env.obstacleHits(), 2);
    EXPECT_NEAR(env.pathFlown(0), 7.0, 1e-9);
    EXPECT_NEAR(env.pathFlown(1), 7.0, 1e-9);
    // Moving apart is no hit; a missing action holds still.
    env.step(std::vector<Action>{{5.0, 0.0}});
    EXPECT_EQ(env.separationHits(), 1);
    EXPECT_NEAR(env.pathFlown(1), 7.0, 1e-9);
}

TEST(TeamEnvironment, ATeamOfOneFliesAsOneUav) {
    const Scenario s = loadShipped("search2.json");
    Environment a(s), b(s);
    auto pa = makeTeamPlanner("belief-greedy", a);
    auto pb = makeSearchPlanner("belief-greedy", b);
    ASSERT_TRUE(pa && pb);
    for (uint64_t seed : {1, 2, 3}) {
        EpisodeTrace ta, tb;
        const EpisodeOutcome oa = runTeamEpisode(a, *pa, seed, &ta), ob = runEpisode(b, *pb, seed, &tb);
        EXPECT_EQ(oa.steps, ob.steps);
        EXPECT_EQ(oa.visitedStep, ob.visitedStep);
        ASSERT_EQ(ta.uav.size(), tb.uav.size());
        for (size_t k = 0; k < ta.uav.size(); ++k) EXPECT_EQ(ta.uav[k], tb.uav[k]);
        EXPECT_TRUE(ta.team.empty());
    }
}

TEST(TeamPlanners, BandsShareTheLanesEvenlyAndGoToWhoFinishesSoonest) {
    std::vector<std::vector<Vec2>> rows;
    for (int k = 0; k < 10; ++k) rows.push_back({Vec2(0, k), Vec2(10, k)});
    const auto bands = splitRows(rows, 3);
    ASSERT_EQ(bands.size(), 3u);
    size_t total = 0;
    for (const auto& b : bands) {
        EXPECT_GE(b.size(), 3u);
        EXPECT_LE(b.size(), 4u);
        total += b.size();
    }
    EXPECT_EQ(total, rows.size());
    EXPECT_EQ(splitRows(rows, 12).size(), 12u);  // more parts than rows: some empty, every row kept
    // UAV 0 is near band 1, UAV 1 near band 0.
    const std::vector<int> owner = assignBands({{5, 1}, {1, 5}});
    EXPECT_EQ(owner[0], 1);
    EXPECT_EQ(owner[1], 0);
}

TEST(TeamPlanners, EveryTeamPlannerFindsTheTargetsWithoutCollisions) {
    Scenario s = teamOf(loadShipped("search1.json"), 2);
    ASSERT_TRUE(validateScenario(s).empty());
    Environment env(s);
    for (const char* name : {"lawnmower", "expanding-square", "belief-greedy", "belief-lookahead"}) {
        auto team = makeTeamPlanner(name, env);
        ASSERT_TRUE(team) << name;
        int found = 0, collisions = 0;
        for (uint64_t seed = 1; seed <= 6; ++seed) {
            EpisodeTrace trace;
            const EpisodeOutcome o = runTeamEpisode(env, *team, seed, &trace);
            found += o.success ? 1 : 0;
            collisions += o.separationHits;
            ASSERT_EQ(trace.team.size(), trace.uav.size()) << name;
            EXPECT_EQ(o.uavs, 2);
            ASSERT_EQ(o.uavDistance.size(), 2u);
            EXPECT_GT(o.uavDistance[1], 0.0) << name << ": the second UAV flies too";
            // The recorded moves replay to the same flight.
            const ReplayedEpisode again = replayTeamEpisode(s, seed, trace.teamActions);
            EXPECT_EQ(again.outcome.visitedStep, o.visitedStep) << name;
            EXPECT_EQ(again.outcome.steps, o.steps) << name;
        }
        EXPECT_GE(found, 4) << name;
        EXPECT_EQ(collisions, 0) << name;
    }
    EXPECT_EQ(makeTeamPlanner("no-such-planner", env), nullptr);
}

TEST(TeamBound, TheSubsetProgrammeCoversEveryTargetWithTheLatestUav) {
    // Two targets; UAV 0 reaches {0} at 3, {1} at 9, both at 10; UAV 1 reaches {1} at 4, {0} at 8.
    const std::vector<int> a{0, 3, 9, 10}, b{0, 8, 4, 9};
    EXPECT_EQ(combineTeamVisits({a, b}, 2), 4);
    EXPECT_EQ(combineTeamVisits({a}, 2), 10);
    EXPECT_EQ(combineTeamVisits({{0, 3, -1, -1}, {0, -1, -1, -1}}, 2), -1);
}

TEST(TeamBound, NoTeamPlannerBeatsItAndItIsNoMoreThanOneUavsBound) {
    for (const char* file : {"search1.json", "search3.json"}) {
        const Scenario s = teamOf(loadShipped(file), 2);
        Environment env(s);
        Environment solo(s.memberView(0));
        std::vector<std::unique_ptr<TeamPolicy>> teams;
        for (const char* name : {"lawnmower", "expanding-square", "belief-greedy", "belief-lookahead"}) teams.push_back(makeTeamPlanner(name, env));
        int exact = 0;
        for (uint64_t seed = 1; seed <= 5; ++seed) {
            env.reset(seed);
            const TeamBound bound = teamLowerBound(env);
            ASSERT_GE(bound.steps, 0) << file << " seed " << seed;
            EXPECT_LE(bound.relaxed, bound.steps);
            exact += bound.exact ? 1 : 0;
            solo.reset(seed);
            TimeOptimalPlanner one(solo);
            one.beginEpisode(seed);
            if (one.firstPlan().isLowerBound() && bound.exact) EXPECT_LE(bound.steps, one.firstPlan().bound) << file << " seed " << seed;
            for (auto& team : teams) {
                const EpisodeOutcome o = runTeamEpisode(env, *team, seed);
                if (o.success) EXPECT_GE(o.stepsToLastVisit, bound.steps) << team->name() << " " << file << " seed " << seed;
            }
        }
        EXPECT_GE(exact, 3) << file;
    }
}

TEST(TeamTrajectories, ReadBackAndTheirVisitsPathsAndSeparationRecompute) {
    Scenario s = teamOf(loadShipped("env3.json"), 2);  // no occlusion: visits from distances alone
    s.otherUavs[0].start = Vec2(35, 10);
    ASSERT_TRUE(validateScenario(s).empty());
    Environment env(s);
    std::vector<TrajectoryEpisode> eps;
    for (const char* name : {"lawnmower", "expanding-square", "belief-greedy", "belief-lookahead", "random"}) {
        auto team = makeTeamPlanner(name, env);
        ASSERT_TRUE(team) << name;
        EvalConfig cfg;
        cfg.episodes = 3;
        cfg.keepTraces = true;
        for (const auto& e : evaluate(env, *team, cfg).episodes) eps.push_back(trajectoryFromEpisode(name, e));
    }
    const std::string text = trajectoriesToText(s, eps);
    auto back = parseTrajectories(text, "t.json");
    ASSERT_TRUE(back.ok()) << back.errors.front().str();
    ASSERT_EQ(back.value->episodes.size(), eps.size());
    EXPECT_EQ(back.value->episodes[0].team, eps[0].team);
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["version"], 2);
    const auto& sc = j["scenario"];
    const double k = sc["sensing"]["k"], d0 = sc["sensing"]["d0"], r = sc["sensing"]["fo_radius"], dmin = sc["sensing"]["d_min"];
    const double apart = double(sc["uavs"][0]["body_radius"]) + double(sc["uavs"][1]["body_radius"]) + 0.5;
    for (const auto& e : j["episodes"]) {
        const auto& team = e["team"];
        const auto& tg = e["targets"];
        const size_t h = tg[0].size(), n = team[0].size();
        std::vector<int> visited(h, -1);
        for (size_t t = 0; t < team.size(); ++t)
            for (size_t u = 0; u < n; ++u)
                for (size_t i = 0; i < h; ++i) {
                    const double d = std::hypot(double(tg[t][i][0]) - double(team[t][u][0]), double(tg[t][i][1]) - double(team[t][u][1]));
                    if (visited[i] < 0 && d <= r && k / std::pow(std::max(d, d0), 4) >= dmin) visited[i] = int(t);
                }
        for (size_t i = 0; i < h; ++i) EXPECT_EQ(e["visited_step"][i].is_null() ? -1 : e["visited_step"][i].get<int>(), visited[i]);
        double path = 0;
        int together = 0;
        for (size_t t = 0; t + 1 < team.size(); ++t) {
            for (size_t u = 0; u < n; ++u)
                path += std::hypot(double(team[t + 1][u][0]) - double(team[t][u][0]), double(team[t + 1][u][1]) - double(team[t][u][1]));
            // Two UAVs moving at once in straight lines: the least distance between them in the step.
            const double px = double(team[t][1][0]) - double(team[t][0][0]), py = double(team[t][1][1]) - double(team[t][0][1]);
            const double vx = (double(team[t + 1][1][0]) - double(team[t][1][0])) - (double(team[t + 1][0][0]) - double(team[t][0][0]));
            const double vy = (double(team[t + 1][1][1]) - double(team[t][1][1])) - (double(team[t + 1][0][1]) - double(team[t][0][1]));
            const double vv = vx * vx + vy * vy;
            const double tau = vv > 0 ? std::clamp(-(px * vx + py * vy) / vv, 0.0, 1.0) : 0.0;
            if (std::hypot(px + tau * vx, py + tau * vy) < apart) ++together;
        }
        EXPECT_NEAR(path, double(e["metrics"]["distance_total"]), 1e-6);
        EXPECT_EQ(double(together), double(e["metrics"]["separation_hits"]));
        ASSERT_EQ(e["team_actions"].size() + 1, team.size());
    }
    // A team file without its team rows is refused where they are missing.
    nlohmann::json bad = j;
    bad["episodes"][0].erase("team");
    auto refused = parseTrajectories(bad.dump(), "bad.json");
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.errors.front().path, "episodes[0].team");
}
