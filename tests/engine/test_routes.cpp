#include <gtest/gtest.h>

#include <cmath>

#include "gen/generator.h"
#include "targets/targets.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

// Every piece of the followed polyline keeps clear of every obstacle (no contact at all).
void expectCollisionFree(const World& w, const Route& r, const std::string& what) {
    const auto& p = r.points();
    ASSERT_FALSE(p.empty()) << what;
    for (size_t k = 0; k + 1 < p.size(); ++k) ASSERT_TRUE(w.segmentClear(p[k], p[k + 1], 0.0)) << what << ": piece " << k << " touches an obstacle";
}

// The leader, moved for the whole episode, ends in the goal area.
void expectLeaderReachesGoal(const Scenario& s, const TargetPlan& plan, const std::string& what) {
    TargetMotion m;
    m.reset(plan, s.targets.motion);
    // The whole episode, or (long routes of search missions) long enough to cover the route.
    const double v = std::isfinite(s.targets.motion.maxSpeed) ? s.targets.motion.maxSpeed : 1.0;
    const int steps = std::max(s.episode.maxSteps, int(std::ceil(plan.routes[0].length() / v)) + 60);
    for (int t = 0; t < steps; ++t) m.step();
    const Vec2 end = m.position(0);
    EXPECT_LT((end - plan.ends[0]).norm(), 0.05) << what;
    // The end point was drawn from N(mean, sigma^2) (or from the goal area) and clipped into the
    // world and free space.
    if (s.goal.isArea)
        EXPECT_TRUE(s.goal.area.contains(end) || s.goal.area.bounds().inflated(s.targets.route.gridCell + s.targets.route.clearance).contains(end))
            << what;
    else
        EXPECT_LT((end - s.goal.mean).norm(), 5.0 * s.goal.sigma + s.targets.route.gridCell + s.targets.route.clearance) << what;
}

}  // namespace

TEST(Routes, ShippedScenariosAreCollisionFreeAndReachTheGoal) {
    for (const char* name : kShipped) {
        const Scenario s = loadShipped(name);
        World w(s);
        TargetPlanner planner(s, w);
        for (uint64_t seed = 0; seed < 50; ++seed) {
            const TargetPlan plan = planner.plan(seed);
            ASSERT_EQ(plan.routes.size(), size_t(s.targets.count));
            for (size_t i = 0; i < plan.routes.size(); ++i) {
                const std::string what = std::string(name) + " seed " + std::to_string(seed) + " target " + std::to_string(i);
                expectCollisionFree(w, plan.routes[i], what);
                EXPECT_EQ(plan.routes[i].points().front(), plan.starts[i]);
                EXPECT_EQ(plan.routes[i].points().back(), plan.ends[i]);
                // Starts lie in the prior (followers of a ring formation: on the ring around the leader).
                if (i == 0 || !std::isfinite(s.targets.formation.startRadius))
                    EXPECT_TRUE(s.targets.prior.contains(plan.starts[i])) << what;
                else
                    EXPECT_LE((plan.starts[i] - plan.starts[0]).norm(), s.targets.formation.startRadius + 1.0) << what;
            }
            expectLeaderReachesGoal(s, plan, std::string(name) + " seed " + std::to_string(seed));
        }
    }
}

class GeneratedRoutes : public ::testing::TestWithParam<int> {};

TEST_P(GeneratedRoutes, ThousandMapsPerLevel) {
    const int level = GetParam();
    Scenario base;
    for (uint64_t seed = 1; seed <= 1000; ++seed) {
        GeneratorConfig g;
        g.level = level;
        g.seed = seed;
        Status err;
        auto s = generateScenario(g, base, &err);
        ASSERT_TRUE(s) << "level " << level << " seed " << seed << ": " << err;
        World w(*s);
        TargetPlanner planner(*s, w);
        const TargetPlan plan = planner.plan(seed);
        for (size_t i = 0; i < plan.routes.size(); ++i)
            expectCollisionFree(w, plan.routes[i], "level " + std::to_string(level) + " seed " + std::to_string(seed));
        expectLeaderReachesGoal(*s, plan, "level " + std::to_string(level) + " seed " + std::to_string(seed));
    }
}

INSTANTIATE_TEST_SUITE_P(Levels, GeneratedRoutes, ::testing::Values(1, 2, 3, 4));

TEST(Routes, BezierCornersAreRoundedAndFallBackNearObstacles) {
    World empty(55, 55, {});
    const Route r = Route::smoothed(empty, {Vec2(5, 5), Vec2(20, 5), Vec2(20, 20)}, 2.0, 0.1);
    // Rounding a right angle shortens the route by (2 - arc length of the quadratic curve).
    EXPECT_LT(r.length(), 30.0);
    EXPECT_GT(r.length(), 30.0 - 2 * 2.0 + 2.0 * std::sqrt(2.0) - 1e-9);
    // A corner hugging an obstacle keeps its polyline shape rather than cut through it.
    CircleObstacle c;
    c.center = Vec2(19.0, 6.0);  // clear of both legs by 0.1, but in the way of the rounded corner
    c.radius = 0.9;
    World w(55, 55, {c});
    int fallbacks = 0;
    const Route tight = Route::smoothed(w, {Vec2(5, 5), Vec2(20, 5), Vec2(20, 20)}, 2.0, 0.1, &fallbacks);
    EXPECT_GE(fallbacks, 1);
    for (size_t k = 0; k + 1 < tight.points().size(); ++k) EXPECT_TRUE(w.segmentClear(tight.points()[k], tight.points()[k + 1], 0.0));
}

TEST(Routes, ArcLengthParametrisation) {
    const Route r = Route::polyline({Vec2(0, 0), Vec2(3, 0), Vec2(3, 4)});
    EXPECT_DOUBLE_EQ(r.length(), 7.0);
    EXPECT_EQ(r.at(-1), Vec2(0, 0));
    EXPECT_EQ(r.at(1.5), Vec2(1.5, 0));
    EXPECT_EQ(r.at(5.0), Vec2(3, 2));
    EXPECT_EQ(r.at(99), Vec2(3, 4));
}

TEST(TargetMotion, LeaderFollowsAlphaAndCapFollowersTrackWithBeta) {
    TargetPlan plan;
    plan.routes = {Route::polyline({Vec2(0, 0), Vec2(100, 0)}), Route::polyline({Vec2(0, 1), Vec2(50, 1)})};
    MotionConfig m;  // alpha = beta = 0.2, cap 1
    TargetMotion tm;
    tm.reset(plan, m);
    tm.step();
    EXPECT_DOUBLE_EQ(tm.arc(0), 1.0);                    // min(0.2 * 100, 1)
    EXPECT_DOUBLE_EQ(tm.arc(1), 0.2 * (50 * 0.01 - 0));  // beta (S_i s_L / S_L - s_i)
    m.maxSpeed = std::numeric_limits<double>::infinity();
    tm.reset(plan, m);
    tm.step();
    EXPECT_DOUBLE_EQ(tm.arc(0), 20.0);
    tm.step();
    EXPECT_DOUBLE_EQ(tm.arc(0), 20.0 + 0.2 * 80.0);
}

TEST(TargetPlanner, SameSeedSamePlanDifferentSeedsDiffer) {
    const Scenario s = loadShipped("env3.json");
    World w(s);
    TargetPlanner a(s, w), b(s, w);
    const TargetPlan p1 = a.plan(7), p2 = b.plan(7), p3 = a.plan(8);
    for (size_t i = 0; i < p1.starts.size(); ++i) {
        EXPECT_EQ(p1.starts[i], p2.starts[i]);
        EXPECT_EQ(p1.ends[i], p2.ends[i]);
        EXPECT_EQ(p1.routes[i].points(), p2.routes[i].points());
    }
    EXPECT_NE(p1.starts[0], p3.starts[0]);
    // Starts keep their separation.
    for (size_t i = 0; i < p1.starts.size(); ++i)
        for (size_t j = i + 1; j < p1.starts.size(); ++j) EXPECT_GE((p1.starts[i] - p1.starts[j]).norm(), s.targets.formation.startSeparation);
}
