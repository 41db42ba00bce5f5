// seeker-cli export: one simulated flight as a flight plan (QGroundControl .plan, WPL, KML, GeoJSON).
// The geo commands: `scenario import` (GIS files into a search mission) and `export` (a flight
// plan or a GIS file of one simulated episode).
#include <cmath>
#include <iostream>

#include "agent/session.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "env/rollout.h"
#include "geo/flight_export.h"
#include "geo/gis_import.h"
#include "geo/preflight.h"
#include "scenario_io/scenario_io.h"

namespace seeker::cli {

namespace {

const char* kExportHelp = R"(Usage: seeker-cli export SCENARIO [--planner NAME | --policy FILE] [--generalist FILE] [--seed S]
                          --format plan|wpl|kml|geojson -o FILE
                          [--cruise-speed M/S] [--max-altitude M] [--force]

Flies one simulated episode of a geo-referenced scenario (seed S, default 1) and writes it as:
  plan     a QGroundControl plan (JSON, version 1): a take-off item, one waypoint per step of the
           flight, return to launch; obstacles as exclusion fences (polygons and circles), the
           map's outline as the inclusion fence
  wpl      QGC WPL 110 plain text (MAVLink's mission file format), the same items
  kml      the map (obstacles, areas) and the flown path, for Google Earth or any GIS
  geojson  the same as GeoJSON (RFC 7946, longitude first)
The plan is the open-loop replay of that one simulated episode, not the closed-loop policy: the
real targets will move differently. The files say so in their description.

Pre-flight checks, printed and written into every file's description: the distance (waypoints and
the straight return to launch), the flight time at --cruise-speed (default 15 m/s, also the
plan's cruise speed), the endurance margin (uav.endurance), every waypoint inside the inclusion
fence, every leg clear of the obstacles (and no contact in simulation), the return to launch
clear of obstacles, and the altitude at most --max-altitude (default 120 m). A plan that fails
one is not written (exit 1, each failure named with its waypoint) unless --force is given.
Planners: the benchmark's (lawnmower, expanding-square, belief-greedy, belief-lookahead, generalist,
generalist-lookahead, ...), or a trained policy with --policy. Without either: the best planner
measured for the mission's scale (the highest found-all, then the fewest steps, on the shipped
maps of that scale), said with its figures. --generalist FILE: the generalist file (from
seeker-cli train-generalist) that generalist and generalist-lookahead fly, default the shipped one.

A team mission (a scenario with "uavs") is flown by a team planner (default belief-lookahead with
sequential allocation) and written as one file per vehicle: FILE with -uav1, -uav2, ... before its
extension, each with its own take-off, waypoints and return; the checks add every pair of UAVs
kept their separation apart at every step, and a team that fails any check writes no file.
)";

void printChecks(std::ostream& o, const Preflight& checks) {
    for (const auto& i : checks.items) o << "  " << (i.passed ? "ok    " : "FAILED") << "  " << i.text << "\n";
}

}  // namespace

namespace {

// FILE.plan -> FILE-uav2.plan.
std::string vehicleFile(const std::string& out, int k) {
    const size_t slash = out.find_last_of('/');
    const size_t dot = out.rfind('.');
    const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
    const std::string tag = "-uav" + std::to_string(k + 1);
    return ext ? out.substr(0, dot) + tag + out.substr(dot) : out + tag;
}

// A team's export: every vehicle's plan, all checked before any is written.
int exportTeam(const Args& args, const Scenario& s, const GeoTransform& transform, FlightFormat format, const FlightOptions& options, uint64_t seed,
               const std::string& out) {
    if (args.has("--policy"))
        return usageError("export", s.name + " is a team mission: give --planner NAME (a team flies generalist files as generalist)");
    Environment env(s);
    Status opened;
    const std::string name = args.value("--planner").value_or("belief-lookahead");
    auto team = makeAnyTeamPlanner(name, env, opened, args.value("--generalist").value_or(""));
    if (!team) return fail("export", opened.error);
    const std::vector<FlownEpisode> flights = flyTeamEpisode(env, *team, seed);
    const PreflightItem apart = teamSeparationCheck(s, flights);
    std::vector<Preflight> checks;
    int failures = apart.passed ? 0 : 1;
    for (int k = 0; k < s.teamSize(); ++k) {
        checks.push_back(preflightChecks(s.memberView(k), transform, flights[size_t(k)], options));
        checks.back().items.push_back(apart);
        failures += checks.back().failures() - (apart.passed ? 0 : 1);
        if (Status st = checkOutputWritable(vehicleFile(out, k)); !st) return fail("export", vehicleFile(out, k), ": ", st.error);
    }
    if (failures > 0 && !args.has("--force")) {
        std::cerr << "seeker-cli export: error: " << failures << " pre-flight check" << (failures > 1 ? "s" : "")
                  << " failed; no vehicle's plan written:\n";
        for (int k = 0; k < s.teamSize(); ++k) std::cerr << "UAV " << k + 1 << ":\n", printChecks(std::cerr, checks[size_t(k)]);
        std::cerr << "(another planner or --seed may pass them; --force writes the plans anyway, their descriptions saying what failed)\n";
        return kExitFailure;
    }
    for (int k = 0; k < s.teamSize(); ++k) {
        const std::string file = vehicleFile(out, k);
        if (Status st = writeFileAtomic(file, exportFlight(s.memberView(k), transform, flights[size_t(k)], format, options)); !st)
            return fail("export", file, ": ", st.error);
        std::cout << "wrote " << file << ": " << flightFormatName(format) << ", UAV " << k + 1 << " of " << s.teamSize() << ", "
                  << flights[size_t(k)].path.size() - 1 << " steps\n";
    }
    const FlownEpisode& e = flights.front();
    std::cout << e.visited << " of " << e.targets << " targets found by the team in simulation (seed " << seed << ", " << team->name() << ")\n"
              << "pre-flight checks " << (failures == 0 ? "passed" : "FAILED (written with --force)") << ":\n";
    for (int k = 0; k < s.teamSize(); ++k) std::cout << "UAV " << k + 1 << ":\n", printChecks(std::cout, checks[size_t(k)]);
    return kExitOk;
}

// One UAV's flight: the planner named or recommended, flown once, checked and written.
int exportOne(const Args& args, const Scenario& s, const GeoTransform& transform, FlightFormat format, const FlightOptions& options, uint64_t seed,
              const std::string& out) {
    Environment env(s);
    Status opened;
    std::string plannerName = args.value("--planner").value_or("");
    if (plannerName.empty() && !args.has("--policy")) {
        const auto choice = recommendedPlanner(s, opened);
        if (!choice) return fail("export", "no planner given and none recommended: ", opened.error, " (give --planner NAME)");
        plannerName = choice->planner;
        std::cerr << "seeker-cli export: flying " << choice->why() << "\n";
    }
    auto planner = plannerFor(plannerName, args.value("--policy").value_or(""), env, opened, args.value("--generalist").value_or(""));
    if (!planner) {
        std::cerr << "seeker-cli export: error: " << opened.error << "\n";
        return args.has("--planner") && !args.has("--generalist") ? kExitUsage : kExitFailure;
    }
    const FlownEpisode e = flyEpisode(env, *planner, seed);
    const Preflight checks = preflightChecks(s, transform, e, options);
    if (!checks.passed() && !args.has("--force")) {
        std::cerr << "seeker-cli export: error: " << checks.failures() << " pre-flight check" << (checks.failures() > 1 ? "s" : "")
                  << " failed; nothing written to " << out << ":\n";
        printChecks(std::cerr, checks);
        std::cerr << "(another planner or --seed may pass them; --force writes the plan anyway, its description saying what failed)\n";
        return kExitFailure;
    }
    if (Status st = writeFileAtomic(out, exportFlight(s, transform, e, format, options)); !st) {
        return fail("export", out, ": ", st.error);
    }
    std::cout << "wrote " << out << ": " << flightFormatName(format) << ", " << e.path.size() - 1 << " steps, " << e.visited << " of " << e.targets
              << " targets found in simulation (seed " << seed << ", " << planner->name() << ")\n"
              << "pre-flight checks " << (checks.passed() ? "passed" : "FAILED (written with --force)") << ":\n";
    printChecks(std::cout, checks);
    return kExitOk;
}

}  // namespace

int cmdExport(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "export", kExportHelp,
                                {{"--planner", "", true},
                                 {"--policy", "", true},
                                 {"--generalist", "", true},
                                 {"--seed", "", true},
                                 {"--format", "", true},
                                 {"--output", "-o", true},
                                 {"--cruise-speed", "", true},
                                 {"--max-altitude", "", true},
                                 {"--force", "", false}},
                                args))
        return *done;
    if (args.positional().size() != 1) return usageError("export", "give one SCENARIO file");
    if (args.has("--planner") && args.has("--policy")) return usageError("export", "give --planner NAME or --policy FILE, not both");
    if (!args.has("--output")) return usageError("export", "-o FILE is required");
    if (const std::string e = generalistFileMisuse(args, {args.value("--planner").value_or("")}, "--planner", true); !e.empty())
        return usageError("export", e);
    const auto format = flightFormatNamed(args.value("--format").value_or(""));
    if (!format) return usageError("export", std::string("--format must be one of ") + flightFormatNames());
    unsigned long long seed = 1;
    if (!args.unsignedInt("--seed", seed, err)) return usageError("export", err);
    FlightOptions options;
    if (!args.number("--cruise-speed", options.cruiseSpeed, err)) return usageError("export", err);
    if (!args.number("--max-altitude", options.maxAltitude, err)) return usageError("export", err);
    if (!(options.cruiseSpeed > 0 && options.cruiseSpeed <= 200))
        return usageError("export", "--cruise-speed must be more than 0 and at most 200 m/s");
    if (!(options.maxAltitude > 0 && options.maxAltitude <= 10000))
        return usageError("export", "--max-altitude must be more than 0 and at most 10000 m");
    auto loaded = loadScenarioFile(args.positional()[0]);
    if (reportFailure(loaded)) return kExitFailure;
    const Scenario& s = *loaded.value;
    if (!s.geo) {
        std::cerr << "seeker-cli export: error: " << args.positional()[0]
                  << " has no geo-reference (\"geo\": latitude, longitude, metres per unit); add one, or import the map with "
                     "'seeker-cli scenario import'\n";
        return kExitFailure;
    }
    const std::string out = *args.value("--output");
    if (Status st = s.teamSize() > 1 ? Status{} : checkOutputWritable(out); !st) {
        return fail("export", out, ": ", st.error);
    }
    Status placed;
    auto transform = GeoTransform::make(*s.geo, placed);
    if (!transform) {
        return fail("export", placed.error);
    }
    if (s.teamSize() > 1) return exportTeam(args, s, *transform, *format, options, seed, out);
    return exportOne(args, s, *transform, *format, options, seed, out);
}

}  // namespace seeker::cli
