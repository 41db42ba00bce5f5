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
};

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
