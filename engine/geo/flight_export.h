#pragma once
// Flight plans and GIS files of a geo-referenced mission and one simulated episode:
// QGroundControl .plan (JSON, version 1), QGC WPL 110 (MAVLink's plain-text missions), KML and
// GeoJSON. A plan is the open-loop replay of the episode: one waypoint per step where the UAV
// flew in simulation, not the closed-loop policy (docs/geo.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec.h"
#include "geo/flown_episode.h"
#include "geo/geo_transform.h"
#include "scenario/scenario.h"

namespace seeker {

struct Preflight;

enum class FlightFormat { Plan, Wpl, Kml, GeoJson };
std::optional<FlightFormat> flightFormatNamed(const std::string& s);  // "plan", "wpl", "kml", "geojson"
const char* flightFormatName(FlightFormat f);
const char* flightFormatNames();  // "plan, wpl, kml, geojson"

// The sentence every exported file carries about what it is; with uav.endurance or uav.return,
// also the endurance, the path flown, the margin left and whether the last leg is the return.
std::string flightDescription(const Scenario& s, const FlownEpisode& e);

// The QGroundControl mission commands and frames used (MAVLink's MAV_CMD and MAV_FRAME).
struct MavCommand {
    static constexpr int Waypoint = 16, ReturnToLaunch = 20, Takeoff = 22, ChangeSpeed = 178;
};
struct MavFrame {
    static constexpr int Global = 0, Mission = 2, GlobalRelativeAltitude = 3;
};

// The file's text. The scenario must carry a geo-reference (t is made from it).
// Every file's description ends with the pre-flight checks (geo/preflight.h) under `options`.
std::string exportFlight(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, FlightFormat f, const FlightOptions& options = {});
// The same with the checks already made (preflightChecks(s, t, e, options), as shown to the operator).
std::string exportFlight(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, FlightFormat f, const FlightOptions& options,
                         const Preflight& checks);

// Circles as polygons for the formats without circles: this many vertices, on the circle.
constexpr int kCircleVertices = 72;

}  // namespace seeker
