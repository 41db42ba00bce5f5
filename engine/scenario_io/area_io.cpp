// An area in files: its JSON and its checks (declared in field_io.h).
#include "geometry/polygon.h"
#include "scenario_io/field_io.h"

namespace seeker {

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
        if (!isFinite(a.min))
            add(jsonPathJoin(path, "min"), "must hold finite numbers");
        else if (!isFinite(a.max))
            add(jsonPathJoin(path, "max"), "must hold finite numbers");
        else if (!(a.min.x() < a.max.x() && a.min.y() < a.max.y()))
            add(path, "min must lie below and left of max");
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
    if (const size_t k = shortPolygonEdge(a.points); k < a.points.size()) {
        add(jsonPathIndex(pp, k), "edge to the next point is shorter than " + fmtNumber(kMinPolygonEdge));
        return errs;
    }
    std::string why;
    size_t where = 0;
    if (!isSimplePolygon(a.points, &why, &where)) add(jsonPathIndex(pp, where), "the polygon " + why);
    return errs;
}

size_t shortPolygonEdge(const std::vector<Vec2>& pts) {
    for (size_t k = 0; k < pts.size(); ++k)
        if ((pts[k] - pts[(k + 1) % pts.size()]).norm() < kMinPolygonEdge) return k;
    return pts.size();
}

}  // namespace seeker
