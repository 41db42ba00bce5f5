// seeker-cli export: one simulated flight as a flight plan (QGroundControl .plan, WPL, KML, GeoJSON).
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

const char* kExportHelp = R"(Usage: seeker-cli export SCENARIO (--planner NAME | --policy FILE) [--seed S]
                          --format plan|wpl|kml|geojson -o FILE

Flies one simulated episode of a geo-referenced scenario (seed S, default 1) and writes it as:
  plan     a QGroundControl plan (JSON, version 1): a take-off item, one waypoint per step of the
           flight, return to launch; obstacles as exclusion fences (polygons and circles), the
           prior area as an inclusion fence
  wpl      QGC WPL 110 plain text (MAVLink's mission file format), the same items
  kml      the map (obstacles, areas) and the flown path, for Google Earth or any GIS
  geojson  the same as GeoJSON (RFC 7946, longitude first)
The plan is the open-loop replay of that one simulated episode, not the closed-loop policy: the
real targets will move differently. The files say so in their description.
Planners: the benchmark's (oracle, dijkstra, lawnmower, expanding-square, belief-greedy, random),
or a trained policy with --policy.
)";

}  // namespace

int cmdExport(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(
            a, "export", kExportHelp,
            {{"--planner", "", true}, {"--policy", "", true}, {"--seed", "", true}, {"--format", "", true}, {"--output", "-o", true}}, args))
        return *done;
    if (args.positional().size() != 1) return usageError("export", "give one SCENARIO file");
    if (args.has("--planner") == args.has("--policy")) return usageError("export", "give --planner NAME or --policy FILE (one of them)");
    if (!args.has("--output")) return usageError("export", "-o FILE is required");
    const auto format = flightFormatNamed(args.value("--format").value_or(""));
    if (!format) return usageError("export", std::string("--format must be one of ") + flightFormatNames());
    unsigned long long seed = 1;
    if (!args.unsignedInt("--seed", seed, err)) return usageError("export", err);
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
    if (Status st = checkOutputWritable(out); !st) {
        return fail("export", out, ": ", st.error);
    }
    Status placed;
    auto transform = GeoTransform::make(*s.geo, placed);
    if (!transform) {
        return fail("export", placed.error);
    }
    Environment env(s);
    Status opened;
    auto planner = plannerFor(args.value("--planner").value_or(""), args.value("--policy").value_or(""), env, opened);
    if (!planner) {
        std::cerr << "seeker-cli export: error: " << opened.error << "\n";
        return args.has("--planner") ? kExitUsage : kExitFailure;
    }
    const FlownEpisode e = flyEpisode(env, *planner, seed);
    if (Status st = writeFileAtomic(out, exportFlight(s, *transform, e, *format)); !st) {
        return fail("export", out, ": ", st.error);
    }
    std::cout << "wrote " << out << ": " << flightFormatName(*format) << ", " << e.path.size() - 1 << " steps, " << e.visited << " of " << e.targets
              << " targets found in simulation (seed " << seed << ", " << planner->name() << ")\n";
    return kExitOk;
}

}  // namespace seeker::cli
