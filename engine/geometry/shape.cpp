#include "geometry/shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seeker {

Shape Shape::circle(const Vec2& c, double r) {
    Shape s;
    s.isCircle = true;
    s.center = c;
    s.radius = r;
    s.box = {c - Vec2(r, r), c + Vec2(r, r)};
    return s;
}

Shape Shape::polygon(std::vector<Vec2> ccwVerts) {
    Shape s;
    s.verts = std::move(ccwVerts);
    if (s.verts.empty()) return s;  // no area: callers validate polygons first
    Vec2 lo = s.verts.front(), hi = s.verts.front();
    Vec2 sum(0, 0);
    for (const auto& v : s.verts) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
        sum += v;
    }
    s.center = sum / double(s.verts.size());
    s.box = {lo, hi};
    return s;
}

double signedDistance(const std::vector<Shape>& pieces, const Vec2& p) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& s : pieces) best = std::min(best, signedDistance(s, p));
    return best;
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

double signedDistance(const Shape& s, const Vec2& p) {
    if (s.isCircle) return (p - s.center).norm() - s.radius;
    const size_t n = s.verts.size();
    bool inside = true;
    double best = std::numeric_limits<double>::infinity();
    double insideDepth = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = s.verts[i];
        const Vec2& b = s.verts[(i + 1) % n];
        const Vec2 e = b - a;
        const double len = e.norm();
        const double side = cross(e, p - a) / len;  // > 0: inner side for CCW
        if (side < 0) inside = false;
        insideDepth = std::min(insideDepth, side);
        best = std::min(best, pointSegmentDistance(p, a, b));
    }
    return inside ? -insideDepth : best;
}

namespace {

// Smallest t in [0, 1] with |p0 + t d - c| = R, entering (ray starts outside).
std::optional<double> rayCircleEnter(const Vec2& p0, const Vec2& d, const Vec2& c, double R) {
    const Vec2 m = p0 - c;
    const double a = d.squaredNorm();
    if (a <= 0) return std::nullopt;
    const double b = m.dot(d);
    const double cc = m.squaredNorm() - R * R;
    if (b > 0 && cc > 0) return std::nullopt;
    const double disc = b * b - a * cc;
    if (disc < 0) return std::nullopt;
    double t = (-b - std::sqrt(disc)) / a;
    if (t < 0) t = 0;
    if (t > 1) return std::nullopt;
    return t;
}

// Smallest t in [0, 1] where p0 + t d crosses segment [a, b].
std::optional<double> raySegment(const Vec2& p0, const Vec2& d, const Vec2& a, const Vec2& b) {
    const Vec2 e = b - a;
    const double den = cross(d, e);
    if (std::fabs(den) < 1e-300) return std::nullopt;
    const Vec2 w = a - p0;
    const double t = cross(w, e) / den;
    const double u = cross(w, d) / den;
    if (t < 0 || t > 1 || u < 0 || u > 1) return std::nullopt;
    return t;
}

}  // namespace

std::optional<double> sweepDisk(const Shape& s, const Vec2& p0, const Vec2& delta, double r) {
    const double d0 = signedDistance(s, p0);
    if (d0 <= r) {
        // Already touching: only a move that leads further in counts as contact.
        Vec2 away;
        if (s.isCircle) {
            away = p0 - s.center;
        } else {
            // Direction from the closest boundary feature toward p0 (outward normal when inside).
            double best = std::numeric_limits<double>::infinity();
            const size_t n = s.verts.size();
            for (size_t i = 0; i < n; ++i) {
                const Vec2& a = s.verts[i];
                const Vec2& b = s.verts[(i + 1) % n];
                const Vec2 e = b - a;
                const double len2 = e.squaredNorm();
                const double t = std::clamp((p0 - a).dot(e) / len2, 0.0, 1.0);
                const Vec2 q = a + t * e;
                const double dist = (p0 - q).norm();
                if (dist < best) {
                    best = dist;
                    away = d0 < 0 || dist < 1e-12 ? Vec2(e.y(), -e.x()) : Vec2(p0 - q);
                }
            }
        }
        if (away.dot(delta) >= 0) return std::nullopt;
        return 0.0;
    }
    if (delta.squaredNorm() <= 0) return std::nullopt;
    if (s.isCircle) return rayCircleEnter(p0, delta, s.center, s.radius + r);
    std::optional<double> best;
    const size_t n = s.verts.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = s.verts[i];
        const Vec2& b = s.verts[(i + 1) % n];
        const Vec2 e = b - a;
        const Vec2 normal = Vec2(e.y(), -e.x()).normalized();  // outward for CCW
        if (normal.dot(delta) < 0) {
            if (auto t = raySegment(p0, delta, a + r * normal, b + r * normal))
                if (!best || *t < *best) best = t;
        }
        if (r > 0)
            if (auto t = rayCircleEnter(p0, delta, a, r))
                if (!best || *t < *best) best = t;
    }
    return best;
}

std::optional<double> rayEnter(const Shape& s, const Vec2& origin, const Vec2& dir, double maxLen) {
    if (signedDistance(s, origin) <= 0) return 0.0;
    auto t = sweepDisk(s, origin, dir * maxLen, 0.0);
    if (!t) return std::nullopt;
    return *t * maxLen;
}

bool shapesCloserThan(const Shape& a, const Shape& b, double gap) {
    if (!a.box.inflated(gap).overlaps(b.box)) return false;
    if (a.isCircle && b.isCircle) return (a.center - b.center).norm() < a.radius + b.radius + gap;
    if (a.isCircle) return signedDistance(b, a.center) < a.radius + gap;
    if (b.isCircle) return signedDistance(a, b.center) < b.radius + gap;
    // Two convex polygons: they intersect iff a vertex of one lies in the other or edges cross;
    // otherwise their distance is attained between a vertex and an edge.
    for (const auto& v : a.verts)
        if (signedDistance(b, v) < gap) return true;
    for (const auto& v : b.verts)
        if (signedDistance(a, v) < gap) return true;
    const size_t na = a.verts.size(), nb = b.verts.size();
    for (size_t i = 0; i < na; ++i) {
        const Vec2& p = a.verts[i];
        const Vec2 d = a.verts[(i + 1) % na] - p;
        for (size_t j = 0; j < nb; ++j)
            if (raySegment(p, d, b.verts[j], b.verts[(j + 1) % nb])) return true;
    }
    return false;
}

}  // namespace seeker
