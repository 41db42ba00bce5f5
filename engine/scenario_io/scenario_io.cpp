#include "scenario_io/scenario_io.h"

#include <cmath>
#include <set>

#include "core/file_io.h"
#include "core/hash.h"
#include "scenario_io/field_io.h"
#include "json/json_reader.h"
#include "scenario_io/validate.h"
#include "scenario/obstacle.h"

namespace seeker {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

ojson vecJson(const Vec2& v) { return ojson::array({v.x(), v.y()}); }

void readObstacle(const json& v, const std::string& path, std::vector<Diagnostic>& errs, std::vector<Obstacle>& out, int version) {
    auto fail = [&](const std::string& p, const std::string& m) {
        Diagnostic d;
        d.path = p;
        d.message = m;
        errs.push_back(d);
    };
    if (!v.is_object()) return fail(path, "must be an object such as {\"type\": \"circle\", ...}, found " + typeName(v));
    auto t = v.find("type");
    if (t == v.end()) return fail(path, "missing \"type\" (\"circle\", \"rect\" or \"polygon\")");
    if (!t->is_string()) return fail(jsonPathJoin(path, "type"), "must be \"circle\", \"rect\" or \"polygon\"");
    const std::string type = t->get<std::string>();
    const size_t before = errs.size();
    FieldReader r(v, path, errs);
    r.skip("type");
    if (type == "circle") {
        CircleObstacle c;
        c.radius = std::numeric_limits<double>::quiet_NaN();
        c.center = Vec2(std::nan(""), std::nan(""));
        if (!r.find("center")) fail(path, "missing \"center\"");
        if (!r.find("radius")) fail(path, "missing \"radius\"");
        r.vec("center", c.center, "");
        r.num("radius", c.radius, Range::positive(), "");
        r.finish();
        if (errs.size() == before) out.emplace_back(c);
    } else if (type == "rect") {
        RectObstacle rc;
        if (!r.find("center")) fail(path, "missing \"center\"");
        if (!r.find("half_size")) fail(path, "missing \"half_size\"");
        r.vec("center", rc.center, "");
        r.vec("half_size", rc.halfSize, "");
        r.num("angle", rc.angle, Range::any(), "");
        r.finish();
        if (errs.size() == before) out.emplace_back(rc);
    } else if (type == "polygon") {
        PolygonObstacle pg;
        const json* pts = r.find("points");
        r.finish();
        if (!pts) return fail(path, "missing \"points\"");
        const std::string pp = jsonPathJoin(path, "points");
        if (!pts->is_array()) return fail(pp, "must be an array of [x, y] points, found " + typeName(*pts));
        const size_t limit = version >= 2 ? ScenarioLimits::maxPolygonPointsV2 : ScenarioLimits::maxPolygonPoints;
        if (pts->size() > limit) return fail(pp, "has " + std::to_string(pts->size()) + " points, more than the limit of " + std::to_string(limit));
        for (size_t i = 0; i < pts->size(); ++i) {
            Vec2 q;
            if (!FieldReader::readVec((*pts)[i], q)) fail(jsonPathIndex(pp, i), "must be an array of two numbers [x, y]");
            pg.points.push_back(q);
        }
        if (errs.size() == before) out.emplace_back(pg);
    } else {
        fail(jsonPathJoin(path, "type"), "unknown obstacle type \"" + type + "\" (expected \"circle\", \"rect\" or \"polygon\")");
    }
}

void readObstacles(FieldReader& r, std::vector<Diagnostic>& errs, std::vector<Obstacle>& out, int version) {
    const json* obs = r.find("obstacles");
    if (!obs) return;
    if (!obs->is_array()) {
        r.error("obstacles", "must be an array of obstacles, found " + typeName(*obs));
    } else if (obs->size() > ScenarioLimits::maxObstacles) {
        r.error("obstacles",
                "has " + std::to_string(obs->size()) + " obstacles, more than the limit of " + std::to_string(ScenarioLimits::maxObstacles));
    } else {
        for (size_t i = 0; i < obs->size(); ++i) readObstacle((*obs)[i], jsonPathIndex("obstacles", i), errs, out, version);
    }
}

// A team (version 2): "uavs", a list of 1 to 8 UAVs in the fields of "uav"; the first becomes
// `uav`, the rest `otherUavs`. A file gives "uav" or "uavs", never both.
void readTeam(FieldReader& r, const json& root, std::vector<Diagnostic>& errs, Scenario& s) {
    const json* team = r.find("uavs");
    if (!team) return;
    if (root.contains("uav")) return r.error("uavs", "give either \"uav\" (one UAV) or \"uavs\" (a team), not both");
    if (!team->is_array()) return r.error("uavs", "must be an array of UAVs such as [{\"start\": [10, 10]}, ...], found " + typeName(*team));
    if (team->empty() || team->size() > size_t(ScenarioLimits::maxUavs))
        return r.error("uavs", "has " + std::to_string(team->size()) + " UAVs; a team has 1 to " + std::to_string(ScenarioLimits::maxUavs));
    for (size_t k = 0; k < team->size(); ++k) {
        const std::string path = jsonPathIndex("uavs", k);
        const json& u = (*team)[k];
        if (!u.is_object()) {
            Diagnostic d;
            d.path = path;
            d.message = "must be an object with the fields of \"uav\", found " + typeName(u);
            errs.push_back(d);
            continue;
        }
        UavConfig c;
        FieldReader sub(u, path, errs, 2);
        c.fields(sub);
        sub.finish();
        if (k == 0)
            s.uav = c;
        else
            s.otherUavs.push_back(c);
    }
}

// After a read with problems: the range problems of the fields that did read, so one pass
// shows them all; a field with a type error holds its default and adds nothing here.
void addRangeProblems(const Scenario& s, std::vector<Diagnostic>& errs) {
    for (auto& d : validateFieldRanges(s)) {
        bool dup = false;
        for (const auto& e : errs) dup = dup || e.path == d.path;
        if (!dup) errs.push_back(std::move(d));
    }
}

// Version 1: the paper's world. Its start_zone becomes a rect prior, every target is drawn on
// its own in it (start_radius null), goals are Gaussian, the UAV starts at a point, and
// detection is deterministic: the in-memory model of version 2 holds all of that.
std::optional<Scenario> loadV1(const json& root, std::vector<Diagnostic>& errs) {
    Scenario s;
    s.targets.formation.startRadius = std::numeric_limits<double>::infinity();
    FieldReader r(root, "", errs, 1);
    r.skip("format");
    r.skip("version");
    r.text("name", s.name);
    r.text("description", s.description);
    StartZone zone;
    r.group("start_zone", zone);
    s.targets.prior = Area::rect(zone.min, zone.max);
    s.groups(r);
    readObstacles(r, errs, s.obstacles, 1);
    r.finish();
    if (!errs.empty()) {
        addRangeProblems(s, errs);
        return std::nullopt;
    }
    return s;
}

// Version 2: search missions (SEARCH.md): prior areas, goal areas, UAV start areas, roaming
// targets, probabilistic detection, non-convex polygons.
std::optional<Scenario> loadV2(const json& root, std::vector<Diagnostic>& errs) {
    Scenario s;
    FieldReader r(root, "", errs, 2);
    r.skip("format");
    r.skip("version");
    r.text("name", s.name);
    r.text("description", s.description);
    s.groups(r);
    readTeam(r, root, errs, s);
    readObstacles(r, errs, s.obstacles, 2);
    if (const json* gj = r.find("geo")) {
        if (gj->is_object() && (!gj->contains("latitude") || !gj->contains("longitude")))
            r.error("geo", "needs the \"latitude\" and \"longitude\" of the map's (0, 0)");
        GeoReference g;
        r.group("geo", g);
        s.geo = g;
    }
    if (r.find("comms")) {
        CommsConfig c;
        r.group("comms", c);
        s.comms = c;
    }
    r.finish();
    if (!errs.empty()) {
        addRangeProblems(s, errs);
        return std::nullopt;
    }
    return s;
}

}  // namespace

Loaded<Scenario> parseScenario(std::string_view text, const std::string& label, ScenarioChecks checks) {
    Loaded<Scenario> out;
    JsonDocument doc;
    Diagnostic syntax;
    auto fail = [&](const std::string& path, const std::string& msg) {
        Diagnostic d;
        d.path = path;
        d.message = msg;
        out.errors.push_back(d);
        placeDiagnostics(out.errors, doc, label);
        return out;
    };
    if (!parseJson(text, doc, syntax)) {
        size_t k = 0;
        while (k < text.size() && (text[k] == ' ' || text[k] == '\n' || text[k] == '\r' || text[k] == '\t')) ++k;
        if (k < text.size() && text[k] != '{' && text[k] != '[')
            syntax.message = "not a Seeker scenario: the file is not JSON (" + syntax.message + ")";
        syntax.file = label;
        out.errors.push_back(syntax);
        return out;
    }
    const json& root = doc.root;
    if (!root.is_object()) return fail("", "not a Seeker scenario: expected a JSON object at the top level, found " + typeName(root));
    auto f = root.find("format");
    if (f == root.end()) return fail("", std::string("not a Seeker scenario: missing \"format\": \"") + kScenarioFormat + "\"");
    if (!f->is_string() || f->get<std::string>() != kScenarioFormat)
        return fail("format", std::string("is ") + f->dump() + ", expected \"" + kScenarioFormat + "\"");
    auto v = root.find("version");
    if (v == root.end()) return fail("", "missing \"version\"");
    if (!v->is_number_integer()) return fail("version", "must be an integer, found " + v->dump());
    const long long ver = v->get<long long>();
    if (ver > kScenarioVersion)
        return fail("version", "version " + std::to_string(ver) + " is newer than this Seeker reads (up to " + std::to_string(kScenarioVersion) +
                                   "); update Seeker to open it");
    std::optional<Scenario> s;
    switch (ver) {
        case 1: s = loadV1(root, out.errors); break;
        case 2: s = loadV2(root, out.errors); break;
        default: return fail("version", "unknown version " + std::to_string(ver) + " (this Seeker reads versions 1 and 2)");
    }
    if (s) {
        const int rules = int(ver);
        out.errors = checks == ScenarioChecks::Full ? validateScenario(*s, rules) : validateDraft(*s);
        if (ver == 1) {
            // Placement rules need shapes that passed the common checks.
            const bool placement = checks == ScenarioChecks::Full && out.errors.empty();
            for (auto& d : validateVersion1Rules(*s, placement)) out.errors.push_back(std::move(d));
            // Version 1 names the prior start_zone.
            for (auto& d : out.errors)
                if (d.path.rfind("targets.prior", 0) == 0) d.path = "start_zone" + d.path.substr(13);
        }
        if (out.errors.empty()) out.value = std::move(s);
    }
    placeDiagnostics(out.errors, doc, label);
    return out;
}

Loaded<Scenario> loadScenarioFile(const std::string& path, ScenarioChecks checks) {
    std::string text;
    if (Status st = readFileLimited(path, kMaxScenarioFileBytes, text); !st) return loadFailure<Scenario>(path, st);
    return parseScenario(text, path, checks);
}

ojson scenarioToJson(const Scenario& sc) {
    Scenario s = sc;  // fields() visits mutable references
    ojson j = ojson::object();
    j["format"] = kScenarioFormat;
    j["version"] = kScenarioVersion;
    j["name"] = s.name;
    if (!s.description.empty()) j["description"] = s.description;
    FieldWriter w(j);
    w.group("world", s.world);
    ojson obs = ojson::array();
    for (const auto& o : s.obstacles) {
        ojson e = ojson::object();
        e["type"] = obstacleTypeName(o);
        if (auto c = std::get_if<CircleObstacle>(&o)) {
            e["center"] = vecJson(c->center);
            e["radius"] = c->radius;
        } else if (auto r = std::get_if<RectObstacle>(&o)) {
            e["center"] = vecJson(r->center);
            e["half_size"] = vecJson(r->halfSize);
            e["angle"] = r->angle;
        } else {
            ojson pts = ojson::array();
            for (const auto& p : std::get<PolygonObstacle>(o).points) pts.push_back(vecJson(p));
            e["points"] = pts;
        }
        obs.push_back(e);
    }
    j["obstacles"] = obs;
    w.goal("goal", s.goal);
    if (s.otherUavs.empty()) {
        w.group("uav", s.uav);
    } else {
        ojson team = ojson::array();
        for (int k = 0; k < s.teamSize(); ++k) {
            ojson u = ojson::object();
            FieldWriter uw(u);
            s.uavAt(k).fields(uw);
            team.push_back(std::move(u));
        }
        j["uavs"] = std::move(team);
    }
    w.group("targets", s.targets);
    w.group("sensing", s.sensing);
    w.group("reward", s.reward);
    w.group("episode", s.episode);
    // Only when present: a scenario without one keeps its content hash.
    if (s.geo) w.group("geo", *s.geo);
    if (s.comms) w.group("comms", *s.comms);
    return j;
}

namespace {
void pretty(const ojson& j, std::string& out, int indent) {
    const std::string pad(size_t(indent), ' ');
    if (j.is_object()) {
        if (j.empty()) {
            out += "{}";
            return;
        }
        out += "{\n";
        size_t k = 0;
        for (auto it = j.begin(); it != j.end(); ++it, ++k) {
            out += pad + "  " + ojson(it.key()).dump() + ": ";
            pretty(it.value(), out, indent + 2);
            out += k + 1 < j.size() ? ",\n" : "\n";
        }
        out += pad + "}";
        return;
    }
    if (j.is_array()) {
        bool flat = true;
        for (const auto& e : j) flat = flat && !e.is_object();
        if (flat) {
            out += j.dump();
            return;
        }
        out += "[\n";
        for (size_t k = 0; k < j.size(); ++k) {
            out += pad + "  ";
            pretty(j[k], out, indent + 2);
            out += k + 1 < j.size() ? ",\n" : "\n";
        }
        out += pad + "]";
        return;
    }
    out += j.dump();
}
}  // namespace

std::string prettyJson(const ojson& j) {
    std::string out;
    pretty(j, out, 0);
    // A space after each comma of the one-line arrays; string contents are left alone.
    std::string spaced;
    spaced.reserve(out.size() + out.size() / 8);
    bool inString = false, escaped = false;
    for (size_t i = 0; i < out.size(); ++i) {
        const char c = out[i];
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        }
        spaced += c;
        if (!inString && c == ',' && i + 1 < out.size() && out[i + 1] != '\n') spaced += ' ';
    }
    return spaced + "\n";
}

std::string scenarioToText(const Scenario& s) { return prettyJson(scenarioToJson(s)); }

Status saveScenarioFile(const std::string& path, const Scenario& s) { return writeFileAtomic(path, scenarioToText(s)).at(path); }

std::string obstaclesToText(const std::vector<Obstacle>& obstacles) {
    Scenario s;
    s.obstacles = obstacles;
    ojson j = ojson::object();
    j["format"] = "seeker-obstacles";
    j["version"] = 2;
    j["obstacles"] = scenarioToJson(s)["obstacles"];
    return prettyJson(j);
}

Loaded<std::vector<Obstacle>> parseObstacles(std::string_view text, const std::string& label) {
    Loaded<std::vector<Obstacle>> out;
    JsonDocument doc;
    Diagnostic syntax;
    if (!parseJson(text, doc, syntax)) {
        syntax.file = label;
        out.errors.push_back(syntax);
        return out;
    }
    std::vector<Diagnostic> errs;
    std::vector<Obstacle> obs;
    const json& root = doc.root;
    if (!root.is_object() || jsonStringField(root, "format") != "seeker-obstacles" || !root.contains("obstacles") || !root["obstacles"].is_array()) {
        Diagnostic d;
        d.message = "not a Seeker obstacle list";
        errs.push_back(d);
    } else {
        for (size_t i = 0; i < root["obstacles"].size() && i < ScenarioLimits::maxObstacles; ++i)
            readObstacle(root["obstacles"][i], jsonPathIndex("obstacles", i), errs, obs, 2);
        if (errs.empty()) errs = validateObstacleShapes(obs);
    }
    placeDiagnostics(errs, doc, label);
    out.errors = std::move(errs);
    if (out.errors.empty()) out.value = std::move(obs);
    return out;
}

std::string scenarioHash(const Scenario& s) { return sha256Hex(scenarioToJson(s).dump()); }

bool operator==(const Scenario& a, const Scenario& b) { return scenarioToJson(a) == scenarioToJson(b); }

}  // namespace seeker
