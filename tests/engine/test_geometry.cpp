#include <gtest/gtest.h>

#include <cmath>

#include "geometry/polygon.h"
#include "geometry/shape.h"
#include "world/world.h"

using namespace seeker;

namespace {

std::vector<Obstacle> oneOf(const Obstacle& o) { return {o}; }

Obstacle rotatedRect() {
    RectObstacle r;
    r.center = Vec2(20, 20);
    r.halfSize = Vec2(3, 1.5);
    r.angle = 0.7;
    return r;
}

Obstacle hexagon() {
    PolygonObstacle p;
    for (int k = 0; k < 6; ++k) p.points.push_back(Vec2(20, 20) + 2.5 * Vec2(std::cos(k * kPi / 3 + 0.2), std::sin(k * kPi / 3 + 0.2)));
    return p;
}

Obstacle decagon() {  // more vertices than one Box2D polygon holds
    PolygonObstacle p;
    for (int k = 0; k < 10; ++k) p.points.push_back(Vec2(20, 20) + 3.0 * Vec2(std::cos(k * kPi / 5), std::sin(k * kPi / 5)));
    return p;
}

Obstacle circle() {
    CircleObstacle c;
    c.center = Vec2(20, 20);
    c.radius = 2.5;
    return c;
}

}  // namespace

class SweepFromEveryDirection : public ::testing::TestWithParam<int> {};

TEST_P(SweepFromEveryDirection, StopsOutsideJustBeforeContact) {
    const Obstacle obs[] = {circle(), rotatedRect(), hexagon(), decagon()};
    const Obstacle& o = obs[GetParam()];
    World w(55, 55, oneOf(o));
    const Shape& s = w.shapes()[0];
    for (double radius : {0.0, 0.3, 1.0}) {
        for (int k = 0; k < 72; ++k) {
            const double ang = 2 * kPi * k / 72.0 + 0.013;
            const Vec2 dir(std::cos(ang), std::sin(ang));
            const Vec2 from = s.center + 8.0 * dir;
            // Aim at the centre, and slightly off it.
            for (double off : {0.0, 0.8}) {
                const Vec2 to = s.center + off * perpLeft(dir);
                const SweepResult r = w.sweep(from, to, radius);
                ASSERT_TRUE(r.hit) << "direction " << k << " radius " << radius;
                const double d = signedDistance(s, r.end);
                EXPECT_GE(d, radius) << "ended inside: direction " << k << " radius " << radius;
                EXPECT_LE(d, radius + 1e-4) << "stopped too early: direction " << k;
                // The stop lies on the segment.
                EXPECT_NEAR(pointSegmentDistance(r.end, from, to), 0.0, 1e-9);
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, SweepFromEveryDirection, ::testing::Values(0, 1, 2, 3));

TEST(Sweep, FreeMoveIsNotCut) {
    World w(55, 55, oneOf(circle()));
    const SweepResult r = w.sweep(Vec2(5, 5), Vec2(9, 8), 0.3);
    EXPECT_FALSE(r.hit);
    EXPECT_FALSE(r.clamped);
    EXPECT_EQ(r.end, Vec2(9, 8));
}

TEST(Sweep, MovingAwayFromContactIsFree) {
    World w(55, 55, oneOf(circle()));
    const Vec2 touching(20 + 2.5 + 0.3, 20);  // body exactly touching the circle
    const SweepResult away = w.sweep(touching, touching + Vec2(2, 0.5), 0.3);
    EXPECT_FALSE(away.hit);
    const SweepResult into = w.sweep(touching, touching - Vec2(2, 0), 0.3);
    EXPECT_TRUE(into.hit);
    EXPECT_NEAR((into.end - touching).norm(), 0.0, 1e-6);
}

TEST(Sweep, LeavingTheWorldIsCutAtTheEdgeAlongTheMove) {
    World w(55, 55, {});
    const SweepResult r = w.sweep(Vec2(53, 10), Vec2(57, 12), 0.3);
    EXPECT_TRUE(r.clamped);
    EXPECT_FALSE(r.hit);
    EXPECT_NEAR(r.end.x(), 55.0, 1e-12);
    EXPECT_NEAR(r.end.y(), 11.0, 1e-12);
    const SweepResult c = w.sweep(Vec2(1, 1), Vec2(-3, -1), 0.0);
    EXPECT_NEAR(c.end.x(), 0.0, 1e-12);
    EXPECT_NEAR(c.end.y(), 0.5, 1e-12);
}

TEST(RayCast, CircleMatchesAnalyticDistance) {
    World w(55, 55, oneOf(circle()));
    const Vec2 o(12, 17);
    for (int k = 0; k < 360; ++k) {
        const double ang = 2 * kPi * k / 360.0;
        const Vec2 d(std::cos(ang), std::sin(ang));
        // Analytic: |o + t d - c| = R.
        const Vec2 m = o - Vec2(20, 20);
        const double b = m.dot(d), c = m.squaredNorm() - 2.5 * 2.5;
        const double disc = b * b - c;
        const double expected = disc >= 0 && -b - std::sqrt(disc) >= 0 ? std::min(20.0, -b - std::sqrt(disc)) : 20.0;
        EXPECT_NEAR(w.rayObstacles(o, d, 20.0), expected, 2e-4) << "angle " << k;
    }
}

TEST(RayCast, AxisAlignedRectAndWalls) {
    RectObstacle r;
    r.center = Vec2(30, 10);
    r.halfSize = Vec2(2, 3);
    World w(55, 55, oneOf(r));
    EXPECT_NEAR(w.rayObstacles(Vec2(20, 10), Vec2(1, 0), 50), 8.0, 1e-4);
    EXPECT_NEAR(w.rayObstacles(Vec2(30, 0.5), Vec2(0, 1), 50), 6.5, 1e-4);
    EXPECT_NEAR(w.rayObstacles(Vec2(20, 20), Vec2(1, 0), 10), 10.0, 1e-6);  // misses
    EXPECT_NEAR(w.rayWithWalls(Vec2(50, 40), Vec2(1, 0), 10), 5.0, 1e-6);   // the edge at x = 55
    EXPECT_NEAR(w.rayWithWalls(Vec2(3, 40), Vec2(-1, 0), 10), 3.0, 1e-6);
    // Exactly on the edge: zero, not a Box2D assertion.
    EXPECT_NEAR(w.rayWithWalls(Vec2(55, 40), Vec2(1, 0), 10), 0.0, 1e-12);
}

TEST(RayCast, RotatedRectMatchesExactGeometry) {
    World w(55, 55, oneOf(rotatedRect()));
    const Shape& s = w.shapes()[0];
    for (int k = 0; k < 180; ++k) {
        const double ang = 2 * kPi * k / 180.0;
        const Vec2 d(std::cos(ang), std::sin(ang));
        const Vec2 o = s.center - 6.0 * d + Vec2(0.4, -0.2);
        auto exact = rayEnter(s, o, d, 12.0);
        EXPECT_NEAR(w.rayObstacles(o, d, 12.0), exact.value_or(12.0), 2e-4);
    }
}

TEST(WorldQueries, CrossingsAndPointQueries) {
    CircleObstacle a;
    a.center = Vec2(10, 10);
    a.radius = 1;
    CircleObstacle b = a;
    b.center = Vec2(20, 10);
    World w(55, 55, {a, b});
    EXPECT_EQ(w.obstaclesCrossed(Vec2(5, 10), Vec2(25, 10)), 2);
    EXPECT_EQ(w.obstaclesCrossed(Vec2(5, 10), Vec2(15, 10)), 1);
    EXPECT_EQ(w.obstaclesCrossed(Vec2(5, 12), Vec2(25, 12)), 0);
    EXPECT_EQ(w.obstaclesCrossed(Vec2(10, 10), Vec2(15, 10)), 1);  // starts inside
    EXPECT_EQ(w.obstacleNear(Vec2(10, 11.5), 0.0), -1);
    EXPECT_EQ(w.obstacleNear(Vec2(10, 11.5), 0.6), 0);
    EXPECT_EQ(w.obstacleNear(Vec2(20, 10), 0.0), 1);
    Rng rng(3);
    for (int k = 0; k < 200; ++k) {
        auto p = w.sampleFree(rng, Aabb{Vec2(8, 8), Vec2(22, 12)}, 0.5);
        ASSERT_TRUE(p);
        EXPECT_TRUE(w.isFree(*p, 0.5));
    }
}

TEST(Convexity, Polygons) {
    EXPECT_TRUE(isConvexPolygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
    bool ccw = true;
    EXPECT_TRUE(isConvexPolygon({{0, 0}, {0, 1}, {1, 1}, {1, 0}}, &ccw));
    EXPECT_FALSE(ccw);
    EXPECT_FALSE(isConvexPolygon({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}));
    EXPECT_FALSE(isConvexPolygon({{0, 0}, {1, 0}, {2, 0}, {1, 1}}));  // collinear
    // A pentagram turns one way at every vertex but winds twice.
    std::vector<Vec2> star;
    for (int k = 0; k < 5; ++k) star.push_back(Vec2(std::cos(k * 4 * kPi / 5), std::sin(k * 4 * kPi / 5)));
    EXPECT_FALSE(isConvexPolygon(star));
}
