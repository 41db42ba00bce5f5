#include "eval/trajectories.h"

#include <cmath>

#include "core/file_io.h"
#include "json/json_reader.h"
#include "scenario/scenario_io.h"

namespace seeker {

using ojson = nlohmann::ordered_json;
using nlohmann::json;

TrajectoryEpisode trajectoryFromEpisode(const std::string& planner, const EvaluatedEpisode& e) {
    TrajectoryEpisode t;
    t.planner = planner;
    t.seed = e.outcome.seed;
    t.uav = e.trace.uav;
    t.targets = e.trace.targets;
    t.visitedStep = e.outcome.visitedStep;
    t.actions = e.trace.actions;
    t.hitSteps = e.trace.hitSteps;
    t.obstacleHits = e.outcome.obstacleHits;
    t.metrics = json::parse(e.metrics.json().dump());
    return t;
}

namespace {
ojson point(const Vec2& p) { return ojson::array({p.x(), p.y()}); }
}

ojson trajectoryEpisodeJson(const TrajectoryEpisode& e) {
    ojson j;
    j["planner"] = e.planner;
    j["seed"] = e.seed;
    ojson uav = ojson::array();
    for (const auto& p : e.uav) uav.push_back(point(p));
    j["uav"] = uav;
    ojson targets = ojson::array();
    for (const auto& step : e.targets) {
        ojson row = ojson::array();
        for (const auto& p : step) row.push_back(point(p));
        targets.push_back(row);
    }
    j["targets"] = targets;
    ojson vs = ojson::array();
    for (int v : e.visitedStep) vs.push_back(v < 0 ? ojson(nullptr) : ojson(v));
    j["visited_step"] = vs;
    j["obstacle_hits"] = e.obstacleHits;
    j["hit_steps"] = e.hitSteps;
    ojson acts = ojson::array();
    for (const auto& a : e.actions) acts.push_back(ojson::array({a.length, a.heading}));
    j["actions"] = acts;
    j["metrics"] = e.metrics;
    return j;
}

std::string trajectoriesToText(const Scenario& s, const std::vector<TrajectoryEpisode>& episodes) {
    ojson j;
    j["format"] = kTrajectoriesFormat;
    j["version"] = kTrajectoriesVersion;
    j["scenario"] = scenarioToJson(s);
    ojson eps = ojson::array();
    for (const auto& e : episodes) eps.push_back(trajectoryEpisodeJson(e));
    j["episodes"] = eps;
    return j.dump() + "\n";
}

namespace {

struct Reader {
    std::vector<Diagnostic>& errs;
    void fail(const std::string& path, const std::string& msg) {
        Diagnostic d;
        d.path = path;
        d.message = msg;
        errs.push_back(d);
    }
    bool point(const json& v, const std::string& path, Vec2& out) {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
            fail(path, "must be a point [x, y]");
            return false;
        }
        out = Vec2(v[0].get<double>(), v[1].get<double>());
        return true;
    }
};

std::optional<TrajectoryFile> readV1(const json& root, const JsonDocument& doc, const std::string& label, std::vector<Diagnostic>& errs) {
    Reader r{errs};
    TrajectoryFile f;
    auto sc = root.find("scenario");
    if (sc == root.end() || !sc->is_object()) {
        r.fail("scenario", "missing: the scenario, inline");
        return std::nullopt;
    }
    auto loaded = parseScenario(sc->dump(), label + " (scenario)");
    if (!loaded.ok()) {
        for (auto& d : loaded.errors) r.fail("scenario." + d.path, d.message);
        return std::nullopt;
    }
    f.scenario = *loaded.value;
    const size_t h = size_t(f.scenario.targets.count);
    auto eps = root.find("episodes");
    if (eps == root.end() || !eps->is_array()) {
        r.fail("episodes", "missing: an array of episodes");
        return std::nullopt;
    }
    for (size_t k = 0; k < eps->size() && errs.empty(); ++k) {
        const std::string p = jsonPathIndex("episodes", k);
        const json& e = (*eps)[k];
        TrajectoryEpisode t;
        if (!e.is_object()) {
            r.fail(p, "must be an object");
            break;
        }
        if (!e.contains("planner") || !e["planner"].is_string()) r.fail(p + ".planner", "must be a string");
        else t.planner = e["planner"].get<std::string>();
        if (!e.contains("seed") || !e["seed"].is_number_integer() || e["seed"].get<long long>() < 0)
            r.fail(p + ".seed", "must be a non-negative integer");
        else t.seed = uint64_t(e["seed"].get<long long>());
        if (!e.contains("uav") || !e["uav"].is_array() || e["uav"].empty()) {
            r.fail(p + ".uav", "must be a non-empty array of points");
            break;
        }
        for (size_t s = 0; s < e["uav"].size(); ++s) {
            Vec2 q;
            if (!r.point(e["uav"][s], jsonPathIndex(p + ".uav", s), q)) break;
            t.uav.push_back(q);
        }
        if (!e.contains("targets") || !e["targets"].is_array() || e["targets"].size() != t.uav.size()) {
            r.fail(p + ".targets", "must hold one row per step (" + std::to_string(t.uav.size()) + ")");
            break;
        }
        for (size_t s = 0; s < e["targets"].size() && errs.empty(); ++s) {
            const json& row = e["targets"][s];
            if (!row.is_array() || row.size() != h) {
                r.fail(jsonPathIndex(p + ".targets", s), "must hold one point per target (" + std::to_string(h) + ")");
                break;
            }
            std::vector<Vec2> pts(h);
            for (size_t i = 0; i < h; ++i)
                if (!r.point(row[i], jsonPathIndex(jsonPathIndex(p + ".targets", s), i), pts[i])) break;
            t.targets.push_back(std::move(pts));
        }
        if (!e.contains("visited_step") || !e["visited_step"].is_array() || e["visited_step"].size() != h) {
            r.fail(p + ".visited_step", "must hold one entry per target");
            break;
        }
        // A step of this episode (0 .. steps taken) or -1 for never; anything else is refused.
        const long long taken = (long long)t.uav.size() - 1;
        bool stepsOk = true;
        for (size_t i = 0; i < h && stepsOk; ++i) {
            const auto& v = e["visited_step"][i];
            if (v.is_null()) {  // never visited
                t.visitedStep.push_back(-1);
                continue;
            }
            if (!v.is_number_integer() || v.get<long long>() < -1 || v.get<long long>() > taken) {
                r.fail(jsonPathIndex(p + ".visited_step", i), "must be a step from 0 to " + std::to_string(taken) + " or null (never), found " + v.dump());
                stepsOk = false;
            } else {
                t.visitedStep.push_back(v.get<int>());
            }
        }
        if (!stepsOk) break;
        if (e.contains("actions")) {
            if (!e["actions"].is_array() || e["actions"].size() + 1 != t.uav.size()) {
                r.fail(p + ".actions", "must hold one [l, theta] per step taken");
                break;
            }
            for (size_t s = 0; s < e["actions"].size(); ++s) {
                Vec2 a;
                if (!r.point(e["actions"][s], jsonPathIndex(p + ".actions", s), a)) break;
                t.actions.push_back(Action{a.x(), a.y()});
            }
        }
        if (e.contains("hit_steps")) {
            if (!e["hit_steps"].is_array()) {
                r.fail(p + ".hit_steps", "must be an array of steps");
                break;
            }
            for (size_t k = 0; k < e["hit_steps"].size() && stepsOk; ++k) {
                const auto& v = e["hit_steps"][k];
                if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > taken) {
                    r.fail(jsonPathIndex(p + ".hit_steps", k), "must be a step from 1 to " + std::to_string(taken) + ", found " + v.dump());
                    stepsOk = false;
                } else {
                    t.hitSteps.push_back(v.get<int>());
                }
            }
            if (!stepsOk) break;
        }
        if (e.contains("obstacle_hits")) {
            const auto& v = e["obstacle_hits"];
            if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > taken) {
                r.fail(p + ".obstacle_hits", "must be a count from 0 to " + std::to_string(taken) + ", found " + v.dump());
                break;
            }
            t.obstacleHits = v.get<int>();
        }
        if (e.contains("metrics")) t.metrics = e["metrics"];
        for (const auto& p2 : t.uav)
            if (!isFinite(p2)) {
                r.fail(p + ".uav", "holds a non-finite coordinate");
                break;
            }
        f.episodes.push_back(std::move(t));
    }
    (void)doc;
    if (!errs.empty()) return std::nullopt;
    return f;
}

}  // namespace

Loaded<TrajectoryFile> parseTrajectories(std::string_view text, const std::string& label) {
    Loaded<TrajectoryFile> out;
    JsonDocument doc;
    Diagnostic syntax;
    JsonLimits limits;
    if (!parseJson(text, doc, syntax, limits)) {
        syntax.file = label;
        out.errors.push_back(syntax);
        return out;
    }
    auto fail = [&](const std::string& path, const std::string& msg) {
        Diagnostic d;
        d.path = path;
        d.message = msg;
        out.errors.push_back(d);
        placeDiagnostics(out.errors, doc, label);
        return out;
    };
    const json& root = doc.root;
    if (!root.is_object() || !root.contains("format") || root["format"] != kTrajectoriesFormat)
        return fail("format", std::string("not a Seeker trajectory file (expected \"format\": \"") + kTrajectoriesFormat + "\")");
    if (!root.contains("version") || !root["version"].is_number_integer()) return fail("version", "must be an integer");
    const long long v = root["version"].get<long long>();
    if (v > kTrajectoriesVersion) return fail("version", "version " + std::to_string(v) + " is newer than this Seeker reads (up to 1)");
    if (v != 1) return fail("version", "unknown version " + std::to_string(v));
    std::vector<Diagnostic> errs;
    auto f = readV1(root, doc, label, errs);
    placeDiagnostics(errs, doc, label);
    out.errors = std::move(errs);
    if (f && out.errors.empty()) out.value = std::move(f);
    return out;
}

Loaded<TrajectoryFile> loadTrajectoriesFile(const std::string& path) {
    std::string text, err;
    if (!readFileLimited(path, kMaxTrajectoryFileBytes, text, err)) return loadFailure<TrajectoryFile>(path, err);
    return parseTrajectories(text, path);
}

}  // namespace seeker
