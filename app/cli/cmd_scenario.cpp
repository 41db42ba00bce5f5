#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "agent/session.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "env/environment.h"
#include "gen/generator.h"
#include "gen/mission_generator.h"
#include "eval/needs_search.h"
#include "scenario_io/field_io.h"
#include "geo/geo_transform.h"
#include "scenario_io/scenario_io.h"
#include "sensing/detection.h"

namespace seeker::cli {

namespace {

const char* kScenarioHelp = R"(Usage: seeker-cli scenario SUBCOMMAND ...

  validate FILE...                 exit 0 when every file is a valid scenario; otherwise
                                   exit 1 and print one line per problem:
                                   FILE:LINE:COL: error: FIELD: MESSAGE
  info FILE [--json]               describe a scenario (world, obstacles, the prior, goal and
                                   UAV start areas with their free area, occlusion, detection,
                                   observation layout, content hash)
  generate --level N --seed S -o FILE [--targets H] [--name NAME] [--detection MODE]
           [--steps T] [--base FILE] [--clutter-prior] [--clutter-per-area]
           [--endurance E] [--return none|launch] [--uavs N] [--comms R]
                                   make a map of clutter level N (1-4) and save it: the model's
                                   defaults for everything else, or those of the --base scenario
                                   (its obstacles replaced); --clutter-prior lets obstacles fall
                                   in the targets' prior area (draws are made in its free space);
                                   --clutter-per-area keeps the level's density on a larger world
                                   (its obstacle count is for 55 x 55); --endurance and --return
                                   set uav.endurance (world units) and uav.return (SCALE.md);
                                   --uavs N (1-8) makes it a team flying from the one launch area
                                   (with --mission too); --comms R limits its sharing of
                                   sightings to UAVs within R units (docs/team.md)
  needs-search FILE [--train-seeds N] [--test-seeds N] [--horizon H] [--json]
                                   does the mission need search? The best of a family of blind
                                   paths (chosen on training seeds) against lawnmower,
                                   belief-greedy and belief-lookahead on other seeds, found-all
                                   within each T
  generate --mission --level N --seed S -o FILE [--targets H] [--family classic|field]
                                   a whole random search mission (SEARCH.md): map, prior area,
                                   roaming targets, UAV start area, occlusion and T from the seed;
                                   seeds below 1000000 are training missions, the rest evaluation;
                                   --family field draws a real-scale mission (SCALE.md: 150 to 400
                                   units a side, some with probabilistic detection or endurance)
  import GIS -o FILE [options]     a geo-referenced search mission from a GIS file (GeoJSON, KML,
                                   Shapefile, GeoPackage): obstacles, prior, goal, UAV start by
                                   attribute or layer; see 'seeker-cli scenario import --help'
)";

int validate(const Argv& a) {
    Args args;
    std::string err;
    if (!args.parse(a, {}, err)) return usageError("scenario validate", err);
    if (args.positional().empty()) return usageError("scenario validate", "no FILE given");
    int bad = 0;
    for (const auto& f : args.positional()) {
        auto r = loadScenarioFile(f);
        if (r.ok()) {
            std::cout << f << ": ok\n";
            continue;
        }
        ++bad;
        for (const auto& d : r.errors) std::cerr << d.str() << "\n";
    }
    return bad ? kExitFailure : kExitOk;
}

std::string fmtNum(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
}

// The best planner measured for the mission's scale, and why (eval/planner_choice.h).
std::string recommendation(const Scenario& s) {
    Status why;
    const auto c = recommendedPlanner(s, why);
    return c ? c->why() : "none recommended: " + why.error;
}

std::string enduranceText(const UavConfig& u) {
    return (std::isfinite(u.endurance) ? fmtNum(u.endurance) + " units of path" : std::string("unlimited")) +
           (u.mustReturn() ? ", return to launch required" : ", no return required");
}

// "UAV:" for one; for a team its size, then each UAV's start, step, body and endurance.
std::string uavLines(const Scenario& s, const World& world) {
    auto start = [&](const UavConfig& u) {
        return u.startArea ? describeArea(*u.startArea) + " (free area " + fmtNum(freeArea(world, *u.startArea, u.bodyRadius)) + " unit^2)"
                           : "(" + fmtNum(u.start.x()) + ", " + fmtNum(u.start.y()) + ")";
    };
    auto line = [&](const UavConfig& u) { return "start " + start(u) + ", L = " + fmtNum(u.maxStep) + ", body radius " + fmtNum(u.bodyRadius); };
    if (s.teamSize() == 1) return "UAV:          " + line(s.uav) + "\n";
    std::string out = "UAVs:         a team of " + std::to_string(s.teamSize()) + ", moving at once, sightings shared" +
                      (s.comms ? " with teammates within " + fmtNum(s.comms->range) + " units (comms), merged on contact" : std::string(" at once")) +
                      "\n";
    for (int k = 0; k < s.teamSize(); ++k)
        out += "  UAV " + std::to_string(k + 1) + ":       " + line(s.uavAt(k)) + "; endurance " + enduranceText(s.uavAt(k)) + "\n";
    return out;
}

// Its obstacles by shape: circles, rectangles, polygons.
struct ShapeCounts {
    int circles = 0, rects = 0, polys = 0;
    explicit ShapeCounts(const Scenario& s) {
        for (const auto& o : s.obstacles) (o.index() == 0 ? circles : o.index() == 1 ? rects : polys)++;
    }
};

nlohmann::ordered_json infoJson(const std::string& f, const Scenario& s, const Environment& env) {
    const ShapeCounts n(s);
    const World& world = env.world();
    const Detector det(s.sensing);
    nlohmann::ordered_json j;
    j["file"] = f;
    j["name"] = s.name;
    j["hash"] = scenarioHash(s);
    j["world"] = {s.world.width, s.world.height};
    j["obstacles"] = {{"circle", n.circles}, {"rect", n.rects}, {"polygon", n.polys}};
    j["targets"] = s.targets.count;
    j["uavs"] = s.teamSize();
    j["comms_range"] = s.comms ? nlohmann::ordered_json(s.comms->range) : nlohmann::ordered_json(nullptr);
    j["prior"] = {{"area", areaJson(s.targets.prior)}, {"free_area", freeArea(world, s.targets.prior, s.targets.route.clearance)}};
    if (s.goal.isArea)
        j["goal"] = {{"area", areaJson(s.goal.area)}, {"free_area", freeArea(world, s.goal.area, s.targets.route.clearance)}};
    else
        j["goal"] = {{"mean", {s.goal.mean.x(), s.goal.mean.y()}}, {"sigma", s.goal.sigma}};
    if (s.uav.startArea)
        j["uav_start"] = {{"area", areaJson(*s.uav.startArea)}, {"free_area", freeArea(world, *s.uav.startArea, s.uav.bodyRadius)}};
    else
        j["uav_start"] = {{"point", {s.uav.start.x(), s.uav.start.y()}}};
    j["motion_mode"] = s.targets.motion.mode == MotionMode::Roam ? "roam" : "goal";
    j["occlusion"] = det.occlusionName();
    j["detection"] = det.detectionName();
    j["visit_distance"] = det.visitDistance();
    j["sweep_width"] = det.sweepWidth(s.uav.maxStep);
    j["d_max"] = det.dMax();
    j["endurance"] = std::isfinite(s.uav.endurance) ? nlohmann::ordered_json(s.uav.endurance) : nlohmann::ordered_json(nullptr);
    j["return"] = s.uav.mustReturn() ? "launch" : "none";
    Status why;
    if (const auto c = recommendedPlanner(s, why))
        j["recommended_planner"] = {{"planner", c->planner}, {"why", c->why()}};
    else
        j["recommended_planner"] = {{"planner", nullptr}, {"why", why.error}};
    j["observation_size"] = env.layout().size();
    j["observation_signature"] = env.layout().signature();
    if (s.geo)
        j["geo"] = {{"latitude", s.geo->latitude},           {"longitude", s.geo->longitude},
                    {"x_axis_bearing", s.geo->xAxisBearing}, {"metres_per_unit", s.geo->metresPerUnit},
                    {"altitude", s.geo->altitude},           {"projection", localProjString(*s.geo)}};
    return j;
}

void printInfo(const std::string& f, const Scenario& s, const Environment& env) {
    const ShapeCounts n(s);
    const World& world = env.world();
    const Detector det(s.sensing);
    std::cout << "file:         " << f << "\n"
              << "name:         " << s.name << "\n";
    if (!s.description.empty()) std::cout << "description:  " << s.description << "\n";
    std::cout << "hash:         " << scenarioHash(s) << "\n"
              << "world:        " << s.world.width << " x " << s.world.height << "\n"
              << "obstacles:    " << s.obstacles.size() << " (" << n.circles << " circles, " << n.rects << " rectangles, " << n.polys
              << " polygons)\n"
              << "prior:        " << describeArea(s.targets.prior) << ", free area "
              << fmtNum(freeArea(world, s.targets.prior, s.targets.route.clearance)) << " unit^2\n"
              << "formation:    "
              << (std::isfinite(s.targets.formation.startRadius) ? "followers start on a ring of radius " + fmtNum(s.targets.formation.startRadius)
                                                                 : std::string("every target drawn on its own in the prior"))
              << "\n"
              << "goal:         "
              << (s.goal.isArea
                      ? describeArea(s.goal.area) + ", free area " + fmtNum(freeArea(world, s.goal.area, s.targets.route.clearance)) + " unit^2"
                      : "N((" + fmtNum(s.goal.mean.x()) + ", " + fmtNum(s.goal.mean.y()) + "), " + fmtNum(s.goal.sigma) + "^2)")
              << ", motion " << (s.targets.motion.mode == MotionMode::Roam ? "roam" : "goal") << "\n"
              << uavLines(s, world) << "detection:    occlusion " << det.occlusionText() << ", " << det.detectionText() << "\n"
              << "targets:      " << s.targets.count << " (alpha " << s.targets.motion.alpha << ", beta " << s.targets.motion.beta << ", speed cap "
              << (std::isinf(s.targets.motion.maxSpeed) ? std::string("none") : fmtNum(s.targets.motion.maxSpeed)) << ")\n"
              << "sensing:      " << det.confidenceText() << "; sweep width W = " << fmtNum(std::round(det.sweepWidth(s.uav.maxStep) * 100) / 100)
              << " per pass of step L\n"
              << "episode:      T = " << s.episode.maxSteps << " steps\n"
              << "endurance:    " << enduranceText(s.uav) << (s.teamSize() > 1 ? " (UAV 1)" : "") << "\n"
              << "planner:      "
              << (s.teamSize() > 1 ? "a team flies lawnmower and expanding-square on a partition of the area, belief-greedy and belief-lookahead "
                                     "with sequential allocation (benchmark measures them); UAV 1 alone: "
                                   : "")
              << recommendation(s.memberView(0)) << "\n"
              << "observation:  " << env.layout().size() << " values: " << env.layout().signature() << "\n";
    if (s.geo)
        std::cout << "geo:          (0, 0) at " << formatLatLon({s.geo->latitude, s.geo->longitude}) << ", x axis bearing "
                  << fmtNum(s.geo->xAxisBearing) << " deg, " << fmtNum(s.geo->metresPerUnit) << " m per unit (world "
                  << fmtNum(s.world.width * s.geo->metresPerUnit) << " x " << fmtNum(s.world.height * s.geo->metresPerUnit) << " m), altitude "
                  << fmtNum(s.geo->altitude) << " m\n";
}

int info(const Argv& a) {
    Args args;
    std::string err;
    if (!args.parse(a, {{"--json", "", false}}, err)) return usageError("scenario info", err);
    if (args.positional().size() != 1) return usageError("scenario info", "give exactly one FILE");
    const std::string& f = args.positional()[0];
    auto r = loadScenarioFile(f);
    if (reportFailure(r)) return kExitFailure;
    Environment env(*r.value, MissionOptions{false});
    if (args.has("--json"))
        std::cout << infoJson(f, *r.value, env).dump(2) << "\n";
    else
        printInfo(f, *r.value, env);
    return kExitOk;
}

// scenario generate's settings, each checked against its range.
struct GenerateOptions {
    long long level = 1, targets = 3, steps = 0, uavs = 1;
    unsigned long long seed = 1;
    double endurance = 0, comms = 0;
    std::optional<std::string> returnTo, detection;
};

std::optional<int> readGenerateOptions(const Args& args, GenerateOptions& o) {
    std::string err;
    const auto usage = [](const std::string& why) { return usageError("scenario generate", why); };
    if (!args.positional().empty()) return usage("unexpected argument '" + args.positional()[0] + "'");
    if (!args.has("--level")) return usage("--level is required");
    if (!args.has("--output")) return usage("-o FILE is required");
    if (args.has("--mission") && args.has("--base")) return usage("--mission draws its own layout: drop --base");
    if (!args.integer("--level", o.level, 1, 4, err) || !args.unsignedInt("--seed", o.seed, err) ||
        !args.integer("--targets", o.targets, 1, ScenarioLimits::maxTargets, err))
        return usage(err);
    if (!args.integer("--steps", o.steps, 1, ScenarioLimits::maxSteps, err)) return usage(err);
    if (!args.number("--endurance", o.endurance, err)) return usage(err);
    if (args.has("--endurance") && !(o.endurance > 0 && o.endurance <= 1e7)) return usage("--endurance must be > 0 and <= 10000000 (world units)");
    o.returnTo = args.value("--return");
    if (o.returnTo && *o.returnTo != "none" && *o.returnTo != "launch") return usage("--return must be none or launch");
    o.detection = args.value("--detection");
    if (o.detection && *o.detection != "deterministic" && *o.detection != "probabilistic")
        return usage("--detection must be deterministic or probabilistic");
    if (!args.integer("--uavs", o.uavs, 1, ScenarioLimits::maxUavs, err)) return usage(err);
    if (!args.number("--comms", o.comms, err)) return usage(err);
    if (args.has("--comms") && !(o.comms > 0 && o.comms <= 2 * ScenarioLimits::maxWorldSize))
        return usage("--comms must be > 0 and <= " + fmtNum(2 * ScenarioLimits::maxWorldSize) + " (world units)");
    if (args.has("--comms") && o.uavs < 2) return usage("--comms is a team's radio: give --uavs 2 or more");
    return std::nullopt;
}

// The map or whole mission drawn (--mission), before the options that override its parts; an
// exit status when it cannot be.
std::optional<int> drawGenerated(const Args& args, const GenerateOptions& o, std::optional<Scenario>& s) {
    Status made;
    if (args.has("--mission")) {
        MissionConfig m;
        m.level = int(o.level);
        m.seed = o.seed;
        m.targets = int(o.targets);
        if (auto f = args.value("--family")) {
            const auto family = missionFamilyNamed(*f);
            if (!family) return usageError("scenario generate", "--family must be classic or field, found '" + *f + "'");
            m.family = *family;
        }
        s = generateMission(m, &made);
    } else {
        Scenario base;
        if (auto b = args.value("--base")) {
            auto loaded = loadScenarioFile(*b, ScenarioChecks::Draft);
            if (reportFailure(loaded)) return kExitFailure;
            base = *loaded.value;
            base.obstacles.clear();
        }
        if (args.has("--targets")) base.targets.count = int(o.targets);
        GeneratorConfig g;
        g.level = int(o.level);
        g.seed = o.seed;
        g.keepPriorFree = !args.has("--clutter-prior");
        g.perArea = args.has("--clutter-per-area");
        s = generateScenario(g, base, &made);
    }
    if (!s) return fail("scenario generate", made.error);
    return std::nullopt;
}

void applyOverrides(const Args& args, const GenerateOptions& o, Scenario& s) {
    if (o.detection) s.sensing.detection = *o.detection == "probabilistic" ? Detection::Probabilistic : Detection::Deterministic;
    if (args.has("--steps")) s.episode.maxSteps = int(o.steps);
    if (args.has("--endurance")) s.uav.endurance = o.endurance;
    if (o.returnTo) s.uav.returnTo = *o.returnTo == "launch" ? ReturnMode::Launch : ReturnMode::None;
    if (auto n = args.value("--name")) s.name = *n;
    // A team from one launch area: every UAV as the first.
    s.otherUavs.assign(size_t(o.uavs - 1), s.uav);
    if (args.has("--comms")) s.comms = CommsConfig{o.comms};
}

int generate(const Argv& a) {
    Args args;
    std::string err;
    if (!args.parse(a,
                    {{"--level", "", true},
                     {"--seed", "", true},
                     {"--output", "-o", true},
                     {"--targets", "", true},
                     {"--name", "", true},
                     {"--mission", "", false},
                     {"--base", "", true},
                     {"--clutter-prior", "", false},
                     {"--clutter-per-area", "", false},
                     {"--endurance", "", true},
                     {"--return", "", true},
                     {"--family", "", true},
                     {"--detection", "", true},
                     {"--steps", "", true},
                     {"--uavs", "", true},
                     {"--comms", "", true}},
                    err))
        return usageError("scenario generate", err);
    GenerateOptions o;
    if (auto exit = readGenerateOptions(args, o)) return *exit;
    std::optional<Scenario> s;
    if (auto exit = drawGenerated(args, o, s)) return *exit;
    applyOverrides(args, o, *s);
    const std::string out = *args.value("--output");
    if (Status st = saveScenarioFile(out, *s); !st) return fail("scenario generate", st.error);
    std::cout << "wrote " << out << " (" << s->obstacles.size() << " obstacles, level " << o.level << ", seed " << o.seed;
    if (args.has("--mission")) std::cout << ", " << missionSeedSetName(missionSeedSet(o.seed)) << " seed, T = " << s->episode.maxSteps;
    std::cout << ")\n";
    return kExitOk;
}

std::string pct(double share) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(1) << 100.0 * share;
    return os.str();
}

int needsSearchCmd(const Argv& a) {
    Args args;
    std::string err;
    if (!args.parse(a, {{"--train-seeds", "", true}, {"--test-seeds", "", true}, {"--horizon", "", true}, {"--json", "", false}}, err))
        return usageError("scenario needs-search", err);
    if (args.positional().size() != 1) return usageError("scenario needs-search", "give exactly one FILE");
    NeedsSearchConfig c;
    long long train = c.trainSeeds, test = c.testSeeds, horizon = c.horizon;
    if (!args.integer("--train-seeds", train, 1, 10000, err) || !args.integer("--test-seeds", test, 1, 10000, err) ||
        !args.integer("--horizon", horizon, 10, 2000, err))
        return usageError("scenario needs-search", err);
    c.trainSeeds = int(train);
    c.testSeeds = int(test);
    c.horizon = int(horizon);
    auto r = loadScenarioFile(args.positional()[0]);
    if (reportFailure(r)) return kExitFailure;
    const NeedsSearchReport rep =
        needsSearch(*r.value, c, [](int done, int total) { std::cerr << "\r" << done << " / " << total << " policies flown" << std::flush; });
    std::cerr << "\n";
    if (args.has("--json")) {
        nlohmann::ordered_json j;
        j["scenario"] = args.positional()[0];
        j["candidates"] = rep.candidates;
        j["train_seeds"] = {c.trainSeed, c.trainSeed + uint64_t(c.trainSeeds) - 1};
        j["test_seeds"] = {c.testSeed, c.testSeed + uint64_t(c.testSeeds) - 1};
        j["window"] = {rep.windowLo, rep.windowHi};
        j["seconds"] = rep.seconds;
        j["rows"] = nlohmann::ordered_json::array();
        for (const auto& row : rep.rows)
            j["rows"].push_back({{"T", row.T},
                                 {"blind_path", row.blindLabel},
                                 {"blind_train", row.blindTrain},
                                 {"blind_test", row.blindTest},
                                 {"lawnmower", row.lawnmower},
                                 {"belief_greedy", row.beliefGreedy},
                                 {"belief_lookahead", row.beliefLookahead},
                                 {"in_window", row.inWindow()}});
        std::cout << j.dump(2) << "\n";
        return kExitOk;
    }
    std::cout << "found-all within T on " << c.testSeeds << " test seeds (blind path chosen on " << c.trainSeeds << " training seeds from "
              << rep.candidates << " candidates):\n"
              << "    T  blind  lawnmower  belief-greedy  belief-lookahead  best blind path\n";
    for (const auto& row : rep.rows)
        if (row.T % 5 == 0 || row.T == rep.windowLo || row.T == rep.windowHi)
            std::cout << std::setw(5) << row.T << std::setw(7) << pct(row.blindTest) << std::setw(11) << pct(row.lawnmower) << std::setw(15)
                      << pct(row.beliefGreedy) << std::setw(18) << pct(row.beliefLookahead) << "  " << row.blindLabel
                      << (row.inWindow() ? "  (needs search)" : "") << "\n";
    if (rep.windowLo < 0)
        std::cout << "no T where the best blind path finds all on at most 60 % and a planner that looks on at least 95 %\n";
    else
        std::cout << "needs search for T from " << rep.windowLo << " to " << rep.windowHi << "\n";
    std::cout << "(" << std::fixed << std::setprecision(1) << rep.seconds << " s)\n";
    return kExitOk;
}

}  // namespace

int cmdScenario(const Argv& a) {
    if (a.empty() || a[0] == "--help" || a[0] == "-h") {
        (a.empty() ? std::cerr : std::cout) << kScenarioHelp;
        return a.empty() ? kExitUsage : kExitOk;
    }
    Argv rest(a.begin() + 1, a.end());
    if (wantsHelp(rest) && a[0] != "import") {
        std::cout << kScenarioHelp;
        return kExitOk;
    }
    if (a[0] == "validate") return validate(rest);
    if (a[0] == "info") return info(rest);
    if (a[0] == "generate") return generate(rest);
    if (a[0] == "needs-search") return needsSearchCmd(rest);
    if (a[0] == "import") return scenarioImport(rest);
    return usageError("scenario", "unknown subcommand '" + a[0] + "'");
}

}  // namespace seeker::cli
