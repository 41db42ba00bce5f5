#include <gtest/gtest.h>

#include <cmath>

#include "env/environment.h"
#include "env/rollout.h"
#include "test_util.h"

using namespace seeker;

namespace {

Action toward(const Vec2& from, const Vec2& to, double maxStep) {
    const Vec2 d = to - from;
    Action a;
    a.length = std::min(maxStep, d.norm());
    a.heading = std::atan2(d.y(), d.x());
    return a;
}

Scenario openField() {
    Scenario s;
    s.obstacles.clear();
    return s;
}

}  // namespace

TEST(Environment, TargetTermIsMinusTheMissingConfidenceOfUnvisitedTargets) {
    Environment env(openField());
    env.reset(3);
    const StepResult r = env.step(Action{0.0, 0.0});
    double expected = 0;
    for (size_t i = 0; i < env.targetCount(); ++i)
        if (!env.visited(i)) expected -= env.detector().dMax() - env.confidence(i);
    EXPECT_DOUBLE_EQ(r.terms.target, expected);
    EXPECT_EQ(r.terms.obstacle, 0.0);
    EXPECT_EQ(r.terms.boundary, 0.0);
    EXPECT_EQ(r.terms.progress, 0.0);
    EXPECT_EQ(r.terms.visit, 0.0);
    EXPECT_DOUBLE_EQ(r.reward, r.terms.total());
    // Far from every target: the full penalty, D = 0 outside the field of observation.
    EXPECT_NEAR(r.terms.target, -3 * env.detector().dMax(), 1e-9);
}

TEST(Environment, ObstacleHitAndBoundaryPenalties) {
    Scenario s = openField();
    s.obstacles.push_back(CircleObstacle{Vec2(27, 15), 1.0});
    Environment env(s);
    env.reset(1);
    const StepResult hit = env.step(Action{5.0, kPi / 2});
    EXPECT_TRUE(hit.info.obstacleHit);
    EXPECT_EQ(hit.info.obstacle, 0);
    EXPECT_DOUBLE_EQ(hit.terms.obstacle, -400.0);
    EXPECT_LT(env.uav().y(), 15 - 1.0 - 0.3 + 1e-9);
    EXPECT_GT(env.uav().y(), 15 - 1.0 - 0.3 - 1e-4);
    EXPECT_EQ(env.obstacleHits(), 1);

    Scenario b = openField();
    b.uav.start = Vec2(2.0, 30);
    Environment e2(b);
    e2.reset(1);
    const StepResult edge = e2.step(Action{1.5, kPi});  // ends at x = 0.5, within the 1.0 margin
    EXPECT_TRUE(edge.info.nearBoundary);
    EXPECT_DOUBLE_EQ(edge.terms.boundary, -800.0);
    const StepResult out = e2.step(Action{5.0, kPi});  // leaves the world: cut at x = 0
    EXPECT_TRUE(out.info.clampedAtEdge);
    EXPECT_NEAR(e2.uav().x(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(out.terms.boundary, -800.0);
}

// The last move is the displacement as flown (an obstacle stops it short), zero after a reset,
// and a copy of the environment keeps it.
TEST(Environment, TheLastMoveIsTheDisplacementFlown) {
    Scenario s = openField();
    s.obstacles.push_back(CircleObstacle{Vec2(27, 15), 1.0});
    Environment env(s);
    env.reset(1);
    EXPECT_EQ(env.lastMove(), Vec2(0, 0));
    const Vec2 start = env.uav();
    env.step(Action{5.0, kPi / 2});  // into the obstacle: stopped short of 5
    EXPECT_EQ(env.lastMove(), env.uav() - start);
    EXPECT_LT(env.lastMove().norm(), 4.0);
    const Environment copy(env);
    EXPECT_EQ(copy.lastMove(), env.lastMove());
    const Vec2 before = env.uav();
    env.step(Action{3.0, kPi});
    EXPECT_NEAR((env.lastMove() - Vec2(-3.0, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(env.lastMove(), env.uav() - before);
    env.reset(2);
    EXPECT_EQ(env.lastMove(), Vec2(0, 0));
}

TEST(Environment, TerminatesWhenEveryTargetIsVisited) {
    Scenario s = openField();
    s.targets.count = 2;
    s.targets.prior.min = Vec2(30, 20);
    s.targets.prior.max = Vec2(34, 24);
    Environment env(s);
    env.reset(11);
    StepResult r;
    int guard = 0;
    while (!env.done() && guard++ < 200) {
        size_t next = env.visited(0) ? 1 : 0;
        r = env.step(toward(env.uav(), env.target(next), s.uav.maxStep));
    }
    EXPECT_TRUE(r.terminated);
    EXPECT_FALSE(r.truncated);
    EXPECT_LT(env.t(), s.episode.maxSteps);
    EXPECT_TRUE(env.visited(0) && env.visited(1));
    EXPECT_EQ(r.terms.target, 0.0);  // no unvisited target left to penalise
    // Stepping a finished episode changes nothing.
    const Vec2 p = env.uav();
    const int t = env.t();
    const StepResult after = env.step(Action{5.0, 0.0});
    EXPECT_TRUE(after.terminated);
    EXPECT_EQ(env.uav(), p);
    EXPECT_EQ(env.t(), t);
}

TEST(Environment, TimeLimitIsTruncationNotTermination) {
    Scenario s = openField();
    s.episode.maxSteps = 5;
    Environment env(s);
    env.reset(2);
    StepResult r;
    for (int k = 0; k < 5; ++k) {
        EXPECT_FALSE(env.done());
        r = env.step(Action{0.0, 0.0});
        if (k < 4) EXPECT_FALSE(r.truncated);
    }
    EXPECT_TRUE(r.truncated);
    EXPECT_FALSE(r.terminated);
    EXPECT_TRUE(env.done());
}

TEST(Environment, ObservationLayoutIsReportedAndFilled) {
    Scenario s = seeker::test::loadShipped("env2.json");
    Environment env(s);
    const ObservationLayout& L = env.layout();
    EXPECT_EQ(L.size(), 3 + 9 * 3 + 16);
    EXPECT_EQ(L.signature(), "seeker-obs/1 uav_position:2 time:1 targets:3x9 rays:16");
    EXPECT_EQ(L.offset("uav_position"), 0);
    EXPECT_EQ(L.offset("time"), 2);
    EXPECT_EQ(L.offset("targets"), 3);
    EXPECT_EQ(L.offset("rays"), 30);
    env.reset(4);
    const auto& o = env.observation();
    ASSERT_EQ(int(o.size()), L.size());
    EXPECT_FLOAT_EQ(o[0], float(27.0 / 55.0));
    EXPECT_FLOAT_EQ(o[1], float(10.0 / 55.0));
    EXPECT_FLOAT_EQ(o[2], 0.0f);
    for (int k = 0; k < 16; ++k) {
        EXPECT_GE(o[size_t(30 + k)], 0.0f);
        EXPECT_LE(o[size_t(30 + k)], 1.0f);
    }
    // Straight down from (27, 10) the edge y = 0 is 10 away: exactly the FO radius.
    EXPECT_NEAR(o[size_t(30 + 12)], 1.0f, 1e-6);
    // A different target count changes the signature.
    Scenario s5 = seeker::test::loadShipped("env3-targets-5.json");
    Environment e5(s5);
    EXPECT_NE(e5.layout().signature(), L.signature());
}

TEST(Environment, SeenTargetSlotsCarryRelativePositionAndMemory) {
    Scenario s = openField();
    s.targets.count = 1;
    s.targets.prior.min = Vec2(30, 12);
    s.targets.prior.max = Vec2(32, 14);
    s.targets.motion.maxSpeed = 1e-6;  // practically still
    Environment env(s);
    env.reset(5);
    const auto& o = env.observation();
    const Vec2 rel = (env.target(0) - env.uav()) / 10.0;
    EXPECT_EQ(o[3], 1.0f);  // seen
    EXPECT_NEAR(o[4], env.confidence(0) / env.detector().dMax(), 1e-6);
    EXPECT_NEAR(o[5], rel.x(), 1e-6);
    EXPECT_NEAR(o[6], rel.y(), 1e-6);
    EXPECT_EQ(o[8], 1.0f);  // known (seen at some time)
    // Fly away out of range: the slot says unseen, but the memory of where it was stays.
    for (int k = 0; k < 4; ++k) env.step(Action{5.0, kPi});
    EXPECT_EQ(env.observation()[3], 0.0f);
    EXPECT_EQ(env.observation()[8], 1.0f);
    EXPECT_GT(env.observation()[11], 0.0f);  // steps since seen
}

TEST(ActionMap, ContinuousAndInRange) {
    // Displacement l (cos theta, sin theta) must vary continuously with u, also across theta's wrap.
    auto disp = [](double ux, double uy) {
        const Action a = actionFromUnit(ux, uy, 5.0);
        return Vec2(a.length * std::cos(a.heading), a.length * std::sin(a.heading));
    };
    for (double ux = -1; ux <= 1; ux += 0.05)
        for (double uy = -1; uy <= 1; uy += 0.05) {
            const Action a = actionFromUnit(ux, uy, 5.0);
            EXPECT_GE(a.length, 0.0);
            EXPECT_LE(a.length, 5.0);
            EXPECT_GE(a.heading, 0.0);
            EXPECT_LT(a.heading, 2 * kPi);
            EXPECT_LT((disp(ux + 1e-7, uy) - disp(ux, uy)).norm(), 1e-5);
            EXPECT_LT((disp(ux, uy + 1e-7) - disp(ux, uy)).norm(), 1e-5);
        }
    EXPECT_LT((disp(0.7, -1e-9) - disp(0.7, 1e-9)).norm(), 1e-6);
    EXPECT_LT(disp(1e-9, 1e-9).norm(), 1e-6);
    EXPECT_DOUBLE_EQ(actionFromUnit(1, 1, 5).length, 5.0);
    EXPECT_DOUBLE_EQ(actionFromUnit(0.3, 0.4, 5).length, 2.5);
}

TEST(Environment, ShapedRewardAddsProgressAndVisitTerms) {
    Scenario s = openField();
    s.targets.count = 1;
    s.targets.prior.min = Vec2(30, 16);
    s.targets.prior.max = Vec2(32, 18);
    s.targets.motion.maxSpeed = 1e-6;
    s.reward.variant = RewardVariant::Shaped;
    Environment env(s);
    env.reset(5);
    const double before = (env.target(0) - env.uav()).norm();
    const StepResult r = env.step(toward(env.uav(), env.target(0), 1.0));
    const double after = (env.target(0) - env.uav()).norm();
    EXPECT_NEAR(r.terms.progress, s.reward.progressWeight * (before - after), 1e-6);
    StepResult v;
    while (!env.done()) v = env.step(toward(env.uav(), env.target(0), 5.0));
    EXPECT_DOUBLE_EQ(v.terms.visit, s.reward.visitBonus);
}

TEST(Rollout, OutcomeCountsAgreeWithTheTrace) {
    Environment env(seeker::test::loadShipped("env4.json"));
    RandomPolicy p(5.0);
    EpisodeTrace tr;
    const EpisodeOutcome o = runEpisode(env, p, 9, &tr);
    EXPECT_EQ(int(tr.uav.size()), o.steps + 1);
    EXPECT_EQ(int(tr.hitSteps.size()), o.obstacleHits);
    double len = 0;
    for (size_t k = 1; k < tr.uav.size(); ++k) len += (tr.uav[k] - tr.uav[k - 1]).norm();
    EXPECT_NEAR(len, o.distance, 1e-9);
}
