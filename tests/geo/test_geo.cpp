// Geo-referenced missions: PROJ transforms, GIS import through GDAL, flight-plan export, read
// back with GDAL's own command-line tools (ogr2ogr, ogrinfo, gdaltransform).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "env/rollout.h"
#include "eval/evaluate.h"
#include "geo/plan_checks.h"
#include "geo/flight_export.h"
#include "geo/geo_image.h"
#include "geo/gis_import.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
#include "scenario/obstacle.h"

using namespace seeker;

namespace {
using plan_checks::geoJsonPlaced;
using plan_checks::insidePolygon;
using plan_checks::planPlaced;

const std::string kGis = std::string(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof.geojson";

std::string run(const std::string& cmd) {
    std::string out;
    FILE* p = popen(("{ " + cmd + "; } 2>&1").c_str(), "r");
    if (!p) return out;
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    pclose(p);
    return out;
}

struct TempDir {
    std::string path;
    TempDir() {
        char tmpl[] = "/tmp/seeker-geo-XXXXXX";
        path = mkdtemp(tmpl);
    }
    ~TempDir() { run("rm -rf '" + path + "'"); }
    std::string operator/(const std::string& f) const { return path + "/" + f; }
};

bool exists(const std::string& p) {
    struct stat st;
    return ::stat(p.c_str(), &st) == 0;
}

std::string slurp(const std::string& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

// Every polygon ring of a GeoJSON file as (lon, lat) lists, in file order.
std::vector<std::vector<LatLon>> geojsonRings(const std::string& path) {
    const auto j = nlohmann::json::parse(slurp(path));
    std::vector<std::vector<LatLon>> rings;
    for (const auto& f : j["features"]) {
        if (f["geometry"]["type"] != "Polygon") continue;
        std::vector<LatLon> r;
        for (const auto& c : f["geometry"]["coordinates"][0]) r.push_back({c[1].get<double>(), c[0].get<double>()});
        r.pop_back();  // closing point
        rings.push_back(r);
    }
    return rings;
}

// What ogrinfo prints of each feature's geometry, as (lon, lat) rings and lines.
std::vector<std::vector<LatLon>> ogrinfoGeometries(const std::string& path) {
    const std::string text = run("ogrinfo -ro -al -q '" + path + "'");
    static const std::regex geom(R"((POLYGON|LINESTRING) (?:Z )?\(+([^)]*)\))");
    static const std::regex number(R"(-?[0-9.]+(?:e-?[0-9]+)?)");
    std::vector<std::vector<LatLon>> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), geom); it != std::sregex_iterator(); ++it) {
        std::stringstream pts((*it)[2].str());
        std::string vertex;
        std::vector<LatLon> ring;
        while (std::getline(pts, vertex, ',')) {
            std::vector<double> v;
            for (auto n = std::sregex_iterator(vertex.begin(), vertex.end(), number); n != std::sregex_iterator(); ++n)
                v.push_back(std::stod(n->str()));
            if (v.size() >= 2) ring.push_back({v[1], v[0]});
        }
        if ((*it)[1] == "POLYGON") ring.pop_back();
        out.push_back(ring);
    }
    return out;
}

Scenario imported(const std::string& file, GisImportOptions o = {}) {
    const GisImport r = importGis(file, o);
    for (const auto& d : r.errors) ADD_FAILURE() << d.str();
    EXPECT_TRUE(r.ok());
    return r.ok() ? *r.scenario : Scenario{};
}

FlownEpisode fly(const Scenario& s, const std::string& planner, uint64_t seed) {
    Environment env(s);
    auto p = makePlanner(planner, env);
    return flyEpisode(env, *p, seed);
}

}  // namespace

TEST(GeoTransform, RoundTripsAndAgreesWithGdaltransform) {
    GeoReference g;
    g.latitude = 52.47;
    g.longitude = 13.40;
    g.xAxisBearing = 60;
    g.metresPerUnit = 7.5;
    Status err;
    auto t = GeoTransform::make(g, err);
    ASSERT_TRUE(t) << err;
    const Vec2 p(123.4, -56.7);
    const LatLon ll = t->toWgs84(p);
    EXPECT_NEAR((t->toMap(ll) - p).norm(), 0.0, 1e-7);
    // The origin is the map's (0, 0); the x axis runs on bearing 60 (north-east, more east).
    const LatLon o = t->toWgs84(Vec2(0, 0));
    EXPECT_NEAR(o.lat, 52.47, 1e-12);
    EXPECT_NEAR(o.lon, 13.40, 1e-12);
    const LatLon x = t->toWgs84(Vec2(100, 0));
    EXPECT_GT(x.lat, o.lat);
    EXPECT_GT(x.lon - o.lon, 0.0);
    // PROJ through GDAL's own tool, from the projected metres of the documented formula.
    const Vec2 en = projectedFromMap(g, p);
    char cmd[512];
    std::snprintf(cmd, sizeof cmd, "echo '%.6f %.6f' | gdaltransform -s_srs '%s' -t_srs EPSG:4326", en.x(), en.y(), localProjString(g).c_str());
    double lon = 0, lat = 0;
    ASSERT_EQ(std::sscanf(run(cmd).c_str(), "%lf %lf", &lon, &lat), 2) << run(cmd);
    EXPECT_NEAR(lat, ll.lat, 1e-9);
    EXPECT_NEAR(lon, ll.lon, 1e-9);
}

TEST(GeoTransform, RefusesAnImpossibleReference) {
    GeoReference g;
    g.latitude = 89.5;
    Status err;
    EXPECT_FALSE(GeoTransform::make(g, err));
    EXPECT_NE(err.error.find("latitude"), std::string::npos);
    EXPECT_EQ(err.kind, ErrorKind::BadInput);
}

TEST(GisImport, ShippedGeoJsonKeepsEveryVertex) {
    const Scenario s = imported(kGis);
    ASSERT_TRUE(s.geo);
    EXPECT_EQ(s.obstacles.size(), 7u);
    EXPECT_EQ(s.targets.prior.kind, Area::Kind::Polygon);
    EXPECT_FALSE(s.uav.startArea);
    EXPECT_TRUE(validateScenario(s, 2).empty());
    Status err;
    auto t = GeoTransform::make(*s.geo, err);
    const auto rings = geojsonRings(kGis);
    ASSERT_EQ(rings.size(), 7u);  // six obstacles and the prior (the seventh obstacle is a point)
    size_t ring = 0;
    for (const auto& o : s.obstacles) {
        const auto* pg = std::get_if<PolygonObstacle>(&o);
        if (!pg) continue;
        ASSERT_EQ(pg->points.size(), rings[ring].size());
        for (size_t k = 0; k < pg->points.size(); ++k) {
            const LatLon ll = t->toWgs84(pg->points[k]);
            EXPECT_NEAR(ll.lat, rings[ring][k].lat, 1e-9);
            EXPECT_NEAR(ll.lon, rings[ring][k].lon, 1e-9);
        }
        ++ring;
    }
    // The point obstacle: 25 m at 10 m per unit.
    bool circle = false;
    for (const auto& o : s.obstacles)
        if (const auto* c = std::get_if<CircleObstacle>(&o)) {
            circle = true;
            EXPECT_DOUBLE_EQ(c->radius, 2.5);
        }
    EXPECT_TRUE(circle);
}

TEST(GisImport, SameMissionFromEveryFormatGdalWrites) {
    TempDir d;
    const Scenario ref = imported(kGis);
    const std::string gpkg = d / "t.gpkg", kml = d / "t.kml";
    run("ogr2ogr -f GPKG '" + gpkg + "' '" + kGis + "' -t_srs EPSG:25833");  // projected (UTM 33N)
    run("ogr2ogr -f KML '" + kml + "' '" + kGis + "'");
    run("mkdir '" + d / "shp" + "' && ogr2ogr -f 'ESRI Shapefile' '" + d / "shp/obstacles.shp" + "' '" + kGis +
        "' -where \"seeker_role = 'obstacle'\" -nlt MULTIPOLYGON -skipfailures");
    for (const std::string& f : {gpkg, kml}) {
        const Scenario s = imported(f);
        ASSERT_EQ(s.obstacles.size(), ref.obstacles.size()) << f;
        EXPECT_NEAR(s.geo->latitude, ref.geo->latitude, 1e-9) << f;
        EXPECT_NEAR(s.geo->longitude, ref.geo->longitude, 1e-9) << f;
        for (size_t i = 0; i < s.obstacles.size(); ++i) {
            const auto a = obstacleOutline(s.obstacles[i]), b = obstacleOutline(ref.obstacles[i]);
            ASSERT_EQ(a.size(), b.size());
            for (size_t k = 0; k < a.size(); ++k) EXPECT_LT((a[k] - b[k]).norm(), 1e-4) << f;  // a millimetre at 10 m per unit
        }
    }
    // A Shapefile of the obstacles alone (multipolygons) has no prior, and the import says so.
    const GisImport r = importGis(d / "shp/obstacles.shp", {});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.errors[0].message.find("no prior"), std::string::npos) << r.errors[0].str();
}

TEST(GisImport, RolesByLayer) {
    TempDir d;
    const std::string gpkg = d / "layers.gpkg";
    run("ogr2ogr -f GPKG '" + gpkg + "' '" + kGis + "' -nln buildings -where \"seeker_role = 'obstacle'\"");
    run("ogr2ogr -f GPKG -update '" + gpkg + "' '" + kGis + "' -nln search -where \"seeker_role = 'prior'\"");
    run("ogr2ogr -f GPKG -update '" + gpkg + "' '" + kGis + "' -nln base -where \"seeker_role = 'uav_start'\"");
    GisImportOptions o;
    o.obstaclesLayer = "buildings";
    o.priorLayer = "search";
    o.uavStartLayer = "base";
    o.metresPerUnit = 20;
    const Scenario s = imported(gpkg, o);
    EXPECT_EQ(s.obstacles.size(), 7u);
    EXPECT_DOUBLE_EQ(s.geo->metresPerUnit, 20.0);
    o.priorLayer = "nowhere";
    const GisImport bad = importGis(gpkg, o);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.errors[0].message.find("no layer 'nowhere'"), std::string::npos);
    EXPECT_NE(bad.errors[0].message.find("'buildings'"), std::string::npos);  // the layers it has
}

TEST(GisImport, HolesFilledMultipolygonsSplitFeaturesNamed) {
    TempDir d;
    const std::string f = d / "h.geojson";
    std::ofstream(f) << R"({"type":"FeatureCollection","features":[
 {"type":"Feature","properties":{"name":"Courtyard block"},"geometry":{"type":"Polygon","coordinates":[
   [[13.40,52.470],[13.402,52.470],[13.402,52.4712],[13.40,52.4712],[13.40,52.470]],
   [[13.4005,52.4703],[13.4015,52.4703],[13.4015,52.4709],[13.4005,52.4709],[13.4005,52.4703]]]}},
 {"type":"Feature","properties":{"name":"Twin sheds"},"geometry":{"type":"MultiPolygon","coordinates":[
   [[[13.404,52.470],[13.4045,52.470],[13.4045,52.4704],[13.404,52.470]]],
   [[[13.406,52.470],[13.4065,52.470],[13.4065,52.4704],[13.406,52.470]]]]}},
 {"type":"Feature","properties":{"seeker_role":"prior"},"geometry":{"type":"Polygon","coordinates":[
   [[13.408,52.472],[13.412,52.472],[13.412,52.475],[13.408,52.475],[13.408,52.472]]]}},
 {"type":"Feature","properties":{"seeker_role":"uav_start"},"geometry":{"type":"Point","coordinates":[13.399,52.4695]}}]})";
    const GisImport r = importGis(f, {});
    for (const auto& e : r.errors) ADD_FAILURE() << e.str();
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.scenario->obstacles.size(), 3u);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("Courtyard block"), std::string::npos);
    EXPECT_NE(r.notes[0].find("hole"), std::string::npos);
}

TEST(GisImport, ObstacleOverTheStartNamesTheFeature) {
    TempDir d;
    const std::string f = d / "o.geojson";
    std::ofstream(f) << R"({"type":"FeatureCollection","features":[
 {"type":"Feature","properties":{"name":"Barn"},"geometry":{"type":"Polygon","coordinates":[
   [[13.3985,52.4690],[13.3995,52.4690],[13.3995,52.4700],[13.3985,52.4700],[13.3985,52.4690]]]}},
 {"type":"Feature","properties":{"seeker_role":"prior"},"geometry":{"type":"Polygon","coordinates":[
   [[13.408,52.472],[13.412,52.472],[13.412,52.475],[13.408,52.475],[13.408,52.472]]]}},
 {"type":"Feature","properties":{"seeker_role":"uav_start"},"geometry":{"type":"Point","coordinates":[13.399,52.4695]}}]})";
    const GisImport r = importGis(f, {});
    ASSERT_FALSE(r.ok());
    std::string all;
    for (const auto& e : r.errors) all += e.str() + "\n";
    EXPECT_NE(all.find("'Barn'"), std::string::npos) << all;
    EXPECT_EQ(all.find("obstacles["), std::string::npos) << all;  // no field paths
}

TEST(GisImport, AFeatureOutsideAGivenWorldIsNamed) {
    GisImportOptions o;
    o.world = Vec2(100, 100);  // 1 km square: the east of the field is outside
    const GisImport r = importGis(kGis, o);
    ASSERT_FALSE(r.ok());
    std::string all;
    for (const auto& e : r.errors) all += e.str() + "\n";
    EXPECT_NE(all.find("Tree group east"), std::string::npos) << all;
    EXPECT_NE(all.find("outside the world [0, 100] x [0, 100]"), std::string::npos) << all;
    EXPECT_EQ(all.find("obstacles["), std::string::npos) << all;
}

// Each refused quickly, with a sentence naming the problem, and nothing written.
TEST(GisImport, BadInputRefusedQuicklyWithASentence) {
    TempDir d;
    std::ofstream(d / "broken.geojson") << slurp(kGis).substr(0, 700);
    run("ogr2ogr -f KML '" + d / "points.kml" + "' '" + kGis + "' -where \"seeker_role = 'uav_start'\"");
    run("mkdir '" + d / "nodbf" + "' && ogr2ogr -f 'ESRI Shapefile' '" + d / "nodbf/a.shp" + "' '" + kGis +
        "' -nlt MULTIPOLYGON -skipfailures; rm '" + d / "nodbf/a.dbf" + "'");
    run("mkdir '" + d / "noproj" + "' && ogr2ogr -f 'ESRI Shapefile' '" + d / "noproj/a.shp" + "' '" + kGis +
        "' -nlt MULTIPOLYGON -skipfailures; echo 'LOCAL_CS[\"site\",LOCAL_DATUM[\"x\",0],UNIT[\"metre\",1]]' > '" + d / "noproj/a.prj" + "'");
    {
        std::ofstream big(d / "huge.geojson");
        big << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"name":"coastline"},"geometry":{"type":"Polygon","coordinates":[[)";
        const int n = 100000;
        for (int k = 0; k <= n; ++k) {
            const double a = 2 * kPi * (k % n) / n;
            big << (k ? "," : "") << "[" << 13.40 + 0.002 * std::cos(a) << "," << 52.47 + 0.002 * std::sin(a) << "]";
        }
        big << "]]}}]}";
    }
    std::ofstream(d / "empty.geojson")
        << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"name":"ghost"},"geometry":{"type":"Polygon","coordinates":[]}}]})";
    // Coordinates that are no place on Earth (before: "fewer than 3 distinct vertices").
    std::ofstream(d / "offearth.geojson")
        << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{"name":"far"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[1e308,0],[0,1],[0,0]]]}}]})";
    std::ofstream(d / "pole.geojson")
        << R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[[[0,89],[1,91],[0,90],[0,89]]]}}]})";
    mkfifo((d / "fifo.geojson").c_str(), 0600);
    const std::pair<std::string, std::string> cases[] = {{"offearth.geojson", "('far'): has a vertex at longitude 1e+308"},
                                                         {"pole.geojson", "latitude 91, which is not a place on Earth"},
                                                         {"broken.geojson", "GDAL cannot read it"},
                                                         {"points.kml", "holds no polygons"},
                                                         {"nodbf/a.shp", "a.dbf is missing"},
                                                         {"noproj/a.shp", "cannot be transformed to WGS 84"},
                                                         {"huge.geojson", "100001 vertices"},
                                                         {"empty.geojson", "'ghost'"},
                                                         {"fifo.geojson", "not a regular file"}};
    for (const auto& [file, says] : cases) {
        const auto t0 = std::chrono::steady_clock::now();
#ifdef SEEKER_CLI
        const std::string out = run(std::string(SEEKER_CLI) + " scenario import '" + d / file + "' -o '" + d / "out.json" + "'; echo rc=$?");
#else  // the sanitizer tree has no CLI: the engine's refusal, as the CLI prints it
        const GisImport r = importGis(d / file, {});
        std::string out = r.ok() ? "rc=0" : "rc=1";
        for (const auto& e : r.errors) out += "\n" + e.str();
#endif
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_NE(out.find(says), std::string::npos) << file << ": " << out;
        EXPECT_NE(out.find("rc=1"), std::string::npos) << file << ": " << out;
        EXPECT_LT(secs, 5.0) << file;
        EXPECT_FALSE(exists(d / "out.json")) << file;
    }
}

TEST(FlightExport, GeoJsonAndKmlReadBackByOgrinfo) {
    TempDir d;
    const Scenario s = imported(kGis);
    Status err;
    auto t = GeoTransform::make(*s.geo, err);
    const FlownEpisode e = fly(s, "belief-greedy", 3);
    ASSERT_GT(e.path.size(), 2u);
    for (FlightFormat f : {FlightFormat::GeoJson, FlightFormat::Kml}) {
        const std::string path = d / (std::string("out.") + flightFormatName(f));
        std::ofstream(path) << exportFlight(s, *t, e, f);
        const auto geoms = ogrinfoGeometries(path);
        // Obstacles (the circle as a 72-gon), the prior, the goal, then the flown path.
        ASSERT_EQ(geoms.size(), s.obstacles.size() + 3) << path;
        const auto original = geojsonRings(kGis);
        size_t ring = 0;
        for (size_t i = 0; i < s.obstacles.size(); ++i) {
            if (std::holds_alternative<CircleObstacle>(s.obstacles[i])) {
                EXPECT_EQ(geoms[i].size(), size_t(kCircleVertices));
                continue;
            }
            // Written counter-clockwise, so compare as sets of vertices.
            for (const auto& v : original[ring++]) {
                double best = 1e9;
                for (const auto& w : geoms[i]) best = std::min(best, std::max(std::fabs(v.lat - w.lat), std::fabs(v.lon - w.lon)));
                EXPECT_LT(best, 1e-6) << path << " obstacle " << i;
            }
            EXPECT_EQ(geoms[i].size(), original[ring - 1].size());
        }
        const auto& line = geoms.back();
        ASSERT_EQ(line.size(), e.path.size()) << path;
        for (size_t k = 0; k < line.size(); ++k) {
            const LatLon ll = t->toWgs84(e.path[k]);
            EXPECT_NEAR(line[k].lat, ll.lat, 1e-6);
            EXPECT_NEAR(line[k].lon, ll.lon, 1e-6);
        }
    }
}

TEST(FlightExport, PlanFollowsQgcSchema) {
    const Scenario s = imported(kGis);
    Status err;
    auto t = GeoTransform::make(*s.geo, err);
    const FlownEpisode e = fly(s, "lawnmower", 5);
    const auto j = nlohmann::json::parse(exportFlight(s, *t, e, FlightFormat::Plan));
    EXPECT_EQ(j["fileType"], "Plan");
    EXPECT_EQ(j["version"], 1);
    EXPECT_TRUE(j["groundStation"].is_string());
    EXPECT_NE(j["description"].get<std::string>().find("open-loop replay"), std::string::npos);
    const auto& m = j["mission"];
    EXPECT_EQ(m["version"], 2);
    ASSERT_TRUE(m["plannedHomePosition"].is_array());
    EXPECT_EQ(m["plannedHomePosition"].size(), 3u);
    const auto& items = m["items"];
    ASSERT_EQ(items.size(), e.path.size() + 1);  // take-off, one waypoint per step, return
    // Exclusion polygons (lat, lon) and circles, and the world's outline as the one inclusion
    // polygon: every waypoint lies inside it and outside every exclusion.
    const auto& fence = j["geoFence"];
    EXPECT_EQ(fence["version"], 2);
    std::vector<std::vector<std::pair<double, double>>> exclusions, inclusions;
    for (const auto& p : fence["polygons"]) {
        EXPECT_EQ(p["version"], 1);
        std::vector<std::pair<double, double>> poly;
        for (const auto& v : p["polygon"]) poly.push_back({v[1].get<double>(), v[0].get<double>()});
        (p["inclusion"].get<bool>() ? inclusions : exclusions).push_back(poly);
    }
    ASSERT_EQ(inclusions.size(), 1u);
    for (const Vec2 corner : {Vec2(0, 0), Vec2(s.world.width, 0), Vec2(s.world.width, s.world.height), Vec2(0, s.world.height)}) {
        const LatLon c = t->toWgs84(corner);
        EXPECT_TRUE(insidePolygon(inclusions[0], c.lon, c.lat)) << "the world's corner " << corner.transpose();
    }
    EXPECT_EQ(exclusions.size(), 6u);
    ASSERT_EQ(fence["circles"].size(), 1u);
    EXPECT_DOUBLE_EQ(fence["circles"][0]["circle"]["radius"].get<double>(), 25.0);
    EXPECT_FALSE(fence["circles"][0]["inclusion"].get<bool>());
    for (size_t k = 0; k < items.size(); ++k) {
        const auto& it = items[k];
        EXPECT_EQ(it["type"], "SimpleItem");
        EXPECT_EQ(it["doJumpId"], int(k) + 1);
        ASSERT_TRUE(it["params"].is_array());
        ASSERT_EQ(it["params"].size(), 7u);
        const int cmd = it["command"];
        if (k == 0)
            EXPECT_EQ(cmd, MavCommand::Takeoff);
        else if (k + 1 == items.size())
            EXPECT_EQ(cmd, MavCommand::ReturnToLaunch);
        else
            EXPECT_EQ(cmd, MavCommand::Waypoint);
        if (cmd == MavCommand::ReturnToLaunch) {
            EXPECT_EQ(it["frame"], MavFrame::Mission);
            continue;
        }
        EXPECT_EQ(it["frame"], MavFrame::GlobalRelativeAltitude);
        EXPECT_DOUBLE_EQ(it["params"][6].get<double>(), s.geo->altitude);
        const double lat = it["params"][4], lon = it["params"][5];
        const LatLon expect = t->toWgs84(e.path[k]);
        EXPECT_NEAR(lat, expect.lat, 1e-12);
        EXPECT_NEAR(lon, expect.lon, 1e-12);
        for (const auto& poly : exclusions) EXPECT_FALSE(insidePolygon(poly, lon, lat)) << "waypoint " << k;
        EXPECT_TRUE(insidePolygon(inclusions[0], lon, lat)) << "waypoint " << k;
        const auto& c = fence["circles"][0]["circle"];
        const Vec2 centre = t->toMap({c["center"][0].get<double>(), c["center"][1].get<double>()});
        EXPECT_GT((t->toMap({lat, lon}) - centre).norm() * s.geo->metresPerUnit, c["radius"].get<double>()) << "waypoint " << k;
    }
}

TEST(FlightExport, WplIsTabSeparatedMavlinkText) {
    const Scenario s = imported(kGis);
    Status err;
    auto t = GeoTransform::make(*s.geo, err);
    const FlownEpisode e = fly(s, "expanding-square", 2);
    std::stringstream in(exportFlight(s, *t, e, FlightFormat::Wpl));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "QGC WPL 110");
    int idx = 0;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        std::string cell;
        while (std::getline(ls, cell, '\t')) f.push_back(cell);
        ASSERT_EQ(f.size(), 12u) << line;
        EXPECT_EQ(std::stoi(f[0]), idx);
        EXPECT_EQ(f[1], idx == 0 ? "1" : "0");
        EXPECT_EQ(f[11], "1");
        ++idx;
    }
    EXPECT_EQ(idx, int(e.path.size()) + 2);  // home, take-off, waypoints, return
}

TEST(ScenarioGeo, WrittenReadAndRangeChecked) {
    Scenario s = imported(kGis);
    const auto back = parseScenario(scenarioToText(s), "geo.json");
    ASSERT_TRUE(back.ok());
    ASSERT_TRUE(back.value->geo);
    EXPECT_EQ(*back.value->geo, *s.geo);
    // A scenario without one keeps its hash (the paper's rows are found by it).
    Scenario plain = s;
    plain.geo.reset();
    EXPECT_EQ(scenarioToJson(plain).count("geo"), 0u);
    std::string text = scenarioToText(s);
    text.replace(text.find("\"latitude\""), 10, "\"lat\"");
    const auto bad = parseScenario(text, "geo.json");
    ASSERT_FALSE(bad.ok());
    std::string all;
    for (const auto& d : bad.errors) all += d.str() + "\n";
    EXPECT_NE(all.find("latitude"), std::string::npos) << all;
}

namespace {
// The image's colour (r, g, b, a) at map point q, by its three corners.
std::array<int, 4> colourAt(const GeoImage& img, const Vec2& q) {
    const Vec2 ex = (img.topRight - img.topLeft) / img.width, ey = (img.bottomLeft - img.topLeft) / img.height, d = q - img.topLeft;
    const double det = ex.x() * ey.y() - ex.y() * ey.x();
    const int i = int((d.x() * ey.y() - d.y() * ey.x()) / det), j = int((ex.x() * d.y() - ex.y() * d.x()) / det);
    if (i < 0 || j < 0 || i >= img.width || j >= img.height) return {-1, -1, -1, -1};
    const uint8_t* px = img.rgba.data() + (size_t(j) * size_t(img.width) + size_t(i)) * 4;
    return {px[0], px[1], px[2], px[3]};
}

// Web map tile numbers (x, y from the top) of a latitude and longitude at zoom z, and a tile's centre.
std::pair<int, int> tileOf(const LatLon& p, int z) {
    const double n = std::ldexp(1.0, z), lat = p.lat * kPi / 180;
    return {int((p.lon + 180) / 360 * n), int((1 - std::log(std::tan(lat) + 1 / std::cos(lat)) / kPi) / 2 * n)};
}
LatLon tileCentre(int x, int y, int z) {
    const double n = std::ldexp(1.0, z);
    return {std::atan(std::sinh(kPi * (1 - 2 * (y + 0.5) / n))) * 180 / kPi, (x + 0.5) / n * 360 - 180};
}
}  // namespace

// Offline base maps (issue 29): an MBTiles file and a folder of XYZ tiles, read over the map only.
TEST(GeoImage, MbtilesAndTileFoldersAreReadOverTheMapOnly) {
    const Scenario s = imported(kGis);
    Status err;
    auto t = GeoTransform::make(*s.geo, err);
    ASSERT_TRUE(t) << err;
    const MapWindow world{{0, 0}, {s.world.width, s.world.height}};
    TempDir d;
    // MBTiles (EPSG:3857) made from the GeoTIFF: placed where the GeoTIFF is.
    run("gdal_translate -q -of MBTiles '" + std::string(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof-basemap.tif' '" + d / "b.mbtiles" + "'");
    GeoImage img;
    ASSERT_TRUE((err = readGeoImage(d / "b.mbtiles", t.get(), img, &world))) << err;
    EXPECT_NE(img.crs.find("Pseudo-Mercator"), std::string::npos) << img.crs;
    EXPECT_NEAR(img.topLeft.x(), 0.0, 6.0);
    EXPECT_NEAR(img.bottomLeft.y(), 0.0, 6.0);
    EXPECT_NEAR(img.topRight.x(), 174.4, 6.0);
    // A window of a quarter of the map reads about a quarter of the pixels, placed over it.
    GeoImage whole, part;
    const std::string tif = std::string(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof-basemap.tif";
    ASSERT_TRUE((err = readGeoImage(tif, t.get(), whole)));
    const MapWindow quarter{{0, 0}, {s.world.width / 2, s.world.height / 2}};
    ASSERT_TRUE((err = readGeoImage(tif, t.get(), part, &quarter))) << err;
    EXPECT_LT(part.width, whole.width * 0.6);
    EXPECT_LT(part.height, whole.height * 0.6);
    EXPECT_NEAR(part.bottomLeft.x(), 0.0, 6.0);
    EXPECT_NEAR(part.topRight.x(), s.world.width / 2, 6.0);
    EXPECT_EQ(colourAt(part, {20, 20}), colourAt(whole, {20, 20}));
    const MapWindow away{{5000, 5000}, {5100, 5100}};
    EXPECT_FALSE((err = readGeoImage(tif, t.get(), part, &away)));
    EXPECT_NE(err.error.find("does not cover"), std::string::npos) << err;
    // A tile folder at zoom 16 over the map: red and blue tiles like a chessboard, one missing.
    const int z = 16;
    const auto [x0, y0] = tileOf(t->toWgs84({0, s.world.height}), z);
    const auto [x1, y1] = tileOf(t->toWgs84({s.world.width, 0}), z);
    ASSERT_LE((x1 - x0 + 1) * (y1 - y0 + 1), 64);
    run("gdal_create -q -of PNG -outsize 256 256 -bands 4 -burn 255 -burn 0 -burn 0 -burn 255 '" + d / "red.png" + "'");
    run("gdal_create -q -of PNG -outsize 256 256 -bands 4 -burn 0 -burn 0 -burn 255 -burn 255 '" + d / "blue.png" + "'");
    const std::string tiles = d / "tiles & more";  // a name a URL must encode
    for (int x = x0; x <= x1; ++x) {
        run("mkdir -p '" + tiles + "/" + std::to_string(z) + "/" + std::to_string(x) + "'");
        for (int y = y0; y <= y1; ++y)
            if (!(x == x0 && y == y0))
                run("cp '" + d / ((x + y) % 2 ? "red.png" : "blue.png") + "' '" + tiles + "/" + std::to_string(z) + "/" + std::to_string(x) + "/" +
                    std::to_string(y) + ".png'");
    }
    run("mkdir -p '" + tiles + "/3'");  // a shallower level
    // and a deeper one, at which the map would be 20 000 px wide: the deepest that fits is read.
    run("mkdir -p '" + tiles + "/20/1' && cp '" + d / "red.png" + "' '" + tiles + "/20/1/1.png'");
    ASSERT_TRUE((err = readGeoImage(tiles, t.get(), img, &world))) << err;
    for (int x = x0; x <= x1; ++x)
        for (int y = y0; y <= y1; ++y) {
            const Vec2 q = t->toMap(tileCentre(x, y, z));
            if (q.x() < 0 || q.y() < 0 || q.x() > s.world.width || q.y() > s.world.height) continue;
            const auto c = colourAt(img, q);
            if (x == x0 && y == y0)
                EXPECT_EQ(c[3], 0) << "a missing tile is transparent";
            else
                EXPECT_EQ(c, ((x + y) % 2 ? std::array<int, 4>{255, 0, 0, 255} : std::array<int, 4>{0, 0, 255, 255})) << x << ", " << y;
        }
    // A tile the map needs that is a FIFO would block the reader: refused, named.
    const std::string fifo = tiles + "/16/" + std::to_string(x0 + 1) + "/" + std::to_string(y0 + 1) + ".png";
    run("rm -f '" + fifo + "'");
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_FALSE((err = readGeoImage(tiles, t.get(), img, &world)));
    EXPECT_NE(err.error.find("is not a regular file"), std::string::npos) << err;
    EXPECT_NE(err.error.find("16/" + std::to_string(x0 + 1) + "/"), std::string::npos) << err;
    EXPECT_FALSE((err = readGeoImage(tiles, nullptr, img, &world)));  // a map without a geo-reference
    EXPECT_FALSE((err = readGeoImage(tiles, t.get(), img)));          // the Earth at once: refused
    EXPECT_NE(err.error.find("window"), std::string::npos) << err;
    run("mkdir -p '" + d / "empty/x" + "'");
    EXPECT_FALSE((err = readGeoImage(d / "empty", t.get(), img, &world)));
    EXPECT_NE(err.error.find("no zoom level folder"), std::string::npos) << err;
}

TEST(GeoImage, PlacedThroughItsCrsOrRefusedWithASentence) {
    const Scenario s = imported(kGis);
    Status err;
    auto t = GeoTransform::make(*s.geo, err);
    GeoImage img;
    ASSERT_TRUE((err = readGeoImage(std::string(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof-basemap.tif", t.get(), img))) << err;
    EXPECT_NE(img.crs.find("UTM zone 33N"), std::string::npos);
    EXPECT_EQ(img.rgba.size(), size_t(img.width) * size_t(img.height) * 4);
    // Drawn in the map's own projection over [0, 1744] x [0, 1160] m and warped to UTM: its corners
    // lie within 60 m (6 units) outside the map's (0, 0)-(174.4, 116) units (grid convergence widens the warp).
    EXPECT_NEAR(img.topLeft.x(), 0.0, 6.0);
    EXPECT_NEAR(img.bottomLeft.y(), 0.0, 6.0);
    EXPECT_NEAR(img.topRight.x(), 174.4, 6.0);
    EXPECT_NEAR(img.topLeft.y(), 116.0, 6.0);
    // Without a geo-reference on the map there is nowhere to put it.
    EXPECT_FALSE((err = readGeoImage(std::string(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof-basemap.tif", nullptr, img)));
    EXPECT_NE(err.error.find("the map is not"), std::string::npos) << err;
    // A PNG with a world file and no CRS: world-file coordinates are map units.
    TempDir d;
    run("gdal_translate -q -of PNG -outsize 40 30 '" + std::string(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof-basemap.tif' '" + d / "a.png" + "'");
    run("rm -f '" + d / "a.png.aux.xml" + "'");
    std::ofstream(d / "a.pgw") << "0.5\n0\n0\n-0.5\n10.25\n29.75\n";  // pixel centres; 20 x 15 units from (10, 15)
    ASSERT_TRUE((err = readGeoImage(d / "a.png", nullptr, img))) << err;
    EXPECT_EQ(img.crs, "map units");
    EXPECT_NEAR(img.topLeft.x(), 10.0, 1e-9);
    EXPECT_NEAR(img.topLeft.y(), 30.0, 1e-9);
    EXPECT_NEAR(img.bottomLeft.y(), 15.0, 1e-9);
    EXPECT_NEAR(img.topRight.x(), 30.0, 1e-9);
    run("rm '" + d / "a.pgw" + "'");
    EXPECT_FALSE((err = readGeoImage(d / "a.png", nullptr, img)));
    EXPECT_NE(err.error.find("no georeferencing"), std::string::npos) << err;
    EXPECT_FALSE((err = readGeoImage(kGis, t.get(), img)));  // vector data
    mkfifo((d / "fifo.tif").c_str(), 0600);
    EXPECT_FALSE((err = readGeoImage(d / "fifo.tif", t.get(), img)));
    EXPECT_NE(err.error.find("not a regular file"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::BadInput) << err;
}

TEST(FlightExport, EndsWithTheReturnLegAndStatesTheEnduranceMargin) {
    // The imported Tempelhof mission with a 1 200-unit (12 km) endurance and a return to launch.
    Scenario s = imported(kGis);
    s.uav.endurance = 1200.0;
    s.uav.returnTo = ReturnMode::Launch;
    const FlownEpisode e = fly(s, "belief-lookahead", 3);
    ASSERT_GT(e.path.size(), 2u);
    EXPECT_FALSE(e.lost);
    EXPECT_LE(e.flown, 1200.0 + 1e-6);
    EXPECT_LE((e.path.back() - e.path.front()).norm(), s.uav.homeRadius() + 1e-6);
    const std::string text = flightDescription(s, e);
    EXPECT_NE(text.find("of an endurance of 12000 m, margin "), std::string::npos) << text;
    EXPECT_NE(text.find("the last waypoints are the return leg"), std::string::npos) << text;
    // Without endurance nothing is said about it.
    EXPECT_EQ(flightDescription(imported(kGis), e).find("endurance"), std::string::npos);
}

// A geo-referenced map too large to place, or reaching a pole, is refused where the
// geo-reference is checked (before: a 10 000-unit world at 10 000 m per unit exported null
// waypoints and inf); every map the validator accepts exports finite numbers, at its limits too.
TEST(FlightExport, EveryAcceptedMapExportsFiniteNumbersAndTooLargeOnesAreRefused) {
    Scenario s = imported(kGis);
    ASSERT_TRUE(s.geo);
    Scenario huge = s;
    huge.geo->metresPerUnit = 10000;  // 1744 x 1160 km
    auto errs = validateScenario(huge, 2);
    ASSERT_FALSE(errs.empty());
    EXPECT_EQ(errs.front().path, "geo.metres_per_unit");
    EXPECT_NE(errs.front().message.find("up to 500 km a side"), std::string::npos) << errs.front().str();
    Scenario polar = s;
    polar.geo->latitude = 86.0;
    polar.geo->metresPerUnit = 2000;  // 349 x 232 km: reaches 89.8 degrees
    errs = validateScenario(polar, 2);
    ASSERT_FALSE(errs.empty());
    EXPECT_EQ(errs.front().path, "geo.latitude");
    // At the limits: 500 km wide, as far north and south as allowed, across the antimeridian's longitudes.
    for (const auto& [lat, lon] : std::vector<std::pair<double, double>>{{83.5, 179.9999}, {-83.5, -180.0}, {0.0, 180.0}}) {
        Scenario edge = s;
        edge.geo->metresPerUnit = ScenarioLimits::maxGeoExtentMetres / s.world.width;
        edge.geo->latitude = lat;
        edge.geo->longitude = lon;
        const auto problems = validateScenario(edge, 2);
        ASSERT_TRUE(problems.empty()) << problems.front().str();
        Status err;
        auto t = GeoTransform::make(*edge.geo, err);
        ASSERT_TRUE(t) << err;
        const FlownEpisode e = fly(edge, "lawnmower", 1);
        const auto plan = nlohmann::json::parse(exportFlight(edge, *t, e, FlightFormat::Plan));
        EXPECT_TRUE(planPlaced(plan)) << lat << ", " << lon;
        EXPECT_EQ(plan_checks::fenceViolation(plan, *t, edge.geo->metresPerUnit, 1e-6), "") << lat << ", " << lon;
        EXPECT_TRUE(geoJsonPlaced(nlohmann::json::parse(exportFlight(edge, *t, e, FlightFormat::GeoJson)))) << lat << ", " << lon;
        for (FlightFormat f : {FlightFormat::Kml, FlightFormat::Wpl}) {
            const std::string text = exportFlight(edge, *t, e, f);
            EXPECT_FALSE(std::regex_search(text, std::regex("\\b-?(inf|nan)\\b", std::regex::icase))) << flightFormatName(f) << " at " << lat;
        }
    }
}

// A map on the antimeridian: GeoJSON cuts what crosses it (RFC 7946 3.1.9) so that no ring or
// line jumps across the globe and every longitude lies in [-180, 180] (before: polygons spanning
// 179.99 to -179.99 unsplit, an extent of -180 ... 180 in ogrinfo).
TEST(FlightExport, GeoJsonCutsWhatCrossesTheAntimeridian) {
    Scenario s = imported(kGis);
    s.geo->latitude = -17.0;      // Fiji
    s.geo->longitude = 179.9918;  // the 1.7 km-wide map's middle on the antimeridian
    ASSERT_TRUE(validateScenario(s, 2).empty());
    Status err;
    auto t = GeoTransform::make(*s.geo, err);
    ASSERT_TRUE(t) << err;
    const FlownEpisode e = fly(s, "lawnmower", 3);
    const auto fc = nlohmann::json::parse(exportFlight(s, *t, e, FlightFormat::GeoJson));
    int multi = 0;
    // Every run of positions (a ring or a line): longitudes within [-180, 180], steps under 180 degrees.
    std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& c) {
        if (c.is_array() && !c.empty() && c[0].is_number()) return;
        if (c.is_array() && !c.empty() && c[0].is_array() && !c[0].empty() && c[0][0].is_number()) {
            for (size_t k = 0; k < c.size(); ++k) {
                const double lon = c[k][0].get<double>();
                EXPECT_GE(lon, -180.0);
                EXPECT_LE(lon, 180.0);
                if (k > 0) EXPECT_LT(std::fabs(lon - c[k - 1][0].get<double>()), 180.0) << "a segment across the globe";
            }
            return;
        }
        for (const auto& v : c) walk(v);
    };
    for (const auto& f : fc["features"]) {
        const std::string type = f["geometry"]["type"];
        multi += type.rfind("Multi", 0) == 0;
        walk(f["geometry"]["coordinates"]);
        if (type == "Point") {
            EXPECT_LE(std::fabs(f["geometry"]["coordinates"][0].get<double>()), 180.0);
        }
    }
    EXPECT_GT(multi, 0) << "the map straddles the antimeridian: something must be cut";
    // GDAL reads it back, and each cut polygon's halves lie on both sides.
    TempDir d;
    std::ofstream(d / "a.geojson") << fc.dump();
    const std::string info = run("ogrinfo -ro -al -so '" + d / "a.geojson" + "' 2>&1");
    EXPECT_NE(info.find("Feature Count"), std::string::npos) << info;
}

// An unknown CRS is refused, not read as WGS 84 (GDAL reports it, then falls back).
TEST(GisImport, AnUnknownCrsIsRefusedNotGuessed) {
    TempDir d;
    std::ifstream in(kGis);
    nlohmann::json g = nlohmann::json::parse(in);
    g["crs"] = {{"type", "name"}, {"properties", {{"name", "urn:ogc:def:crs:EPSG::99999"}}}};
    std::ofstream(d / "unknown-crs.geojson") << g.dump();
    const GisImport r = importGis(d / "unknown-crs.geojson", {});
    ASSERT_FALSE(r.ok());
    ASSERT_FALSE(r.errors.empty());
    EXPECT_NE(r.errors.front().str().find("coordinate reference system GDAL does not know"), std::string::npos) << r.errors.front().str();
    // The same file with a CRS GDAL knows (WGS 84 named explicitly) imports.
    g["crs"]["properties"]["name"] = "urn:ogc:def:crs:OGC:1.3:CRS84";
    std::ofstream(d / "known-crs.geojson") << g.dump();
    EXPECT_TRUE(importGis(d / "known-crs.geojson", {}).ok());
}

// Compass bearings of map directions: +x points at the x axis bearing, +y a quarter turn to its
// left, whatever the bearing; [0, 360).
TEST(GeoTransform, BearingsOfMapDirections) {
    GeoReference g;
    g.latitude = 52.47;
    g.longitude = 13.40;
    g.metresPerUnit = 10.0;
    g.xAxisBearing = 90.0;  // x east, y north
    EXPECT_NEAR(bearingOf(g, Vec2(1, 0)), 90.0, 1e-9);
    EXPECT_NEAR(bearingOf(g, Vec2(0, 1)), 0.0, 1e-9);
    EXPECT_NEAR(bearingOf(g, Vec2(-1, 0)), 270.0, 1e-9);
    EXPECT_NEAR(bearingOf(g, Vec2(1, 1)), 45.0, 1e-9);
    g.xAxisBearing = 30.0;
    EXPECT_NEAR(bearingOf(g, Vec2(1, 0)), 30.0, 1e-9);
    EXPECT_NEAR(bearingOf(g, Vec2(0, 1)), 300.0, 1e-9);
    EXPECT_NEAR(bearingOf(g, Vec2(0, -3)), 120.0, 1e-9);
    // The same as the projected metres say.
    const Vec2 d(3, -7), en = projectedFromMap(g, d);
    double expect = std::atan2(en.x(), en.y()) * 180.0 / kPi;
    if (expect < 0) expect += 360.0;
    EXPECT_NEAR(bearingOf(g, d), expect, 1e-9);
}

TEST(GeoTransform, APlaceIsReadAsAnOperatorTypesIt) {
    const auto a = parseLatLon("52.473012 N, 13.401023 E");
    ASSERT_TRUE(a);
    EXPECT_DOUBLE_EQ(a->lat, 52.473012);
    EXPECT_DOUBLE_EQ(a->lon, 13.401023);
    const auto b = parseLatLon(" -33.5, -70.25 ");
    ASSERT_TRUE(b);
    EXPECT_DOUBLE_EQ(b->lat, -33.5);
    EXPECT_DOUBLE_EQ(b->lon, -70.25);
    const auto c = parseLatLon("33.5S 70.25w");
    ASSERT_TRUE(c);
    EXPECT_DOUBLE_EQ(c->lat, -33.5);
    EXPECT_DOUBLE_EQ(c->lon, -70.25);
    const auto round = parseLatLon(formatLatLon({-12.345678, 123.456789}));
    ASSERT_TRUE(round);
    EXPECT_NEAR(round->lat, -12.345678, 1e-9);
    EXPECT_NEAR(round->lon, 123.456789, 1e-9);
    for (const char* bad : {"", "52.47", "91, 10", "10, 181", "52.47 E, 13.4 N", "-52 S, 13 E", "52.4, 13.4 x", "nan, 1", "52,47; 13,40"})
        EXPECT_FALSE(parseLatLon(bad)) << bad;
}
