// The agent environments (env/agent_environment.h, env/vector_environment.h): the same episode
// as the engine's Environment, the action forms, random missions, next-step autoreset, and the
// same batches whatever the number of threads.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "env/agent_environment.h"
#include "env/vector_environment.h"
#include "eval/evaluate.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {
MissionSource fixedSource(const std::string& name) {
    MissionSource s;
    s.fixed = Mission::build(loadShipped(name));
    return s;
}
}  // namespace

TEST(AgentEnvironment, UnitActionsFlyAsTheEnvironmentDoes) {
    AgentEnvironment a(fixedSource("search4.json"), ObservationKind::Paper, ActionKind::Unit);
    Environment e(loadShipped("search4.json"));
    Status error;
    ASSERT_TRUE((error = a.reset(9))) << error;
    e.reset(9);
    Rng rng(4);
    while (!e.done()) {
        const double u0 = rng.uniform(-1.2, 1.2), u1 = rng.uniform(-1.2, 1.2);
        const StepResult r = e.step(actionFromUnit(u0, u1, e.scenario().uav.maxStep));
        const StepResult& s = a.step(u0, u1);
        ASSERT_EQ(s.reward, r.reward);
        ASSERT_EQ(a.environment().uav(), e.uav());
        ASSERT_EQ(a.observation(), e.observation());
        ASSERT_EQ(s.terminated, r.terminated);
        ASSERT_EQ(s.truncated, r.truncated);
    }
    EXPECT_TRUE(a.done());
    EXPECT_EQ(a.outcome().steps, e.t());
}

TEST(AgentEnvironment, PaperActionsRoundTripAPlannersMoveToTheBit) {
    AgentEnvironment a(fixedSource("search3.json"), ObservationKind::Search, ActionKind::Paper);
    Status error;
    ASSERT_TRUE((error = a.reset(5))) << error;
    auto planner = makePlanner("belief-greedy", a.environment());
    planner->beginEpisode(5);
    Environment e(loadShipped("search3.json"));
    auto twin = makePlanner("belief-greedy", e);
    const EpisodeOutcome o = runEpisode(e, *twin, 5);
    while (!a.done()) {
        const auto v = a.toActionForm(planner->act(a.environment().observation()));
        a.step(v[0], v[1]);
    }
    EXPECT_EQ(a.outcome().steps, o.steps);
    EXPECT_EQ(a.outcome().visitedStep, o.visitedStep);
    EXPECT_EQ(a.outcome().distance, o.distance);
}

TEST(AgentEnvironment, SearchObservationIsWithinItsBounds) {
    AgentEnvironment a(fixedSource("search2.json"), ObservationKind::Search, ActionKind::Unit);
    const ObservationBounds b = a.observationBounds();
    ASSERT_EQ(int(b.low.size()), a.observationSize());
    Status error;
    Rng rng(2);
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        ASSERT_TRUE((error = a.reset(seed)));
        while (!a.done()) {
            a.step(rng.uniform(-1, 1), rng.uniform(-1, 1));
            for (size_t k = 0; k < b.low.size(); ++k) {
                ASSERT_GE(a.observation()[k], b.low[k]) << k;
                ASSERT_LE(a.observation()[k], b.high[k]) << k;
            }
        }
    }
}

TEST(AgentEnvironment, TheBeliefIsTheEpisodesWhicheverTheObservation) {
    for (ObservationKind k : {ObservationKind::Paper, ObservationKind::Search}) {
        AgentEnvironment a(fixedSource("search3.json"), k, ActionKind::Unit);
        Status error;
        ASSERT_TRUE((error = a.reset(4)));
        for (int t = 0; t < 20 && !a.done(); ++t) {
            a.step(0.7, -0.2);
            ASSERT_EQ(a.combinedBelief(), a.environment().belief()->combined()) << kObservationKindNames[size_t(k)];
        }
    }
}

TEST(AgentEnvironment, NonFiniteActionsAreNamed) {
    EXPECT_EQ(AgentEnvironment::actionProblem(0.1, 0.2), "");
    EXPECT_EQ(AgentEnvironment::actionProblem(std::nan(""), 0.2), "action[0] is NaN: an action must be finite");
    EXPECT_EQ(AgentEnvironment::actionProblem(0.1, -INFINITY), "action[1] is infinite: an action must be finite");
}

TEST(AgentEnvironment, RandomMissionsAreTrainingMissionsAndFollowTheSeed) {
    MissionSource s;
    s.random = RandomMissionFamily{1, 3, 1, 4, 55.0, 80.0};
    EXPECT_EQ(s.random->problem(), "");
    AgentEnvironment a(s, ObservationKind::Search, ActionKind::Unit), b(s, ObservationKind::Search, ActionKind::Unit);
    Status error;
    std::set<std::string> names;
    for (uint64_t seed = 0; seed < 6; ++seed) {
        const MissionConfig c = s.random->configFor(seed);
        EXPECT_EQ(missionSeedSet(c.seed), MissionSeedSet::Training);
        ASSERT_TRUE((error = a.reset(seed))) << error;
        ASSERT_TRUE((error = b.reset(seed))) << error;
        EXPECT_EQ(a.scenario().name, b.scenario().name);
        EXPECT_EQ(a.observation(), b.observation());
        names.insert(a.scenario().name);
    }
    EXPECT_GT(names.size(), 3u);
    EXPECT_NE((RandomMissionFamily{0, 2, 1, 3, 55, 55}).problem(), "");
    EXPECT_NE((RandomMissionFamily{1, 2, 3, 1, 55, 55}).problem(), "");
    EXPECT_NE((RandomMissionFamily{1, 2, 1, 3, 55, 1e9}).problem(), "");
}

TEST(VectorEnvironment, NextStepAutoresetAndTheSeedsThatFollow) {
    const int n = 3;
    VectorEnvironment v(std::vector<MissionSource>(n, fixedSource("search1.json")), ObservationKind::Search, ActionKind::Unit, 2);
    Status error;
    ASSERT_TRUE((error = v.reset({10, 11, 12}))) << error;
    std::vector<double> still(2 * n, 0.0);
    int ended = -1;
    for (int k = 0; k < 10000 && ended < 0; ++k) {
        ASSERT_TRUE((error = v.step(still.data()))) << error;
        for (int i = 0; i < n; ++i)
            if (v.terminations()[size_t(i)] || v.truncations()[size_t(i)]) ended = i;
    }
    ASSERT_GE(ended, 0);
    ASSERT_TRUE((error = v.step(still.data())));
    EXPECT_TRUE(v.wasReset()[size_t(ended)]);
    EXPECT_EQ(v.rewards()[size_t(ended)], 0.0);
    EXPECT_FALSE(v.terminations()[size_t(ended)] || v.truncations()[size_t(ended)]);
    EXPECT_EQ(v.at(ended).seed(), uint64_t(10 + ended + n));
    EXPECT_EQ(v.at(ended).environment().t(), 0);
}

TEST(VectorEnvironment, OneThreadOrTwoGiveTheSameBatches) {
    const int n = 5;
    std::vector<MissionSource> src(n, fixedSource("search4.json"));
    VectorEnvironment one(src, ObservationKind::Search, ActionKind::Unit, 1), two(src, ObservationKind::Search, ActionKind::Unit, 2);
    EXPECT_EQ(one.threads(), 1);
    EXPECT_EQ(two.threads(), 2);
    Status error;
    std::vector<uint64_t> seeds{3, 4, 5, 6, 7};
    ASSERT_TRUE((error = one.reset(seeds)));
    ASSERT_TRUE((error = two.reset(seeds)));
    Rng rng(8);
    std::vector<double> a(2 * n);
    for (int k = 0; k < 300; ++k) {
        for (double& x : a) x = rng.uniform(-1, 1);
        ASSERT_TRUE((error = one.step(a.data())));
        ASSERT_TRUE((error = two.step(a.data())));
        ASSERT_EQ(one.observations(), two.observations());
        ASSERT_EQ(one.rewards(), two.rewards());
        ASSERT_EQ(one.terminations(), two.terminations());
    }
}

TEST(VectorEnvironment, RefusesMixedObservationSizesAndWrongSeedCounts) {
    std::vector<MissionSource> src{fixedSource("env1.json"), fixedSource("env3-targets-5.json")};
    EXPECT_THROW(VectorEnvironment(src, ObservationKind::Paper, ActionKind::Unit), std::invalid_argument);
    VectorEnvironment ok(src, ObservationKind::Search, ActionKind::Unit, 1);
    Status error;
    EXPECT_FALSE((error = ok.reset({1})));
    EXPECT_NE(error.error.find("one seed per sub-environment (2)"), std::string::npos) << error;
    EXPECT_EQ(error.kind, ErrorKind::BadInput);
}
