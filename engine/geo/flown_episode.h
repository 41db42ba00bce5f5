#pragma once
// One simulated episode as the flight exports take it (geo/flight_export.h) and the pre-flight
// checks read it (geo/preflight.h), with the options of the export.
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec.h"
#include "env/rollout.h"

namespace seeker {

// One flown episode: the UAV's position at steps 0..n and what it achieved.
struct FlownEpisode {
    std::string planner;
    uint64_t seed = 0;
    std::vector<Vec2> path;
    int targets = 0, visited = 0, obstacleHits = 0;
    double flown = 0.0;         // path length, world units
    bool lost = false;          // a return to launch was required and not made
    std::vector<int> hitSteps;  // steps whose move met an obstacle (the UAV's body touched it)
    // Per waypoint (path's size when set, empty while nothing was set): the altitude in m above
    // take-off and the speed in m/s on the leg into the waypoint; NaN: the plan's own (the
    // geo-reference's altitude, the cruise speed). [0] is the take-off point's.
    std::vector<double> altitude, speed;
    // Edits made after the simulation (the desktop's flight on the map): the simulated figures
    // (targets found, hits, lost) describe the flight before them, not the plan.
    int edits = 0;
};

// The altitude of waypoint k (m above take-off) and the speed of the leg into it (m/s), or the
// fallback where none was set.
double waypointAltitude(const FlownEpisode& e, size_t k, double fallback);
double legSpeed(const FlownEpisode& e, size_t k, double fallback);

// An operator's edits of the plan, each counted in edits. The take-off point (waypoint 0) is
// where the UAV starts: it is not moved or deleted, and one waypoint after it always remains.
// False (nothing changed) for an index these rules do not allow or a point that is not finite.
bool moveWaypoint(FlownEpisode& e, size_t k, const Vec2& to);
bool insertWaypoint(FlownEpisode& e, size_t k, const Vec2& at);  // becomes waypoint k (1..size)
bool deleteWaypoint(FlownEpisode& e, size_t k);
// NaN for either keeps the plan's own; altitude and speed are checked by the pre-flight checks.
bool setWaypointLeg(FlownEpisode& e, size_t k, double altitude, double speed);

// What the export is told beyond the episode: the plan's cruise speed and the highest altitude
// the pre-flight checks accept.
struct FlightOptions {
    double cruiseSpeed = 15.0;   // m/s, written into the plan and used for its flight time
    double maxAltitude = 120.0;  // m above take-off: the open category's limit (EU 2019/947; US Part 107, 400 ft)
};

// One episode of policy on env from seed, as the exporters take it (the CLI's export, the GUI's).
FlownEpisode flyEpisode(Environment& env, Policy& policy, uint64_t seed);
// A team's episode, one flight per UAV (each UAV's own path and distance; the targets, visits
// and hit steps are the team's).
std::vector<FlownEpisode> flyTeamEpisode(Environment& env, TeamPolicy& team, uint64_t seed);

}  // namespace seeker
