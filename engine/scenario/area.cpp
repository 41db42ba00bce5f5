#include <algorithm>
#include <cmath>

#include "core/format.h"
#include "geometry/polygon.h"
#include "geometry/shape.h"
#include "scenario/scenario.h"

namespace seeker {

bool Area::contains(const Vec2& p) const {
    if (isRect()) return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
    return points.size() >= 3 && pointInPolygon(p, points);
}

Aabb Area::bounds() const {
    if (isRect()) return {min.cwiseMin(max), min.cwiseMax(max)};
    if (points.empty()) return {};
    Aabb b{points[0], points[0]};
    for (const auto& q : points) {
        b.lo = b.lo.cwiseMin(q);
        b.hi = b.hi.cwiseMax(q);
    }
    return b;
}

std::vector<Vec2> Area::outline() const {
    if (isRect()) return {min, {max.x(), min.y()}, max, {min.x(), max.y()}};
    std::vector<Vec2> pts = points;
    if (polygonSignedArea(pts) < 0) std::reverse(pts.begin(), pts.end());
    return pts;
}

double Area::area() const { return std::fabs(polygonSignedArea(outline())); }

Vec2 Area::centroid() const {
    if (isRect()) return 0.5 * (min + max);
    const double a = polygonSignedArea(points);
    if (points.empty()) return {0, 0};
    if (std::fabs(a) < 1e-12) {
        Vec2 sum(0, 0);
        for (const auto& q : points) sum += q;
        return sum / double(points.size());
    }
    Vec2 c(0, 0);
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec2& p = points[i];
        const Vec2& q = points[(i + 1) % points.size()];
        c += (p + q) * cross(p, q);
    }
    return c / (6.0 * a);
}

void Area::translate(const Vec2& d) {
    min += d;
    max += d;
    for (auto& q : points) q += d;
}

std::string describeArea(const Area& a) {
    if (a.isRect())
        return "rect [" + fmtNumber(a.min.x()) + ", " + fmtNumber(a.max.x()) + "] x [" + fmtNumber(a.min.y()) + ", " + fmtNumber(a.max.y()) + "]";
    const Vec2 c = a.centroid();
    return "polygon of " + std::to_string(a.points.size()) + " points around (" + fmtNumber(c.x()) + ", " + fmtNumber(c.y()) + ")";
}

}  // namespace seeker
