// The motion law's particles that belief-lookahead scores its tours on (env/target_particles.h):
// in a formation, a member's visit says where the members still to visit are.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "planners/search_planners.h"
#include "env/target_particles.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {
// The particles' weighted mean, as of now.
Vec2 weightedMean(const TargetParticles& tp, const std::vector<Vec2>& now) {
    Vec2 m(0, 0);
    for (size_t i = 0; i < tp.size(); ++i) m += double(tp.weights()[i]) * now[i];
    return m;
}

// A target visited while another of the formation is still to visit and was never seen.
bool aMemberLeftUnseen(const Environment& env, size_t* visited) {
    bool unseen = false;
    *visited = env.targetCount();
    for (size_t i = 0; i < env.targetCount(); ++i) {
        if (env.visited(i) && *visited == env.targetCount()) *visited = i;
        if (!env.visited(i) && env.lastSeenStep(i, 0) < 0) unseen = true;
    }
    return unseen && *visited < env.targetCount();
}
}  // namespace

TEST(TargetParticles, AVisitedMemberOfAFormationSaysWhereTheRestAre) {
    // field3-noisy: a formation of three, a sensor that misses. Whenever a member is visited and
    // another was never seen, ten steps later the particles are centred where the formation can
    // have gone since the visit (the formation's radius plus its speed cap for ten steps), not
    // spread over the field from the grid belief, which takes each target on its own.
    const Scenario s = loadShipped("field3-noisy.json");
    Environment env(s);
    auto planner = makeSearchPlanner("belief-greedy", env);
    ASSERT_TRUE(planner);
    const UavKnowledge k(env);
    TargetParticles tp(k, 600);
    const double reach = 1.0 + s.targets.formation.radius + s.targets.motion.maxSpeed * 10.0 + 3.0;
    int cases = 0;
    std::vector<Vec2> now;
    for (uint64_t seed = 1; seed <= 40 && cases < 3; ++seed) {
        env.reset(seed);
        planner->beginEpisode(seed);
        tp.reset(seed);
        int since = -1;
        Vec2 at(0, 0);
        while (!env.done()) {
            env.step(planner->act(env.observation()));
            tp.update(k);
            size_t v = 0;
            if (!aMemberLeftUnseen(env, &v)) {
                since = -1;
                continue;
            }
            if (since < 0) since = env.t(), at = env.lastSeenPosition(v, 0);
            if (env.t() - since < 10) continue;
            tp.predict(0, now);
            const Vec2 m = weightedMean(tp, now);
            EXPECT_LE((m - at).norm(), reach) << "seed " << seed << " step " << env.t() << ": the particles' mean at (" << m.x() << ", " << m.y()
                                              << "), the visit at (" << at.x() << ", " << at.y() << ")";
            ++cases;
            break;
        }
    }
    EXPECT_GT(cases, 0) << "no episode left a member unseen after a visit: the test saw nothing";
}

// A cloud started again flies its episode again: with a team's radio, the groups' meetings of
// the last episode do not carry over (the first meeting of the next one redraws the cloud from the
// merged belief, as it did the first time).
TEST(TargetParticles, StartedAgainItRepeatsAnEpisodeWithCommsMeetings) {
    Scenario s = loadShipped("search1.json");
    s.uav.startArea.reset();
    s.uav.start = {12, 45};
    s.otherUavs.assign(1, s.uav);
    s.otherUavs[0].start = {12, 12};
    s.comms = CommsConfig{10.0};
    Environment env(s);
    const UavKnowledge k(env, 0);
    TargetParticles tp(k, 300);
    std::vector<std::vector<Vec2>> ends;
    std::vector<std::vector<float>> weights;
    for (int run = 0; run < 2; ++run) {
        env.reset(3);
        tp.reset(3);
        // UAV 1 flies to UAV 2 and back, and again: the groups meet (and part).
        for (int t = 0; t < 40 && !env.done(); ++t) {
            const Vec2 to = (t / 10) % 2 == 0 ? env.uav(1) : Vec2(12, 45);
            const Vec2 d = to - env.uav(0);
            env.step(std::vector<Action>{{std::min(5.0, std::max(0.0, d.norm() - 3.0)), std::atan2(d.y(), d.x())}, {}});
            tp.update(k);
        }
        ASSERT_GE(env.commsMerges(), 1) << "the groups never met";
        std::vector<Vec2> now;
        tp.predict(0, now);
        ends.push_back(now);
        weights.push_back(tp.weights());
    }
    for (size_t i = 0; i < ends[0].size(); ++i) {
        ASSERT_EQ(ends[0][i], ends[1][i]) << "particle " << i;
        ASSERT_EQ(weights[0][i], weights[1][i]) << "particle " << i;
    }
}

// The forecast at chosen steps is the step-by-step prediction's, on a field's cloud before and after
// it has learnt from what the UAV saw, with and without a speed cap.
TEST(TargetParticles, TheForecastAtChosenStepsIsTheStepByStepOnes) {
    for (const bool capped : {true, false}) {
        Scenario s = loadShipped("field3-noisy.json");
        if (!capped) s.targets.motion.maxSpeed = std::numeric_limits<double>::infinity();
        Environment env(s);
        const UavKnowledge k(env);
        TargetParticles tp(k, 500);
        env.reset(2);
        tp.reset(2);
        const std::vector<int> steps = {0, 1, 3, 11, 44, 60};
        for (int t = 0; t < 30 && !env.done(); ++t) {
            if (t % 10 == 0) {
                std::vector<Vec2> each, at;
                tp.predict(60, each);
                tp.predictAt(steps, at);
                for (size_t j = 0; j < steps.size(); ++j)
                    for (size_t i = 0; i < tp.size(); ++i)
                        ASSERT_LT((at[j * tp.size() + i] - each[size_t(steps[j]) * tp.size() + i]).norm(), 1e-6)
                            << "capped " << capped << " step " << t << " +" << steps[j] << " particle " << i;
            }
            env.step(Action{env.scenario().uav.maxStep, 0.5 * t});
            tp.update(k);
        }
    }
}
