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

namespace seeker {

TEST(Detection, ProbabilityMissAndDrawAgree) {
    SensingConfig c;
    c.detection = Detection::Probabilistic;
    c.dRef = 3.0;
    const Detector det(c);
    for (double d : {0.0, 2.0, 5.0, 9.9}) {
        const double D = det.confidence(d);
        const double p = det.detectionProbability(D);
        EXPECT_NEAR(p, 1.0 - std::exp(-D / 3.0), 1e-15) << d;
        EXPECT_NEAR(det.missProbability(D), 1.0 - p, 1e-12) << d;
        EXPECT_TRUE(det.detects(D, std::nextafter(p, 0.0))) << d;
        EXPECT_FALSE(det.detects(D, p)) << d;
    }
    EXPECT_EQ(det.detectionProbability(det.confidence(10.5)), 0.0);  // beyond r
    EXPECT_FALSE(det.detects(0.0, 0.0));
    SensingConfig dc;
    const Detector sure(dc);
    EXPECT_EQ(sure.detectionProbability(sure.confidence(9.0)), 1.0);
    EXPECT_EQ(sure.missProbability(sure.confidence(9.0)), 0.0);
    EXPECT_TRUE(sure.detects(sure.confidence(9.0), 0.999));
}

TEST(Detection, RangeAtProbabilityInvertsTheModel) {
    SensingConfig c;
    c.detection = Detection::Probabilistic;
    c.k = 512;
    c.dRef = 2.0;
    const Detector det(c);
    for (double p : {0.1, 0.5, 0.9}) {
        const double d = det.rangeAtProbability(p);
        if (d < c.foRadius) EXPECT_NEAR(det.detectionProbability(det.confidence(d)), p, 1e-12) << p;
    }
    EXPECT_GT(det.rangeAtProbability(0.1), det.rangeAtProbability(0.9));
    EXPECT_EQ(Detector(SensingConfig{}).rangeAtProbability(0.5), 10.0);
}

TEST(Detection, SweepWidthIsTheLateralRangeCurvesIntegral) {
    // A definite-range sensor looking often: W = 2r.
    SensingConfig c;
    EXPECT_NEAR(Detector(c).sweepWidth(1.0), 20.0, 0.05);
    // Looks farther apart than the field's chord at the edge miss some passes there.
    EXPECT_LT(Detector(c).sweepWidth(15.0), 19.5);
    // A sensor that misses: less than 2r, more the more often it looks.
    c.detection = Detection::Probabilistic;
    c.dRef = 40.0;  // p = 1 - exp(-D / 40): 0.99 at d0, ~0.03 at d = 10
    const double sparse = Detector(c).sweepWidth(4.0), dense = Detector(c).sweepWidth(1.0);
    EXPECT_GT(sparse, 0.0);
    EXPECT_LT(sparse, dense);
    EXPECT_LT(dense, 20.0);
    // Looking at a 1-unit grid of offsets by brute force gives the same integral.
    const Detector det(c);
    double brute = 0;
    const int n = 2000, phases = 200;
    for (int i = 0; i < n; ++i) {
        const double x = -10.0 + (i + 0.5) * 20.0 / n;
        double hit = 0;
        for (int ph = 0; ph < phases; ++ph) {
            double miss = 1;
            for (double y = -30.0 + (ph + 0.5) / phases * 4.0; y <= 30.0; y += 4.0)
                miss *= 1 - det.detectionProbability(det.confidence(std::hypot(x, y)));
            hit += 1 - miss;
        }
        brute += hit / phases * 20.0 / n;
    }
    EXPECT_NEAR(sparse, brute, 0.02 * brute);
    EXPECT_EQ(det.sweepWidth(0.0), 0.0);
}

TEST(Detection, TextsNameTheModel) {
    SensingConfig c;
    c.occlusion = Occlusion::Attenuate;
    c.attenuation = 0.25;
    c.detection = Detection::Probabilistic;
    c.dRef = 3;
    const Detector det(c);
    EXPECT_EQ(det.occlusionText(), "attenuate (0.25 per obstacle)");
    EXPECT_EQ(det.detectionText(), "probabilistic (d_ref 3)");
    EXPECT_EQ(det.confidenceText(), "D = 512 / max(d, 1.5)^4 within r = 10; visit at D >= 2 (d <= 4)");
}

}  // namespace seeker
