#include "geo/gis_import.h"
#include "geo/gdal_session.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_api.h>
#include <ogr_srs_api.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "core/file_io.h"
#include "gen/mission_generator.h"
#include "scenario_io/field_io.h"
#include "geometry/polygon.h"
#include "scenario_io/validate.h"

namespace seeker {

const char* featureRoleName(FeatureRole r) {
    switch (r) {
        case FeatureRole::Obstacle: return "obstacle";
        case FeatureRole::Prior: return "prior";
        case FeatureRole::Goal: return "goal";
        default: return "uav_start";
    }
}

std::optional<FeatureRole> featureRoleNamed(const std::string& s) {
    for (FeatureRole r : {FeatureRole::Obstacle, FeatureRole::Prior, FeatureRole::Goal, FeatureRole::UavStart})
        if (s == featureRoleName(r)) return r;
    return std::nullopt;
}

namespace {

constexpr size_t kMaxGisFileBytes = size_t(2) << 30;

// One polygon part (outer ring, no closing point) or one point, in WGS 84.
struct Part {
    bool isPoint = false;
    std::vector<LatLon> ring;
    LatLon point;
    int holes = 0;
};

struct RawFeature {
    FeatureRole role = FeatureRole::Obstacle;
    std::string where;  // "layer 'buildings', feature 12 ('Town hall')"
    std::vector<Part> parts;
    double radiusMetres = 0.0;
};

// A feature in map units, as it becomes part of the scenario.
struct MapFeature {
    const RawFeature* raw = nullptr;
    std::vector<std::vector<Vec2>> rings;  // polygon parts
    std::vector<Vec2> points;
};

std::string gdalReason() { return gdal::lastError("not a format GDAL reads"); }

struct DatasetHandle {
    GDALDatasetH h = nullptr;
    ~DatasetHandle() {
        if (h) GDALClose(h);
    }
};
struct FeatureHandle {
    OGRFeatureH h = nullptr;
    ~FeatureHandle() {
        if (h) OGR_F_Destroy(h);
    }
};
struct GeometryHandle {
    OGRGeometryH h = nullptr;
    ~GeometryHandle() {
        if (h) OGR_G_DestroyGeometry(h);
    }
};
struct SrsHandle {
    OGRSpatialReferenceH h = nullptr;
    ~SrsHandle() {
        if (h) OSRDestroySpatialReference(h);
    }
};
struct TransformHandle {
    OGRCoordinateTransformationH h = nullptr;
    ~TransformHandle() {
        if (h) OCTDestroyCoordinateTransformation(h);
    }
};

struct Context {
    std::string file;
    const GisImportOptions& opt;
    std::vector<Diagnostic>& errors;
    std::vector<std::string>& notes;
    void fail(const std::string& where, const std::string& message) {
        Diagnostic d;
        d.file = file;
        d.path = where;
        d.message = message;
        errors.push_back(std::move(d));
    }
};

std::string lowerExtension(const std::string& path) {
    const size_t dot = path.rfind('.'), slash = path.rfind('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string e = path.substr(dot + 1);
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

bool exists(const std::string& p) {
    struct stat st;
    return ::stat(p.c_str(), &st) == 0;
}

// A Shapefile is three files; GDAL would open the .shp alone and lose every attribute.
bool checkShapefileParts(Context& c) {
    if (lowerExtension(c.file) != "shp") return true;
    const std::string stem = c.file.substr(0, c.file.size() - 4);
    for (const char* ext : {"dbf", "shx"}) {
        std::string upper = ext;
        for (char& ch : upper) ch = char(std::toupper(static_cast<unsigned char>(ch)));
        if (!exists(stem + "." + ext) && !exists(stem + "." + upper)) {
            c.fail("", std::string("the Shapefile's ") + (ext[0] == 'd' ? "attribute table " : "index ") + stem + "." + ext +
                           " is missing; a Shapefile is its .shp, .shx and .dbf files together");
            return false;
        }
    }
    return true;
}

std::string featureWhere(OGRLayerH layer, OGRFeatureH f) {
    std::string w = std::string("layer '") + OGR_L_GetName(layer) + "', feature " + std::to_string(OGR_F_GetFID(f));
    OGRFeatureDefnH defn = OGR_F_GetDefnRef(f);
    for (const char* key : {"name", "Name", "NAME"}) {
        const int i = OGR_FD_GetFieldIndex(defn, key);
        if (i >= 0 && OGR_F_IsFieldSetAndNotNull(f, i)) return w + " ('" + OGR_F_GetFieldAsString(f, i) + "')";
    }
    return w;
}

size_t vertexCount(OGRGeometryH g) {
    const int n = OGR_G_GetGeometryCount(g);
    if (n == 0) return size_t(std::max(0, OGR_G_GetPointCount(g)));
    size_t total = 0;
    for (int k = 0; k < n; ++k) total += vertexCount(OGR_G_GetGeometryRef(g, k));
    return total;
}

// Rings and points of g (already in WGS 84, longitude first) into parts; false with a reason.
bool collectParts(OGRGeometryH g, std::vector<Part>& parts, std::string& why) {
    const OGRwkbGeometryType t = wkbFlatten(OGR_G_GetGeometryType(g));
    if (OGR_G_IsEmpty(g)) return true;
    if (t == wkbPoint) {
        Part p;
        p.isPoint = true;
        p.point = {OGR_G_GetY(g, 0), OGR_G_GetX(g, 0)};
        parts.push_back(p);
        return true;
    }
    if (t == wkbPolygon) {
        OGRGeometryH outer = OGR_G_GetGeometryRef(g, 0);
        Part p;
        p.holes = OGR_G_GetGeometryCount(g) - 1;
        const int n = OGR_G_GetPointCount(outer);
        for (int i = 0; i < n; ++i) p.ring.push_back({OGR_G_GetY(outer, i), OGR_G_GetX(outer, i)});
        parts.push_back(std::move(p));
        return true;
    }
    if (t == wkbMultiPolygon || t == wkbMultiPoint || t == wkbGeometryCollection) {
        for (int k = 0; k < OGR_G_GetGeometryCount(g); ++k)
            if (!collectParts(OGR_G_GetGeometryRef(g, k), parts, why)) return false;
        return true;
    }
    why = std::string("is a ") + OGRGeometryTypeToName(t) +
          "; Seeker imports polygons (obstacles, areas) and points (the UAV start, point obstacles with a radius)";
    return false;
}

// Empty when every vertex is a place on Earth (latitude within [-90, 90], longitude within
// [-180, 180], after the transformation to WGS 84), else which one is not.
std::string offTheEarth(const std::vector<Part>& parts) {
    for (const auto& p : parts) {
        const std::vector<LatLon> one{p.point};
        for (const LatLon& q : p.isPoint ? one : p.ring) {
            if (std::isfinite(q.lat) && std::isfinite(q.lon) && std::abs(q.lat) <= 90 && std::abs(q.lon) <= 180) continue;
            return "has a vertex at longitude " + fmtNumber(q.lon) + ", latitude " + fmtNumber(q.lat) +
                   ", which is not a place on Earth (longitude -180 to 180, latitude -90 to 90 in WGS 84)";
        }
    }
    return "";
}

std::optional<FeatureRole> roleOf(Context& c, OGRFeatureH f, const std::optional<FeatureRole>& layerRole, const std::string& where, bool& bad) {
    if (layerRole) return layerRole;
    int i = OGR_FD_GetFieldIndex(OGR_F_GetDefnRef(f), c.opt.roleField.c_str());
    // A Shapefile cuts field names to 10 characters: seeker_role is seeker_rol there.
    if (i < 0 && c.opt.roleField.size() > 10) i = OGR_FD_GetFieldIndex(OGR_F_GetDefnRef(f), c.opt.roleField.substr(0, 10).c_str());
    if (i < 0 || !OGR_F_IsFieldSetAndNotNull(f, i)) return std::nullopt;
    const std::string v = OGR_F_GetFieldAsString(f, i);
    auto r = featureRoleNamed(v);
    if (!r) {
        c.fail(where, "its " + c.opt.roleField + " is '" + v + "'; expected obstacle, prior, goal or uav_start");
        bad = true;
    }
    return r;
}

// One feature read, checked and moved to WGS 84.
void readFeature(Context& c, OGRLayerH layer, OGRFeatureH f, const std::optional<FeatureRole>& layerRole, OGRCoordinateTransformationH ct,
                 std::vector<RawFeature>& out) {
    RawFeature rf;
    rf.where = featureWhere(layer, f);
    bool bad = false;
    const auto role = roleOf(c, f, layerRole, rf.where, bad);
    if (bad) return;
    OGRGeometryH g = OGR_F_GetGeometryRef(f);
    if (!g) return c.fail(rf.where, "has no geometry");
    if (OGR_G_IsEmpty(g)) return c.fail(rf.where, "has an empty geometry");
    const size_t n = vertexCount(g);
    if (n > kMaxImportVertices)
        return c.fail(rf.where, "has " + std::to_string(n) + " vertices, more than Seeker imports (" + std::to_string(kMaxImportVertices) +
                                    "); simplify it first, e.g. ogr2ogr -simplify TOLERANCE out.gpkg in.gpkg");
    GeometryHandle wgs{OGR_G_Clone(g)};
    if (OGR_G_Transform(wgs.h, ct) != OGRERR_NONE) return c.fail(rf.where, "cannot be transformed to WGS 84: " + gdalReason());
    std::string why;
    if (!collectParts(wgs.h, rf.parts, why)) return c.fail(rf.where, why);
    if (const std::string off = offTheEarth(rf.parts); !off.empty()) return c.fail(rf.where, off);
    const bool points = !rf.parts.empty() && rf.parts[0].isPoint;
    for (const auto& p : rf.parts)
        if (p.isPoint != points) return c.fail(rf.where, "mixes points and polygons; give them as separate features");
    rf.role = role ? *role : FeatureRole::Obstacle;
    if (!role && points)
        return c.fail(rf.where, "is a point without a " + c.opt.roleField + "; set it to uav_start, or to obstacle with a " + c.opt.radiusField);
    if (points && rf.role == FeatureRole::Obstacle) {
        const int ri = OGR_FD_GetFieldIndex(OGR_F_GetDefnRef(f), c.opt.radiusField.c_str());
        rf.radiusMetres = ri >= 0 && OGR_F_IsFieldSetAndNotNull(f, ri) ? OGR_F_GetFieldAsDouble(f, ri) : 0.0;
        if (!(rf.radiusMetres > 0) || !std::isfinite(rf.radiusMetres))
            return c.fail(rf.where, "is a point obstacle without a positive " + c.opt.radiusField + " (its radius in metres)");
    }
    if (points && (rf.role == FeatureRole::Prior || rf.role == FeatureRole::Goal))
        return c.fail(rf.where, std::string("is a point, but the ") + featureRoleName(rf.role) + " must be a polygon");
    out.push_back(std::move(rf));
}

bool makeToWgs84(Context& c, OGRLayerH layer, TransformHandle& ct) {
    const std::string where = std::string("layer '") + OGR_L_GetName(layer) + "'";
    OGRSpatialReferenceH src = OGR_L_GetSpatialRef(layer);
    if (!src) {
        c.fail(where, "has no coordinate reference system (unknown projection); assign one, e.g. ogr2ogr -a_srs EPSG:32633 out.gpkg in.shp");
        return false;
    }
    SrsHandle srcCopy{OSRClone(src)}, wgs{OSRNewSpatialReference(nullptr)};
    OSRImportFromEPSG(wgs.h, 4326);
    OSRSetAxisMappingStrategy(srcCopy.h, OAMS_TRADITIONAL_GIS_ORDER);
    OSRSetAxisMappingStrategy(wgs.h, OAMS_TRADITIONAL_GIS_ORDER);
    ct.h = OCTNewCoordinateTransformation(srcCopy.h, wgs.h);
    if (!ct.h) {
        const char* name = OSRGetName(src);
        c.fail(where, std::string("is in a coordinate reference system that cannot be transformed to WGS 84 (") + (name ? name : "unnamed") +
                          "): " + gdalReason());
        return false;
    }
    return true;
}

void readLayer(Context& c, OGRLayerH layer, const std::optional<FeatureRole>& role, std::vector<RawFeature>& out) {
    TransformHandle ct;
    if (!makeToWgs84(c, layer, ct)) return;
    OGR_L_ResetReading(layer);
    const size_t before = out.size();
    while (true) {
        FeatureHandle f{OGR_L_GetNextFeature(layer)};
        if (!f.h) break;
        readFeature(c, layer, f.h, role, ct.h, out);
        if (c.errors.size() >= 50) return;  // enough to act on
    }
    if (out.size() == before && c.errors.empty()) c.fail(std::string("layer '") + OGR_L_GetName(layer) + "'", "holds no features");
}

// The layers to read and the role each gives its features (none: by attribute).
bool pickLayers(Context& c, GDALDatasetH ds, std::vector<std::pair<OGRLayerH, std::optional<FeatureRole>>>& picked) {
    const int n = GDALDatasetGetLayerCount(ds);
    if (n == 0) {
        c.fail("", "holds no vector layers");
        return false;
    }
    std::string names;
    for (int i = 0; i < n; ++i) names += std::string(i ? ", " : "") + "'" + OGR_L_GetName(GDALDatasetGetLayer(ds, i)) + "'";
    auto byName = [&](const std::string& name, std::optional<FeatureRole> role) {
        OGRLayerH l = GDALDatasetGetLayerByName(ds, name.c_str());
        if (!l) {
            c.fail("", "has no layer '" + name + "' (its layers: " + names + ")");
            return false;
        }
        picked.emplace_back(l, role);
        return true;
    };
    const GisImportOptions& o = c.opt;
    const std::pair<const std::string*, FeatureRole> byRole[] = {{&o.obstaclesLayer, FeatureRole::Obstacle},
                                                                 {&o.priorLayer, FeatureRole::Prior},
                                                                 {&o.goalLayer, FeatureRole::Goal},
                                                                 {&o.uavStartLayer, FeatureRole::UavStart}};
    bool any = false, ok = true;
    for (const auto& [name, role] : byRole)
        if (!name->empty()) any = true, ok = byName(*name, role) && ok;
    if (any || !ok) return ok;
    if (!o.layer.empty()) return byName(o.layer, std::nullopt);
    for (int i = 0; i < n; ++i) picked.emplace_back(GDALDatasetGetLayer(ds, i), std::nullopt);
    return true;
}

bool readFeatures(Context& c, std::vector<RawFeature>& out) {
    if (Status st = checkRegularFile(c.file, kMaxGisFileBytes); !st) {
        c.fail("", st.error);
        return false;
    }
    if (!checkShapefileParts(c)) return false;
    gdal::registerDrivers();
    gdal::QuietErrors quiet;
    DatasetHandle ds{GDALOpenEx(c.file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)};
    if (!ds.h) {
        c.fail("", "GDAL cannot read it as GIS data (GeoJSON, KML, Shapefile, GeoPackage): " + gdalReason());
        return false;
    }
    // A coordinate reference system GDAL does not know is a failure GDAL reports and then reads
    // past (GeoJSON falls back to WGS 84): the map would land in the wrong place, so it is refused.
    for (const std::string& msg : quiet.failures())
        if (msg.find("crs") != std::string::npos || msg.find("PROJ") != std::string::npos) {
            c.fail("", "names a coordinate reference system GDAL does not know (" + msg +
                           "); Seeker does not guess WGS 84: give an EPSG code GDAL knows");
            return false;
        }
    std::vector<std::pair<OGRLayerH, std::optional<FeatureRole>>> layers;
    if (!pickLayers(c, ds.h, layers)) return false;
    for (const auto& [layer, role] : layers) readLayer(c, layer, role, out);
    if (!c.errors.empty()) return false;
    size_t polygons = 0;
    for (const auto& f : out) polygons += !f.parts.empty() && !f.parts[0].isPoint;
    if (polygons == 0) {
        c.fail("", "holds no polygons (" + std::to_string(out.size()) + " point features); the obstacles and the prior area are polygons");
        return false;
    }
    return true;
}

}  // namespace

namespace {

// The map's (0, 0): given, or the lower-left corner of the data's bounding box on the map, less
// the margin (found with a provisional origin at the data's south-west corner).
std::optional<GeoReference> chooseReference(Context& c, const std::vector<RawFeature>& feats) {
    GeoReference g;
    g.metresPerUnit = c.opt.metresPerUnit;
    g.xAxisBearing = c.opt.xAxisBearing;
    g.altitude = c.opt.altitude;
    if (c.opt.origin) {
        g.latitude = c.opt.origin->lat;
        g.longitude = c.opt.origin->lon;
        return g;
    }
    double minLat = 1e9, minLon = 1e9;
    for (const auto& f : feats)
        for (const auto& p : f.parts) {
            if (p.isPoint) minLat = std::min(minLat, p.point.lat), minLon = std::min(minLon, p.point.lon);
            for (const auto& q : p.ring) minLat = std::min(minLat, q.lat), minLon = std::min(minLon, q.lon);
        }
    g.latitude = minLat;
    g.longitude = minLon;
    Status err;
    auto t = GeoTransform::make(g, err);
    if (!t) {
        c.fail("", "the data lies where Seeker cannot place a map (" + err.error + ")");
        return std::nullopt;
    }
    Vec2 lo(1e300, 1e300);
    for (const auto& f : feats)
        for (const auto& p : f.parts) {
            if (p.isPoint) lo = lo.cwiseMin(t->toMap(p.point));
            for (const auto& q : p.ring) lo = lo.cwiseMin(t->toMap(q));
        }
    const LatLon o = t->toWgs84(lo - Vec2(c.opt.margin, c.opt.margin));
    g.latitude = o.lat;
    g.longitude = o.lon;
    return g;
}

// Map coordinates kept to 1e-6 units (a micrometre at 1 m per unit): readable files, no loss.
Vec2 rounded(const Vec2& p) { return {std::round(p.x() * 1e6) / 1e6, std::round(p.y() * 1e6) / 1e6}; }

// Consecutive duplicates and the closing point dropped.
std::vector<Vec2> cleanRing(std::vector<Vec2> r) {
    std::vector<Vec2> out;
    for (const auto& p : r)
        if (out.empty() || (p - out.back()).norm() > 1e-9) out.push_back(p);
    while (out.size() > 1 && (out.front() - out.back()).norm() <= 1e-9) out.pop_back();
    return out;
}

// GEOS (through OGR) simplification of one ring in map units, topology kept.
bool simplifyRing(std::vector<Vec2>& ring, double tolerance, std::string& why) {
    GeometryHandle poly{OGR_G_CreateGeometry(wkbPolygon)};
    OGRGeometryH lr = OGR_G_CreateGeometry(wkbLinearRing);
    for (const auto& p : ring) OGR_G_AddPoint_2D(lr, p.x(), p.y());
    OGR_G_AddPoint_2D(lr, ring[0].x(), ring[0].y());
    OGR_G_AddGeometryDirectly(poly.h, lr);
    GeometryHandle s{OGR_G_SimplifyPreserveTopology(poly.h, tolerance)};
    if (!s.h || wkbFlatten(OGR_G_GetGeometryType(s.h)) != wkbPolygon || OGR_G_GetGeometryCount(s.h) < 1) {
        why = "cannot be simplified (" + gdalReason() + ")";
        return false;
    }
    OGRGeometryH outer = OGR_G_GetGeometryRef(s.h, 0);
    std::vector<Vec2> out;
    for (int i = 0; i < OGR_G_GetPointCount(outer); ++i) out.emplace_back(OGR_G_GetX(outer, i), OGR_G_GetY(outer, i));
    for (auto& p : out) p = rounded(p);
    ring = cleanRing(out);
    return true;
}

bool mapRing(Context& c, const GeoTransform& t, const RawFeature& f, const Part& p, std::vector<Vec2>& ring) {
    ring.clear();
    for (const auto& q : p.ring) ring.push_back(rounded(t.toMap(q)));
    ring = cleanRing(ring);
    const size_t raw = ring.size();
    std::string why;
    if (c.opt.simplifyMetres > 0 && ring.size() >= 3 && !simplifyRing(ring, c.opt.simplifyMetres / t.metresPerUnit(), why)) {
        c.fail(f.where, why);
        return false;
    }
    if (ring.size() < 3) {
        c.fail(f.where, "has a polygon with fewer than 3 distinct vertices");
        return false;
    }
    if (ring.size() > ScenarioLimits::maxPolygonPointsV2) {
        c.fail(f.where, "has a polygon of " + std::to_string(ring.size()) + " vertices, more than a scenario holds (" +
                            std::to_string(ScenarioLimits::maxPolygonPointsV2) + "); import with --simplify METRES" +
                            (c.opt.simplifyMetres > 0 ? " and a larger tolerance" : ""));
        return false;
    }
    if (ring.size() < raw)
        c.notes.push_back(f.where + ": simplified from " + std::to_string(raw) + " to " + std::to_string(ring.size()) + " vertices");
    return true;
}

std::vector<MapFeature> toMap(Context& c, const GeoTransform& t, const std::vector<RawFeature>& feats) {
    std::vector<MapFeature> out;
    for (const auto& f : feats) {
        MapFeature m;
        m.raw = &f;
        const bool area = f.role == FeatureRole::Prior || f.role == FeatureRole::Goal || f.role == FeatureRole::UavStart;
        int holes = 0;
        for (const auto& p : f.parts) {
            if (p.isPoint) {
                m.points.push_back(rounded(t.toMap(p.point)));
                continue;
            }
            holes += p.holes;
            std::vector<Vec2> ring;
            if (mapRing(c, t, f, p, ring)) m.rings.push_back(std::move(ring));
        }
        if (area && (m.rings.size() + m.points.size()) > 1)
            c.fail(f.where, std::string("has ") + std::to_string(f.parts.size()) + " parts; the " + featureRoleName(f.role) + " must be one polygon" +
                                (f.role == FeatureRole::UavStart ? " or one point" : ""));
        else if (area && holes > 0)
            c.fail(f.where, std::string("has a hole; the ") + featureRoleName(f.role) + " must be a polygon without holes");
        else if (holes > 0)
            c.notes.push_back(f.where + ": " + std::to_string(holes) +
                              " hole(s) filled: the obstacle is its outline (a courtyard is not flown into)");
        out.push_back(std::move(m));
    }
    return out;
}

// The scenario's parameters before the features go in: the base's, or a random mission's.
Scenario baseScenario(const GisImportOptions& o) {
    if (o.base) {
        Scenario s = *o.base;
        s.obstacles.clear();
        s.geo.reset();
        s.uav.startArea.reset();
        return s;
    }
    Scenario s;
    s.targets.motion.mode = MotionMode::Roam;
    s.sensing.occlusion = Occlusion::Block;
    return s;
}

// The one feature of a role (areas and the start); null, with a diagnostic when required, if none.
const MapFeature* single(Context& c, const std::vector<MapFeature>& fs, FeatureRole role, bool required, const std::string& hint) {
    const MapFeature* found = nullptr;
    for (const auto& f : fs) {
        if (f.raw->role != role) continue;
        if (found) {
            c.fail(f.raw->where, std::string("is a second ") + featureRoleName(role) + " (the first is " + found->raw->where + "); give one");
            return nullptr;
        }
        found = &f;
    }
    if (!found && required) c.fail("", std::string("has no ") + featureRoleName(role) + " feature; " + hint);
    return found;
}

Vec2 fittedWorld(const Context& c, const std::vector<MapFeature>& fs) {
    Vec2 hi(0, 0);
    for (const auto& f : fs) {
        for (const auto& r : f.rings)
            for (const auto& p : r) hi = hi.cwiseMax(p);
        for (size_t k = 0; k < f.points.size(); ++k) {
            const double rad = f.raw->role == FeatureRole::Obstacle ? f.raw->radiusMetres / c.opt.metresPerUnit : 0.0;
            hi = hi.cwiseMax(f.points[k] + Vec2(rad, rad));
        }
    }
    const auto round = [](double v) { return std::ceil(v * 100.0) / 100.0; };
    return {round(hi.x() + c.opt.margin), round(hi.y() + c.opt.margin)};
}

std::optional<Scenario> assemble(Context& c, const std::vector<MapFeature>& fs, const GeoReference& g, std::vector<std::string>& obstacleWhere) {
    Scenario s = baseScenario(c.opt);
    s.geo = g;
    const Vec2 world = c.opt.world ? *c.opt.world : fittedWorld(c, fs);
    s.world.width = world.x();
    s.world.height = world.y();
    for (const auto& f : fs) {
        if (f.raw->role != FeatureRole::Obstacle) continue;
        for (const auto& r : f.rings) s.obstacles.emplace_back(PolygonObstacle{r}), obstacleWhere.push_back(f.raw->where);
        for (const auto& p : f.points)
            s.obstacles.emplace_back(CircleObstacle{p, f.raw->radiusMetres / g.metresPerUnit}), obstacleWhere.push_back(f.raw->where);
    }
    const MapFeature* prior =
        single(c, fs, FeatureRole::Prior, true,
               "mark the area where the targets may be with " + c.opt.roleField + " = prior, or name its layer with --prior LAYER");
    const MapFeature* goal = single(c, fs, FeatureRole::Goal, false, "");
    const MapFeature* start =
        single(c, fs, FeatureRole::UavStart, true,
               "mark the take-off point or area with " + c.opt.roleField + " = uav_start, or name its layer with --uav-start LAYER");
    if (!c.errors.empty()) return std::nullopt;
    s.targets.prior = Area::polygon(prior->rings[0]);
    s.targets.count = c.opt.targets;
    s.goal.isArea = true;
    s.goal.area = goal ? Area::polygon(goal->rings[0]) : Area::rect(Vec2(0, 0), Vec2(s.world.width, s.world.height));
    if (!start->points.empty()) {
        s.uav.start = start->points[0];
    } else {
        s.uav.startArea = Area::polygon(start->rings[0]);
        s.uav.start = s.uav.startArea->centroid();
    }
    s.episode.maxSteps = c.opt.maxSteps ? *c.opt.maxSteps : missionStepsRuleOfThumb(s);
    return s;
}

// The validator's field paths in the user's terms: obstacles[3] is the feature it came from.
void relabel(Context& c, std::vector<Diagnostic> errs, const std::vector<MapFeature>& fs, const std::vector<std::string>& obstacleWhere) {
    static const std::regex obstacleRef(R"(obstacles\[(\d+)\])");
    auto whereOf = [&](FeatureRole r) -> std::string {
        for (const auto& f : fs)
            if (f.raw->role == r) return f.raw->where;
        return "";
    };
    auto rename = [&](std::string text) {
        std::smatch m;
        std::string out;
        while (std::regex_search(text, m, obstacleRef)) {
            const size_t i = std::stoul(m[1].str());
            out += m.prefix().str() + (i < obstacleWhere.size() ? "the obstacle of " + obstacleWhere[i] : m[0].str());
            text = m.suffix().str();
        }
        return out + text;
    };
    for (auto& d : errs) {
        std::string where = d.path;
        if (where.rfind("targets.prior", 0) == 0)
            where = whereOf(FeatureRole::Prior) + " (prior)";
        else if (where.rfind("goal", 0) == 0 && !whereOf(FeatureRole::Goal).empty())
            where = whereOf(FeatureRole::Goal) + " (goal)";
        else if (where.rfind("uav.start", 0) == 0)
            where = whereOf(FeatureRole::UavStart) + " (UAV start)";
        c.fail(rename(where), rename(d.message));
    }
}

}  // namespace

GisImport importGis(const std::string& path, const GisImportOptions& options) {
    GisImport out;
    Context c{path, options, out.errors, out.notes};
    std::vector<RawFeature> raw;
    if (!readFeatures(c, raw)) return out;
    const auto ref = chooseReference(c, raw);
    if (!ref) return out;
    Status err;
    const auto t = GeoTransform::make(*ref, err);
    if (!t) {
        c.fail("", err.error);
        return out;
    }
    const auto fs = toMap(c, *t, raw);
    if (!c.errors.empty()) return out;
    std::vector<std::string> obstacleWhere;
    auto s = assemble(c, fs, *ref, obstacleWhere);
    if (!s) return out;
    s->name = options.name;
    if (s->name.empty()) {
        const size_t slash = path.rfind('/');
        s->name = path.substr(slash == std::string::npos ? 0 : slash + 1);
        const size_t dot = s->name.rfind('.');
        if (dot != std::string::npos && dot > 0) s->name.resize(dot);
    }
    s->description = "Imported from " + path + " (" + std::to_string(s->obstacles.size()) + " obstacles; the map's (0, 0) at " +
                     formatLatLon({ref->latitude, ref->longitude}) + ", " + fmtNumber(ref->metresPerUnit) + " m per unit)";
    relabel(c, validateScenario(*s, 2), fs, obstacleWhere);
    if (c.errors.empty()) out.scenario = std::move(s);
    return out;
}

Status listGisLayers(const std::string& path, std::vector<GisLayerInfo>& layers) {
    if (Status st = checkRegularFile(path, kMaxGisFileBytes); !st) return st;
    gdal::registerDrivers();
    gdal::QuietErrors quiet;
    DatasetHandle ds{GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)};
    if (!ds.h) return Status::failure("GDAL cannot read it as GIS data: " + gdalReason(), ErrorKind::BadInput);
    for (int i = 0; i < GDALDatasetGetLayerCount(ds.h); ++i) {
        OGRLayerH l = GDALDatasetGetLayer(ds.h, i);
        GisLayerInfo info;
        info.name = OGR_L_GetName(l);
        info.geometry = OGRGeometryTypeToName(OGR_L_GetGeomType(l));
        info.features = OGR_L_GetFeatureCount(l, 1);
        OGRSpatialReferenceH srs = OGR_L_GetSpatialRef(l);
        const char* n = srs ? OSRGetName(srs) : nullptr;
        info.crs = n ? n : "none";
        layers.push_back(info);
    }
    return {};
}

}  // namespace seeker
