#include "scenario/validate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "geometry/shape.h"
#include "json/field_io.h"
#include "json/json_reader.h"
#include "planning/grid.h"
#include "world/world.h"

namespace seeker {

namespace {

// Box2D welds vertices closer than half its linear slop (0.0025): keep well clear of that.
constexpr double kMinPolygonEdge = 0.01;

void add(std::vector<Diagnostic>& errs, const std::string& path, const std::string& msg, const std::string& related = {}) {
    Diagnostic d;
    d.path = path;
    d.message = msg;
    d.related = related;
    errs.push_back(d);
}

std::string obstaclePath(size_t i) { return jsonPathIndex("obstacles", i); }

void checkObstacle(const Obstacle& o, size_t i, std::vector<Diagnostic>& errs) {
    const std::string p = obstaclePath(i);
    if (auto c = std::get_if<CircleObstacle>(&o)) {
        if (!isFinite(c->center)) add(errs, p + ".center", "must hold finite numbers");
        if (!std::isfinite(c->radius) || c->radius <= 0) add(errs, p + ".radius", "must be > 0, found " + fmtNumber(c->radius));
    } else if (auto r = std::get_if<RectObstacle>(&o)) {
        if (!isFinite(r->center)) add(errs, p + ".center", "must hold finite numbers");
        if (!isFinite(r->halfSize) || r->halfSize.x() <= 0 || r->halfSize.y() <= 0)
            add(errs, p + ".half_size", "must be > 0 in both directions");
        if (!std::isfinite(r->angle)) add(errs, p + ".angle", "must be a finite number");
    } else {
        const auto& pts = std::get<PolygonObstacle>(o).points;
        if (pts.size() < 3) return add(errs, p + ".points", "a polygon needs at least 3 points, found " + std::to_string(pts.size()));
        if (pts.size() > ScenarioLimits::maxPolygonPoints)
            return add(errs, p + ".points", "more than " + std::to_string(ScenarioLimits::maxPolygonPoints) + " points");
        for (size_t k = 0; k < pts.size(); ++k)
            if (!isFinite(pts[k])) return add(errs, jsonPathIndex(p + ".points", k), "must hold finite numbers");
        if (!isConvexPolygon(pts)) return add(errs, p + ".points", "the polygon must be convex, without repeated or collinear points");
        for (size_t k = 0; k < pts.size(); ++k)
            if ((pts[k] - pts[(k + 1) % pts.size()]).norm() < kMinPolygonEdge)
                return add(errs, jsonPathIndex(p + ".points", k), "edge to the next point is shorter than " + fmtNumber(kMinPolygonEdge));
        if (std::fabs(polygonSignedArea(pts)) < 1e-4) add(errs, p + ".points", "the polygon has no area");
    }
}

}  // namespace

std::vector<Diagnostic> validateFieldRanges(const Scenario& sc) {
    std::vector<Diagnostic> errs;
    Scenario s = sc;
    RangeChecker rc("", errs);
    s.groups(rc);
    return errs;
}

std::vector<Diagnostic> validateObstacleShapes(const std::vector<Obstacle>& obstacles) {
    std::vector<Diagnostic> errs;
    for (size_t i = 0; i < obstacles.size(); ++i) checkObstacle(obstacles[i], i, errs);
    return errs;
}

std::vector<Diagnostic> validateDraft(const Scenario& s) {
    std::vector<Diagnostic> errs = validateFieldRanges(s);
    if (s.obstacles.size() > ScenarioLimits::maxObstacles)
        add(errs, "obstacles", "more than " + std::to_string(ScenarioLimits::maxObstacles) + " obstacles");
    for (size_t i = 0; i < s.obstacles.size() && i < ScenarioLimits::maxObstacles; ++i) checkObstacle(s.obstacles[i], i, errs);
    return errs;
}

std::vector<Diagnostic> validateScenario(const Scenario& sc) {
    std::vector<Diagnostic> errs = validateDraft(sc);
    const Scenario& s = sc;
    if (!errs.empty()) return errs;  // geometry below needs sane numbers

    const double X = s.world.width, Y = s.world.height;
    const std::string worldText = "[0, " + fmtNumber(X) + "] x [0, " + fmtNumber(Y) + "]";
    std::vector<Shape> shapes;
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
        shapes.push_back(makeShape(s.obstacles[i]));
        const Aabb& b = shapes.back().box;
        const double tol = 1e-9 * std::max(X, Y);
        if (b.lo.x() < -tol || b.lo.y() < -tol || b.hi.x() > X + tol || b.hi.y() > Y + tol)
            add(errs, obstaclePath(i), "lies (partly) outside the world " + worldText);
    }

    const StartZone& z = s.startZone;
    bool zoneOk = true;
    if (!(z.min.x() < z.max.x() && z.min.y() < z.max.y())) {
        add(errs, "start_zone", "min must lie below and left of max");
        zoneOk = false;
    } else if (z.min.x() < 0 || z.min.y() < 0 || z.max.x() > X || z.max.y() > Y) {
        add(errs, "start_zone", "must lie inside the world " + worldText);
        zoneOk = false;
    }
    if (zoneOk) {
        Shape zone = Shape::polygon({z.min, {z.max.x(), z.min.y()}, z.max, {z.min.x(), z.max.y()}});
        for (size_t i = 0; i < shapes.size(); ++i)
            if (shapesCloserThan(zone, shapes[i], 0.0)) add(errs, "start_zone", "overlaps " + obstaclePath(i), obstaclePath(i));
    }
    const Vec2& g = s.goal.mean;
    if (g.x() < 0 || g.y() < 0 || g.x() > X || g.y() > Y) add(errs, "goal.mean", "must lie inside the world " + worldText);
    const Vec2& u = s.uav.start;
    if (u.x() < 0 || u.y() < 0 || u.x() > X || u.y() > Y) {
        add(errs, "uav.start", "must lie inside the world " + worldText);
    } else {
        for (size_t i = 0; i < shapes.size(); ++i)
            if (signedDistance(shapes[i], u) < s.uav.bodyRadius)
                add(errs, "uav.start", std::string(signedDistance(shapes[i], u) < 0 ? "lies inside " : "is within the body radius of ") +
                                           obstaclePath(i),
                    obstaclePath(i));
    }
    const double cell = s.targets.route.gridCell;
    if (std::ceil(X / cell) * std::ceil(Y / cell) > double(ScenarioLimits::maxRouteGridCells))
        add(errs, "targets.route.grid_cell", "too fine for this world: over " +
                                                 std::to_string(ScenarioLimits::maxRouteGridCells) + " cells; use a larger cell");
    if (!errs.empty()) return errs;

    // Is there a route for the targets? Free cells of S0 and of the goal area must connect.
    World world(s);
    OccupancyGrid grid(world, cell, s.targets.route.clearance);
    std::set<int> startComponents;
    for (int idx = 0; idx < int(grid.size()); ++idx) {
        const Vec2 c = grid.center(idx);
        if (!grid.blocked(idx) && c.x() >= z.min.x() && c.x() <= z.max.x() && c.y() >= z.min.y() && c.y() <= z.max.y())
            startComponents.insert(grid.component(idx));
    }
    if (startComponents.empty()) {
        const int near = grid.nearestFree(0.5 * (z.min + z.max));
        if (near >= 0 && Aabb{z.min, z.max}.inflated(cell).contains(grid.center(near))) startComponents.insert(grid.component(near));
    }
    if (startComponents.empty()) {
        add(errs, "start_zone", "has no room for targets: every point is within targets.route.clearance of an obstacle");
        return errs;
    }
    const double reach = std::max({3.0 * s.goal.sigma, s.targets.formation.radius, 1.5 * cell});
    bool connected = false;
    const Vec2 gc(std::clamp(g.x(), 0.0, X), std::clamp(g.y(), 0.0, Y));
    for (int comp : startComponents) {
        const int near = grid.nearestFree(gc, comp);
        if (near >= 0 && (grid.center(near) - gc).norm() <= reach + cell) connected = true;
    }
    if (!connected)
        add(errs, "goal", "no obstacle-free route from start_zone to the goal area (obstacles inflated by targets.route.clearance = " +
                              fmtNumber(s.targets.route.clearance) + ")",
            "obstacles");
    return errs;
}

}  // namespace seeker
