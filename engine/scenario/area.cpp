#include <algorithm>
#include <cmath>

#include "geometry/polygon.h"
#include "geometry/shape.h"
#include "json/field_io.h"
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

nlohmann::ordered_json areaJson(const Area& a) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    if (a.isRect()) {
        j["type"] = "rect";
        j["min"] = nlohmann::ordered_json::array({a.min.x(), a.min.y()});
        j["max"] = nlohmann::ordered_json::array({a.max.x(), a.max.y()});
    } else {
        j["type"] = "polygon";
        nlohmann::ordered_json pts = nlohmann::ordered_json::array();
        for (const auto& q : a.points) pts.push_back(nlohmann::ordered_json::array({q.x(), q.y()}));
        j["points"] = pts;
    }
    return j;
}

std::vector<Diagnostic> checkArea(const Area& a, const std::string& path) {
    std::vector<Diagnostic> errs;
    auto add = [&](const std::string& p, const std::string& m) {
        Diagnostic d;
        d.path = p;
        d.message = m;
        errs.push_back(std::move(d));
    };
    if (a.isRect()) {
        if (!isFinite(a.min)) add(jsonPathJoin(path, "min"), "must hold finite numbers");
        else if (!isFinite(a.max)) add(jsonPathJoin(path, "max"), "must hold finite numbers");
        else if (!(a.min.x() < a.max.x() && a.min.y() < a.max.y())) add(path, "min must lie below and left of max");
        return errs;
    }
    const std::string pp = jsonPathJoin(path, "points");
    if (a.points.size() < 3) {
        add(pp, "a polygon needs at least 3 points, found " + std::to_string(a.points.size()));
        return errs;
    }
    if (a.points.size() > ScenarioLimits::maxPolygonPointsV2) {
        add(pp, "more than " + std::to_string(ScenarioLimits::maxPolygonPointsV2) + " points");
        return errs;
    }
    for (size_t k = 0; k < a.points.size(); ++k)
        if (!isFinite(a.points[k])) {
            add(jsonPathIndex(pp, k), "must hold finite numbers");
            return errs;
        }
    std::string why;
    size_t where = 0;
    if (!isSimplePolygon(a.points, &why, &where)) add(jsonPathIndex(pp, where), "the polygon " + why);
    return errs;
}

}  // namespace seeker
