#include "sweep/sweep.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>

#include "core/file_io.h"
#include "core/hash.h"
#include "eval/evaluate.h"
#include "scenario_io/field_io.h"
#include "json/json_reader.h"
#include "scenario_io/scenario_io.h"

namespace seeker {

namespace fs = std::filesystem;
using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

namespace {

// The names of the training settings (TrainConfig::fields), for "unknown setting" messages.
struct KeyCollector {
    std::vector<std::string> keys;
    template <class T, class... R> void num(const char* k, T&, R&&...) { keys.push_back(k); }
    template <class T, class... R> void integer(const char* k, T&, R&&...) { keys.push_back(k); }
    template <class E> void choice(const char* k, E&, std::initializer_list<std::pair<const char*, E>>, const char*) { keys.push_back(k); }
};

const std::vector<std::string>& trainingKeys() {
    static const std::vector<std::string> keys = [] {
        KeyCollector c;
        TrainConfig t;
        t.fields(c);
        return c.keys;
    }();
    return keys;
}

struct Reader {
    std::vector<Diagnostic>& errs;
    void fail(const std::string& path, const std::string& message) {
        Diagnostic d;
        d.path = path;
        d.message = message;
        errs.push_back(std::move(d));
    }
    // An override key: a training setting other than the seed (training_seeds gives those).
    bool knownKey(const std::string& path, const std::string& key) {
        if (key == "seed") return fail(path, "the training seed comes from training_seeds, not from overrides"), false;
        for (const auto& k : trainingKeys())
            if (k == key) return true;
        std::string all;
        for (const auto& k : trainingKeys()) all += (all.empty() ? "" : ", ") + k;
        fail(path, "unknown training setting \"" + key + "\" (known: " + all + ")");
        return false;
    }
};

std::string resolve(const std::string& base, const std::string& p) { return p.empty() || p[0] == '/' ? p : (fs::path(base) / p).string(); }

void readScenarios(Reader& r, const json& root, const std::string& dir, SweepSpec& s) {
    const auto it = root.find("scenarios");
    if (it == root.end() || !it->is_array() || it->empty()) return r.fail("scenarios", "must be a non-empty array of scenario files");
    for (size_t i = 0; i < it->size(); ++i) {
        const std::string path = "scenarios[" + std::to_string(i) + "]";
        if (!(*it)[i].is_string()) {
            r.fail(path, "must be a file name");
            continue;
        }
        const std::string file = resolve(dir, (*it)[i].get<std::string>());
        auto loaded = loadScenarioFile(file);
        if (!loaded.ok()) {
            r.fail(path, "cannot use " + file + ": " + (loaded.errors.empty() ? std::string("unknown problem") : loaded.errors[0].message));
            continue;
        }
        const std::string hash = scenarioHash(*loaded.value);
        bool twice = false;
        for (size_t k = 0; k < s.scenarios.size() && !twice; ++k)
            if (scenarioHash(s.scenarios[k]) == hash) {
                r.fail(path, "the same scenario as scenarios[" + std::to_string(k) + "] (" + s.scenarioFiles[k] + "): each cell runs once");
                twice = true;
            }
        if (twice) continue;
        s.scenarioFiles.push_back(file);
        s.scenarios.push_back(*loaded.value);
    }
}

void readSeeds(Reader& r, const json& root, SweepSpec& s) {
    const auto it = root.find("training_seeds");
    if (it == root.end()) return r.fail("training_seeds", "is missing: a list of seeds [1, 2, 3] or {\"first\": 1, \"count\": 10}");
    if (it->is_object()) {
        const auto first = it->find("first"), count = it->find("count");
        uint64_t from = 0;
        if (first == it->end() || !jsonSeed(*first, from) || count == it->end() || !count->is_number_integer() || count->get<long long>() < 1 ||
            count->get<long long>() > 100000 || from > uint64_t(INT64_MAX) - uint64_t(count->get<long long>()))
            return r.fail("training_seeds", "must be {\"first\": SEED, \"count\": 1 to 100000}, the seeds within 0 to 2^63 - 1");
        for (long long k = 0; k < count->get<long long>(); ++k) s.trainingSeeds.push_back(from + uint64_t(k));
        return;
    }
    if (!it->is_array() || it->empty()) return r.fail("training_seeds", "must be a non-empty list of seeds or {\"first\", \"count\"}");
    if (it->size() > 100000) return r.fail("training_seeds", "has more than 100000 seeds");
    for (size_t i = 0; i < it->size(); ++i) {
        const std::string path = "training_seeds[" + std::to_string(i) + "]";
        uint64_t seed = 0;
        if (!jsonSeed((*it)[i], seed)) {
            r.fail(path, "must be an integer from 0 to 2^63 - 1");
            continue;
        }
        const auto was = std::find(s.trainingSeeds.begin(), s.trainingSeeds.end(), seed);
        if (was != s.trainingSeeds.end())
            r.fail(path, "seed " + std::to_string(seed) + " is listed twice (also training_seeds[" + std::to_string(was - s.trainingSeeds.begin()) +
                             "]): each cell runs once");
        else
            s.trainingSeeds.push_back(seed);
    }
}

// The configurations: the grid's cartesian product (keys in file order), or the list, or one.
void readConfigs(Reader& r, const json& root, SweepSpec& s, size_t cellsPerConfig) {
    const auto grid = root.find("grid"), list = root.find("configs");
    if (grid != root.end() && list != root.end()) return r.fail("configs", "give either grid or configs, not both");
    s.configs = {ojson::object()};
    if (grid != root.end()) {
        if (!grid->is_object() || grid->empty()) return r.fail("grid", "must be an object of setting: [values] with at least one setting");
        size_t total = 1;
        for (auto it = grid->begin(); it != grid->end(); ++it) {
            const std::string path = "grid." + it.key();
            if (!r.knownKey(path, it.key())) continue;
            if (!it->is_array() || it->empty()) return r.fail(path, "is empty: give at least one value, e.g. [" + std::string("1e-4, 3e-4]"));
            total *= it->size();
            if (total * cellsPerConfig > kMaxSweepCells)
                return r.fail("grid", "makes more than " + std::to_string(kMaxSweepCells) + " cells with the scenarios and seeds");
            std::vector<ojson> next;
            for (const auto& c : s.configs)
                for (const auto& v : *it) {
                    ojson o = c;
                    o[it.key()] = v;
                    next.push_back(o);
                }
            s.configs = next;
        }
    } else if (list != root.end()) {
        if (!list->is_array() || list->empty()) return r.fail("configs", "must be a non-empty list of override objects");
        if (list->size() * cellsPerConfig > kMaxSweepCells)
            return r.fail("configs", "makes more than " + std::to_string(kMaxSweepCells) + " cells with the scenarios and seeds");
        s.configs.clear();
        for (size_t i = 0; i < list->size(); ++i) {
            const std::string path = "configs[" + std::to_string(i) + "]";
            if (!(*list)[i].is_object()) {
                r.fail(path, "must be an object of setting: value");
                continue;
            }
            for (auto it = (*list)[i].begin(); it != (*list)[i].end(); ++it) r.knownKey(path + "." + it.key(), it.key());
            s.configs.push_back(ojson((*list)[i]));
        }
    }
}

void readEvaluation(Reader& r, const json& root, SweepSpec& s) {
    const auto it = root.find("evaluation");
    if (it == root.end()) return;
    if (!it->is_object()) return r.fail("evaluation", "must be an object {\"episodes\", \"seed\", \"planners\"}");
    for (auto k = it->begin(); k != it->end(); ++k)
        if (k.key() != "episodes" && k.key() != "seed" && k.key() != "planners")
            r.fail("evaluation." + k.key(), "unknown field (episodes, seed, planners)");
    if (const auto e = it->find("episodes"); e != it->end()) {
        if (!e->is_number_integer() || e->get<long long>() < 1 || e->get<long long>() > 100000)
            r.fail("evaluation.episodes", "must be 1 to 100000");
        else
            s.evaluation.episodes = e->get<int>();
    }
    if (const auto e = it->find("seed"); e != it->end()) {
        if (!jsonSeed(*e, s.evaluation.seed)) r.fail("evaluation.seed", "must be an integer from 0 to 2^63 - 1");
    }
    if (const auto e = it->find("planners"); e != it->end()) {
        if (!e->is_array()) return r.fail("evaluation.planners", "must be a list of planner names");
        s.evaluation.planners.clear();
        for (size_t i = 0; i < e->size(); ++i) {
            const std::string name = (*e)[i].is_string() ? (*e)[i].get<std::string>() : "";
            bool known = false;
            for (const auto& n : plannerNames()) known = known || n == name;
            const std::string path = "evaluation.planners[" + std::to_string(i) + "]";
            if (!known)
                r.fail(path, "unknown planner (available: " + plannerNameList() + ")");
            else if (std::find(s.evaluation.planners.begin(), s.evaluation.planners.end(), name) != s.evaluation.planners.end())
                r.fail(path, "'" + name + "' is listed twice: each planner flies once");
            else
                s.evaluation.planners.push_back(name);
        }
    }
}

// Each configuration as the training reads it: errors named where the setting was given.
std::vector<TrainConfig> parseConfigs(Reader& r, const SweepSpec& s, bool fromGrid) {
    std::vector<TrainConfig> out;
    for (size_t i = 0; i < s.configs.size(); ++i) {
        ojson merged = {{"format", "seeker-train-config"}, {"version", 1}};
        for (auto it = s.train.begin(); it != s.train.end(); ++it) merged[it.key()] = *it;
        for (auto it = s.configs[i].begin(); it != s.configs[i].end(); ++it) merged[it.key()] = *it;
        auto c = parseTrainConfig(merged.dump(), "");
        for (const auto& d : c.errors) {
            const bool overridden = s.configs[i].contains(d.path);
            r.fail((overridden ? (fromGrid ? "grid." : "configs[" + std::to_string(i) + "].") : std::string("train.")) + d.path,
                   d.message + (overridden && fromGrid ? " (in the combination " + s.configs[i].dump() + ")" : ""));
        }
        if (!c.ok()) continue;
        // Two configurations that train alike would be one cell twice (and race for its folder).
        const std::string same = trainConfigToJson(*c.value).dump();
        for (size_t k = 0; k < out.size(); ++k)
            if (trainConfigToJson(out[k]).dump() == same) {
                r.fail(fromGrid ? std::string("grid") : "configs[" + std::to_string(i) + "]",
                       "trains as " + (fromGrid ? "another combination" : "configs[" + std::to_string(k) + "]") + " does (" + s.configs[i].dump() +
                           "): each cell runs once");
                break;
            }
        out.push_back(*c.value);
    }
    return out;
}

}  // namespace

Loaded<SweepSpec> loadSweepFile(const std::string& path) {
    std::string text;
    if (Status st = readFileLimited(path, 1u << 20, text); !st) return loadFailure<SweepSpec>(path, st);
    return parseSweep(text, path);
}

Loaded<SweepSpec> parseSweep(std::string_view text, const std::string& path) {
    Loaded<SweepSpec> out;
    JsonDocument doc;
    Diagnostic syntax;
    if (!parseJson(text, doc, syntax)) {
        syntax.file = path;
        out.errors.push_back(syntax);
        return out;
    }
    Reader r{out.errors};
    const json& root = doc.root;
    SweepSpec s;
    s.file = path;
    if (jsonStringField(root, "format") != kSweepFormat) {
        r.fail("format", std::string("not a sweep file (expected \"format\": \"") + kSweepFormat + "\")");
    } else if (!root.contains("version") || root["version"] != 1) {
        r.fail("version", "must be 1 (this Seeker reads sweep files of version 1)");
    } else {
        static const char* known[] = {"format", "version", "name",    "scenarios",  "training_seeds",
                                      "train",  "grid",    "configs", "evaluation", "results"};
        for (auto it = root.begin(); it != root.end(); ++it)
            if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return it.key() == k; }) == std::end(known))
                r.fail(it.key(), "unknown field");
        const std::string dir = fs::path(path).parent_path().string();
        s.name = jsonStringField(root, "name", fs::path(path).stem().string());
        if (root.contains("name") && !root["name"].is_string()) r.fail("name", "must be a string");
        readScenarios(r, root, dir, s);
        readSeeds(r, root, s);
        if (const auto t = root.find("train"); t != root.end()) {
            if (!t->is_object())
                r.fail("train", "must be an object of setting: value");
            else
                for (auto it = t->begin(); it != t->end(); ++it)
                    if (r.knownKey("train." + it.key(), it.key())) s.train[it.key()] = *it;
        }
        readConfigs(r, root, s, std::max<size_t>(1, s.scenarios.size() * s.trainingSeeds.size()));
        readEvaluation(r, root, s);
        const auto res = root.find("results");
        s.resultsDir = (fs::path(path).parent_path() / (fs::path(path).stem().string() + ".results")).string();
        if (res != root.end()) {
            // Cells and logs go under it: never the filesystem's root (an empty name resolved there).
            const std::string given = res->is_string() ? res->get<std::string>() : std::string();
            std::error_code ec;
            const fs::path resolved = given.empty() ? fs::path() : fs::absolute(resolve(dir.empty() ? "." : dir, given), ec).lexically_normal();
            if (given.empty())
                r.fail("results", "must be a folder name (relative to the sweep file), not empty");
            else if (ec || resolved == resolved.root_path())
                r.fail("results", "must not be the filesystem's root: give a folder of its own");
            else
                s.resultsDir = resolve(dir, given);
        }
        if (out.errors.empty()) s.trainConfigs = parseConfigs(r, s, root.contains("grid"));
    }
    placeDiagnostics(out.errors, doc, path);
    if (out.errors.empty()) out.value = std::move(s);
    return out;
}

std::string SweepCell::label() const { return "seed " + std::to_string(seed) + (overrides.empty() ? "" : ", " + overrides); }

std::vector<SweepCell> planSweep(const SweepSpec& spec) {
    std::vector<SweepCell> cells;
    for (size_t sc = 0; sc < spec.scenarios.size(); ++sc) {
        const std::string hash = scenarioHash(spec.scenarios[sc]);
        for (uint64_t seed : spec.trainingSeeds)
            for (size_t c = 0; c < spec.trainConfigs.size(); ++c) {
                SweepCell cell;
                cell.index = int(cells.size());
                cell.scenario = sc;
                cell.config = c;
                cell.seed = seed;
                cell.train = spec.trainConfigs[c];
                cell.train.seed = seed;
                for (auto it = spec.configs[c].begin(); it != spec.configs[c].end(); ++it)
                    cell.overrides += (cell.overrides.empty() ? "" : ", ") + it.key() + "=" + (it->is_string() ? it->get<std::string>() : it->dump());
                const ojson what = {
                    {"cell", "seeker-sweep-cell/1"},
                    {"scenario", hash},
                    {"train", trainConfigToJson(cell.train)},
                    {"evaluation", {{"episodes", spec.evaluation.episodes}, {"seed", spec.evaluation.seed}, {"planners", spec.evaluation.planners}}}};
                cell.key = sha256Hex(what.dump()).substr(0, 16);
                cells.push_back(std::move(cell));
            }
    }
    return cells;
}

std::string cellDirectory(const SweepSpec& spec, const SweepCell& cell) { return spec.resultsDir + "/cells/" + cell.key; }
std::string cellDoneFile(const SweepSpec& spec, const SweepCell& cell) { return cellDirectory(spec, cell) + "/done.json"; }
std::string cellDatabase(const SweepSpec& spec, const SweepCell& cell) { return cellDirectory(spec, cell) + "/cell.db"; }
std::string cellAttemptsFile(const SweepSpec& spec, const SweepCell& cell) { return spec.resultsDir + "/cells/" + cell.key + ".attempts"; }

std::string cellLockFile(const SweepSpec& spec, const SweepCell& cell) { return spec.resultsDir + "/cells/" + cell.key + ".lock"; }

bool cellFinished(const SweepSpec& spec, const SweepCell& cell) {
    CellResult r;
    return bool(readCellResult(spec, cell, r));
}

namespace {
// A metric of done.json: a finite number (optional ones default to 0); false otherwise.
bool finiteField(const json& j, const char* key, double& out, bool required) {
    const auto it = j.find(key);
    if (it == j.end()) return out = 0.0, !required;
    if (!it->is_number() || !std::isfinite(it->get<double>())) return false;
    out = it->get<double>();
    return true;
}
}  // namespace

Status readCellResult(const SweepSpec& spec, const SweepCell& cell, CellResult& out) {
    const std::string file = cellDoneFile(spec, cell);
    std::error_code ec;
    if (!fs::exists(cellDirectory(spec, cell), ec)) return Status::failure("cell " + cell.key + " has not finished", ErrorKind::NotFound);
    std::string text;
    if (Status st = readFileLimited(file, 1u << 20, text); !st)
        return Status::failure(file + ": " + st.error + " (the cell's folder is there, its result is not)", ErrorKind::Damaged);
    return parseCellResult(text, file, cell.key, out);
}

Status parseCellResult(std::string_view text, const std::string& file, const std::string& cellKey, CellResult& out) {
    const json j = json::parse(text.begin(), text.end(), nullptr, false);
    auto damaged = [&](const std::string& why) { return Status::failure(file + ": " + why, ErrorKind::Damaged); };
    if (j.is_discarded() || !j.is_object()) return damaged("not JSON (cut short or overwritten?)");
    const auto key = j.find("key");
    if (key == j.end() || !key->is_string() || *key != cellKey) return damaged("not this cell's result (its key is not " + cellKey + ")");
    const auto planners = j.find("planners");
    if (planners == j.end() || !planners->is_array() || planners->empty()) return damaged("it lists no planner's metrics");
    CellResult r;
    r.key = cellKey;
    if (!finiteField(j, "train_seconds", r.trainSeconds, false) || !finiteField(j, "eval_seconds", r.evalSeconds, false))
        return damaged("train_seconds and eval_seconds must be finite numbers");
    for (size_t k = 0; k < planners->size(); ++k) {
        const json& p = (*planners)[k];
        const std::string where = "planners[" + std::to_string(k) + "]";
        if (!p.is_object() || !p.contains("planner") || !p["planner"].is_string()) return damaged(where + " names no planner");
        CellMetrics m;
        m.planner = p["planner"].get<std::string>();
        for (auto [name, field] : {std::pair<const char*, double*>{"found_all", &m.foundAll},
                                   {"success", &m.success},
                                   {"steps", &m.steps},
                                   {"path", &m.path},
                                   {"hits", &m.hits}})
            if (!finiteField(p, name, *field, true)) return damaged(where + "." + name + " must be a finite number");
        r.planners.push_back(m);
    }
    out = std::move(r);
    return {};
}

Status lockSweepResults(const SweepSpec& spec, FileLock& lock) {
    std::error_code ec;
    fs::create_directories(spec.resultsDir, ec);
    if (ec) return Status::failure(spec.resultsDir + ": " + ec.message(), errnoKind(ec.value()));
    return lock.acquire(spec.resultsDir + "/.sweep-run.lock", "the sweep's results folder " + spec.resultsDir);
}

}  // namespace seeker
