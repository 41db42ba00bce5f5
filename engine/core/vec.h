#pragma once
// Double-precision 2-D vectors for everything the model computes; Box2D (float) is used
// only where its broad-phase answers a query, never as the source of truth for positions.
#include <Eigen/Core>
#include <cmath>

namespace seeker {

using Vec2 = Eigen::Vector2d;

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
inline Vec2 perpLeft(const Vec2& v) { return {-v.y(), v.x()}; }
inline bool isFinite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

struct Aabb {
    Vec2 lo{0, 0};
    Vec2 hi{0, 0};
    bool contains(const Vec2& p) const { return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y(); }
    bool overlaps(const Aabb& o) const { return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y(); }
    Aabb inflated(double r) const { return {lo - Vec2(r, r), hi + Vec2(r, r)}; }
};

constexpr double kPi = 3.14159265358979323846;

}  // namespace seeker
