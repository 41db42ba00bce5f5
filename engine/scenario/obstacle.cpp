#include "scenario/obstacle.h"

#include <algorithm>
#include <cmath>

#include "geometry/polygon.h"

namespace seeker {

std::vector<Vec2> obstacleOutline(const Obstacle& o) {
    if (auto r = std::get_if<RectObstacle>(&o)) {
        const double c = std::cos(r->angle), s = std::sin(r->angle);
        const Vec2 ax(c, s), ay(-s, c);
        const double hx = r->halfSize.x(), hy = r->halfSize.y();
        return {r->center - hx * ax - hy * ay, r->center + hx * ax - hy * ay, r->center + hx * ax + hy * ay, r->center - hx * ax + hy * ay};
    }
    if (auto p = std::get_if<PolygonObstacle>(&o)) {
        std::vector<Vec2> pts = p->points;
        if (polygonSignedArea(pts) < 0) std::reverse(pts.begin(), pts.end());
        return pts;
    }
    return {};
}

const char* obstacleTypeName(const Obstacle& o) {
    switch (o.index()) {
        case 0: return "circle";
        case 1: return "rect";
        default: return "polygon";
    }
}

Shape makeShape(const Obstacle& o) {
    if (auto c = std::get_if<CircleObstacle>(&o)) return Shape::circle(c->center, c->radius);
    return Shape::polygon(obstacleOutline(o));
}

std::vector<Shape> makeShapes(const Obstacle& o) {
    const auto* pg = std::get_if<PolygonObstacle>(&o);
    if (!pg || isConvexPolygon(pg->points)) return {makeShape(o)};
    std::vector<Shape> out;
    for (auto& piece : convexPieces(pg->points, 8)) out.push_back(Shape::polygon(std::move(piece)));
    if (out.empty()) out.push_back(makeShape(o));
    return out;
}

Aabb obstacleBounds(const Obstacle& o) {
    if (std::get_if<CircleObstacle>(&o)) return makeShape(o).box;
    const auto pts = obstacleOutline(o);
    Aabb b{pts.front(), pts.front()};
    for (const auto& q : pts) {
        b.lo = b.lo.cwiseMin(q);
        b.hi = b.hi.cwiseMax(q);
    }
    return b;
}

}  // namespace seeker
