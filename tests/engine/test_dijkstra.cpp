#include <gtest/gtest.h>

#include "bench/dijkstra_planner.h"
#include "eval/evaluate.h"
#include "gen/generator.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {
void expectPerfect(Environment& env, DijkstraPlanner& p, uint64_t seed, const std::string& what) {
    const EpisodeOutcome o = runEpisode(env, p, seed);
    EXPECT_EQ(o.obstacleHits, 0) << what;
    EXPECT_EQ(o.visited, o.targets) << what;
    EXPECT_TRUE(o.terminated) << what;
}
}  // namespace

TEST(Dijkstra, ShippedScenariosNoHitsAllVisited) {
    for (const char* name : kShipped) {
        Environment env(loadShipped(name));
        DijkstraPlanner p(env);
        for (uint64_t seed = 1; seed <= 40; ++seed) expectPerfect(env, p, seed, std::string(name) + " seed " + std::to_string(seed));
    }
}

class DijkstraGenerated : public ::testing::TestWithParam<int> {};

TEST_P(DijkstraGenerated, HundredsOfMapsAndSeeds) {
    Scenario base;
    for (uint64_t seed = 1; seed <= 100; ++seed) {
        GeneratorConfig g;
        g.level = GetParam();
        g.seed = 7000 + seed;
        auto s = generateScenario(g, base);
        ASSERT_TRUE(s);
        Environment env(*s);
        DijkstraPlanner p(env);
        for (uint64_t ep = 0; ep < 2; ++ep)
            expectPerfect(env, p, seed * 10 + ep, "level " + std::to_string(g.level) + " map " + std::to_string(g.seed) + " episode " + std::to_string(ep));
    }
}

INSTANTIATE_TEST_SUITE_P(Levels, DijkstraGenerated, ::testing::Values(1, 2, 3, 4));
