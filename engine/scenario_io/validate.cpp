#include "scenario_io/validate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "geometry/polygon.h"
#include "scenario/obstacle.h"
#include "scenario_io/field_io.h"
#include "json/json_reader.h"
#include "grid/grid.h"
#include "world/world.h"

namespace seeker {

namespace {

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
        if (!isFinite(r->halfSize) || r->halfSize.x() <= 0 || r->halfSize.y() <= 0) add(errs, p + ".half_size", "must be > 0 in both directions");
        if (!std::isfinite(r->angle)) add(errs, p + ".angle", "must be a finite number");
    } else {
        const auto& pts = std::get<PolygonObstacle>(o).points;
        if (pts.size() < 3) return add(errs, p + ".points", "a polygon needs at least 3 points, found " + std::to_string(pts.size()));
        if (pts.size() > ScenarioLimits::maxPolygonPointsV2)
            return add(errs, p + ".points", "more than " + std::to_string(ScenarioLimits::maxPolygonPointsV2) + " points");
        for (size_t k = 0; k < pts.size(); ++k)
            if (!isFinite(pts[k])) return add(errs, jsonPathIndex(p + ".points", k), "must hold finite numbers");
        if (const size_t k = shortPolygonEdge(pts); k < pts.size())
            return add(errs, jsonPathIndex(p + ".points", k), "edge to the next point is shorter than " + fmtNumber(kMinPolygonEdge));
        std::string why;
        size_t where = 0;
        if (!isSimplePolygon(pts, &why, &where)) return add(errs, jsonPathIndex(p + ".points", where), "the polygon " + why);
        if (std::fabs(polygonSignedArea(pts)) < 1e-4) add(errs, p + ".points", "the polygon has no area");
    }
}

}  // namespace

std::vector<Diagnostic> validateFieldRanges(const Scenario& sc) {
    std::vector<Diagnostic> errs;
    Scenario s = sc;
    RangeChecker rc("", errs);
    s.groups(rc);
    if (s.geo) rc.group("geo", *s.geo);
    if (s.comms) rc.group("comms", *s.comms);
    if (!s.otherUavs.empty()) {
        // A team's first UAV is the file's uavs[0], not "uav".
        for (Diagnostic& d : errs)
            if (d.path.rfind("uav.", 0) == 0) d.path = "uavs[0]" + d.path.substr(3);
        for (int k = 1; k < s.teamSize(); ++k) {
            RangeChecker uc(jsonPathIndex("uavs", size_t(k)), errs);
            s.uavAt(k).fields(uc);
        }
    }
    return errs;
}

std::vector<Diagnostic> validateObstacleShapes(const std::vector<Obstacle>& obstacles) {
    std::vector<Diagnostic> errs;
    for (size_t i = 0; i < obstacles.size(); ++i) checkObstacle(obstacles[i], i, errs);
    return errs;
}

namespace {
// A text field that reaches terminals, SVG, reports and plans: no control characters (a NUL made
// invalid SVG and a report with a NUL byte; escape sequences reached the terminal raw), and in a
// description only line breaks and tabs.
void checkText(const std::string& text, const char* path, bool multiline, std::vector<Diagnostic>& errs) {
    for (size_t i = 0; i < text.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if ((c < 0x20 || c == 0x7f) && !(multiline && (c == '\n' || c == '\t'))) {
            char code[8];
            std::snprintf(code, sizeof code, "U+%04X", unsigned(c));
            add(errs, path,
                std::string("holds the control character ") + code + " at byte " + std::to_string(i) +
                    (multiline ? ": only line breaks and tabs may stand in it" : ": a name is one line of printable text"));
            return;
        }
    }
}
}  // namespace

namespace {
// A geo-referenced map must lie where its flight plans can be written: within the extent a
// local projection places (every exported coordinate finite) and clear of the poles.
void checkGeoExtent(const Scenario& s, std::vector<Diagnostic>& errs) {
    if (!s.geo || !(s.geo->metresPerUnit > 0) || !(s.world.width > 0) || !(s.world.height > 0)) return;
    const double w = s.world.width * s.geo->metresPerUnit, h = s.world.height * s.geo->metresPerUnit;
    if (std::max(w, h) > ScenarioLimits::maxGeoExtentMetres) {
        char km[96];
        std::snprintf(km, sizeof km, "%.1f x %.1f km", w / 1000.0, h / 1000.0);
        add(errs, "geo.metres_per_unit",
            "the map spans " + std::string(km) + " on the ground (world x metres_per_unit); Seeker places maps of up to " +
                fmtNumber(ScenarioLimits::maxGeoExtentMetres / 1000.0) + " km a side",
            "world");
        return;
    }
    const double reach = std::hypot(w, h) / 111320.0;  // degrees of latitude the map can reach from its origin
    if (std::fabs(s.geo->latitude) + reach > ScenarioLimits::maxGeoLatitudeReach)
        add(errs, "geo.latitude",
            "the map reaches within a degree of a pole (latitude " + fmtNumber(s.geo->latitude) + " and up to " +
                fmtNumber(std::round(reach * 10.0) / 10.0) + " degrees of map): its flight plans cannot be placed there");
}
}  // namespace

std::vector<Diagnostic> validateDraft(const Scenario& s) {
    std::vector<Diagnostic> errs = validateFieldRanges(s);
    checkText(s.name, "name", false, errs);
    checkText(s.description, "description", true, errs);
    if (s.obstacles.size() > ScenarioLimits::maxObstacles)
        add(errs, "obstacles", "more than " + std::to_string(ScenarioLimits::maxObstacles) + " obstacles");
    for (size_t i = 0; i < s.obstacles.size() && i < ScenarioLimits::maxObstacles; ++i) checkObstacle(s.obstacles[i], i, errs);
    checkGeoExtent(s, errs);
    if (s.teamSize() > ScenarioLimits::maxUavs)
        add(errs, "uavs", "has " + std::to_string(s.teamSize()) + " UAVs; a team has 1 to " + std::to_string(ScenarioLimits::maxUavs));
    return errs;
}

namespace {

struct Checked {
    const Scenario& s;
    std::vector<Diagnostic>& errs;
    std::string worldText;
    int rules;  // file format version whose rules apply
};

bool insideWorld(const Aabb& b, const Scenario& s) {
    const double tol = 1e-9 * std::max(s.world.width, s.world.height);
    return b.lo.x() >= -tol && b.lo.y() >= -tol && b.hi.x() <= s.world.width + tol && b.hi.y() <= s.world.height + tol;
}

// An area must lie in the world and keep at least 1 unit^2 free of obstacles inflated by margin.
bool checkAreaPlace(Checked& c, const World& world, const Area& a, const std::string& path, double margin, const char* marginName) {
    if (!insideWorld(a.bounds(), c.s)) {
        add(c.errs, path, "must lie inside the world " + c.worldText);
        return false;
    }
    if (c.rules < 2) return true;  // version 1: the start zone must be clear of obstacles instead
    const double free = freeArea(world, a, margin);
    if (free < kMinFreeArea) {
        add(c.errs, path,
            "has " + fmtNumber(free) + " unit^2 free of obstacles (kept " + fmtNumber(margin) + " away, " + marginName + "), less than the " +
                fmtNumber(kMinFreeArea) + " unit^2 needed",
            "obstacles");
        return false;
    }
    return true;
}

// Where UAV k's fields sit in the file: "uav" for a team of one, "uavs[k]" for a team.
std::string uavPath(const Scenario& s, int k) { return s.otherUavs.empty() ? std::string("uav") : jsonPathIndex("uavs", size_t(k)); }

void checkUavStart(Checked& c, const World& world, const std::vector<Shape>& shapes, const std::vector<int>& owner, int k) {
    const Scenario& s = c.s;
    const UavConfig& uav = s.uavAt(k);
    const std::string path = uavPath(s, k) + ".start";
    if (uav.startArea) {
        checkAreaPlace(c, world, *uav.startArea, path, uav.bodyRadius, "the body radius");
        return;
    }
    const Vec2& u = uav.start;
    if (u.x() < 0 || u.y() < 0 || u.x() > s.world.width || u.y() > s.world.height) {
        add(c.errs, path, "must lie inside the world " + c.worldText);
        return;
    }
    std::set<int> reported;
    for (size_t i = 0; i < shapes.size(); ++i) {
        const double d = signedDistance(shapes[i], u);
        if (d < uav.bodyRadius && reported.insert(owner[i]).second)
            add(c.errs, path, std::string(d < 0 ? "lies inside " : "is within the body radius of ") + obstaclePath(size_t(owner[i])),
                obstaclePath(size_t(owner[i])));
    }
}

// Two UAVs of a team starting at fixed points closer than their separation would collide at
// the start; UAVs sharing a launch area are placed apart each episode (teamStartsFor).
void checkTeamSeparation(Checked& c) {
    const Scenario& s = c.s;
    for (int a = 0; a < s.teamSize(); ++a)
        for (int b = a + 1; b < s.teamSize(); ++b) {
            const UavConfig &ua = s.uavAt(a), &ub = s.uavAt(b);
            if (ua.startArea || ub.startArea) continue;
            const double need = teamSeparation(ua, ub);
            if ((ua.start - ub.start).norm() < need)
                add(c.errs, uavPath(s, b) + ".start",
                    "is " + fmtNumber((ua.start - ub.start).norm()) + " from UAV " + std::to_string(a + 1) +
                        "'s start, closer than their separation " + fmtNumber(need) + " (the body radii plus 0.5)",
                    uavPath(s, a) + ".start");
        }
}

// Free route-grid cells whose centres lie in the area (the cell nearest its centre if none does).
std::set<int> componentsIn(const OccupancyGrid& grid, const Area& a) {
    std::set<int> comps;
    const Aabb b = a.bounds();
    const double cell = grid.cell();
    const int i0 = std::max(0, int(std::floor(b.lo.x() / cell))), i1 = std::min(grid.nx() - 1, int(std::floor(b.hi.x() / cell)));
    const int j0 = std::max(0, int(std::floor(b.lo.y() / cell))), j1 = std::min(grid.ny() - 1, int(std::floor(b.hi.y() / cell)));
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const int idx = grid.index(i, j);
            if (!grid.blocked(idx) && a.contains(grid.center(idx))) comps.insert(grid.component(idx));
        }
    if (comps.empty()) {
        const int near = grid.nearestFree(a.centroid());
        if (near >= 0 && b.inflated(cell).contains(grid.center(near))) comps.insert(grid.component(near));
    }
    return comps;
}

void checkRoutes(Checked& c, const World& world) {
    const Scenario& s = c.s;
    const double cell = s.targets.route.gridCell;
    OccupancyGrid grid(world, cell, s.targets.route.clearance);
    const std::set<int> startComponents = componentsIn(grid, s.targets.prior);
    if (startComponents.empty()) {
        add(c.errs, "targets.prior", "has no room for targets: every point is within targets.route.clearance of an obstacle");
        return;
    }
    bool connected = false;
    if (s.goal.isArea) {
        for (int comp : componentsIn(grid, s.goal.area)) connected = connected || startComponents.count(comp) > 0;
    } else {
        const Vec2& g = s.goal.mean;
        const double reach = std::max({3.0 * s.goal.sigma, s.targets.formation.radius, 1.5 * cell});
        const Vec2 gc(std::clamp(g.x(), 0.0, s.world.width), std::clamp(g.y(), 0.0, s.world.height));
        for (int comp : startComponents) {
            const int near = grid.nearestFree(gc, comp);
            if (near >= 0 && (grid.center(near) - gc).norm() <= reach + cell) connected = true;
        }
    }
    if (!connected)
        add(c.errs, "goal",
            std::string("no obstacle-free route from ") + (c.rules < 2 ? "start_zone" : "the prior area") +
                " to the goal area (obstacles inflated by targets.route.clearance = " + fmtNumber(s.targets.route.clearance) + ")",
            "obstacles");
}

}  // namespace

std::vector<Diagnostic> validateScenario(const Scenario& s, int rules) {
    std::vector<Diagnostic> errs = validateDraft(s);
    if (!errs.empty()) return errs;  // geometry below needs sane numbers

    const double X = s.world.width, Y = s.world.height;
    Checked c{s, errs, "[0, " + fmtNumber(X) + "] x [0, " + fmtNumber(Y) + "]", rules};
    for (size_t i = 0; i < s.obstacles.size(); ++i)
        if (!insideWorld(obstacleBounds(s.obstacles[i]), s)) add(errs, obstaclePath(i), "lies (partly) outside the world " + c.worldText);
    const double cell = s.targets.route.gridCell;
    if (std::ceil(X / cell) * std::ceil(Y / cell) > double(ScenarioLimits::maxRouteGridCells))
        add(errs, "targets.route.grid_cell",
            "too fine for this world: over " + std::to_string(ScenarioLimits::maxRouteGridCells) + " cells; use a larger cell");
    if (!errs.empty()) return errs;

    World world(s);
    std::vector<Shape> shapes;
    std::vector<int> owner;
    for (size_t i = 0; i < s.obstacles.size(); ++i)
        for (auto& piece : makeShapes(s.obstacles[i])) {
            shapes.push_back(std::move(piece));
            owner.push_back(int(i));
        }
    const bool priorOk = checkAreaPlace(c, world, s.targets.prior, "targets.prior", s.targets.route.clearance, "targets.route.clearance");
    bool goalOk = true;
    if (s.goal.isArea) {
        goalOk = checkAreaPlace(c, world, s.goal.area, "goal", s.targets.route.clearance, "targets.route.clearance");
    } else {
        const Vec2& g = s.goal.mean;
        if (g.x() < 0 || g.y() < 0 || g.x() > X || g.y() > Y) {
            add(errs, "goal.mean", "must lie inside the world " + c.worldText);
            goalOk = false;
        }
    }
    for (int k = 0; k < s.teamSize(); ++k) checkUavStart(c, world, shapes, owner, k);
    checkTeamSeparation(c);
    if (!errs.empty() || !priorOk || !goalOk) return errs;
    checkRoutes(c, world);
    return errs;
}

std::vector<Diagnostic> validateVersion1Rules(const Scenario& s, bool placement) {
    std::vector<Diagnostic> errs;
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
        const auto* pg = std::get_if<PolygonObstacle>(&s.obstacles[i]);
        if (pg && pg->points.size() >= 3 && !isConvexPolygon(pg->points))
            add(errs, obstaclePath(i) + ".points",
                "the polygon must be convex, without repeated or collinear points (version 1 files; version 2 allows any simple polygon)");
    }
    if (!placement || !errs.empty()) return errs;
    const Area& z = s.targets.prior;
    if (z.isRect() && z.min.x() < z.max.x() && z.min.y() < z.max.y()) {
        const Shape zone = Shape::polygon(z.outline());
        for (size_t i = 0; i < s.obstacles.size(); ++i)
            for (const auto& piece : makeShapes(s.obstacles[i]))
                if (shapesCloserThan(zone, piece, 0.0)) {
                    add(errs, "start_zone", "overlaps " + obstaclePath(i), obstaclePath(i));
                    break;
                }
    }
    return errs;
}

}  // namespace seeker
