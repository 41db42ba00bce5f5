#include "geo/flight_export.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "geo/preflight.h"
#include "scenario_io/field_io.h"
#include "scenario_io/scenario_io.h"
#include "scenario/obstacle.h"

namespace seeker {

using ojson = nlohmann::ordered_json;

std::optional<FlightFormat> flightFormatNamed(const std::string& s) {
    for (FlightFormat f : {FlightFormat::Plan, FlightFormat::Wpl, FlightFormat::Kml, FlightFormat::GeoJson})
        if (s == flightFormatName(f)) return f;
    return std::nullopt;
}

const char* flightFormatName(FlightFormat f) {
    switch (f) {
        case FlightFormat::Plan: return "plan";
        case FlightFormat::Wpl: return "wpl";
        case FlightFormat::Kml: return "kml";
        default: return "geojson";
    }
}

const char* flightFormatNames() { return "plan, wpl, kml, geojson"; }

namespace {
// The endurance sentence (empty when the mission sets neither endurance nor a return).
std::string enduranceText(const Scenario& s, const FlownEpisode& e) {
    const UavConfig& u = s.uav;
    if (!u.limited()) return {};
    const double m = s.geo ? s.geo->metresPerUnit : 1.0;
    const std::string unit = s.geo ? " m" : " units";
    std::string out = " Path flown " + fmtNumber(std::round(e.flown * m)) + unit;
    if (std::isfinite(u.endurance))
        out += " of an endurance of " + fmtNumber(std::round(u.endurance * m)) + unit + ", margin " +
               fmtNumber(std::round((u.endurance - e.flown) * m)) + unit + " (" +
               fmtNumber(std::round(100.0 * (u.endurance - e.flown) / u.endurance)) + " %)";
    if (u.mustReturn())
        out += e.lost ? "; in simulation the UAV did NOT get back within " + fmtNumber(u.homeRadius() * m) + unit +
                            " of the take-off point (lost): do not fly this plan as it is"
                      : "; the last waypoints are the return leg, ending within " + fmtNumber(u.homeRadius() * m) + unit + " of the take-off point";
    return out + ".";
}
}  // namespace

std::string flightDescription(const Scenario& s, const FlownEpisode& e) {
    const int steps = e.path.empty() ? 0 : int(e.path.size()) - 1;
    return "Seeker mission '" + s.name + "': the open-loop replay of one simulated episode (planner " + e.planner + ", seed " +
           std::to_string(e.seed) + ", " + std::to_string(steps) + " steps, " + std::to_string(e.visited) + " of " + std::to_string(e.targets) +
           " simulated targets found" + (e.obstacleHits ? ", " + std::to_string(e.obstacleHits) + " obstacle hits" : std::string()) +
           "). The waypoints are where the UAV flew in simulation against simulated targets; this is not the closed-loop policy, "
           "which reacts to what it sees, and real targets will move differently. Altitude " +
           fmtNumber(s.geo ? s.geo->altitude : 0.0) + " m above the take-off point" +
           (e.altitude.empty() && e.speed.empty() ? std::string() : " where a waypoint does not set its own") + "." +
           (e.edits ? " Edited by the operator after the simulation (" + std::to_string(e.edits) + " edit" + (e.edits > 1 ? "s" : "") +
                          "): the simulated figures are the flight's before the edits; the pre-flight checks are this plan's."
                    : std::string()) +
           enduranceText(s, e);
}

namespace {

// The outline of an obstacle or area, counter-clockwise; circles as kCircleVertices points.
std::vector<Vec2> outlineOf(const Obstacle& o) {
    if (const auto* c = std::get_if<CircleObstacle>(&o)) {
        std::vector<Vec2> pts;
        for (int k = 0; k < kCircleVertices; ++k) {
            const double a = 2.0 * kPi * k / kCircleVertices;
            pts.push_back(c->center + c->radius * Vec2(std::cos(a), std::sin(a)));
        }
        return pts;
    }
    return obstacleOutline(o);
}

struct GeoFeature {
    std::string role, name;
    std::vector<LatLon> ring;  // polygon: closed on writing
    std::vector<LatLon> line;  // the flown path
    std::optional<LatLon> point;
    double radiusMetres = 0.0;         // circles
    std::vector<double> lineAltitude;  // the line's points' altitudes (empty: the geo-reference's)
};

std::vector<LatLon> toWgs(const GeoTransform& t, const std::vector<Vec2>& pts) {
    std::vector<LatLon> out;
    for (const auto& p : pts) out.push_back(t.toWgs84(p));
    return out;
}

// Everything a GIS file shows: obstacles, prior, goal, UAV start, the flown path.
std::vector<GeoFeature> mapFeatures(const Scenario& s, const GeoTransform& t, const FlownEpisode& e) {
    std::vector<GeoFeature> fs;
    for (size_t i = 0; i < s.obstacles.size(); ++i) {
        GeoFeature f;
        f.role = "obstacle";
        f.name = "obstacle " + std::to_string(i + 1) + " (" + obstacleTypeName(s.obstacles[i]) + ")";
        f.ring = toWgs(t, outlineOf(s.obstacles[i]));
        if (const auto* c = std::get_if<CircleObstacle>(&s.obstacles[i])) f.radiusMetres = c->radius * s.geo->metresPerUnit;
        fs.push_back(std::move(f));
    }
    fs.push_back({"prior", "prior area (where the targets may start)", toWgs(t, s.targets.prior.outline()), {}, {}, 0});
    if (s.goal.isArea)
        fs.push_back({"goal", "goal area (where the targets head)", toWgs(t, s.goal.area.outline()), {}, {}, 0});
    else
        fs.push_back({"goal", "goal (the leader's mean end point)", {}, {}, t.toWgs84(s.goal.mean), 0});
    if (s.uav.startArea) fs.push_back({"uav_start", "UAV start area", toWgs(t, s.uav.startArea->outline()), {}, {}, 0});
    if (!e.path.empty()) {
        fs.push_back({"take_off", "take-off (this episode's UAV start)", {}, {}, t.toWgs84(e.path.front()), 0});
        GeoFeature f{
            "flown_path", std::string(e.edits ? "planned path, edited" : "flown path") + " (" + e.planner + ", seed " + std::to_string(e.seed) + ")",
            {},           toWgs(t, e.path),
            {},           0};
        for (size_t k = 0; k < e.path.size(); ++k) f.lineAltitude.push_back(waypointAltitude(e, k, s.geo->altitude));
        fs.push_back(std::move(f));
    }
    return fs;
}

ojson lonLat(const LatLon& p, double alt = std::nan("")) {
    ojson a = ojson::array({p.lon, p.lat});
    if (std::isfinite(alt)) a.push_back(alt);
    return a;
}

// GeoJSON's antimeridian rule (RFC 7946, 3.1.9): a geometry that crosses it is cut in two so that
// neither part does. The map is small (500 km at most), so a geometry crosses it at most once.
// Longitudes are first made continuous along the geometry (x), then cut at the boundary B.
struct Unwrapped {
    std::vector<double> x, y;  // longitude (continuous), latitude
};
Unwrapped unwrap(const std::vector<LatLon>& pts) {
    Unwrapped u;
    for (const auto& p : pts) {
        double lon = p.lon;
        if (!u.x.empty()) lon = u.x.back() + std::remainder(lon - u.x.back(), 360.0);
        u.x.push_back(lon);
        u.y.push_back(p.lat);
    }
    if (!u.x.empty() && (u.x.front() > 180.0 || u.x.front() < -180.0)) {
        const double shift = std::round(u.x.front() / 360.0) * 360.0;
        for (double& x : u.x) x -= shift;
    }
    return u;
}
// The boundary the geometry crosses (180 or -180), or 0 when it stays within [-180, 180].
double crossedBoundary(const Unwrapped& u) {
    for (double x : u.x) {
        if (x > 180.0) return 180.0;
        if (x < -180.0) return -180.0;
    }
    return 0.0;
}
// The part of a closed ring on one side of x = b (Sutherland-Hodgman for one half-plane), its
// longitudes shifted back into [-180, 180].
ojson clippedRing(const Unwrapped& u, double b, bool below) {
    auto inside = [&](double x) { return below ? x <= b : x >= b; };
    const double shift = b > 0 ? (below ? 0.0 : -360.0) : (below ? 360.0 : 0.0);  // the part beyond b comes back
    ojson ring = ojson::array();
    const size_t n = u.x.size();
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        const bool in1 = inside(u.x[i]), in2 = inside(u.x[j]);
        if (in1) ring.push_back(ojson::array({u.x[i] + shift, u.y[i]}));
        if (in1 != in2) {
            const double f = (b - u.x[i]) / (u.x[j] - u.x[i]);
            ring.push_back(ojson::array({b + shift, u.y[i] + f * (u.y[j] - u.y[i])}));
        }
    }
    if (!ring.empty()) ring.push_back(ring.front());
    return ring;
}
ojson polygonGeometry(const std::vector<LatLon>& pts) {
    const Unwrapped u = unwrap(pts);
    const double b = crossedBoundary(u);
    ojson g = ojson::object();
    if (b == 0.0) {
        ojson ring = ojson::array();
        for (size_t i = 0; i < u.x.size(); ++i) ring.push_back(ojson::array({u.x[i], u.y[i]}));
        ring.push_back(ring.front());
        g["type"] = "Polygon";
        g["coordinates"] = ojson::array({ring});
        return g;
    }
    ojson parts = ojson::array();
    for (bool below : {true, false})
        if (ojson r = clippedRing(u, b, below); r.size() >= 4) parts.push_back(ojson::array({r}));
    g["type"] = "MultiPolygon";
    g["coordinates"] = parts;
    return g;
}
ojson lineGeometry(const std::vector<LatLon>& pts, const std::vector<double>& alt) {
    const Unwrapped u = unwrap(pts);
    const double b = crossedBoundary(u);
    size_t i = 0;  // the point whose altitude a coordinate takes (a cut's point: the one after it)
    auto at = [&](double x, double y) { return ojson::array({x, y, alt[std::min(i, alt.size() - 1)]}); };
    ojson g = ojson::object();
    if (b == 0.0) {
        ojson line = ojson::array();
        for (i = 0; i < u.x.size(); ++i) line.push_back(at(u.x[i], u.y[i]));
        g["type"] = "LineString";
        g["coordinates"] = line;
        return g;
    }
    // Each piece on one side of the boundary, the far side's longitudes shifted by 360 degrees.
    ojson pieces = ojson::array(), piece = ojson::array();
    auto beyond = [&](double x) { return b > 0 ? x > b : x < b; };
    auto shifted = [&](double x) { return beyond(x) ? x - std::copysign(360.0, b) : x; };
    for (i = 0; i < u.x.size(); ++i) {
        if (i > 0 && beyond(u.x[i]) != beyond(u.x[i - 1])) {
            const double f = (b - u.x[i - 1]) / (u.x[i] - u.x[i - 1]);
            const double y = u.y[i - 1] + f * (u.y[i] - u.y[i - 1]);
            piece.push_back(at(beyond(u.x[i - 1]) ? -b : b, y));
            if (piece.size() >= 2) pieces.push_back(piece);
            piece = ojson::array({at(beyond(u.x[i]) ? -b : b, y)});
        }
        piece.push_back(at(shifted(u.x[i]), u.y[i]));
    }
    if (piece.size() >= 2) pieces.push_back(piece);
    g["type"] = "MultiLineString";
    g["coordinates"] = pieces;
    return g;
}

std::string geoJson(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, const std::string& description) {
    ojson fc = ojson::object();
    fc["type"] = "FeatureCollection";
    fc["name"] = s.name;
    fc["description"] = description;
    ojson feats = ojson::array();
    for (const auto& f : mapFeatures(s, t, e)) {
        ojson g = ojson::object();
        if (!f.ring.empty()) {
            g = polygonGeometry(f.ring);
        } else if (!f.line.empty()) {
            g = lineGeometry(f.line, f.lineAltitude.empty() ? std::vector<double>{s.geo->altitude} : f.lineAltitude);
        } else {
            g["type"] = "Point";
            g["coordinates"] = lonLat({f.point->lat, std::remainder(f.point->lon, 360.0)});
        }
        ojson props = {{"role", f.role}, {"name", f.name}};
        if (f.radiusMetres > 0) props["radius_m"] = f.radiusMetres;
        feats.push_back({{"type", "Feature"}, {"properties", props}, {"geometry", g}});
    }
    fc["features"] = feats;
    return fc.dump(1) + "\n";
}

std::string xmlEscape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '&')
            o += "&amp;";
        else if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '"')
            o += "&quot;";
        else
            o += c;
    }
    return o;
}

std::string kmlCoords(const std::vector<LatLon>& pts, const std::vector<double>& alt, bool close) {
    std::string o;
    char buf[96];
    for (size_t i = 0; i < pts.size() + (close ? 1 : 0); ++i) {
        const LatLon& p = pts[i % pts.size()];
        std::snprintf(buf, sizeof buf, "%.10f,%.10f,%.3f ", p.lon, p.lat, alt.empty() ? 0.0 : alt[std::min(i % pts.size(), alt.size() - 1)]);
        o += buf;
    }
    return o;
}

std::string kml(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, const std::string& description) {
    std::ostringstream o;
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n"
      << "<name>" << xmlEscape(s.name) << "</name>\n<description>" << xmlEscape(description) << "</description>\n";
    const std::pair<const char*, const char*> styles[] = {{"obstacle", "b0404040"},  {"prior", "5000a5ff"},    {"goal", "5000c000"},
                                                          {"uav_start", "50ff8000"}, {"take_off", "ffff8000"}, {"flown_path", "ff0000e0"}};
    for (const auto& [id, colour] : styles)
        o << "<Style id=\"" << id << "\"><LineStyle><color>" << colour << "</color><width>2</width></LineStyle><PolyStyle><color>" << colour
          << "</color></PolyStyle></Style>\n";
    for (const auto& f : mapFeatures(s, t, e)) {
        o << "<Placemark><name>" << xmlEscape(f.name) << "</name><styleUrl>#" << f.role << "</styleUrl>";
        o << "<ExtendedData><Data name=\"role\"><value>" << f.role << "</value></Data></ExtendedData>";
        if (!f.ring.empty())
            o << "<Polygon><outerBoundaryIs><LinearRing><coordinates>" << kmlCoords(f.ring, {}, true)
              << "</coordinates></LinearRing></outerBoundaryIs></Polygon>";
        else if (!f.line.empty())
            o << "<LineString><altitudeMode>relativeToGround</altitudeMode><coordinates>"
              << kmlCoords(f.line, f.lineAltitude.empty() ? std::vector<double>{s.geo->altitude} : f.lineAltitude, false)
              << "</coordinates></LineString>";
        else
            o << "<Point><coordinates>" << kmlCoords({*f.point}, {}, false) << "</coordinates></Point>";
        o << "</Placemark>\n";
    }
    o << "</Document>\n</kml>\n";
    return o.str();
}

// QGroundControl's SimpleItem: MAVLink command, frame and its seven parameters.
ojson simpleItem(int seq, int command, int frame, const ojson& params, double altitude) {
    ojson it = ojson::object();
    it["AMSLAltAboveTerrain"] = nullptr;
    it["Altitude"] = altitude;
    it["AltitudeMode"] = 1;  // relative to the launch point
    it["autoContinue"] = true;
    it["command"] = command;
    it["doJumpId"] = seq;
    it["frame"] = frame;
    it["params"] = params;
    it["type"] = "SimpleItem";
    return it;
}

// A closed outline with each side cut into pieces of at most 2 km on the ground, so that the
// fence's straight lines in latitude and longitude follow the map's straight edges.
std::vector<Vec2> densified(const std::vector<Vec2>& outline, double metresPerUnit) {
    std::vector<Vec2> out;
    for (size_t k = 0; k < outline.size(); ++k) {
        const Vec2 a = outline[k], b = outline[(k + 1) % outline.size()];
        const int pieces = std::clamp(int(std::ceil((b - a).norm() * metresPerUnit / 2000.0)), 1, 256);
        for (int i = 0; i < pieces; ++i) out.push_back(a + (b - a) * (double(i) / pieces));
    }
    return out;
}

ojson planFence(const Scenario& s, const GeoTransform& t) {
    ojson circles = ojson::array(), polygons = ojson::array();
    auto polygon = [&](const std::vector<Vec2>& pts, bool inclusion) {
        ojson poly = ojson::array();
        for (const auto& p : densified(pts, s.geo->metresPerUnit)) {
            const LatLon ll = t.toWgs84(p);
            poly.push_back({ll.lat, ll.lon});
        }
        polygons.push_back({{"inclusion", inclusion}, {"polygon", poly}, {"version", 1}});
    };
    for (const auto& o : s.obstacles) {
        if (const auto* c = std::get_if<CircleObstacle>(&o)) {
            const LatLon ll = t.toWgs84(c->center);
            circles.push_back(
                {{"circle", {{"center", {ll.lat, ll.lon}}, {"radius", c->radius * s.geo->metresPerUnit}}}, {"inclusion", false}, {"version", 1}});
        } else {
            polygon(obstacleOutline(o), false);
        }
    }
    polygon(flightArea(s), true);
    return {{"circles", circles}, {"polygons", polygons}, {"version", 2}};
}

std::string plan(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, const std::string& description, const FlightOptions& o) {
    const double alt = s.geo->altitude;
    ojson items = ojson::array();
    const LatLon home = t.toWgs84(e.path.front());
    const double a0 = waypointAltitude(e, 0, alt);
    items.push_back(simpleItem(1, MavCommand::Takeoff, MavFrame::GlobalRelativeAltitude, {0, 0, 0, nullptr, home.lat, home.lon, a0}, a0));
    double speed = o.cruiseSpeed;
    for (size_t k = 1; k < e.path.size(); ++k) {
        // A leg at its own speed: MAV_CMD_DO_CHANGE_SPEED (ground speed) before its waypoint.
        if (const double v = legSpeed(e, k, o.cruiseSpeed); v != speed)
            items.push_back(simpleItem(int(items.size()) + 1, MavCommand::ChangeSpeed, MavFrame::Mission, {1, v, -1, 0, 0, 0, 0}, 0)), speed = v;
        const LatLon p = t.toWgs84(e.path[k]);
        const double a = waypointAltitude(e, k, alt);
        items.push_back(
            simpleItem(int(items.size()) + 1, MavCommand::Waypoint, MavFrame::GlobalRelativeAltitude, {0, 0, 0, nullptr, p.lat, p.lon, a}, a));
    }
    items.push_back(simpleItem(int(items.size()) + 1, MavCommand::ReturnToLaunch, MavFrame::Mission, {0, 0, 0, 0, 0, 0, 0}, 0));
    ojson mission = ojson::object();
    mission["cruiseSpeed"] = o.cruiseSpeed;
    mission["firmwareType"] = 12;  // PX4; ArduPilot reads the same items
    mission["globalPlanAltitudeMode"] = 1;
    mission["hoverSpeed"] = 5;
    mission["items"] = items;
    mission["plannedHomePosition"] = {home.lat, home.lon, 0};
    mission["vehicleType"] = 2;  // multirotor
    mission["version"] = 2;
    ojson root = ojson::object();
    root["fileType"] = "Plan";
    root["geoFence"] = planFence(s, t);
    root["groundStation"] = "Seeker";
    root["mission"] = mission;
    root["rallyPoints"] = {{"points", ojson::array()}, {"version", 2}};
    root["version"] = 1;
    // Not read by QGroundControl (it ignores keys it does not know): what the plan is.
    root["description"] = description;
    return root.dump(4) + "\n";
}

std::string wpl(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, const FlightOptions& opt) {
    const double alt = s.geo->altitude;
    std::string o = "QGC WPL 110\n";
    char buf[256];
    int idx = 0;
    auto line = [&](int current, int frame, int cmd, double p1, double p2, const LatLon& p, double z) {
        std::snprintf(buf, sizeof buf, "%d\t%d\t%d\t%d\t%.10g\t%.10g\t0\t0\t%.10f\t%.10f\t%.3f\t1\n", idx++, current, frame, cmd, p1, p2, p.lat,
                      p.lon, z);
        o += buf;
    };
    const LatLon home = t.toWgs84(e.path.front());
    line(1, MavFrame::Global, MavCommand::Waypoint, 0, 0, home, 0.0);  // home (the launch point)
    line(0, MavFrame::GlobalRelativeAltitude, MavCommand::Takeoff, 0, 0, home, waypointAltitude(e, 0, alt));
    double speed = opt.cruiseSpeed;
    for (size_t k = 1; k < e.path.size(); ++k) {
        if (const double v = legSpeed(e, k, opt.cruiseSpeed); v != speed)
            line(0, MavFrame::Mission, MavCommand::ChangeSpeed, 1, v, {0, 0}, 0.0), speed = v;
        line(0, MavFrame::GlobalRelativeAltitude, MavCommand::Waypoint, 0, 0, t.toWgs84(e.path[k]), waypointAltitude(e, k, alt));
    }
    line(0, MavFrame::Mission, MavCommand::ReturnToLaunch, 0, 0, {0, 0}, 0.0);
    return o;
}

}  // namespace

std::string exportFlight(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, FlightFormat f, const FlightOptions& options) {
    return exportFlight(s, t, e, f, options, preflightChecks(s, t, e, options));
}

std::string exportFlight(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, FlightFormat f, const FlightOptions& options,
                         const Preflight& checks) {
    const std::string description = flightDescription(s, e) + " Pre-flight checks " +
                                    (checks.passed() ? std::string("passed") : "FAILED (" + std::to_string(checks.failures()) + ")") + ": " +
                                    checks.summary() + ".";
    switch (f) {
        case FlightFormat::Plan: return plan(s, t, e, description, options);
        case FlightFormat::Wpl: return wpl(s, t, e, options);
        case FlightFormat::Kml: return kml(s, t, e, description);
        default: return geoJson(s, t, e, description);
    }
}

}  // namespace seeker
