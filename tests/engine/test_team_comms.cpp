// A team's radio (env/team_comms.h; SCALE.md, "Teams"): "comms" in files, Belief::merge, each
// group's own knowledge, merged when groups meet, and the team planners flying with it.
#include <gtest/gtest.h>

#include <cmath>

#include "belief/belief.h"
#include "env/environment.h"
#include "env/knowledge.h"
#include "planners/team_planners.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

// search1 (fo_radius 10, prior [0, 25]^2) flown by two UAVs at fixed starts.
Scenario pairAt(const Vec2& a, const Vec2& b, std::optional<double> range) {
    Scenario s = loadShipped("search1.json");
    s.uav.startArea.reset();
    s.uav.start = a;
    s.otherUavs.assign(1, s.uav);
    s.otherUavs[0].start = b;
    if (range) s.comms = CommsConfig{*range};
    return s;
}

void expectSameGrids(const Belief& a, const Belief& b, float tol, const char* what) {
    ASSERT_EQ(a.targets(), b.targets());
    for (size_t i = 0; i < a.targets(); ++i) {
        ASSERT_EQ(a.active(i), b.active(i)) << what;
        for (size_t c = 0; c < a.grid(i).size(); ++c) ASSERT_NEAR(a.grid(i)[c], b.grid(i)[c], tol) << what << ": target " << i << " cell " << c;
    }
}

}  // namespace

TEST(TeamCommsFile, ReadsBackAndSaysWhatIsWrongAndWhere) {
    Scenario s = pairAt({10, 40}, {40, 40}, 30.0);
    ASSERT_TRUE(validateScenario(s).empty());
    const auto j = scenarioToJson(s);
    ASSERT_EQ(j["comms"]["range"], 30.0);
    auto back = parseScenario(j.dump(), "comms.json");
    ASSERT_TRUE(back.ok()) << back.errors.front().str();
    ASSERT_TRUE(back.value->comms.has_value());
    EXPECT_EQ(back.value->comms->range, 30.0);
    EXPECT_EQ(scenarioHash(*back.value), scenarioHash(s));
    // Without comms, no "comms" is written (a file's hash is unchanged).
    EXPECT_EQ(scenarioToJson(pairAt({10, 40}, {40, 40}, std::nullopt)).count("comms"), 0u);
    auto bad = j;
    bad["comms"]["range"] = -5;
    auto r = parseScenario(bad.dump(), "comms.json");
    ASSERT_FALSE(r.ok());
    bool named = false;
    for (const auto& d : r.errors) named = named || d.path == "comms.range";
    EXPECT_TRUE(named) << r.errors.front().str();
    bad["comms"] = {{"range", 10}, {"bandwidth", 3}};
    EXPECT_FALSE(parseScenario(bad.dump(), "comms.json").ok());
}

TEST(TeamCommsBelief, MergingKeepsEachOnesMissesAndTheLaterSighting) {
    const Scenario s = loadShipped("search1.json");
    auto mission = Mission::build(s);
    const BeliefModel& m = *mission->belief();
    const Detector& det = mission->detector();
    const std::vector<int> none(3, -1);
    Belief a, b, both;
    for (Belief* x : {&a, &b, &both}) x->reset(m, 3);
    const Vec2 p(6, 6), q(18, 14);
    a.observe(m, det, p, {}, none);
    b.observe(m, det, q, {}, none);
    both.observe(m, det, p, {}, none);
    both.observe(m, det, q, {}, none);
    Belief merged = a;
    merged.merge(m, b, none, none);
    // Deterministic detection: the merge is what one belief sensing from both places holds.
    expectSameGrids(merged, both, 1e-6f, "merged misses");
    Belief again = merged;
    again.merge(m, merged, none, none);
    expectSameGrids(again, merged, 1e-6f, "merging what one knows already");
    // b sighted target 1 at step 4: its grid wins whatever a holds.
    Belief seer = b;
    seer.observe(m, det, q, {Sighting{1, Vec2(20, 12)}}, none);
    Belief told = a;
    told.merge(m, seer, {-1, -1, -1}, {-1, 4, -1});
    EXPECT_EQ(told.grid(1), seer.grid(1));
    EXPECT_FLOAT_EQ(told.at(1, m.cellOf(Vec2(20, 12))), 1.0f);
    // A target done for either is done.
    Belief done = a;
    done.observe(m, det, p, {}, std::vector<int>{-1, -1, 2});
    Belief m2 = b;
    m2.merge(m, done, none, none);
    EXPECT_FALSE(m2.active(2));
}

TEST(TeamCommsEnvironment, GroupsOutOfRangeKeepTheirOwnKnowledgeAndMergeOnContact) {
    // UAV 1 sits in the prior, UAV 0 far from it: out of range, UAV 0 learns nothing of what
    // UAV 1 senses until it flies within range.
    const Scenario s = pairAt({12, 45}, {12, 12}, 10.0);
    const auto problems = validateScenario(s);
    ASSERT_TRUE(problems.empty()) << problems.front().str();
    Environment env(s);
    uint64_t seed = 0;
    for (uint64_t k = 1; k <= 200 && !seed; ++k) {
        env.reset(k);
        for (size_t i = 0; i < env.targetCount(); ++i)
            if (env.seen(i)) seed = k;
    }
    ASSERT_NE(seed, 0u) << "no seed puts a target in UAV 2's sight";
    env.reset(seed);
    ASSERT_TRUE(env.commsLimited());
    EXPECT_FALSE(env.linked(0, 1));
    EXPECT_NE(env.belief(0), env.belief(1));
    for (size_t i = 0; i < env.targetCount(); ++i) {
        EXPECT_EQ(env.seen(i), env.seen(i, 1)) << "UAV 2 sees what the team sees";
        EXPECT_FALSE(env.seen(i, 0)) << "UAV 1 is 20 units from the prior";
        EXPECT_EQ(env.lastSeenStep(i, 0), -1);
    }
    const UavKnowledge k0(env, 0), k1(env, 1);
    EXPECT_EQ(k0.group(), 0);
    EXPECT_EQ(k1.group(), 1);
    EXPECT_FALSE(k0.linked(1));
    // UAV 0 flies to UAV 1 (5 a step) and UAV 1 holds: once within 10 they share one belief.
    int met = -1;
    for (int t = 0; t < 12 && met < 0 && !env.done(); ++t) {
        const Vec2 d = env.uav(1) - env.uav(0);
        env.step(std::vector<Action>{{std::min(5.0, std::max(0.0, d.norm() - 3.0)), std::atan2(d.y(), d.x())}, {}});
        if (env.linked(0, 1)) met = env.t();
    }
    ASSERT_GT(met, 0) << "the UAVs never came within range";
    EXPECT_EQ(env.commsMerges(), 1);
    EXPECT_EQ(env.belief(0), env.belief(1));
    for (size_t i = 0; i < env.targetCount(); ++i) {
        EXPECT_EQ(env.lastSeenStep(i, 0), env.lastSeenStep(i, 1));
    }
    // The copy of an environment copies each group's knowledge.
    Environment copy(env);
    EXPECT_EQ(copy.commsMerges(), 1);
    expectSameGrids(*copy.belief(0), *env.belief(0), 0.0f, "copied");
}

TEST(TeamCommsPlanners, ARangeThatAlwaysReachesFliesAsSharedAndAShortOneStillFinds) {
    const Scenario shared = pairAt({45, 52}, {41, 52}, std::nullopt);
    const auto problems = validateScenario(shared);
    ASSERT_TRUE(problems.empty()) << problems.front().str();
    Scenario wide = shared, shortRange = shared;
    wide.comms = CommsConfig{1000.0};
    shortRange.comms = CommsConfig{8.0};
    Environment es(shared), ew(wide), en(shortRange);
    for (const char* name : {"belief-greedy", "belief-lookahead"}) {
        auto ps = makeTeamPlanner(name, es), pw = makeTeamPlanner(name, ew), pn = makeTeamPlanner(name, en);
        ASSERT_TRUE(ps && pw && pn) << name;
        int found = 0, collisions = 0;
        for (uint64_t seed = 1; seed <= 5; ++seed) {
            const EpisodeOutcome os = runTeamEpisode(es, *ps, seed), ow = runTeamEpisode(ew, *pw, seed);
            EXPECT_EQ(os.steps, ow.steps) << name << " seed " << seed;
            EXPECT_EQ(os.visitedStep, ow.visitedStep) << name << " seed " << seed;
            EpisodeTrace trace;
            const EpisodeOutcome on = runTeamEpisode(en, *pn, seed, &trace);
            found += on.success ? 1 : 0;
            collisions += on.separationHits;
            const ReplayedEpisode again = replayTeamEpisode(shortRange, seed, trace.teamActions);
            EXPECT_EQ(again.outcome.visitedStep, on.visitedStep) << name;
        }
        EXPECT_GE(found, 3) << name << " with comms of 8";
        EXPECT_EQ(collisions, 0) << name;
    }
}
