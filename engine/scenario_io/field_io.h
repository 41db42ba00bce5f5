#pragma once
// Field-by-field walkers over config structs' fields() lists: FieldReader reads JSON (types
// only), FieldWriter writes it, RangeChecker checks each value against its declared Range.
// Scenario files, training configs and the editor's property panel share them.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/vec.h"
#include "core/format.h"
#include "json/json_reader.h"
#include "scenario/scenario.h"

namespace seeker {

inline std::string typeName(const nlohmann::json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
}

// Reads one JSON object into a config struct through its fields() list: types only.
// Ranges and cross-field rules are the validator's, so the editor reports the same.
class FieldReader {
public:
    // version: the file format version being read; fields newer than it are unknown fields.
    FieldReader(const nlohmann::json& obj, std::string path, std::vector<Diagnostic>& errs, int version = 1000)
        : obj_(obj), path_(std::move(path)), errs_(errs), version_(version) {}

    bool since(int v) const { return version_ >= v; }
    bool present(bool) const { return true; }
    // {"type": "rect", "min", "max"} or {"type": "polygon", "points"}.
    void area(const char* key, Area& out, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        readArea(*v, jsonPathJoin(path_, key), out);
    }
    // A point [x, y], or (version 2) an area.
    void place(const char* key, Vec2& point, std::optional<Area>& area, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        if (v->is_object() && since(2)) {
            Area a;
            if (readArea(*v, jsonPathJoin(path_, key), a)) {
                area = a;
                point = a.centroid();
            }
            return;
        }
        if (!readVec(*v, point))
            typeError(
                key,
                since(2) ? "an array of two numbers [x, y] or an area {\"type\": \"rect\" | \"polygon\", ...}" : "an array of two numbers [x, y]",
                *v);
        area.reset();
    }
    // The Gaussian {"mean", "sigma"}, or (version 2) an area.
    void goal(const char* key, GoalArea& g) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        if (v->is_object() && v->contains("type") && since(2)) {
            readArea(*v, jsonPathJoin(path_, key), g.area);
            g.isArea = true;
            return;
        }
        group(key, g);
    }

    void num(const char* key, double& out, Range, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        if (!v->is_number()) return typeError(key, "a number", *v);
        out = v->get<double>();
    }
    void numOrNone(const char* key, double& out, Range, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        if (v->is_null()) {
            out = std::numeric_limits<double>::infinity();
            return;
        }
        if (!v->is_number()) return typeError(key, "a number or null", *v);
        out = v->get<double>();
    }
    void integer(const char* key, int& out, int lo, int hi, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        const double d = v->is_number() ? v->get<double>() : 0.0;
        if (!v->is_number() || d != std::floor(d))
            return error(key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", found " +
                                  (v->is_number() ? v->dump() : typeName(*v)));
        if (d < -2e9 || d > 2e9) return error(key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
        out = int(d);
    }
    // A 64-bit count or seed: an integer (a whole-valued number below 2^53 too) that T holds.
    template <class T> void count(const char* key, T& out, T lo, T hi, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        if (!readCount(*v, out))
            error(key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", found " +
                           (v->is_number() ? v->dump() : typeName(*v)));
    }
    // [lo, hi]: two integers (the range is the checker's).
    void intRange(const char* key, int& lo, int& hi, int, int, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        int a = 0, b = 0;
        if (!v->is_array() || v->size() != 2 || !readCount((*v)[0], a) || !readCount((*v)[1], b))
            return typeError(key, "an array of two integers [min, max]", *v);
        lo = a, hi = b;
    }
    void vec(const char* key, Vec2& out, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        if (!readVec(*v, out)) typeError(key, "an array of two numbers [x, y]", *v);
    }
    void text(const char* key, std::string& out) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        if (!v->is_string()) return typeError(key, "a string", *v);
        out = v->get<std::string>();
    }
    template <class E> void choice(const char* key, E& out, std::initializer_list<std::pair<const char*, E>> options, const char*) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        std::string names;
        for (const auto& o : options) names += std::string(names.empty() ? "" : ", ") + "\"" + o.first + "\"";
        if (v->is_string())
            for (const auto& o : options)
                if (v->get<std::string>() == o.first) {
                    out = o.second;
                    return;
                }
        error(key, "must be one of " + names + ", found " + (v->is_string() ? v->dump() : typeName(*v)));
    }
    template <class G> void group(const char* key, G& g) {
        const nlohmann::json* v = find(key);
        if (!v) return;
        if (!v->is_object()) return typeError(key, "an object", *v);
        FieldReader sub(*v, jsonPathJoin(path_, key), errs_, version_);
        g.fields(sub);
        sub.finish();
    }
    // Marks a key as known without reading it (handled elsewhere).
    void skip(const char* key) { seen_.insert(key); }
    const nlohmann::json* find(const char* key) {
        seen_.insert(key);
        auto it = obj_.find(key);
        return it == obj_.end() ? nullptr : &*it;
    }
    void finish() {
        for (auto it = obj_.begin(); it != obj_.end(); ++it)
            if (!seen_.count(it.key())) error(it.key().c_str(), "unknown field");
    }
    void error(const char* key, const std::string& msg) {
        Diagnostic d;
        d.path = jsonPathJoin(path_, key);
        d.message = msg;
        errs_.push_back(std::move(d));
    }
    template <class T> static bool readCount(const nlohmann::json& v, T& out) {
        if (v.is_number_unsigned()) {
            const uint64_t u = v.get<uint64_t>();
            if (u > uint64_t(std::numeric_limits<T>::max())) return false;
            return out = T(u), true;
        }
        if (v.is_number_integer()) {
            const int64_t i = v.get<int64_t>();
            if (i < 0 && !std::numeric_limits<T>::is_signed) return false;
            if (i < int64_t(std::numeric_limits<T>::min()) || (i > 0 && uint64_t(i) > uint64_t(std::numeric_limits<T>::max()))) return false;
            return out = T(i), true;
        }
        if (!v.is_number_float()) return false;
        const double d = v.get<double>();
        if (!(d == std::floor(d)) || std::fabs(d) > 9007199254740992.0) return false;
        if (d < double(std::numeric_limits<T>::min()) || d > double(std::numeric_limits<T>::max())) return false;
        return out = T(d), true;
    }
    static bool readVec(const nlohmann::json& v, Vec2& out) {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) return false;
        out = Vec2(v[0].get<double>(), v[1].get<double>());
        return true;
    }
    // Reads an area object at path; problems are reported there. True when it read.
    bool readArea(const nlohmann::json& v, const std::string& path, Area& out) {
        const size_t before = errs_.size();
        auto fail = [&](const std::string& p, const std::string& m) {
            Diagnostic d;
            d.path = p;
            d.message = m;
            errs_.push_back(std::move(d));
            return false;
        };
        if (!v.is_object()) return fail(path, "must be an area {\"type\": \"rect\" | \"polygon\", ...}, found " + typeName(v));
        auto t = v.find("type");
        if (t == v.end()) return fail(path, "missing \"type\" (\"rect\" or \"polygon\")");
        const std::string type = t->is_string() ? t->get<std::string>() : std::string();
        FieldReader r(v, path, errs_, version_);
        r.skip("type");
        Area a;
        if (type == "rect") {
            if (!r.find("min")) fail(path, "missing \"min\"");
            if (!r.find("max")) fail(path, "missing \"max\"");
            r.vec("min", a.min, "");
            r.vec("max", a.max, "");
        } else if (type == "polygon") {
            a.kind = Area::Kind::Polygon;
            const nlohmann::json* pts = r.find("points");
            const std::string pp = jsonPathJoin(path, "points");
            if (!pts) {
                fail(path, "missing \"points\"");
            } else if (!pts->is_array()) {
                fail(pp, "must be an array of [x, y] points, found " + typeName(*pts));
            } else if (pts->size() > ScenarioLimits::maxPolygonPointsV2) {
                fail(pp,
                     "has " + std::to_string(pts->size()) + " points, more than the limit of " + std::to_string(ScenarioLimits::maxPolygonPointsV2));
            } else {
                for (size_t i = 0; i < pts->size(); ++i) {
                    Vec2 q;
                    if (!readVec((*pts)[i], q)) fail(jsonPathIndex(pp, i), "must be an array of two numbers [x, y]");
                    a.points.push_back(q);
                }
            }
        } else {
            return fail(jsonPathJoin(path, "type"), "must be \"rect\" or \"polygon\", found " + t->dump());
        }
        r.finish();
        if (errs_.size() != before) return false;
        out = std::move(a);
        return true;
    }

private:
    void typeError(const char* key, const char* expected, const nlohmann::json& found) {
        error(key, std::string("must be ") + expected + ", found " + foundText(found));
    }
    // What was found, in words: an array says its length and its first item that is not a
    // number ("an array of 2 items, item 0 the string \"NaN\" (JSON numbers are finite)").
    static std::string foundText(const nlohmann::json& v) {
        if (!v.is_array()) return typeName(v);
        std::string s = "an array of " + std::to_string(v.size()) + (v.size() == 1 ? " item" : " items");
        for (size_t k = 0; k < v.size(); ++k) {
            if (v[k].is_number()) continue;
            s += ", item " + std::to_string(k) + " ";
            if (!v[k].is_string()) return s + typeName(v[k]);
            const std::string t = v[k].get<std::string>();
            s += "the string " + nlohmann::json(t.size() > 20 ? t.substr(0, 20) + "..." : t).dump(-1, ' ', true);
            if (t == "NaN" || t == "nan" || t == "Infinity" || t == "inf" || t == "-Infinity" || t == "-inf") s += " (JSON numbers are finite)";
            return s;
        }
        return s;
    }
    const nlohmann::json& obj_;
    std::string path_;
    std::vector<Diagnostic>& errs_;
    int version_;
    std::set<std::string> seen_;
};

nlohmann::ordered_json areaJson(const Area& a);

class FieldWriter {
public:
    explicit FieldWriter(nlohmann::ordered_json& out) : out_(out) {}
    bool since(int) const { return true; }
    bool present(bool set) const { return set; }
    void area(const char* key, Area& a, const char*) { out_[key] = areaJson(a); }
    void place(const char* key, Vec2& point, std::optional<Area>& area, const char*) {
        if (area)
            out_[key] = areaJson(*area);
        else
            out_[key] = nlohmann::ordered_json::array({point.x(), point.y()});
    }
    void goal(const char* key, GoalArea& g) {
        if (g.isArea)
            out_[key] = areaJson(g.area);
        else
            group(key, g);
    }
    void num(const char* key, double& v, Range, const char*) { out_[key] = v; }
    void numOrNone(const char* key, double& v, Range, const char*) {
        if (std::isinf(v))
            out_[key] = nullptr;
        else
            out_[key] = v;
    }
    void integer(const char* key, int& v, int, int, const char*) { out_[key] = v; }
    template <class T> void count(const char* key, T& v, T, T, const char*) { out_[key] = v; }
    void intRange(const char* key, int& lo, int& hi, int, int, const char*) { out_[key] = nlohmann::ordered_json::array({lo, hi}); }
    void vec(const char* key, Vec2& v, const char*) { out_[key] = nlohmann::ordered_json::array({v.x(), v.y()}); }
    template <class E> void choice(const char* key, E& v, std::initializer_list<std::pair<const char*, E>> options, const char*) {
        for (const auto& o : options)
            if (o.second == v) out_[key] = o.first;
    }
    template <class G> void group(const char* key, G& g) {
        nlohmann::ordered_json sub = nlohmann::ordered_json::object();
        FieldWriter w(sub);
        g.fields(w);
        out_[key] = std::move(sub);
    }

private:
    nlohmann::ordered_json& out_;
};

inline std::string rangeText(const Range& r) {
    const bool lo = std::isfinite(r.lo), hi = std::isfinite(r.hi);
    if (lo && hi && !r.loOpen) return "must be between " + fmtNumber(r.lo) + " and " + fmtNumber(r.hi);
    std::string s = "must be";
    if (lo) s += std::string(r.loOpen ? " > " : " >= ") + fmtNumber(r.lo);
    if (hi) s += std::string(lo ? " and" : "") + " <= " + fmtNumber(r.hi);
    return s;
}

// Walks the same fields() lists as the file reader and checks each value's range.
std::vector<Diagnostic> checkArea(const Area& a, const std::string& path);
// Every polygon's shortest edge, obstacles and areas alike: Box2D welds vertices closer than half
// its linear slop (0.0025), and closer points are a slip of the mouse or a crafted file (a 1e-12
// edge passed as a prior's).
constexpr double kMinPolygonEdge = 0.01;
// The first point whose edge to the next is shorter than kMinPolygonEdge, or pts.size().
size_t shortPolygonEdge(const std::vector<Vec2>& pts);

class RangeChecker {
public:
    RangeChecker(std::string path, std::vector<Diagnostic>& errs) : path_(std::move(path)), errs_(errs) {}
    bool since(int) const { return true; }
    bool present(bool) const { return true; }
    void area(const char* key, Area& a, const char*) {
        for (auto& d : checkArea(a, jsonPathJoin(path_, key))) errs_.push_back(std::move(d));
    }
    void place(const char* key, Vec2& point, std::optional<Area>& area, const char* help) {
        if (area)
            this->area(key, *area, help);
        else
            vec(key, point, help);
    }
    void goal(const char* key, GoalArea& g) {
        if (g.isArea)
            area(key, g.area, "");
        else
            group(key, g);
    }
    void num(const char* key, double& v, Range r, const char*) {
        if (!std::isfinite(v)) return add(key, "must be a finite number");
        if (!r.contains(v)) add(key, rangeText(r) + ", found " + fmtNumber(v));
    }
    void numOrNone(const char* key, double& v, Range r, const char*) {
        if (std::isinf(v) && v > 0) return;
        num(key, v, r, "");
    }
    void integer(const char* key, int& v, int lo, int hi, const char*) {
        if (v < lo || v > hi)
            add(key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", found " + std::to_string(v));
    }
    template <class T> void count(const char* key, T& v, T lo, T hi, const char*) {
        if (v < lo || v > hi)
            add(key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", found " + std::to_string(v));
    }
    void intRange(const char* key, int& lo, int& hi, int min, int max, const char*) {
        if (lo < min || hi > max || lo > hi)
            add(key, "must be [MIN, MAX] with " + std::to_string(min) + " <= MIN <= MAX <= " + std::to_string(max) + ", found [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    void vec(const char* key, Vec2& v, const char*) {
        if (!isFinite(v)) add(key, "must hold finite numbers");
    }
    template <class E> void choice(const char*, E&, std::initializer_list<std::pair<const char*, E>>, const char*) {}
    template <class G> void group(const char* key, G& g) {
        RangeChecker sub(jsonPathJoin(path_, key), errs_);
        g.fields(sub);
    }

private:
    void add(const char* key, const std::string& msg) {
        Diagnostic d;
        d.path = jsonPathJoin(path_, key);
        d.message = msg;
        errs_.push_back(d);
    }
    std::string path_;
    std::vector<Diagnostic>& errs_;
};

}  // namespace seeker
