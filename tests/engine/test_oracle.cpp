// The time-optimal oracle (SEARCH.md, "Planners"): a known answer, and a lower bound that no
// other planner beats on any seed: the paper's benchmark, the search planners, random flight and
// every fixed blind path of the needs-search family. (A trained policy is checked in
// tests/agent/test_agent.cpp, Learning.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "oracle/time_optimal.h"
#include "eval/evaluate.h"
#include "eval/needs_search.h"
#include "gen/mission_generator.h"
#include "scenario_io/validate.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

// Steps to visit every target (-1 when not all within T) and hits, flown to the end.
struct Flight {
    int steps = -1;
    int hits = 0;
};
Flight fly(Environment& env, Policy& p, uint64_t seed) {
    const EpisodeOutcome o = runEpisode(env, p, seed);
    return {o.success ? o.steps : -1, o.obstacleHits};
}

}  // namespace

TEST(Oracle, KnownAnswerInOpenSpace) {
    // One nearly still target 40 units away; visits need 4 units (k = 512, d_min = 2): 36 units
    // at 5 per step is 7.2, so 8 steps, and no fewer.
    Scenario s;
    s.name = "open";
    s.targets.count = 1;
    s.targets.prior.min = Vec2(9.9, 49.9);
    s.targets.prior.max = Vec2(10.1, 50.1);
    s.targets.motion.maxSpeed = 0.001;
    s.uav.start = Vec2(50, 50);
    s.episode.maxSteps = 30;
    Environment env(s);
    TimeOptimalPlanner oracle(env);
    for (uint64_t seed = 1; seed <= 5; ++seed) {
        const Flight f = fly(env, oracle, seed);
        EXPECT_EQ(f.steps, 8) << "seed " << seed;
        EXPECT_EQ(oracle.firstPlan().steps, 8);
        EXPECT_EQ(f.hits, 0);
    }
}

TEST(Oracle, VisitsSeveralTargetsInOneStepWhenTheyAreClose) {
    const Scenario s = loadShipped("search3-targets-8.json");
    Environment env(s);
    TimeOptimalPlanner oracle(env);
    int together = 0;
    for (uint64_t seed = 1; seed <= 10; ++seed) {
        const EpisodeOutcome o = runEpisode(env, oracle, seed);
        ASSERT_TRUE(o.success) << "seed " << seed;
        EXPECT_EQ(o.obstacleHits, 0) << "seed " << seed;
        int same = 0;
        for (int v : env.visitedSteps()) same += v == o.steps;
        together += same > 1;
    }
    EXPECT_GE(together, 5);
}

TEST(Oracle, NoPlannerVisitsAllTargetsInFewerSteps) {
    std::vector<std::string> names{"search1.json", "search4.json", "search3-noisy.json", "env1.json", "env4.json"};
    if (const char* only = std::getenv("SEEKER_ORACLE_SCENARIOS")) names = {only};
    for (const std::string& name : names) {
        const Scenario s = loadShipped(name);
        Environment env(s);
        TimeOptimalPlanner oracle(env);
        std::vector<std::unique_ptr<Policy>> others;
        for (const char* p : {"dijkstra", "dijkstra-exact", "lawnmower", "expanding-square", "belief-greedy", "random"})
            others.push_back(makePlanner(p, env));
        BlindFamilyConfig bc;
        bc.spacings = {6, 10};
        bc.delays = {0};
        bc.grow = {0};
        bc.parkingStep = 11;
        for (const BlindPath& b : blindPathFamily(s, bc)) others.push_back(std::make_unique<FixedPathPolicy>(UavKnowledge(env), b.label, b.path));
        const uint64_t seeds = std::getenv("SEEKER_ORACLE_SEEDS") ? std::strtoull(std::getenv("SEEKER_ORACLE_SEEDS"), nullptr, 10) : 12;
        for (uint64_t seed = 1; seed <= seeds; ++seed) {
            const Flight best = fly(env, oracle, seed);
            ASSERT_GE(best.steps, 0) << name << " seed " << seed;
            EXPECT_EQ(best.hits, 0) << name << " seed " << seed;
            EXPECT_LE(best.steps, std::max(oracle.firstPlan().steps, 0) + 1) << name << " seed " << seed;
            for (auto& p : others) {
                const Flight f = fly(env, *p, seed);
                if (f.steps >= 0) EXPECT_GE(f.steps, best.steps) << p->name() << " beat the oracle on " << name << " seed " << seed;
            }
        }
    }
}

TEST(Oracle, IsALowerBoundOnRandomEvaluationMissions) {
    // Held-out maps: generated missions of every clutter level, polygon priors included.
    const int missions = std::getenv("SEEKER_ORACLE_MISSIONS") ? std::atoi(std::getenv("SEEKER_ORACLE_MISSIONS")) : 4;
    BlindFamilyConfig bc;
    bc.spacings = {6, 10};
    bc.delays = {0};
    bc.grow = {0};
    bc.parkingStep = 11;
    for (int m = 0; m < missions; ++m) {
        MissionConfig mc;
        mc.level = 1 + m % 4;
        mc.seed = kFirstEvaluationMissionSeed + uint64_t(m);
        mc.targets = m % 3 == 2 ? 5 : 3;
        Status why;
        const auto s = generateMission(mc, &why);
        ASSERT_TRUE(s) << why;
        Environment env(*s);
        TimeOptimalPlanner oracle(env);
        std::vector<std::unique_ptr<Policy>> others;
        for (const char* p : {"dijkstra", "lawnmower", "expanding-square", "belief-greedy"}) others.push_back(makePlanner(p, env));
        for (const BlindPath& b : blindPathFamily(*s, bc)) others.push_back(std::make_unique<FixedPathPolicy>(UavKnowledge(env), b.label, b.path));
        for (uint64_t seed = 1; seed <= 3; ++seed) {
            const Flight best = fly(env, oracle, seed);
            ASSERT_GE(best.steps, 0) << s->name << " seed " << seed;
            EXPECT_EQ(best.hits, 0) << s->name << " seed " << seed;
            for (auto& p : others) {
                const Flight f = fly(env, *p, seed);
                if (f.steps >= 0) EXPECT_GE(f.steps, best.steps) << p->name() << " beat the oracle on " << s->name << " seed " << seed;
            }
        }
    }
}

TEST(Oracle, ReplansWhenPushedOffItsPlan) {
    const Scenario s = loadShipped("search2.json");
    Environment env(s);
    TimeOptimalPlanner oracle(env);
    env.reset(3);
    oracle.beginEpisode(3);
    env.step(Action{5.0, 0.0});  // not the oracle's move
    while (!env.done()) env.step(oracle.act(env.observation()));
    EXPECT_EQ(env.visitedCount(), int(env.targetCount()));
    EXPECT_GE(oracle.replans(), 2);
}

TEST(Oracle, LargeWorldsStayWithinTheGridBudget) {
    // 3 000 x 3 000 units: the grid covers only the box around the start and the targets' paths.
    Scenario s;
    s.name = "large";
    s.world.width = s.world.height = 3000;
    s.goal.mean = Vec2(2900, 2900);
    s.targets.count = 3;
    s.targets.prior.min = Vec2(140, 140);
    s.targets.prior.max = Vec2(150, 150);
    s.uav.start = Vec2(100, 100);
    s.episode.maxSteps = 60;
    Environment env(s);
    TimeOptimalPlanner oracle(env);
    const EpisodeOutcome o = runEpisode(env, oracle, 1);
    EXPECT_TRUE(oracle.firstPlan().withinBudget);
    EXPECT_TRUE(o.success);
    EXPECT_EQ(o.steps, oracle.firstPlan().steps);
}

namespace {
// A serpentine maze: walls across the world with the gap at alternate ends, the prior at the far
// end of the corridor, the UAV taking off at the near one.
Scenario maze() {
    Scenario s;
    s.name = "maze";
    s.world.width = s.world.height = 80;
    for (int k = 1; k <= 4; ++k) {
        RectObstacle w;
        w.center = Vec2(k % 2 ? 35.0 : 45.0, 16.0 * k);
        w.halfSize = Vec2(35.0, 0.75);
        s.obstacles.push_back(w);
    }
    s.targets.prior = Area::rect({5, 68}, {75, 78});
    s.targets.motion.mode = MotionMode::Roam;
    s.goal.isArea = true;
    s.goal.area = Area::rect({0, 0}, {80, 80});
    s.uav.startArea = Area::rect({1, 1}, {10, 10});
    s.uav.start = s.uav.startArea->centroid();
    s.sensing.occlusion = Occlusion::Block;
    s.episode.maxSteps = 150;
    return s;
}

// On every seed: the oracle finds all whenever another planner does, in no more steps, and it
// never stands still with targets left (a plan that finds nothing hands over to dijkstra).
void expectNeverBeaten(const Scenario& s, const std::vector<uint64_t>& seeds) {
    Environment env(s);
    auto oracle = makePlanner("oracle", env);
    std::vector<std::unique_ptr<Policy>> others;
    for (const char* p : {"dijkstra", "lawnmower", "expanding-square", "belief-greedy", "belief-lookahead"}) others.push_back(makePlanner(p, env));
    for (uint64_t seed : seeds) {
        const EpisodeOutcome best = runEpisode(env, *oracle, seed);
        for (auto& p : others) {
            const EpisodeOutcome o = runEpisode(env, *p, seed);
            if (!o.success) continue;
            EXPECT_TRUE(best.success) << p->name() << " found all and the oracle did not, " << s.name << " seed " << seed;
            if (best.success)
                EXPECT_LE(best.stepsToLastVisit, o.stepsToLastVisit) << p->name() << " beat the oracle on " << s.name << " seed " << seed;
        }
    }
}
}  // namespace

TEST(Oracle, IsNeverBeatenOnAMaze) {
    const Scenario s = maze();
    ASSERT_TRUE(validateScenario(s).empty()) << validateScenario(s).front().str();
    expectNeverBeaten(s, {1000000, 1000001, 1000002, 1000003});
}

TEST(Oracle, IsNeverBeatenOnTheLargestField) {
    // Coarse cells over 330 x 330 units: the plan is no lower bound there, so the oracle flies
    // the best of its portfolio when that beats its plan.
    const Scenario s = loadShipped("field-large.json");
    Environment env(s);
    TimeOptimalPlanner oracle(env);
    env.reset(1000000);
    oracle.beginEpisode(1000000);
    EXPECT_TRUE(oracle.firstPlan().coarse);
    EXPECT_FALSE(oracle.firstPlan().isLowerBound());
    expectNeverBeaten(s, {1000000, 1000001});
}

TEST(Oracle, IsNeverBeatenOnARandomRealScaleMission) {
    MissionConfig mc;
    mc.family = MissionFamily::Field;
    mc.level = 3;
    mc.seed = kFirstEvaluationMissionSeed + 7;
    Status why;
    const auto s = generateMission(mc, &why);
    ASSERT_TRUE(s) << why;
    expectNeverBeaten(*s, {1000000, 1000001});
}

TEST(Oracle, AbandonsAPlanThatTakesTooLongAndStillFlies) {
    // A plan budget no search can meet: the first plan is abandoned, and the flight still finds
    // every target (the portfolio's best).
    const Scenario s = loadShipped("search3.json");
    Environment env(s);
    OracleConfig c;
    c.planSeconds = 0.0;
    TimeOptimalPlanner oracle(env, c);
    const EpisodeOutcome o = runEpisode(env, oracle, 5);
    EXPECT_TRUE(oracle.firstPlan().timedOut);
    EXPECT_NE(oracle.flying(), "plan");
    EXPECT_TRUE(o.success);
}
