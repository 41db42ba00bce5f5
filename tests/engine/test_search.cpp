// Search missions (SEARCH.md): non-convex polygons, scenario format version 2, the mission /
// episode split, UAV start areas, roaming, probabilistic detection, the belief, the generator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "eval/consistency.h"
#include "core/rng.h"
#include "gen/generator.h"
#include "gen/mission_generator.h"
#include "geometry/polygon.h"
#include "geometry/shape.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

// An L-shaped room wall: concave, 6 points.
const std::vector<Vec2> kEll = {{20, 20}, {34, 20}, {34, 24}, {24, 24}, {24, 34}, {20, 34}};

std::vector<Vec2> star(int n, double r1, double r2, const Vec2& c) {
    std::vector<Vec2> pts;
    for (int k = 0; k < 2 * n; ++k) {
        const double a = kPi * k / n;
        const double r = k % 2 ? r2 : r1;
        pts.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
    }
    return pts;
}

Scenario searchScenario() {
    Scenario s;
    s.targets.prior = Area::rect({0, 0}, {25, 25});
    s.goal.isArea = true;
    s.goal.area = Area::rect({0, 0}, {55, 55});
    s.targets.motion.mode = MotionMode::Roam;
    s.uav.startArea = Area::rect({45, 45}, {55, 55});
    s.uav.start = {50, 50};
    s.sensing.occlusion = Occlusion::Block;
    s.episode.maxSteps = 60;
    return s;
}

}  // namespace

TEST(Polygon, SimpleOrNot) {
    EXPECT_TRUE(isSimplePolygon(kEll));
    EXPECT_TRUE(isSimplePolygon(star(7, 10, 4, {30, 30})));
    std::string why;
    size_t where = 99;
    EXPECT_FALSE(isSimplePolygon({{0, 0}, {10, 10}, {10, 0}, {0, 10}}, &why, &where));  // a bow tie
    EXPECT_NE(why.find("crosses itself"), std::string::npos);
    EXPECT_FALSE(isSimplePolygon({{0, 0}, {10, 0}, {10, 0}, {0, 10}}));           // repeated point
    EXPECT_FALSE(isSimplePolygon({{0, 0}, {10, 0}, {5, 0}, {5, 5}}));             // folds back
    EXPECT_FALSE(isSimplePolygon({{0, 0}, {10, 0}, {10, 10}, {5, 0}, {0, 10}}));  // touches an edge
}

TEST(Polygon, ConvexPiecesCoverThePolygonExactly) {
    Rng rng(7);
    for (const auto& poly : {kEll, star(5, 10, 3, {20, 20}), star(16, 12, 9, {30, 30})}) {
        const auto pieces = convexPieces(poly, 8);
        double area = 0;
        for (const auto& pc : pieces) {
            EXPECT_LE(pc.size(), 8u);
            EXPECT_TRUE(isConvexPolygon(pc));
            area += polygonSignedArea(pc);
        }
        EXPECT_NEAR(area, std::fabs(polygonSignedArea(poly)), 1e-9);
        for (int k = 0; k < 2000; ++k) {
            const Vec2 p(rng.uniform(0, 50), rng.uniform(0, 50));
            int inside = 0;
            for (const auto& pc : pieces) inside += pointInPolygon(p, pc);
            EXPECT_EQ(inside > 0, pointInPolygon(p, poly)) << p.transpose();
            EXPECT_LE(inside, 1) << "pieces overlap at " << p.transpose();
        }
    }
}

TEST(World, NonConvexObstacleBlocksItsNotchButNotItsOutside) {
    const World w(55, 55, {PolygonObstacle{kEll}});
    EXPECT_GT(w.shapes().size(), 1u);
    EXPECT_EQ(w.obstacleCount(), 1u);
    // Into the L's arm: stopped, and the hit names obstacle 0.
    const SweepResult hit = w.sweep({22, 10}, {22, 30}, 0.3);
    EXPECT_TRUE(hit.hit);
    EXPECT_EQ(hit.obstacle, 0);
    EXPECT_NEAR(hit.end.y(), 20 - 0.3, 1e-5);
    // Through the notch (outside the L, inside its convex hull): free.
    EXPECT_FALSE(w.sweep({30, 30}, {33, 33}, 0.3).hit);
    EXPECT_TRUE(w.isFree({30, 30}, 0.5));
    EXPECT_FALSE(w.isFree({22, 30}, 0.0));
    // One obstacle crossed, however many pieces the ray passes.
    EXPECT_EQ(w.obstaclesCrossed({10, 22}, {40, 22}), 1);
}

TEST(ScenarioV2, EveryNewFieldRoundTrips) {
    Scenario s = searchScenario();
    s.obstacles.push_back(PolygonObstacle{kEll});
    s.targets.prior = Area::polygon({{2, 2}, {18, 3}, {10, 9}, {17, 17}, {3, 16}});
    s.targets.formation.startRadius = 2.0;
    s.sensing.detection = Detection::Probabilistic;
    s.sensing.dRef = 3.0;
    ASSERT_TRUE(validateScenario(s).empty()) << validateScenario(s).front().path << ": " << validateScenario(s).front().message;
    auto back = parseScenario(scenarioToText(s), "v2.json");
    ASSERT_TRUE(back.ok()) << back.errors.front().str();
    EXPECT_EQ(*back.value, s);
    EXPECT_TRUE(back.value->goal.isArea);
    ASSERT_TRUE(back.value->uav.startArea.has_value());
    EXPECT_EQ(*back.value->uav.startArea, *s.uav.startArea);
    EXPECT_EQ(back.value->targets.motion.mode, MotionMode::Roam);
    EXPECT_EQ(back.value->sensing.detection, Detection::Probabilistic);
    EXPECT_EQ(scenarioToText(*back.value), scenarioToText(s));
}

TEST(ScenarioV2, VersionOneKeepsItsRules) {
    // A concave obstacle: version 2 takes it, version 1 refuses it.
    const std::string obstacle = R"("obstacles": [{"type": "polygon", "points": [[20, 20], [34, 20], [34, 24], [24, 24], [24, 34], [20, 34]]}])";
    auto v2 = parseScenario(R"({"format": "seeker-scenario", "version": 2, )" + obstacle + "}", "a.json");
    EXPECT_TRUE(v2.ok()) << (v2.errors.empty() ? "" : v2.errors.front().str());
    auto v1 = parseScenario(R"({"format": "seeker-scenario", "version": 1, )" + obstacle + "}", "b.json");
    ASSERT_FALSE(v1.ok());
    EXPECT_NE(v1.errors.front().str().find("must be convex"), std::string::npos);
    // Version 2's fields are unknown to version 1.
    auto mode = parseScenario(R"({"format": "seeker-scenario", "version": 1, "targets": {"motion": {"mode": "roam"}}})", "c.json");
    ASSERT_FALSE(mode.ok());
    EXPECT_NE(mode.errors.front().str().find("targets.motion.mode: unknown field"), std::string::npos);
    // A version 1 start zone over an obstacle is an error; a version 2 prior over one is not.
    auto zone =
        parseScenario(R"({"format": "seeker-scenario", "version": 1, "obstacles": [{"type": "circle", "center": [3, 3], "radius": 1}]})", "d.json");
    ASSERT_FALSE(zone.ok());
    EXPECT_NE(zone.errors.front().str().find("start_zone: overlaps obstacles[0]"), std::string::npos);
    auto prior =
        parseScenario(R"({"format": "seeker-scenario", "version": 2, "obstacles": [{"type": "circle", "center": [3, 3], "radius": 1}]})", "e.json");
    EXPECT_TRUE(prior.ok()) << (prior.errors.empty() ? "" : prior.errors.front().str());
}

TEST(ScenarioV2, AreasNeedFreeSpace) {
    Scenario s = searchScenario();
    s.obstacles.push_back(RectObstacle{{50, 50}, {5, 5}, 0.0});  // covers the UAV start area
    auto errs = validateScenario(s);
    bool named = false;
    for (const auto& e : errs) named = named || e.path == "uav.start";
    EXPECT_TRUE(named);
    s.obstacles = {RectObstacle{{12.5, 12.5}, {12.5, 12.5}, 0.0}};  // fills the prior
    errs = validateScenario(s);
    ASSERT_FALSE(errs.empty());
    EXPECT_EQ(errs.front().path, "targets.prior");
}

TEST(Mission, SharedByEnvironmentsThatRunAsIfAlone) {
    const Scenario s = loadShipped("search3.json");
    auto mission = Mission::build(s);
    Environment a(mission), b(mission), alone(s);
    RandomPolicy pa(s.uav.maxStep), pb(s.uav.maxStep), pc(s.uav.maxStep);
    const EpisodeOutcome oa = runEpisode(a, pa, 11), ob = runEpisode(b, pb, 12), oc = runEpisode(alone, pc, 11);
    EXPECT_EQ(a.mission().get(), b.mission().get());
    EXPECT_EQ(oa.steps, oc.steps);
    EXPECT_EQ(oa.distance, oc.distance);
    EXPECT_EQ(oa.visitedStep, oc.visitedStep);
    (void)ob;
    // A copied environment continues exactly as the original.
    Environment x(mission);
    x.reset(5);
    for (int k = 0; k < 10; ++k) x.step({3.0, 0.3 * k});
    Environment y(x);
    for (int k = 0; k < 30 && !x.done(); ++k) {
        const StepResult rx = x.step({4.0, 2.0 + 0.1 * k}), ry = y.step({4.0, 2.0 + 0.1 * k});
        EXPECT_EQ(rx.reward, ry.reward);
        EXPECT_EQ(x.uav(), y.uav());
        for (size_t i = 0; i < x.targetCount(); ++i) EXPECT_EQ(x.target(i), y.target(i));
    }
}

TEST(Episode, UavStartsAreDrawnFreeInTheirAreaFromTheSeed) {
    const Scenario s = loadShipped("search4.json");
    Environment env(s, MissionOptions{false});
    std::set<std::pair<double, double>> starts;
    for (uint64_t seed = 1; seed <= 50; ++seed) {
        env.reset(seed);
        const Vec2 u = env.uavStart();
        EXPECT_TRUE(s.uav.startArea->contains(u));
        EXPECT_TRUE(env.world().isFree(u, s.uav.bodyRadius));
        starts.insert({u.x(), u.y()});
        env.reset(seed);
        EXPECT_EQ(env.uavStart(), u);
    }
    EXPECT_GT(starts.size(), 45u);
}

TEST(Episode, FormationStartsOnItsRingRoamsAndNoTargetOutrunsTheCap) {
    const Scenario s = loadShipped("search3-targets-5.json");
    Environment env(s, MissionOptions{false});
    int replans = 0;
    for (uint64_t seed = 1; seed <= 5; ++seed) {
        env.reset(seed);
        const TargetPlan& plan = env.targetPlanForOracle();
        EXPECT_TRUE(env.world().isFree(plan.starts[0], s.targets.route.clearance - 1e-9));
        for (size_t i = 1; i < plan.starts.size(); ++i) EXPECT_LE((plan.starts[i] - plan.starts[0]).norm(), s.targets.formation.startRadius + 1.0);
        // Roam for a long time, far beyond T, without the UAV finding anyone.
        TargetMotion m = env.targetMotionForOracle();
        std::vector<Vec2> prev;
        for (size_t i = 0; i < m.count(); ++i) prev.push_back(m.position(i));
        for (int t = 0; t < 400; ++t) {
            m.step(&env.targetPlanner());
            for (size_t i = 0; i < m.count(); ++i) {
                const Vec2 p = m.position(i);
                // Re-planning starts the new route where the target is, so no step jumps.
                EXPECT_LE((p - prev[i]).norm(), s.targets.motion.maxSpeed + 1e-9) << "target " << i << " step " << t;
                EXPECT_TRUE(env.world().isFree(p, 0.0)) << "target " << i << " in an obstacle at step " << t;
                prev[i] = p;
            }
        }
        replans += m.legs() - 1;
    }
    EXPECT_GT(replans, 5);
}

TEST(Episode, FollowersAreCappedInVersionOneFilesToo) {
    const Scenario s = loadShipped("env3-targets-12.json");
    Environment env(s, MissionOptions{false});
    env.reset(3);
    std::vector<Vec2> prev;
    for (size_t i = 0; i < env.targetCount(); ++i) prev.push_back(env.target(i));
    for (int t = 0; t < 60; ++t) {
        env.step({0.0, 0.0});
        for (size_t i = 0; i < env.targetCount(); ++i) {
            EXPECT_LE((env.target(i) - prev[i]).norm(), 1.0 + 1e-9);
            prev[i] = env.target(i);
        }
        if (env.done()) break;
    }
}

TEST(Detection, ProbabilisticSightingsFollowTheirLawAndVisitsNeedThem) {
    Scenario s;
    s.targets.count = 1;
    s.targets.prior = Area::rect({29.5, 9.5}, {30.5, 10.5});  // about 3 units from the UAV
    s.goal.mean = {30, 10};
    s.goal.sigma = 0;
    s.targets.motion.maxSpeed = 1e-9;
    s.sensing.detection = Detection::Probabilistic;
    s.sensing.dMin = 1e9;  // never visited: count sightings
    s.uav.start = {27, 10};
    ASSERT_TRUE(validateScenario(s).empty()) << validateScenario(s).front().path << ": " << validateScenario(s).front().message;
    Environment env(s, MissionOptions{false});
    int seen = 0, steps = 0;
    double expected = 0;
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        env.reset(seed);
        for (int k = 0; k < 50; ++k) {
            env.step({0.0, 0.0});
            const double d = (env.target(0) - env.uav()).norm();
            expected += 1.0 - std::exp(-env.detector().confidence(d) / s.sensing.dRef);
            seen += env.seen(0);
            ++steps;
        }
    }
    EXPECT_NEAR(double(seen) / steps, expected / steps, 0.03);
    EXPECT_GT(seen, 0);
    EXPECT_LT(seen, steps);
    // With d_min back, a visit happens only at a step where the target is seen.
    s.sensing.dMin = 2.0;
    Environment env2(s, MissionOptions{false});
    for (uint64_t seed = 1; seed <= 40; ++seed) {
        env2.reset(seed);
        while (!env2.done()) {
            const StepResult r = env2.step({0.0, 0.0});
            for (int i : r.info.newlyVisited) EXPECT_TRUE(env2.seen(size_t(i)));
        }
    }
}

TEST(Belief, StaysAProbabilityOverFreeUnseenCells) {
    const Scenario s = loadShipped("search4.json");
    Environment env(s);
    BeliefPeakPolicy policy(env);
    const BeliefModel& m = *env.mission()->belief();
    for (uint64_t seed = 1; seed <= 5; ++seed) {
        env.reset(seed);
        policy.beginEpisode(seed);
        while (!env.done()) {
            env.step(policy.act(env.observation()));
            const Belief& b = *env.belief();
            for (size_t i = 0; i < b.targets(); ++i) {
                if (!b.active(i)) continue;
                double sum = 0;
                for (int c = 0; c < int(m.size()); ++c) {
                    const float v = b.at(i, c);
                    EXPECT_GE(v, 0.0f);
                    if (!m.free(c)) EXPECT_EQ(v, 0.0f);
                    sum += v;
                }
                EXPECT_NEAR(sum, 1.0, 1e-4);
                // Deterministic detection: no mass where the UAV looks and did not see this target.
                if (!env.seen(i)) {
                    const Vec2 u = env.uav();
                    for (int c = 0; c < int(m.size()); ++c) {
                        const Vec2 p = m.center(c);
                        if (m.free(c) && (p - u).norm() < s.sensing.foRadius - 1.0 && env.world().obstaclesCrossed(u, p) == 0 && m.lineOfSight(u, p))
                            EXPECT_EQ(b.at(i, c), 0.0f);
                    }
                }
            }
        }
    }
}

TEST(Belief, TracksTheTruthOnEverySearchScenario) {
    for (const char* name : kShippedSearch) {
        Environment env(loadShipped(name));
        BeliefPeakPolicy policy(env);
        const BeliefConsistency c = measureBeliefConsistency(env, policy, 1, 12);
        EXPECT_GT(c.samples, 100) << name;
        EXPECT_GE(c.supportShare(), 0.99) << name;
        EXPECT_GT(c.meanLogLikelihood(), c.meanLogUniform()) << name;
        // A belief that never moved its mass would fail here once the formation left the prior.
        RandomPolicy random(5.0);
        const BeliefConsistency r = measureBeliefConsistency(env, random, 1, 4);
        EXPECT_GE(r.supportShare(), 0.99) << name;
    }
}

TEST(Belief, LineOfSightGridIsConservative) {
    const Scenario s = loadShipped("search4.json");
    auto mission = Mission::build(s);
    const World& w = mission->world();
    const BeliefModel& m = *mission->belief();
    Rng rng(3);
    int clear = 0;
    for (int k = 0; k < 3000; ++k) {
        const Vec2 a(rng.uniform(0, 55), rng.uniform(0, 55)), b = a + Vec2(rng.uniform(-10, 10), rng.uniform(-10, 10));
        if (!w.inside(b)) continue;
        if (m.lineOfSight(a, b)) {
            ++clear;
            EXPECT_EQ(w.obstaclesCrossed(a, b), 0) << a.transpose() << " -> " << b.transpose();
        }
    }
    EXPECT_GT(clear, 1000);
}

TEST(MissionGenerator, ValidMissionsFromEverySeedSplitIntoTrainingAndEvaluation) {
    for (int level = 1; level <= 4; ++level)
        for (uint64_t seed : {uint64_t(1), uint64_t(2), uint64_t(999999), uint64_t(1000000), uint64_t(1000007)}) {
            MissionConfig c;
            c.level = level;
            c.seed = seed;
            Status err;
            auto s = generateMission(c, &err);
            ASSERT_TRUE(s) << err;
            EXPECT_TRUE(validateScenario(*s).empty()) << "level " << level << " seed " << seed;
            EXPECT_EQ(s->targets.motion.mode, MotionMode::Roam);
            EXPECT_TRUE(s->uav.startArea.has_value());
            EXPECT_GE((s->uav.startArea->centroid() - s->targets.prior.centroid()).norm(), 15.0);
            EXPECT_EQ(int(s->obstacles.size()), obstacleCountForLevel(level));
            auto again = generateMission(c);
            EXPECT_EQ(*again, *s);
            EXPECT_NE(s->description.find(seed < kFirstEvaluationMissionSeed ? "training" : "evaluation"), std::string::npos);
        }
    EXPECT_EQ(missionSeedSet(999999), MissionSeedSet::Training);
    EXPECT_EQ(missionSeedSet(1000000), MissionSeedSet::Evaluation);
}

// The replay's belief overlay: a recorded episode flown again from its seed and applied actions
// has, step by step, the belief the planner flew by.
TEST(BeliefFrames, ReplayingARecordedEpisodeGivesTheBeliefItFlewBy) {
    const Scenario s = loadShipped("search3.json");
    Environment env(s);
    RandomPolicy pilot(s.uav.maxStep);
    env.reset(7);
    pilot.beginEpisode(7);
    std::vector<std::vector<float>> seen{env.belief()->combined()};
    std::vector<Action> applied;
    while (!env.done()) {
        const StepResult r = env.step(pilot.act(env.observation()));
        applied.push_back(r.info.applied);
        seen.push_back(env.belief()->combined());
    }
    const BeliefFrames f = beliefFrames(s, 7, applied);
    ASSERT_EQ(f.frames.size(), seen.size());
    EXPECT_EQ(size_t(f.nx * f.ny), seen[0].size());
    for (size_t t = 0; t < seen.size(); ++t) EXPECT_EQ(f.frames[t], seen[t]) << "step " << t;
    // The mass falls where the UAV has looked: the last frame holds less than the first.
    double first = 0, last = 0;
    for (float v : f.frames.front()) first += v;
    for (float v : f.frames.back()) last += v;
    EXPECT_LE(last, first + 1e-6);
}
