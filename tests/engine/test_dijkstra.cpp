#include <gtest/gtest.h>

#include "oracle/dijkstra_planner.h"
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
            expectPerfect(env, p, seed * 10 + ep,
                          "level " + std::to_string(g.level) + " map " + std::to_string(g.seed) + " episode " + std::to_string(ep));
    }
}

INSTANTIATE_TEST_SUITE_P(Levels, DijkstraGenerated, ::testing::Values(1, 2, 3, 4));

// Round 1's benchmark built 0.5-unit cells over any world: 400 million on the largest one a file
// may describe (issue 16). Now the grid keeps to its budget, says so, and still flies.
TEST(Dijkstra, TheLargestWorldStaysWithinTheGridBudget) {
    Scenario s;
    s.name = "largest";
    s.world.width = s.world.height = 10000;
    s.goal.mean = Vec2(9900, 9900);
    s.targets.route.gridCell = 5.0;  // the validator's own budget for the route grid
    s.targets.prior.min = Vec2(100, 100);
    s.targets.prior.max = Vec2(110, 110);
    s.uav.start = Vec2(60, 60);
    s.episode.maxSteps = 30;
    Environment env(s, MissionOptions{false});
    DijkstraPlanner p(env);
    EXPECT_LE(double(p.grid().size()), DijkstraConfig::kMaxCells * 1.01);
    EXPECT_NE(p.notice().find("cells"), std::string::npos) << p.notice();
    const EpisodeOutcome o = runEpisode(env, p, 1);
    EXPECT_EQ(o.obstacleHits, 0);
    Environment env1(loadShipped("env1.json"));
    DijkstraPlanner small(env1);
    EXPECT_TRUE(small.notice().empty()) << small.notice();
}
