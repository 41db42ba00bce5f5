#pragma once
// Pre-flight checks of a flight plan before it leaves the program: what an operator reads before
// loading it into a vehicle (seeker-cli export prints them and refuses a plan that fails one
// unless told to write it anyway; every exported file's description carries them). Figures in
// real units: metres, seconds at a cruise speed in m/s (docs/geo.md).
#include <string>
#include <vector>

#include "geo/flown_episode.h"
#include "geo/geo_transform.h"
#include "scenario/scenario.h"

namespace seeker {

enum class PreflightCheck { Distance, FlightTime, Endurance, Fence, Obstacles, Return, Altitude, Separation, Count };
// "distance", "flight time", ...: kPreflightCheckNames[int(c)].
extern const char* const kPreflightCheckNames[int(PreflightCheck::Count)];

struct PreflightItem {
    PreflightCheck check = PreflightCheck::Distance;
    bool passed = true;
    std::string text;  // the figure or what failed where: "waypoint 17 (52.470112 N, 13.401230 E) lies 3 m inside obstacles[2]"
};

struct Preflight {
    std::vector<PreflightItem> items;  // one per check, in PreflightCheck's order (separation: a team's plans only)
    bool passed() const;
    int failures() const;
    // One line: "distance 2.41 km; flight time 2 min 41 s at 15 m/s; ...".
    std::string summary() const;
};

// The plan's inclusion fence on the map: the world's outline widened by the UAV's body radius
// (at least 2 m), so that a waypoint on the world's edge lies inside.
std::vector<Vec2> flightArea(const Scenario& s);

// The plan's checks: its distance (the waypoints, then the straight return to launch), its
// flight time at options.cruiseSpeed, the endurance margin (uav.endurance), every waypoint inside
// the inclusion fence (the world), every leg clear of every obstacle by half the UAV's body
// radius, the return to launch clear of obstacles (a vehicle flies it straight), and the
// altitude within options.maxAltitude.
Preflight preflightChecks(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, const FlightOptions& options);
// A team's plans flown together, step by step: every pair of UAVs at least their separation
// (the body radii plus 0.5) apart at every moment (straight legs flown at once), in metres.
PreflightItem teamSeparationCheck(const Scenario& team, const std::vector<FlownEpisode>& flights);

}  // namespace seeker
