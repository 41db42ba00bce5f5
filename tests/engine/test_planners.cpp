// Search planners (SEARCH.md, "Planners"): patterns, pursuit, what they may know, and whether
// the shipped search missions need search.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "eval/evaluate.h"
#include "eval/needs_search.h"
#include "planners/search_planners.h"
#include "scenario_io/validate.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

// Actions of a planner over the first `steps` steps of a seed, and whether it sensed anything.
std::vector<Action> flown(Environment& env, Policy& p, uint64_t seed, int steps, bool& sensed) {
    std::vector<Action> out;
    env.reset(seed);
    p.beginEpisode(seed);
    sensed = false;
    for (int k = 0; k < steps && !env.done(); ++k) {
        for (size_t i = 0; i < env.targetCount(); ++i) sensed = sensed || env.seen(i);
        if (sensed) break;
        const Action a = p.act(env.observation());
        out.push_back(a);
        env.step(a);
    }
    return out;
}

}  // namespace

TEST(SearchPatterns, LawnmowerLanesCoverTheArea) {
    const Area a = Area::polygon({{2, 2}, {30, 4}, {20, 14}, {32, 28}, {4, 26}});
    const double spacing = 8;
    const auto pts = lawnmowerWaypoints(a, spacing, {50, 50});
    ASSERT_GE(pts.size(), 4u);
    // Every point of the area lies within half a spacing (plus the inset) of a lane.
    for (double y = 2.5; y < 28; y += 0.5)
        for (double x = 2.5; x < 32; x += 0.5) {
            if (!a.contains({x, y})) continue;
            double best = 1e9;
            for (size_t k = 0; k + 1 < pts.size(); ++k) {
                const Vec2 &p = pts[k], &q = pts[k + 1];
                if (std::fabs(p.y() - q.y()) > 1e-9) continue;  // lanes are horizontal
                const double t = std::clamp((x - p.x()) / (q.x() - p.x() + 1e-12), 0.0, 1.0);
                best = std::min(best, (Vec2(x, y) - (p + t * (q - p))).norm());
            }
            EXPECT_LE(best, spacing) << x << ", " << y;
        }
    // It starts at the corner nearest the UAV.
    EXPECT_LT((pts.front() - Vec2(50, 50)).norm(), (pts.back() - Vec2(50, 50)).norm() + 1e-9);
}

TEST(SearchPatterns, ExpandingSquareLegsGrowEveryTwoTurns) {
    const auto pts = expandingSquareWaypoints({27.5, 27.5}, 5, Aabb{{0, 0}, {55, 55}});
    ASSERT_GE(pts.size(), 6u);
    EXPECT_EQ(pts[0], Vec2(27.5, 27.5));
    EXPECT_NEAR((pts[1] - pts[0]).norm(), 5, 1e-9);
    EXPECT_NEAR((pts[2] - pts[1]).norm(), 5, 1e-9);
    EXPECT_NEAR((pts[3] - pts[2]).norm(), 10, 1e-9);
    EXPECT_NEAR((pts[4] - pts[3]).norm(), 10, 1e-9);
    EXPECT_NEAR((pts[5] - pts[4]).norm(), 15, 1e-9);
}

TEST(SearchPlanners, SeeOnlyWhatTheUavMayKnow) {
    // A fixed start point, so two seeds differ only in what is hidden: while nothing has been
    // sensed, a planner that reads only its knowledge flies the same moves on both.
    Scenario s = loadShipped("search3.json");
    s.uav.startArea.reset();
    s.uav.start = {50, 50};
    Environment a(s), b(s);
    for (const char* name : {"lawnmower", "expanding-square", "belief-greedy"}) {
        auto pa = makePlanner(name, a), pb = makePlanner(name, b);
        ASSERT_TRUE(pa && pb) << name;
        int compared = 0;
        for (uint64_t seed = 1; seed <= 20; ++seed) {
            bool sa = false, sb = false;
            const auto ma = flown(a, *pa, seed, 8, sa), mb = flown(b, *pb, seed + 100, 8, sb);
            const size_t n = std::min(ma.size(), mb.size());
            for (size_t k = 0; k < n; ++k) {
                EXPECT_EQ(ma[k].length, mb[k].length) << name << " step " << k;
                EXPECT_EQ(ma[k].heading, mb[k].heading) << name << " step " << k;
            }
            compared += int(n);
        }
        EXPECT_GT(compared, 60) << name;
    }
}

TEST(SearchPlanners, FindTheTargetsWithoutHittingAnything) {
    for (const char* scen : {"search1.json", "search4.json", "search3-noisy.json"}) {
        Environment env(loadShipped(scen));
        for (const char* name : {"lawnmower", "expanding-square", "belief-greedy"}) {
            auto p = makePlanner(name, env);
            EvalConfig c;
            c.episodes = 20;
            c.seed = 1;
            const EvalResult r = evaluate(env, *p, c);
            int found = 0, hits = 0;
            for (const auto& e : r.episodes) found += e.outcome.success, hits += e.outcome.obstacleHits;
            // Probabilistic detection misses targets in sight: lower bars there (docs/results.md has 200 seeds).
            const bool noisy = std::string(scen) == "search3-noisy.json";
            EXPECT_GE(found, noisy ? 12 : 17) << name << " on " << scen;
            EXPECT_EQ(hits, 0) << name << " on " << scen;
        }
    }
}

TEST(SearchPlanners, FixedPathsAreBlind) {
    Scenario s = loadShipped("search2.json");
    s.uav.startArea.reset();
    s.uav.start = {50, 50};
    Environment env(s, MissionOptions{false});
    const auto family = blindPathFamily(s);
    ASSERT_GT(family.size(), 100u);
    FixedPathPolicy p(UavKnowledge(env), family[7].label, family[7].path);
    std::vector<Vec2> first;
    for (uint64_t seed : {uint64_t(1), uint64_t(2)}) {
        env.reset(seed);
        p.beginEpisode(seed);
        std::vector<Vec2> path;
        while (!env.done()) {
            env.step(p.act(env.observation()));
            path.push_back(env.uav());
        }
        const size_t n = std::min(first.size(), path.size());
        for (size_t k = 0; k < n; ++k) EXPECT_EQ(first[k], path[k]) << "step " << k;
        if (first.empty()) first = path;
    }
}

TEST(NeedsSearch, ShippedSearchMissionsNeedSearchAtTheirT) {
    // Fewer seeds and candidates than tools/calibrate-search.sh, so the window is wider than
    // the rule; the docs hold the full figures.
    NeedsSearchConfig c;
    c.trainSeeds = 30;
    c.testSeeds = 60;
    c.family.spacings = {6, 8, 10, 12};
    c.family.delays = {0, 5};
    c.family.parkingStep = 11;
    for (const char* name : {"search1.json", "search3.json"}) {
        const Scenario s = loadShipped(name);
        c.horizon = s.episode.maxSteps;
        c.minT = s.episode.maxSteps;
        const NeedsSearchReport r = needsSearch(s, c);
        ASSERT_EQ(r.rows.size(), 1u);
        const NeedsSearchRow& row = r.rows[0];
        EXPECT_LE(row.blindTest, 0.65) << name << ": " << row.blindLabel;
        EXPECT_GE(std::max(row.lawnmower, row.beliefGreedy), 0.95) << name;
    }
}

// A sensor the validator accepts but far too small for the area (before: fo_radius 1e-6 took
// 61 s and 5.9 GB, then bad_alloc; below 1e-8 the lane count overflowed to one lane): the
// lawnmower plans no more lanes than the UAV can reach, and flies.
TEST(SearchPatterns, ATinySensorGivesABoundedLawnmower) {
    for (const auto& [radius, k, probabilistic] :
         std::vector<std::tuple<double, double, bool>>{{1e-6, 512.0, false}, {1e-12, 512.0, false}, {10.0, 1e-22, true}}) {
        Scenario s = loadShipped("search1.json");
        s.sensing.foRadius = radius;
        s.sensing.k = k;
        if (probabilistic) s.sensing.detection = Detection::Probabilistic;
        ASSERT_TRUE(validateScenario(s, 2).empty()) << radius;
        const double spacing = trackSpacing(s);
        const auto pts = lawnmowerPattern(s, spacing, s.uav.start);
        const double reach = double(s.episode.maxSteps) * s.uav.maxStep / std::max(spacing, 1e-12) + 2;
        EXPECT_GE(pts.size(), 4u) << radius;  // lanes, not a single one
        EXPECT_LE(pts.size(), size_t(4 * std::min(reach, double(kMaxLawnmowerLanes))) + 8) << radius;
        Environment env(s);
        auto p = makePlanner("lawnmower", env);
        EvalConfig c;
        c.episodes = 1;
        const EvalResult r = evaluate(env, *p, c);
        EXPECT_EQ(r.episodes.size(), 1u);
    }
}

TEST(Flight, AGoalThatCannotBeReachedIsFlownTowardWithoutTouchingTheWall) {
    // The goal inside a closed box of walls: no path; the straight step from just outside would
    // run into the wall, so the planner turns it aside (field3-noisy seed 1000195 hit one so).
    Scenario s;
    s.name = "boxed";
    s.world.width = s.world.height = 40;
    for (const auto& [cx, cy, hx, hy] :
         {std::tuple{20.0, 14.0, 6.0, 0.5}, std::tuple{20.0, 26.0, 6.0, 0.5}, std::tuple{14.0, 20.0, 0.5, 6.0}, std::tuple{26.0, 20.0, 0.5, 6.0}}) {
        RectObstacle w;
        w.center = Vec2(cx, cy);
        w.halfSize = Vec2(hx, hy);
        s.obstacles.push_back(w);
    }
    s.uav.start = Vec2(20, 11);
    Environment env(s);
    FlightPlanner flight(s, env.world());
    const Vec2 from(20, 12.2), goal(20, 20);
    bool reachable = true;
    const Action a = flight.toward(from, goal, &reachable);
    EXPECT_FALSE(reachable);
    const Vec2 to = from + a.length * Vec2(std::cos(a.heading), std::sin(a.heading));
    EXPECT_FALSE(env.world().sweep(from, to, s.uav.bodyRadius).hit) << "to (" << to.x() << ", " << to.y() << ")";
    // Where the straight step is clear, it is the straight step.
    const Action free = flight.toward(Vec2(5, 5), Vec2(5, 9), &reachable);
    EXPECT_TRUE(reachable);
    EXPECT_NEAR(free.length, 4.0, 1e-9);
}

TEST(Flight, TheShieldLetsAUavStartingBesideAnObstacleLeave) {
    // A start nearer a wall than the body's radius plus the shield's margin (search4 seeds 1000067,
    // 1000142 and 1000158 start so): every segment from it failed the margin's test at its first
    // point, the shield answered no move, and the generalist hovered there to T. It now keeps what
    // clearance there is and moves; into the wall it still does not.
    Scenario s;
    s.name = "beside";
    s.world.width = s.world.height = 40;
    RectObstacle w;
    w.center = Vec2(20, 20);
    w.halfSize = Vec2(5, 5);
    s.obstacles.push_back(w);
    s.uav.start = Vec2(10, 10);
    Environment env(s);
    const double r = s.uav.bodyRadius;
    // 0.02 beyond the body's radius (within the 0.05 margin), and touching the wall.
    for (const double gap : {0.02, 0.0}) {
        const Vec2 from(20, 25 + r + gap);
        for (const double heading : {kPi / 2, 0.0, kPi, 3 * kPi / 2}) {
            const Action a = shieldAction(env.world(), from, {4.0, heading}, r);
            ASSERT_GT(a.length, 0.5) << "gap " << gap << ", heading " << heading;
            const Vec2 to = from + a.length * Vec2(std::cos(a.heading), std::sin(a.heading));
            EXPECT_FALSE(env.world().sweep(from, to, r).hit) << "gap " << gap << ", heading " << heading;
            EXPECT_GE(to.y(), from.y() - 1e-9) << "gap " << gap << ", heading " << heading;  // not toward the wall
            if (heading == kPi / 2) EXPECT_NEAR(a.heading, kPi / 2, 1e-9);                   // away from it: as asked
        }
    }
    // With the margin to spare, as before: the move itself where it is clear.
    const Action free = shieldAction(env.world(), Vec2(5, 5), {4.0, 0.0}, r);
    EXPECT_NEAR(free.length, 4.0, 1e-9);
    EXPECT_NEAR(free.heading, 0.0, 1e-9);
}
