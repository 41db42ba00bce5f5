// The sweep's inputs and the flight-plan export under fuzzing (they need the sweep and geo
// libraries, as the checkpoint needs LibTorch).
#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "fuzz_targets.h"
#include "geo/flight_export.h"
#include "scenario_io/scenario_io.h"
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

namespace {
bool finiteCoordinates(const nlohmann::json& j) {
    if (j.is_number()) return std::isfinite(j.get<double>());
    if (!j.is_array() || j.empty()) return false;
    for (const auto& v : j)
        if (!finiteCoordinates(v)) return false;
    return true;
}
}  // namespace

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
    if (plan.is_discarded() || !finiteCoordinates(plan["mission"]["plannedHomePosition"])) __builtin_trap();
    for (const auto& it : plan["mission"]["items"])
        if (it["command"] != 20 && !(finiteCoordinates(it["params"][4]) && finiteCoordinates(it["params"][5]))) __builtin_trap();
    const auto gj = nlohmann::json::parse(exportFlight(s, *t, e, FlightFormat::GeoJson), nullptr, false);
    if (gj.is_discarded()) __builtin_trap();
    for (const auto& f : gj["features"])
        if (!finiteCoordinates(f["geometry"]["coordinates"])) __builtin_trap();
    for (FlightFormat f : {FlightFormat::Kml, FlightFormat::Wpl}) {
        const std::string text = exportFlight(s, *t, e, f);
        for (const char* bad : {"inf\t", "nan\t", "inf,", "nan,", "-inf", "-nan", ">inf", ">nan"})
            if (text.find(bad) != std::string::npos) __builtin_trap();
    }
}

}  // namespace seeker::fuzz
