#include <gtest/gtest.h>

#include "gen/generator.h"
#include "scenario/obstacle.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"

using namespace seeker;

TEST(Generator, ClutterRisesWithLevelAndMapsAreValid) {
    Scenario base;
    size_t last = 0;
    for (int level = 1; level <= 4; ++level) {
        GeneratorConfig g;
        g.level = level;
        g.seed = 5;
        auto s = generateScenario(g, base);
        ASSERT_TRUE(s);
        EXPECT_GT(s->obstacles.size(), last);
        last = s->obstacles.size();
        EXPECT_TRUE(validateScenario(*s).empty());
        // Non-overlapping with the gap, and clear of S0, the goal and the UAV start.
        std::vector<Shape> shapes;
        for (const auto& o : s->obstacles) shapes.push_back(makeShape(o));
        for (size_t i = 0; i < shapes.size(); ++i) {
            for (size_t j = i + 1; j < shapes.size(); ++j) EXPECT_FALSE(shapesCloserThan(shapes[i], shapes[j], g.gap * 0.999));
            EXPECT_GT(signedDistance(shapes[i], base.uav.start), base.uav.bodyRadius + 1.0);
            EXPECT_GT(signedDistance(shapes[i], base.goal.mean), 3 * base.goal.sigma);
        }
    }
}

TEST(Generator, SameSeedSameMap) {
    Scenario base;
    GeneratorConfig g;
    g.level = 3;
    g.seed = 42;
    auto a = generateScenario(g, base), b = generateScenario(g, base);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(scenarioToText(*a), scenarioToText(*b));
    g.seed = 43;
    auto c = generateScenario(g, base);
    EXPECT_NE(scenarioToText(*a), scenarioToText(*c));
}

TEST(Generator, RefusesBadLevel) {
    GeneratorConfig g;
    g.level = 5;
    Status err;
    EXPECT_FALSE(generateScenario(g, Scenario{}, &err));
    EXPECT_FALSE(err.ok);
    EXPECT_EQ(err.kind, ErrorKind::BadInput);
}
