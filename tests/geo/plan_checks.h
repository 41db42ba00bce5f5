#pragma once
// Checks of an exported flight plan, shared by the geo tests and the flight-export fuzz harness:
// every number that leaves the program finite, every waypoint inside the plan's inclusion fence
// and outside its exclusions.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "geo/geo_transform.h"

namespace seeker::plan_checks {

// Every coordinate finite: JSON writes a non-finite number as null.
inline bool finiteCoordinates(const nlohmann::json& j) {
    if (j.is_number()) return std::isfinite(j.get<double>());
    if (!j.is_array() || j.empty()) return false;
    for (const auto& v : j)
        if (!finiteCoordinates(v)) return false;
    return true;
}

// The positions a plan carries: home, each waypoint's latitude and longitude, the fences.
inline bool planPlaced(const nlohmann::json& plan) {
    if (!finiteCoordinates(plan["mission"]["plannedHomePosition"])) return false;
    for (const auto& it : plan["mission"]["items"])
        if (it["command"] != 20 && !(finiteCoordinates(it["params"][4]) && finiteCoordinates(it["params"][5]))) return false;
    for (const auto& c : plan["geoFence"]["circles"])
        if (!finiteCoordinates(c["circle"]["center"])) return false;
    for (const auto& p : plan["geoFence"]["polygons"])
        if (!finiteCoordinates(p["polygon"])) return false;
    return true;
}

inline bool geoJsonPlaced(const nlohmann::json& fc) {
    for (const auto& f : fc["features"])
        if (!finiteCoordinates(f["geometry"]["coordinates"])) return false;
    return !fc["features"].empty();
}

using Polygon = std::vector<std::pair<double, double>>;  // (x, y)

inline bool insidePolygon(const Polygon& poly, double x, double y) {
    bool in = false;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const auto [xi, yi] = poly[i];
        const auto [xj, yj] = poly[j];
        if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
    }
    return in;
}

inline double distanceToOutline(const Polygon& poly, double x, double y) {
    double best = INFINITY;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const double ax = poly[j].first, ay = poly[j].second, dx = poly[i].first - ax, dy = poly[i].second - ay;
        const double len2 = dx * dx + dy * dy;
        const double u = len2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(x - ax - u * dx, y - ay - u * dy));
    }
    return best;
}

// Longitude relative to ref, within [-180, 180): a fence near the antimeridian stays one shape.
inline double unwrapped(double lon, double ref) { return ref + std::remainder(lon - ref, 360.0); }

// The waypoints (latitude, longitude) of a plan's navigation items, home first.
inline std::vector<LatLon> planWaypoints(const nlohmann::json& plan) {
    std::vector<LatLon> out;
    for (const auto& it : plan["mission"]["items"])
        if (it["command"] != 20) out.push_back({it["params"][4].get<double>(), it["params"][5].get<double>()});
    return out;
}

// Empty when every waypoint lies inside each inclusion polygon (tested in latitude and longitude,
// as a vehicle tests its fence) and outside every exclusion (tested on the map: the fence's
// vertices mapped back, within `tolerance` map units of an outline counted as outside), else
// what is where.
inline std::string fenceViolation(const nlohmann::json& plan, const GeoTransform& t, double metresPerUnit, double tolerance) {
    const std::vector<LatLon> points = planWaypoints(plan);
    if (points.empty()) return "no waypoints";
    const double ref = points.front().lon;
    int inclusions = 0;
    for (const auto& p : plan["geoFence"]["polygons"]) {
        Polygon geo, map;
        for (const auto& v : p["polygon"]) {
            geo.push_back({unwrapped(v[1].get<double>(), ref), v[0].get<double>()});
            const Vec2 m = t.toMap({v[0].get<double>(), v[1].get<double>()});
            map.push_back({m.x(), m.y()});
        }
        const bool inclusion = p["inclusion"].get<bool>();
        inclusions += inclusion;
        for (size_t k = 0; k < points.size(); ++k) {
            if (inclusion && !insidePolygon(geo, unwrapped(points[k].lon, ref), points[k].lat))
                return "waypoint " + std::to_string(k) + " outside the inclusion fence";
            const Vec2 m = t.toMap(points[k]);
            if (!inclusion && insidePolygon(map, m.x(), m.y()) && distanceToOutline(map, m.x(), m.y()) > tolerance)
                return "waypoint " + std::to_string(k) + " inside an exclusion polygon";
        }
    }
    if (inclusions != 1) return std::to_string(inclusions) + " inclusion polygons";
    for (const auto& c : plan["geoFence"]["circles"]) {
        const Vec2 centre = t.toMap({c["circle"]["center"][0].get<double>(), c["circle"]["center"][1].get<double>()});
        const double r = c["circle"]["radius"].get<double>() / metresPerUnit;
        for (size_t k = 0; k < points.size(); ++k)
            if ((t.toMap(points[k]) - centre).norm() < r - tolerance) return "waypoint " + std::to_string(k) + " inside an exclusion circle";
    }
    return "";
}

}  // namespace seeker::plan_checks
