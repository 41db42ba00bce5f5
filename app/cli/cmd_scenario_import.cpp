// The geo commands: `scenario import` (GIS files into a search mission) and `export` (a flight
// plan or a GIS file of one simulated episode).
#include <cmath>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "env/rollout.h"
#include "geo/flight_export.h"
#include "geo/gis_import.h"
#include "scenario_io/scenario_io.h"

namespace seeker::cli {

namespace {

const char* kImportHelp = R"(Usage: seeker-cli scenario import FILE -o SCENARIO.json [options]
       seeker-cli scenario import FILE --list

Reads a GIS file through GDAL (GeoJSON, KML, Shapefile with its .shx and .dbf, GeoPackage, ...)
and writes a geo-referenced search mission (scenario version 2). Features take roles:
  by attribute   each feature's seeker_role (--role-field) is obstacle, prior, goal or uav_start;
                 a polygon without one is an obstacle; every layer is read, or only --layer L
  by layer       --obstacles L, --prior L, --goal L, --uav-start L give whole layers a role
Obstacles are polygons (concave, with holes filled, multipolygons split) or points with a radius
in metres (radius_m, --radius-field). The prior (where the targets may start) is one polygon and
the UAV start one point or polygon; both are required. The goal (where the targets head) is one
polygon, or else the whole map (the targets roam).

Options:
  --list                 print the file's layers, geometry types, feature counts and CRS
  --origin LAT,LON       the map's (0, 0) (default: south-west of the data, less the margin)
  --metres-per-unit M    ground metres per map unit (default 10)
  --bearing DEG          compass bearing of the map's x axis (default 90: x east, y north)
  --altitude M           cruise altitude above take-off for exported plans (default 50)
  --margin UNITS         free map around the data when the world is fitted (default 5)
  --world W,H            the world's size in map units (default: fitted to the data)
  --simplify METRES      simplify polygons with this tolerance (GEOS, topology kept); needed for
                         outlines of more than 256 vertices
  --targets H            number of targets (default 3)
  --steps T              episode length (default: the random missions' rule of thumb)
  --base FILE            sensing, motion, reward and UAV settings from this scenario
  --name NAME            the scenario's name (default: the file's base name)
Refusals name the file, the layer and the feature; nothing is written unless all is well.
)";

bool parsePair(const std::string& text, double& a, double& b) {
    const size_t comma = text.find(',');
    if (comma == std::string::npos) return false;
    try {
        size_t n1 = 0, n2 = 0;
        a = std::stod(text.substr(0, comma), &n1);
        b = std::stod(text.substr(comma + 1), &n2);
        return n1 == comma && n2 == text.size() - comma - 1 && std::isfinite(a) && std::isfinite(b);
    } catch (...) {
        return false;
    }
}

int listLayers(const std::string& file) {
    std::vector<GisLayerInfo> layers;
    if (Status st = listGisLayers(file, layers); !st) {
        std::cerr << file << ": error: " << st.error << "\n";
        return kExitFailure;
    }
    for (const auto& l : layers) std::cout << l.name << "\t" << l.geometry << "\t" << l.features << " features\t" << l.crs << "\n";
    return kExitOk;
}

// The options that are numbers or pairs; false (usage) with the reason.
bool readImportNumbers(const Args& args, GisImportOptions& o, std::string& err) {
    double a = 0, b = 0;
    if (auto v = args.value("--origin")) {
        if (!parsePair(*v, a, b) || std::fabs(a) > 85 || std::fabs(b) > 180) return err = "--origin must be LAT,LON in degrees (|LAT| <= 85)", false;
        o.origin = LatLon{a, b};
    }
    if (auto v = args.value("--world")) {
        if (!parsePair(*v, a, b) || a <= 0 || b <= 0) return err = "--world must be WIDTH,HEIGHT in map units", false;
        o.world = Vec2(a, b);
    }
    const std::pair<const char*, double*> nums[] = {{"--metres-per-unit", &o.metresPerUnit},
                                                    {"--bearing", &o.xAxisBearing},
                                                    {"--altitude", &o.altitude},
                                                    {"--margin", &o.margin},
                                                    {"--simplify", &o.simplifyMetres}};
    for (const auto& [name, out] : nums)
        if (!args.number(name, *out, err)) return false;
    if (!(o.metresPerUnit > 0)) return err = "--metres-per-unit must be > 0", false;
    if (o.margin < 0 || o.simplifyMetres < 0) return err = "--margin and --simplify must be >= 0", false;
    long long targets = o.targets, steps = 0;
    if (!args.integer("--targets", targets, 1, ScenarioLimits::maxTargets, err) || !args.integer("--steps", steps, 1, ScenarioLimits::maxSteps, err))
        return false;
    o.targets = int(targets);
    if (args.has("--steps")) o.maxSteps = int(steps);
    return true;
}

}  // namespace

int scenarioImport(const Argv& a) {
    Args args;
    std::string err;
    const std::vector<OptionSpec> spec = {{"--output", "-o", true},
                                          {"--list", "", false},
                                          {"--layer", "", true},
                                          {"--obstacles", "", true},
                                          {"--prior", "", true},
                                          {"--goal", "", true},
                                          {"--uav-start", "", true},
                                          {"--role-field", "", true},
                                          {"--radius-field", "", true},
                                          {"--origin", "", true},
                                          {"--metres-per-unit", "", true},
                                          {"--bearing", "", true},
                                          {"--altitude", "", true},
                                          {"--margin", "", true},
                                          {"--world", "", true},
                                          {"--simplify", "", true},
                                          {"--targets", "", true},
                                          {"--steps", "", true},
                                          {"--base", "", true},
                                          {"--name", "", true}};
    if (auto done = openCommand(a, "scenario import", kImportHelp, spec, args)) return *done;
    if (args.positional().size() != 1) return usageError("scenario import", "give one GIS FILE");
    const std::string file = args.positional()[0];
    if (args.has("--list")) return listLayers(file);
    if (!args.has("--output")) return usageError("scenario import", "-o SCENARIO.json is required");
    GisImportOptions o;
    if (!readImportNumbers(args, o, err)) return usageError("scenario import", err);
    o.layer = args.value("--layer").value_or("");
    o.obstaclesLayer = args.value("--obstacles").value_or("");
    o.priorLayer = args.value("--prior").value_or("");
    o.goalLayer = args.value("--goal").value_or("");
    o.uavStartLayer = args.value("--uav-start").value_or("");
    o.roleField = args.value("--role-field").value_or(o.roleField);
    o.radiusField = args.value("--radius-field").value_or(o.radiusField);
    o.name = args.value("--name").value_or("");
    Scenario base;
    if (auto b = args.value("--base")) {
        auto loaded = loadScenarioFile(*b, ScenarioChecks::Draft);
        if (reportFailure(loaded)) return kExitFailure;
        base = *loaded.value;
        o.base = &base;
    }
    const std::string out = *args.value("--output");
    if (Status st = checkOutputWritable(out); !st) {
        return fail("scenario import", out, ": ", st.error);
    }
    const GisImport r = importGis(file, o);
    for (const auto& d : r.errors) std::cerr << d.str() << "\n";
    if (!r.ok()) return kExitFailure;
    for (const auto& n : r.notes) std::cerr << "note: " << n << "\n";
    if (Status st = saveScenarioFile(out, *r.scenario); !st) {
        return fail("scenario import", st.error);
    }
    const GeoReference& g = *r.scenario->geo;
    std::cout << "wrote " << out << ": " << r.scenario->obstacles.size() << " obstacles, world " << r.scenario->world.width << " x "
              << r.scenario->world.height << " units of " << g.metresPerUnit << " m, (0, 0) at " << formatLatLon({g.latitude, g.longitude}) << "\n";
    return kExitOk;
}

}  // namespace seeker::cli
