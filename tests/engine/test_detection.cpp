#include <gtest/gtest.h>

#include <cmath>

#include "sensing/detection.h"

using namespace seeker;

TEST(Detection, DefaultValuesAndVisitDistance) {
    SensingConfig c;
    Detector d(c);
    EXPECT_NEAR(d.dMax(), 512.0 / std::pow(1.5, 4), 1e-12);
    EXPECT_NEAR(d.dMax(), 101.135802, 1e-5);
    EXPECT_NEAR(d.confidence(1.0), d.dMax(), 1e-12);  // saturated below d0
    EXPECT_NEAR(d.confidence(4.0), 2.0, 1e-12);
    EXPECT_NEAR(d.confidence(8.0), 512.0 / 4096.0, 1e-12);
    EXPECT_NEAR(d.confidence(10.0), 0.0512, 1e-12);
    EXPECT_EQ(d.confidence(10.0001), 0.0);
    EXPECT_NEAR(d.visitDistance(), 4.0, 1e-12);
    EXPECT_TRUE(d.visits(d.confidence(4.0)));
    EXPECT_FALSE(d.visits(d.confidence(4.0001)));
}

TEST(Detection, OcclusionModes) {
    RectObstacle wall;
    wall.center = Vec2(20, 20);
    wall.halfSize = Vec2(0.5, 5);
    RectObstacle wall2 = wall;
    wall2.center = Vec2(22, 20);
    World w(55, 55, {wall, wall2});
    const Vec2 uav(17, 20), behindOne(21.2, 20), behindTwo(24, 20), clear(17, 23);
    SensingConfig c;
    {
        Detector d(c);  // none: senses through walls
        EXPECT_NEAR(d.sense(w, uav, behindOne), d.confidence(4.2), 1e-12);
        EXPECT_NEAR(d.sense(w, uav, clear), d.confidence(3.0), 1e-12);
    }
    c.occlusion = Occlusion::Block;
    {
        Detector d(c);
        EXPECT_EQ(d.sense(w, uav, behindOne), 0.0);
        EXPECT_NEAR(d.sense(w, uav, clear), d.confidence(3.0), 1e-12);
    }
    c.occlusion = Occlusion::Attenuate;
    c.attenuation = 0.5;
    {
        Detector d(c);
        EXPECT_NEAR(d.sense(w, uav, behindOne), 0.5 * d.confidence(4.2), 1e-12);
        EXPECT_NEAR(d.sense(w, uav, behindTwo), 0.25 * d.confidence(7.0), 1e-12);
        EXPECT_NEAR(d.sense(w, uav, clear), d.confidence(3.0), 1e-12);
    }
}
