#include "geometry/polygon.h"

#include <algorithm>
#include <cmath>

namespace seeker {

namespace {

int orient(const Vec2& a, const Vec2& b, const Vec2& c, double eps) {
    const double z = cross(b - a, c - a);
    const double scale = std::max({(b - a).norm(), (c - a).norm(), 1e-300});
    if (std::fabs(z) <= eps * scale) return 0;
    return z > 0 ? 1 : -1;
}

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
    return std::min(a.x(), b.x()) - 1e-12 <= p.x() && p.x() <= std::max(a.x(), b.x()) + 1e-12 && std::min(a.y(), b.y()) - 1e-12 <= p.y() &&
           p.y() <= std::max(a.y(), b.y()) + 1e-12;
}

// Closed segments a-b and c-d share a point.
bool segmentsTouch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    const double eps = 1e-12;
    const int o1 = orient(a, b, c, eps), o2 = orient(a, b, d, eps), o3 = orient(c, d, a, eps), o4 = orient(c, d, b, eps);
    if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0) {
        if (o1 != 0 || o2 != 0) return true;
    }
    if (o1 == 0 && onSegment(a, b, c)) return true;
    if (o2 == 0 && onSegment(a, b, d)) return true;
    if (o3 == 0 && onSegment(c, d, a)) return true;
    if (o4 == 0 && onSegment(c, d, b)) return true;
    return false;
}

std::vector<Vec2> ccwCopy(const std::vector<Vec2>& pts) {
    std::vector<Vec2> out = pts;
    if (polygonSignedArea(out) < 0) std::reverse(out.begin(), out.end());
    return out;
}

// Drops vertices where the outline goes straight on (they add nothing and upset convexity tests).
std::vector<Vec2> dropCollinear(std::vector<Vec2> pts) {
    bool changed = true;
    while (changed && pts.size() > 3) {
        changed = false;
        for (size_t i = 0; i < pts.size() && pts.size() > 3; ++i) {
            const Vec2& a = pts[(i + pts.size() - 1) % pts.size()];
            const Vec2& c = pts[(i + 1) % pts.size()];
            if (orient(a, pts[i], c, 1e-10) == 0) {
                pts.erase(pts.begin() + long(i));
                changed = true;
                break;
            }
        }
    }
    return pts;
}

bool pointInTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
}

// Ear clipping of a simple counter-clockwise polygon into triangles of vertex indices.
std::vector<std::vector<int>> triangulate(const std::vector<Vec2>& v) {
    std::vector<int> idx(v.size());
    for (size_t i = 0; i < v.size(); ++i) idx[i] = int(i);
    std::vector<std::vector<int>> tris;
    size_t guard = 0;
    while (idx.size() > 3 && guard++ < 4 * v.size() * v.size()) {
        bool clipped = false;
        const size_t n = idx.size();
        for (size_t k = 0; k < n; ++k) {
            const int ia = idx[(k + n - 1) % n], ib = idx[k], ic = idx[(k + 1) % n];
            const Vec2 &a = v[size_t(ia)], &b = v[size_t(ib)], &c = v[size_t(ic)];
            if (cross(b - a, c - b) <= 0) continue;  // reflex or flat: not an ear
            bool empty = true;
            for (size_t m = 0; m < n && empty; ++m) {
                const int im = idx[m];
                if (im == ia || im == ib || im == ic) continue;
                if (pointInTriangle(v[size_t(im)], a, b, c)) empty = false;
            }
            if (!empty) continue;
            tris.push_back({ia, ib, ic});
            idx.erase(idx.begin() + long(k));
            clipped = true;
            break;
        }
        if (!clipped) break;  // numerically degenerate rest: clip the flattest vertex
    }
    if (idx.size() >= 3) {
        for (size_t k = 1; k + 1 < idx.size(); ++k) tris.push_back({idx[0], idx[k], idx[k + 1]});
    }
    return tris;
}

bool convexIndexPolygon(const std::vector<Vec2>& v, const std::vector<int>& poly) {
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = v[size_t(poly[i])];
        const Vec2& b = v[size_t(poly[(i + 1) % n])];
        const Vec2& c = v[size_t(poly[(i + 2) % n])];
        if (cross(b - a, c - b) < -1e-12 * std::max(1.0, (b - a).norm() * (c - b).norm())) return false;
    }
    return true;
}

// The union of two pieces sharing the edge (p, q), or empty when they do not share it.
std::vector<int> mergeAcross(const std::vector<int>& A, const std::vector<int>& B) {
    const size_t na = A.size(), nb = B.size();
    for (size_t i = 0; i < na; ++i) {
        const int p = A[i], q = A[(i + 1) % na];
        for (size_t j = 0; j < nb; ++j) {
            if (B[j] != q || B[(j + 1) % nb] != p) continue;
            std::vector<int> out;
            // A from q around to p, then B from p around to q, without repeating p and q.
            for (size_t k = 0; k < na; ++k) out.push_back(A[(i + 1 + k) % na]);
            for (size_t k = 2; k < nb; ++k) out.push_back(B[(j + k) % nb]);
            return out;
        }
    }
    return {};
}

}  // namespace

double polygonSignedArea(const std::vector<Vec2>& pts) {
    double a = 0;
    for (size_t i = 0; i < pts.size(); ++i) a += cross(pts[i], pts[(i + 1) % pts.size()]);
    return 0.5 * a;
}

bool isConvexPolygon(const std::vector<Vec2>& pts, bool* ccw) {
    const size_t n = pts.size();
    if (n < 3) return false;
    int sign = 0;
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = pts[i];
        const Vec2& b = pts[(i + 1) % n];
        const Vec2& c = pts[(i + 2) % n];
        double z = cross(b - a, c - b);
        double scale = (b - a).norm() * (c - b).norm();
        if (scale <= 0 || std::fabs(z) <= 1e-12 * scale) return false;  // repeated or collinear
        int s = z > 0 ? 1 : -1;
        if (sign == 0)
            sign = s;
        else if (s != sign)
            return false;
    }
    // A star polygon turns the same way at every vertex but winds more than once.
    double turning = 0;
    for (size_t i = 0; i < n; ++i) {
        Vec2 e1 = pts[(i + 1) % n] - pts[i];
        Vec2 e2 = pts[(i + 2) % n] - pts[(i + 1) % n];
        turning += std::atan2(cross(e1, e2), e1.dot(e2));
    }
    if (std::fabs(std::fabs(turning) - 2 * kPi) > 1e-6) return false;
    if (ccw) *ccw = sign > 0;
    return true;
}

bool isSimplePolygon(const std::vector<Vec2>& pts, std::string* why, size_t* where) {
    auto fail = [&](const std::string& w, size_t at) {
        if (why) *why = w;
        if (where) *where = at;
        return false;
    };
    const size_t n = pts.size();
    if (n < 3) return fail("a polygon needs at least 3 points", 0);
    for (size_t i = 0; i < n; ++i)
        if ((pts[i] - pts[(i + 1) % n]).norm() <= 1e-12) return fail("repeats a point", i);
    for (size_t i = 0; i < n; ++i) {
        const Vec2 &a = pts[i], &b = pts[(i + 1) % n], &c = pts[(i + 2) % n];
        // Adjacent edges that fold back onto each other overlap.
        if (orient(a, b, c, 1e-12) == 0 && (a - b).dot(c - b) > 0) return fail("folds back on itself", (i + 1) % n);
    }
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = i + 1; j < n; ++j) {
            if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
            if (segmentsTouch(pts[i], pts[(i + 1) % n], pts[j], pts[(j + 1) % n]))
                return fail("crosses itself (edge from point " + std::to_string(i) + " meets edge from point " + std::to_string(j) + ")", i);
        }
    }
    if (std::fabs(polygonSignedArea(pts)) <= 1e-12) return fail("has no area", 0);
    return true;
}

bool pointInPolygon(const Vec2& p, const std::vector<Vec2>& pts) {
    bool in = false;
    const size_t n = pts.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 &a = pts[i], &b = pts[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < x) in = !in;
        }
    }
    return in;
}

std::vector<std::vector<Vec2>> convexPieces(const std::vector<Vec2>& input, size_t maxVertices) {
    const std::vector<Vec2> v = dropCollinear(ccwCopy(input));
    std::vector<std::vector<Vec2>> out;
    if (isConvexPolygon(v) && v.size() <= maxVertices) {
        out.push_back(v);
        return out;
    }
    std::vector<std::vector<int>> pieces = triangulate(v);
    // Merge greedily, largest gain first is not needed: any maximal merge is Hertel-Mehlhorn.
    bool merged = true;
    while (merged) {
        merged = false;
        for (size_t a = 0; a < pieces.size() && !merged; ++a)
            for (size_t b = a + 1; b < pieces.size() && !merged; ++b) {
                std::vector<int> u = mergeAcross(pieces[a], pieces[b]);
                if (u.empty() || u.size() > maxVertices || !convexIndexPolygon(v, u)) continue;
                // Drop vertices made collinear by the merge, if the piece stays valid.
                pieces[a] = u;
                pieces.erase(pieces.begin() + long(b));
                merged = true;
            }
    }
    for (const auto& pc : pieces) {
        std::vector<Vec2> poly;
        for (int i : pc) poly.push_back(v[size_t(i)]);
        poly = dropCollinear(poly);
        if (std::fabs(polygonSignedArea(poly)) > 1e-12) out.push_back(std::move(poly));
    }
    return out;
}

}  // namespace seeker
