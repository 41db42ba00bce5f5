// Problems in the operator's words (scenario/describe.h), and the axis ticks of every chart
// (render/axis.h).
#include <gtest/gtest.h>

#include <cmath>

#include "render/axis.h"
#include "scenario/describe.h"
#include "scenario/validate.h"

using namespace seeker;

TEST(Describe, AnObstacleOnTheUavStartIsNamedByShapeAndPlace) {
    Scenario s;
    s.obstacles.push_back(CircleObstacle{{40, 40}, 1.0});
    s.obstacles.push_back(CircleObstacle{s.uav.start, 2.0});
    bool named = false;
    for (const Diagnostic& d : validateScenario(s)) {
        const std::string m = operatorMessage(s, d);
        EXPECT_EQ(m.find("obstacles["), std::string::npos) << m;
        if (m.find("Obstacle 2 (circle at") == 0 || m.find("obstacle 2 (circle at") != std::string::npos) named = true;
    }
    EXPECT_TRUE(named);
    EXPECT_EQ(describeField(s, "obstacles[0].radius"), "obstacle 1 (circle at 40.0, 40.0, radius 1.0)");
    EXPECT_EQ(describeField(s, "uav.start"), "the UAV start");
    EXPECT_EQ(describeField(s, "targets.prior.points[2]"), "the targets' prior area");
    Diagnostic d;
    d.path = "goal.sigma";
    d.message = "lies inside obstacles[1]";
    EXPECT_EQ(operatorMessage(s, d), "The goal area: lies inside obstacle 2 (circle at 27.0, 10.0, radius 2.0)");
}

TEST(Axis, TicksAreNiceStepsAndPlainNumbers) {
    const AxisTicks t = niceAxis(-3.33e-10, 2e-9, 5);
    for (double v : t.values) EXPECT_EQ(tickLabel(v, t.step).find('e'), std::string::npos) << tickLabel(v, t.step);
    const AxisTicks p = niceAxis(0, 100, 5);
    EXPECT_EQ(p.min, 0);
    EXPECT_EQ(p.max, 100);
    EXPECT_EQ(p.step, 20);
    const AxisTicks big = niceAxis(0, 190000, 4);
    EXPECT_EQ(big.max, 200000);
    EXPECT_EQ(tickLabel(150000, 50000), "150k");
    EXPECT_EQ(tickLabel(1500, 500), "1500");
    EXPECT_EQ(tickLabel(0.25, 0.05), "0.25");
    EXPECT_EQ(tickLabel(2.5e6, 5e5), "2.5M");
    const AxisTicks flat = niceAxis(3, 3, 5);  // one value: a range of one
    EXPECT_LT(flat.min, flat.max);
    const AxisTicks bad = niceAxis(std::nan(""), 1, 5);
    EXPECT_EQ(bad.min, 0);
}
