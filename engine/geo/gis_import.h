#pragma once
// GIS files (GeoJSON, KML, Shapefile, GeoPackage: whatever GDAL/OGR reads) into a search
// mission (scenario version 2 with a geo-reference). Polygons and points become obstacles, the
// prior area, the goal area and the UAV start, by attribute or by layer (docs/geo.md). Every
// refusal names the file, the layer and the feature; nothing is returned half-made.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "geo/geo_transform.h"
#include "scenario/scenario.h"

namespace seeker {

enum class FeatureRole { Obstacle, Prior, Goal, UavStart };
const char* featureRoleName(FeatureRole r);
std::optional<FeatureRole> featureRoleNamed(const std::string& s);  // "obstacle", "prior", "goal", "uav_start"

struct GisImportOptions {
    // Roles by layer: every feature of the named layer has that role. Empty: not used.
    std::string obstaclesLayer, priorLayer, goalLayer, uavStartLayer;
    // Otherwise every layer (or only this one) is read and each feature's role is its
    // roleField attribute; a polygon without one is an obstacle.
    std::string layer;
    std::string roleField = "seeker_role";
    std::string radiusField = "radius_m";  // a point obstacle's radius, metres
    std::optional<LatLon> origin;          // the map's (0, 0); default: south-west of the data, less the margin
    double metresPerUnit = 10.0;
    double xAxisBearing = 90.0;
    double altitude = 50.0;
    double margin = 5.0;          // map units of free world around the data (when the world is fitted)
    std::optional<Vec2> world;    // width, height in map units; default: fitted to the data
    double simplifyMetres = 0.0;  // > 0: polygons simplified (topology kept) with this tolerance
    int targets = 3;
    std::optional<int> maxSteps;     // default: the random missions' rule of thumb
    std::string name;                // default: the file's base name
    const Scenario* base = nullptr;  // sensing, motion, reward, UAV from here (default: a search mission's)
};

struct GisImport {
    std::optional<Scenario> scenario;
    std::vector<Diagnostic> errors;
    std::vector<std::string> notes;  // what the user should know (holes filled, polygons simplified)
    bool ok() const { return scenario.has_value() && errors.empty(); }
};

// The most vertices one feature may have before anything is done with it.
constexpr size_t kMaxImportVertices = 20000;

GisImport importGis(const std::string& path, const GisImportOptions& options);

// The layers of a GIS file with their feature counts and geometry types, for `scenario import
// --list`; false with the reason when GDAL cannot read it.
struct GisLayerInfo {
    std::string name, geometry, crs;
    int64_t features = 0;
};
Status listGisLayers(const std::string& path, std::vector<GisLayerInfo>& layers);

}  // namespace seeker
