#include "agent/train_config.h"

#include "core/file_io.h"
#include "scenario_io/field_io.h"

namespace seeker {

constexpr const char* kTrainConfigFormat = "seeker-train-config";

nlohmann::ordered_json trainConfigToJson(const TrainConfig& c) {
    TrainConfig copy = c;
    nlohmann::ordered_json j;
    j["format"] = kTrainConfigFormat;
    j["version"] = 1;
    j["seed"] = c.seed;
    FieldWriter w(j);
    copy.fields(w);
    return j;
}

std::string trainConfigToText(const TrainConfig& c) { return trainConfigToJson(c).dump(2) + "\n"; }

std::vector<Diagnostic> validateTrainConfig(const TrainConfig& c) {
    std::vector<Diagnostic> errs;
    TrainConfig copy = c;
    RangeChecker rc("", errs);
    copy.fields(rc);
    if (c.epsilonMin > c.epsilonStart) {
        Diagnostic d;
        d.path = "epsilon_min";
        d.message = "must not exceed epsilon_start";
        errs.push_back(d);
    }
    return errs;
}

Loaded<TrainConfig> parseTrainConfig(std::string_view text, const std::string& label) {
    Loaded<TrainConfig> out;
    JsonDocument doc;
    Diagnostic syntax;
    if (!parseJson(text, doc, syntax)) {
        syntax.file = label;
        out.errors.push_back(syntax);
        return out;
    }
    std::vector<Diagnostic> errs;
    auto fail = [&](const std::string& path, const std::string& msg) {
        Diagnostic d;
        d.path = path;
        d.message = msg;
        errs.push_back(d);
    };
    const nlohmann::json& root = doc.root;
    if (!root.is_object()) {
        fail("", "expected a JSON object");
    } else if (!root.contains("format") || root["format"] != kTrainConfigFormat) {
        fail("format", std::string("not a training configuration (expected \"format\": \"") + kTrainConfigFormat + "\")");
    } else if (!root.contains("version") || !root["version"].is_number_integer()) {
        fail("version", "must be an integer");
    } else if (root["version"].get<long long>() != 1) {
        fail("version", root["version"].get<long long>() > 1 ? "newer than this Seeker reads (up to 1)" : "unknown version");
    } else {
        TrainConfig c;
        FieldReader r(root, "", errs);
        r.skip("format");
        r.skip("version");
        if (const nlohmann::json* s = r.find("seed")) {
            if (!jsonSeed(*s, c.seed)) fail("seed", "must be an integer from 0 to 2^63 - 1");
        }
        c.fields(r);
        r.finish();
        // Range problems too, so one pass shows them all (a mistyped field keeps its default).
        for (auto& d : validateTrainConfig(c)) {
            bool dup = false;
            for (const auto& e : errs) dup = dup || e.path == d.path;
            if (!dup) errs.push_back(std::move(d));
        }
        if (errs.empty()) out.value = c;
    }
    placeDiagnostics(errs, doc, label);
    out.errors = std::move(errs);
    return out;
}

Loaded<TrainConfig> loadTrainConfigFile(const std::string& path) {
    std::string text;
    if (Status st = readFileLimited(path, 1u << 20, text); !st) return loadFailure<TrainConfig>(path, st);
    return parseTrainConfig(text, path);
}

}  // namespace seeker
