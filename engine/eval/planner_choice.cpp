#include "eval/planner_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "core/file_io.h"
#include "core/install_paths.h"
#include "json/json_reader.h"

namespace seeker {

namespace {

constexpr const char* kFormat = "seeker-planner-choice";
constexpr size_t kMaxBytes = size_t(1) << 20;

std::string figure(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// One row: {"planner", "episodes", "found_all", "median_steps"}, every field of its type and range.
Status readRow(const nlohmann::json& r, const std::string& where, MeasuredPlanner& out) {
    if (!r.is_object()) return Status::failure(where + " is not an object", ErrorKind::Damaged);
    const std::string name = jsonStringField(r, "planner");
    if (name.empty()) return Status::failure(where + ".planner is missing", ErrorKind::Damaged);
    const auto num = [&](const char* key, double lo, double hi, double& v) -> Status {
        const auto it = r.find(key);
        if (it == r.end() || !it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < lo || it->get<double>() > hi)
            return Status::failure(where + "." + key + " must be a number from " + figure(lo, 0) + " to " + figure(hi, 0), ErrorKind::Damaged);
        v = it->get<double>();
        return {};
    };
    double episodes = 0;
    if (Status s = num("episodes", 1, 1e9, episodes); !s) return s;
    if (episodes != std::floor(episodes)) return Status::failure(where + ".episodes must be a whole number", ErrorKind::Damaged);
    out.planner = name;
    out.episodes = int(episodes);
    if (Status s = num("found_all", 0, 100, out.foundAll); !s) return s;
    if (Status s = num("median_steps", 0, 1e9, out.medianSteps); !s) return s;
    return r.contains("score") ? num("score", -1e9, 1e9, out.score) : Status{};
}

bool better(const MeasuredPlanner& a, const MeasuredPlanner& b) {
    if (a.foundAll != b.foundAll) return a.foundAll > b.foundAll;
    return a.medianSteps != b.medianSteps ? a.medianSteps < b.medianSteps : a.score > b.score;
}

}  // namespace

MissionScale missionScaleOf(const Scenario& s) {
    return std::max(s.world.width, s.world.height) > kFieldScaleSide ? MissionScale::Field : MissionScale::Classic;
}

std::string missionScaleWords(MissionScale s) {
    return s == MissionScale::Field ? "real-scale fields (over 100 units a side)" : "maps up to 100 units a side";
}

Status parsePlannerMeasurements(std::string_view text, PlannerMeasurements& out) {
    JsonDocument doc;
    Diagnostic d;
    if (!parseJson(text, doc, d)) return Status::failure("not JSON: " + d.message, ErrorKind::Damaged);
    const nlohmann::json& j = doc.root;
    const auto version = j.is_object() ? j.find("version") : j.end();
    if (jsonStringField(j, "format") != kFormat || version == j.end() || !version->is_number_integer() || *version != 1)
        return Status::failure(std::string("not a ") + kFormat + " file of version 1", ErrorKind::Unsupported);
    PlannerMeasurements m;
    m.source = jsonStringField(j, "source");
    const auto scales = j.find("scales");
    if (scales == j.end() || !scales->is_object()) return Status::failure("scales is missing", ErrorKind::Damaged);
    for (size_t k = 0; k < kMissionScaleNames.size(); ++k) {
        const auto rows = scales->find(kMissionScaleNames[k]);
        if (rows == scales->end()) continue;
        if (!rows->is_array()) return Status::failure(std::string("scales.") + kMissionScaleNames[k] + " is not a list", ErrorKind::Damaged);
        for (size_t i = 0; i < rows->size(); ++i) {
            MeasuredPlanner p;
            if (Status s = readRow((*rows)[i], jsonPathIndex(std::string("scales.") + kMissionScaleNames[k], i), p); !s) return s;
            m.byScale[k].push_back(std::move(p));
        }
    }
    out = std::move(m);
    return {};
}

const PlannerMeasurements* shippedPlannerMeasurements(Status* error) {
    static std::once_flag once;
    static PlannerMeasurements table;
    static Status problem;
    std::call_once(once, [] {
        const std::string path = shippedDirectory(ShippedData::Policies) + "/planner-choice.json";
        std::string text;
        if (problem = readFileLimited(path, kMaxBytes, text).at(path); !problem) return;
        problem = parsePlannerMeasurements(text, table).at(path);
    });
    if (!problem) {
        if (error) *error = problem;
        return nullptr;
    }
    return &table;
}

std::string PlannerChoice::why() const {
    std::string s = planner + ", the best measured on " + missionScaleWords(scale) + ": every target found on " + figure(figures.foundAll, 1) +
                    " % of " + std::to_string(figures.episodes) + " episodes, median " + figure(figures.medianSteps, 1) + " steps";
    if (runnerUp) {
        s += " (next: " + runnerUp->planner + ", " + figure(runnerUp->foundAll, 1) + " %, " + figure(runnerUp->medianSteps, 1) + " steps";
        if (runnerUp->foundAll == figures.foundAll && runnerUp->medianSteps == figures.medianSteps)
            s += "; a tie broken by the time-discounted score, " + figure(figures.score, 3) + " against " + figure(runnerUp->score, 3);
        s += ")";
    }
    if (!source.empty()) s += "; " + source;
    return s;
}

std::optional<PlannerChoice> choosePlanner(const PlannerMeasurements& m, const Scenario& s,
                                           const std::function<bool(const std::string&)>& available) {
    const MissionScale scale = missionScaleOf(s);
    std::vector<MeasuredPlanner> rows;
    for (const MeasuredPlanner& p : m.byScale[size_t(scale)])
        if (p.planner != "oracle" && p.planner != "dijkstra" && p.planner != "dijkstra-exact" && (!available || available(p.planner)))
            rows.push_back(p);  // the planners that know everything cannot fly a real mission
    if (rows.empty()) return std::nullopt;
    std::stable_sort(rows.begin(), rows.end(), better);
    PlannerChoice c;
    c.planner = rows[0].planner;
    c.scale = scale;
    c.figures = rows[0];
    if (rows.size() > 1) c.runnerUp = rows[1];
    c.source = m.source;
    return c;
}

}  // namespace seeker
