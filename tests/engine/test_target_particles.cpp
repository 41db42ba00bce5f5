// The motion law's particles that belief-lookahead scores its tours on (env/target_particles.h):
// in a formation, a member's visit says where the members still to visit are.
#include <gtest/gtest.h>

#include <cmath>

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
