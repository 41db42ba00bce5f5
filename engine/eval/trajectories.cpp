#include "eval/trajectories.h"

#include <fstream>

#include <cmath>

#include "core/file_io.h"
#include "json/json_reader.h"
#include "scenario_io/scenario_io.h"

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
    t.team = e.trace.team;
    t.teamActions = e.trace.teamActions;
    t.metrics = json::parse(e.metrics.json().dump());
    return t;
}

namespace {
ojson point(const Vec2& p) { return ojson::array({p.x(), p.y()}); }
}  // namespace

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
    if (!e.team.empty()) {
        ojson team = ojson::array(), moves = ojson::array();
        for (const auto& step : e.team) {
            ojson row = ojson::array();
            for (const auto& p : step) row.push_back(point(p));
            team.push_back(row);
        }
        for (const auto& step : e.teamActions) {
            ojson row = ojson::array();
            for (const auto& a : step) row.push_back(ojson::array({a.length, a.heading}));
            moves.push_back(row);
        }
        j["team"] = team;
        j["team_actions"] = moves;
    }
    j["metrics"] = e.metrics;
    return j;
}

namespace {
// The first line: everything before the episodes, up to and including the array's bracket.
std::string headerLine(const Scenario& s) {
    ojson j;
    j["format"] = kTrajectoriesFormat;
    j["version"] = s.teamSize() > 1 ? 2 : 1;
    j["scenario"] = scenarioToJson(s);
    j["episodes"] = ojson::array();
    std::string text = j.dump();
    text.resize(text.size() - 2);  // drop "]}"
    return text + "\n";
}
constexpr const char* kFooter = "]}\n";
}  // namespace

std::string trajectoriesToText(const Scenario& s, const std::vector<TrajectoryEpisode>& episodes) {
    std::string text = headerLine(s);
    for (size_t k = 0; k < episodes.size(); ++k) text += trajectoryEpisodeJson(episodes[k]).dump() + (k + 1 < episodes.size() ? ",\n" : "\n");
    return text + kFooter;
}

Status TrajectoryWriter::open(const std::string& path, const Scenario& s) {
    count_ = 0;
    Status st = file_.open(path);
    return st ? file_.write(headerLine(s)) : st;
}

Status TrajectoryWriter::add(const TrajectoryEpisode& e) {
    const std::string line = (count_ ? ",\n" : "") + trajectoryEpisodeJson(e).dump();
    Status st = file_.write(line);
    if (st) ++count_;
    return st;
}

Status TrajectoryWriter::commit() {
    Status st = file_.write(std::string(count_ ? "\n" : "") + kFooter);
    return st ? file_.commit() : st;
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

// The scenario of a trajectory file's header.
std::optional<Scenario> readHeader(const json& root, const std::string& label, Reader& r) {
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
    return *loaded.value;
}

// An array of steps, each an integer from lo to hi (or null for -1 when nullable).
bool readSteps(const json& v, const std::string& path, long long lo, long long hi, bool nullable, std::vector<int>& out, Reader& r) {
    for (size_t i = 0; i < v.size(); ++i) {
        const json& x = v[i];
        if (nullable && x.is_null()) {  // never
            out.push_back(-1);
            continue;
        }
        if (!x.is_number_integer() || x.get<long long>() < lo || x.get<long long>() > hi) {
            r.fail(jsonPathIndex(path, i), "must be a step from " + std::to_string(lo) + " to " + std::to_string(hi) +
                                               (nullable ? " or null (never)" : "") + ", found " + x.dump());
            return false;
        }
        out.push_back(x.get<int>());
    }
    return true;
}

// The UAV's points and the targets' rows: one per step, start included.
bool readPaths(const json& e, const std::string& p, size_t h, TrajectoryEpisode& t, Reader& r) {
    if (!e.contains("uav") || !e["uav"].is_array() || e["uav"].empty()) {
        r.fail(jsonPathJoin(p, "uav"), "must be a non-empty array of points");
        return false;
    }
    for (size_t s = 0; s < e["uav"].size(); ++s) {
        Vec2 q;
        if (!r.point(e["uav"][s], jsonPathIndex(jsonPathJoin(p, "uav"), s), q)) return false;
        if (!isFinite(q)) {
            r.fail(jsonPathIndex(jsonPathJoin(p, "uav"), s), "holds a non-finite coordinate");
            return false;
        }
        t.uav.push_back(q);
    }
    if (!e.contains("targets") || !e["targets"].is_array() || e["targets"].size() != t.uav.size()) {
        r.fail(jsonPathJoin(p, "targets"), "must hold one row per step (" + std::to_string(t.uav.size()) + ")");
        return false;
    }
    for (size_t s = 0; s < e["targets"].size(); ++s) {
        const json& row = e["targets"][s];
        const std::string rp = jsonPathIndex(jsonPathJoin(p, "targets"), s);
        if (!row.is_array() || row.size() != h) {
            r.fail(rp, "must hold one point per target (" + std::to_string(h) + ")");
            return false;
        }
        std::vector<Vec2> pts(h);
        for (size_t i = 0; i < h; ++i)
            if (!r.point(row[i], jsonPathIndex(rp, i), pts[i])) return false;
        t.targets.push_back(std::move(pts));
    }
    return true;
}

// Visits, actions, hits: each must be what an episode of this many steps can hold.
bool readEvents(const json& e, const std::string& p, size_t h, TrajectoryEpisode& t, Reader& r, int uavs) {
    const long long taken = (long long)t.uav.size() - 1;
    if (!e.contains("visited_step") || !e["visited_step"].is_array() || e["visited_step"].size() != h) {
        r.fail(jsonPathJoin(p, "visited_step"), "must hold one entry per target");
        return false;
    }
    if (!readSteps(e["visited_step"], jsonPathJoin(p, "visited_step"), 0, taken, true, t.visitedStep, r)) return false;
    if (e.contains("actions")) {
        if (!e["actions"].is_array() || e["actions"].size() + 1 != t.uav.size()) {
            r.fail(jsonPathJoin(p, "actions"), "must hold one [l, theta] per step taken");
            return false;
        }
        for (size_t s = 0; s < e["actions"].size(); ++s) {
            Vec2 a;
            if (!r.point(e["actions"][s], jsonPathIndex(jsonPathJoin(p, "actions"), s), a)) return false;
            t.actions.push_back(Action{a.x(), a.y()});
        }
    }
    if (e.contains("hit_steps")) {
        if (!e["hit_steps"].is_array()) {
            r.fail(jsonPathJoin(p, "hit_steps"), "must be an array of steps");
            return false;
        }
        if (!readSteps(e["hit_steps"], jsonPathJoin(p, "hit_steps"), 1, taken, false, t.hitSteps, r)) return false;
    }
    if (e.contains("obstacle_hits")) {
        const auto& v = e["obstacle_hits"];
        if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > taken * uavs) {
            r.fail(jsonPathJoin(p, "obstacle_hits"), "must be a count from 0 to " + std::to_string(taken * uavs) + ", found " + v.dump());
            return false;
        }
        t.obstacleHits = v.get<int>();
    }
    return true;
}

// A team's rows at p: one per step (or step taken), each of `uavs` points ([x, y] or [l, theta]).
bool readTeamRows(const json& e, const std::string& p, const char* key, size_t rows, int uavs, std::vector<std::vector<Vec2>>& out, Reader& r) {
    const std::string kp = jsonPathJoin(p, key);
    if (!e.contains(key) || !e[key].is_array() || e[key].size() != rows) {
        r.fail(kp, "must hold " + std::to_string(rows) + " rows (one per step" + (std::string(key) == "team" ? "" : " taken") + ") for a team of " +
                       std::to_string(uavs));
        return false;
    }
    for (size_t s = 0; s < rows; ++s) {
        const json& row = e[key][s];
        const std::string rp = jsonPathIndex(kp, s);
        if (!row.is_array() || row.size() != size_t(uavs)) {
            r.fail(rp, "must hold one entry per UAV (" + std::to_string(uavs) + ")");
            return false;
        }
        std::vector<Vec2> pts(static_cast<size_t>(uavs));
        for (size_t k = 0; k < pts.size(); ++k) {
            if (!r.point(row[k], jsonPathIndex(rp, k), pts[k])) return false;
            if (!isFinite(pts[k])) {
                r.fail(jsonPathIndex(rp, k), "holds a non-finite number");
                return false;
            }
        }
        out.push_back(std::move(pts));
    }
    return true;
}

// Version 2: a team's positions (UAV 1's the same as `uav`) and moves.
bool readTeam(const json& e, const std::string& p, int uavs, TrajectoryEpisode& t, Reader& r) {
    if (!readTeamRows(e, p, "team", t.uav.size(), uavs, t.team, r)) return false;
    for (size_t s = 0; s < t.team.size(); ++s)
        if (t.team[s][0] != t.uav[s]) {
            r.fail(jsonPathIndex(jsonPathIndex(jsonPathJoin(p, "team"), s), 0), "must be UAV 1's point, the same as uav[" + std::to_string(s) + "]");
            return false;
        }
    std::vector<std::vector<Vec2>> moves;
    if (!readTeamRows(e, p, "team_actions", t.uav.size() - 1, uavs, moves, r)) return false;
    for (const auto& row : moves) {
        std::vector<Action> a;
        for (const Vec2& m : row) a.push_back(Action{m.x(), m.y()});
        t.teamActions.push_back(std::move(a));
    }
    return true;
}

// One episode at path p (its fields' paths are jsonPathJoin(p, "uav") and so on), for h targets
// and a team of `uavs`.
std::optional<TrajectoryEpisode> readEpisode(const json& e, const std::string& p, size_t h, Reader& r, int uavs) {
    TrajectoryEpisode t;
    const size_t before = r.errs.size();
    if (!e.is_object()) {
        r.fail(p, "must be an object");
        return std::nullopt;
    }
    if (!e.contains("planner") || !e["planner"].is_string())
        r.fail(jsonPathJoin(p, "planner"), "must be a string");
    else
        t.planner = e["planner"].get<std::string>();
    if (!e.contains("seed") || !e["seed"].is_number_integer() || e["seed"].get<long long>() < 0)
        r.fail(jsonPathJoin(p, "seed"), "must be a non-negative integer");
    else
        t.seed = uint64_t(e["seed"].get<long long>());
    if (!readPaths(e, p, h, t, r) || !readEvents(e, p, h, t, r, uavs)) return std::nullopt;
    if (uavs > 1 && !readTeam(e, p, uavs, t, r)) return std::nullopt;
    if (e.contains("metrics")) t.metrics = e["metrics"];
    if (r.errs.size() != before) return std::nullopt;
    return t;
}

std::optional<TrajectoryFile> readV1(const json& root, const std::string& label, std::vector<Diagnostic>& errs) {
    Reader r{errs};
    TrajectoryFile f;
    auto sc = readHeader(root, label, r);
    if (!sc) return std::nullopt;
    f.scenario = *sc;
    const size_t h = size_t(f.scenario.targets.count);
    auto eps = root.find("episodes");
    if (eps == root.end() || !eps->is_array()) {
        r.fail("episodes", "missing: an array of episodes");
        return std::nullopt;
    }
    for (size_t k = 0; k < eps->size() && errs.empty(); ++k) {
        auto t = readEpisode((*eps)[k], jsonPathIndex("episodes", k), h, r, f.scenario.teamSize());
        if (!t) break;
        f.episodes.push_back(std::move(*t));
    }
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
    if (v > kTrajectoriesVersion) return fail("version", "version " + std::to_string(v) + " is newer than this Seeker reads (up to 2)");
    if (v != 1 && v != 2) return fail("version", "unknown version " + std::to_string(v));
    std::vector<Diagnostic> errs;
    auto f = readV1(root, label, errs);
    placeDiagnostics(errs, doc, label);
    out.errors = std::move(errs);
    if (f && out.errors.empty()) out.value = std::move(f);
    return out;
}

namespace {

// Checks the header's format and version (the same sentences as a whole-file read).
bool checkFormat(const json& root, Reader& r) {
    if (!root.is_object() || !root.contains("format") || root["format"] != kTrajectoriesFormat) {
        r.fail("format", std::string("not a Seeker trajectory file (expected \"format\": \"") + kTrajectoriesFormat + "\")");
        return false;
    }
    if (!root.contains("version") || !root["version"].is_number_integer()) {
        r.fail("version", "must be an integer");
        return false;
    }
    const long long v = root["version"].get<long long>();
    if (v > kTrajectoriesVersion)
        r.fail("version", "version " + std::to_string(v) + " is newer than this Seeker reads (up to 2)");
    else if (v != 1 && v != 2)
        r.fail("version", "unknown version " + std::to_string(v));
    return r.errs.empty();
}

// One line as JSON, its diagnostics placed at the file's line numbers under pathPrefix.
bool parseLine(const std::string& text, int lineNo, const std::string& label, JsonDocument& doc, std::vector<Diagnostic>& errs) {
    Diagnostic syntax;
    if (parseJson(text, doc, syntax, JsonLimits{})) return true;
    syntax.file = label;
    if (syntax.line > 0) syntax.line += lineNo - 1;
    errs.push_back(syntax);
    return false;
}

void placeAt(std::vector<Diagnostic>& errs, size_t from, const JsonDocument& doc, const std::string& label, int lineNo, const std::string& prefix) {
    std::vector<Diagnostic> mine(errs.begin() + long(from), errs.end());
    placeDiagnostics(mine, doc, label);
    for (Diagnostic& d : mine) {
        if (d.line > 0) d.line += lineNo - 1;
        if (!prefix.empty()) d.path = d.path.empty() ? prefix : jsonPathJoin(prefix, d.path);
    }
    errs.resize(from);
    errs.insert(errs.end(), mine.begin(), mine.end());
}

// One line (without its newline) of at most maxBytes; false at the end of the input or when the
// line is longer (tooLong).
bool readLine(std::istream& in, std::string& line, size_t maxBytes, bool& tooLong) {
    line.clear();
    tooLong = false;
    char buf[1 << 16];
    for (;;) {
        in.getline(buf, sizeof buf);
        const std::streamsize n = in.gcount();
        if (in.bad()) return false;
        if (in.eof()) {
            line.append(buf, size_t(n));
            return n > 0;
        }
        if (in.fail()) {  // the buffer filled before the newline
            line.append(buf, size_t(n));
            in.clear();
            if (line.size() > maxBytes) {
                tooLong = true;
                return false;
            }
            continue;
        }
        line.append(buf, size_t(n > 0 ? n - 1 : 0));  // n counts the newline taken
        return true;
    }
}

// A file in Seeker's own layout, line by line; false (nothing consumed) when it is not in it.
bool streamLines(std::istream& in, const std::string& label, const TrajectoryScenarioSink& onScenario, const TrajectoryEpisodeSink& onEpisode,
                 std::vector<Diagnostic>& errs) {
    std::string line;
    bool tooLong = false;
    if (!readLine(in, line, kMaxTrajectoryFileBytes, tooLong)) return false;
    const std::string tail = "\"episodes\":[";
    if (line.size() < tail.size() || line.compare(line.size() - tail.size(), tail.size(), tail) != 0) return false;
    Reader r{errs};
    JsonDocument head;
    if (!parseLine(line + "]}", 1, label, head, errs)) return true;
    if (!checkFormat(head.root, r)) {
        placeAt(errs, 0, head, label, 1, "");
        return true;
    }
    auto sc = readHeader(head.root, label, r);
    if (!sc) {
        placeAt(errs, 0, head, label, 1, "");
        return true;
    }
    onScenario(*sc);
    const size_t h = size_t(sc->targets.count);
    int lineNo = 1;
    size_t k = 0;
    while (readLine(in, line, kMaxTrajectoryFileBytes, tooLong)) {
        ++lineNo;
        if (line == "]}") return true;
        if (!line.empty() && line.back() == ',') line.pop_back();
        JsonDocument doc;
        if (!parseLine(line, lineNo, label, doc, errs)) return true;
        const size_t before = errs.size();
        auto t = readEpisode(doc.root, "", h, r, sc->teamSize());
        if (!t) {
            placeAt(errs, before, doc, label, lineNo, jsonPathIndex("episodes", k));
            return true;
        }
        if (!onEpisode(k++, std::move(*t))) return true;
    }
    r.fail("episodes",
           tooLong ? "episode " + std::to_string(k) + " is longer than the " + std::to_string(kMaxTrajectoryFileBytes >> 20) + " MB a line may hold"
                   : std::string("the file ends before the episodes' closing \"]}\" (cut short?)"));
    errs.back().file = label;
    return true;
}

}  // namespace

Loaded<bool> streamTrajectories(std::istream& in, const std::string& label, const TrajectoryScenarioSink& onScenario,
                                const TrajectoryEpisodeSink& onEpisode) {
    Loaded<bool> out;
    if (!streamLines(in, label, onScenario, onEpisode, out.errors))
        return loadFailure<bool>(label,
                                 Status::failure("not in Seeker's line layout (the header line must end with \"episodes\":[)", ErrorKind::BadInput));
    if (out.errors.empty()) out.value = true;
    return out;
}

Loaded<bool> streamTrajectoriesFile(const std::string& path, const TrajectoryScenarioSink& onScenario, const TrajectoryEpisodeSink& onEpisode) {
    Loaded<bool> out;
    if (Status st = checkRegularFile(path, kMaxStreamedTrajectoryBytes); !st) return loadFailure<bool>(path, st);
    {
        std::ifstream in(path, std::ios::binary);
        if (!in) return loadFailure<bool>(path, Status::failure("cannot open", ErrorKind::Io));
        if (streamLines(in, path, onScenario, onEpisode, out.errors)) {
            if (out.errors.empty()) out.value = true;
            return out;
        }
    }
    // Another layout: read whole (within the size limit) and hand the episodes on.
    auto whole = loadTrajectoriesFile(path);
    if (!whole.ok()) {
        out.errors = std::move(whole.errors);
        return out;
    }
    onScenario(whole.value->scenario);
    for (size_t k = 0; k < whole.value->episodes.size(); ++k)
        if (!onEpisode(k, std::move(whole.value->episodes[k]))) break;
    out.value = true;
    return out;
}

Loaded<TrajectoryFile> loadTrajectoriesFile(const std::string& path) {
    std::string text;
    if (Status st = readFileLimited(path, kMaxTrajectoryFileBytes, text); !st) return loadFailure<TrajectoryFile>(path, st);
    return parseTrajectories(text, path);
}

}  // namespace seeker
