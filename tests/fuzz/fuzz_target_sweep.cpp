// The sweep's inputs, GIS files and the flight-plan export under fuzzing (they need the sweep and geo
// libraries, as the checkpoint needs LibTorch).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "fuzz_targets.h"
#include "geo/plan_checks.h"
#include "geo/flight_export.h"
#include "geo/gis_import.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
#include "sweep/sweep.h"

namespace seeker::fuzz {

void sweepFile(std::string_view bytes) {
    // Relative scenario paths resolve from the shipped scenarios' folder.
    auto r = parseSweep(bytes, std::string(SEEKER_SCENARIO_DIR) + "/fuzz-sweep.json");
    if (!r.ok()) return;
    // An accepted sweep plans cells with distinct keys (duplicates are refused before anything runs).
    const auto cells = planSweep(*r.value);
    std::set<std::string> keys;
    for (const auto& c : cells)
        if (!keys.insert(c.key).second) __builtin_trap();
    if (r.value->resultsDir.empty()) __builtin_trap();  // never the filesystem's root
}

void cellResult(std::string_view bytes) {
    CellResult r;
    const Status st = parseCellResult(bytes, "done.json", "0123456789abcdef", r);
    if (!st) {
        if (st.kind != ErrorKind::Damaged || st.error.rfind("done.json: ", 0) != 0) __builtin_trap();  // named, of one kind
        return;
    }
    // Whatever is accepted can be counted: every metric finite.
    if (r.planners.empty() || !std::isfinite(r.trainSeconds) || !std::isfinite(r.evalSeconds)) __builtin_trap();
    for (const auto& m : r.planners)
        for (double v : {m.foundAll, m.success, m.steps, m.path, m.hits})
            if (!std::isfinite(v)) __builtin_trap();
}

void flightExport(std::string_view bytes) {
    auto r = parseScenario(bytes, "fuzz.json");
    if (!r.ok() || !r.value->geo) return;
    const Scenario& s = *r.value;
    if (s.world.width * s.world.height > 1e6) return;  // keep runs short
    Status err;
    auto t = GeoTransform::make(*s.geo, err);
    if (!t) __builtin_trap();  // the validator accepted the geo-reference: it must place the map
    Environment env(s);
    env.reset(1);
    FlownEpisode e;
    e.planner = "fuzz";
    e.path.push_back(env.uav());
    for (int k = 0; k < 5 && !env.done(); ++k) {
        env.step(Action{s.uav.maxStep, 0.7 * k});
        e.path.push_back(env.uav());
    }
    // Every coordinate that leaves the program is finite: a plan's home and waypoints, GeoJSON's
    // geometries; the text formats carry no inf or nan.
    const auto plan = nlohmann::json::parse(exportFlight(s, *t, e, FlightFormat::Plan), nullptr, false);
    if (plan.is_discarded() || !plan_checks::planPlaced(plan)) __builtin_trap();
    // Every waypoint inside the inclusion fence and outside the exclusions (a UAV with no body
    // may stop on an obstacle's outline: within a millionth of the map's size counts as outside).
    const double tolerance = 1e-6 * std::max({1.0, s.world.width, s.world.height});
    if (!plan_checks::fenceViolation(plan, *t, s.geo->metresPerUnit, tolerance).empty()) __builtin_trap();
    const auto gj = nlohmann::json::parse(exportFlight(s, *t, e, FlightFormat::GeoJson), nullptr, false);
    if (gj.is_discarded() || !plan_checks::geoJsonPlaced(gj)) __builtin_trap();
    for (FlightFormat f : {FlightFormat::Kml, FlightFormat::Wpl}) {
        const std::string text = exportFlight(s, *t, e, f);
        for (const char* bad : {"inf\t", "nan\t", "inf,", "nan,", "-inf", "-nan", ">inf", ">nan"})
            if (text.find(bad) != std::string::npos) __builtin_trap();
    }
}

void gisInput(std::string_view bytes) {
    // GDAL opens files by name: the bytes go to one file of this process (GDAL tells the
    // format by its content: GeoJSON, KML, GPX, GML, a GeoPackage's SQLite, ...).
    static const std::string path = "/tmp/seeker-fuzz-gis-" + std::to_string(::getpid()) + ".geojson";
    {
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f.write(bytes.data(), std::streamsize(bytes.size()));
        if (!f) __builtin_trap();
    }
    std::vector<GisLayerInfo> layers;
    if (Status st = listGisLayers(path, layers); !st && st.error.empty()) __builtin_trap();  // a sentence (the caller names the file)
    const GisImport r = importGis(path, GisImportOptions{});
    if (!r.ok()) {
        // Refused with a reason that names the file; nothing half-made.
        if (r.errors.empty() || r.scenario) __builtin_trap();
        for (const auto& d : r.errors)
            if (d.file != path || d.message.empty()) __builtin_trap();
        return;
    }
    // An imported mission is a valid, placed scenario that saves and reloads equal.
    const Scenario& s = *r.scenario;
    if (!s.geo || !validateScenario(s, 2).empty()) __builtin_trap();
    Status err;
    if (!GeoTransform::make(*s.geo, err)) __builtin_trap();
    auto back = parseScenario(scenarioToText(s), "again.json");
    if (!back.ok() || !(*back.value == s)) __builtin_trap();
}

}  // namespace seeker::fuzz
