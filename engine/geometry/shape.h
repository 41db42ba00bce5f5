#pragma once
// Exact (double) geometry of one obstacle: a disk or a convex polygon.
#include <optional>
#include <vector>

#include "core/vec.h"

namespace seeker {

struct Shape {
    bool isCircle = false;
    Vec2 center{0, 0};
    double radius = 0.0;      // circles
    std::vector<Vec2> verts;  // polygons, counter-clockwise
    Aabb box;

    static Shape circle(const Vec2& c, double r);
    static Shape polygon(std::vector<Vec2> ccwVerts);
};

// Signed distance to the union of pieces (exact outside; inside, at least as negative as the deepest piece).
double signedDistance(const std::vector<Shape>& pieces, const Vec2& p);

// Signed distance from p to the shape's boundary: negative inside.
double signedDistance(const Shape& s, const Vec2& p);

// The first t in [0, 1] at which a disk of radius r moving from p0 by delta touches s.
// A disk that already overlaps s counts as touching at t = 0 unless delta leads away.
std::optional<double> sweepDisk(const Shape& s, const Vec2& p0, const Vec2& delta, double r);

// Distance along the unit direction dir at which the ray from origin enters s (<= maxLen).
std::optional<double> rayEnter(const Shape& s, const Vec2& origin, const Vec2& dir, double maxLen);

// True when the two shapes come closer than gap (or intersect).
bool shapesCloserThan(const Shape& a, const Shape& b, double gap);

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace seeker
