#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "core/format.h"
#include "eval/evaluate.h"
#include "eval/stored_run.h"
#include "store/store.h"

namespace seeker::cli {

namespace {

const char* kRunsHelp = R"(Usage: seeker-cli runs SUBCOMMAND [--db PATH]

  list                       every run in the database: id, kind, status, scenario, seed, start
  show RUN                   one run: its configuration, parameters and per-planner metrics
  export RUN --csv|--json [-o FILE]
                             the run's episodes (and, with --json, its metric series)

The database defaults to $XDG_DATA_HOME/seeker/seeker.db (~/.local/share/seeker/seeker.db).
)";

std::unique_ptr<Store> openForReading(const Args& args, std::string& err) {
    Status st;
    auto store = Store::open(args.value("--db").value_or(Store::defaultPath()), Store::Mode::ReadOnly, st);
    err = st.error;
    return store;
}

int list(const Argv& a) {
    Args args;
    std::string err;
    if (!args.parse(a, {{"--db", "", true}, {"--json", "", false}}, err)) return usageError("runs list", err);
    auto store = openForReading(args, err);
    if (!store) {
        return fail("runs list", err);
    }
    Status read;
    const auto runs = store->runs(&read);
    if (!read) {
        return fail("runs list", read.error);
    }
    if (args.has("--json")) {
        nlohmann::ordered_json j = nlohmann::ordered_json::array();
        for (const auto& r : runs)
            j.push_back({{"id", r.id},
                         {"kind", r.kind},
                         {"status", r.status},
                         {"scenario", r.scenarioName},
                         {"seed", r.seed},
                         {"started_at", r.startedAt},
                         {"finished_at", r.finishedAt}});
        std::cout << j.dump(2) << "\n";
        return kExitOk;
    }
    std::cout << std::left << std::setw(6) << "id" << std::setw(18) << "kind" << std::setw(13) << "status" << std::setw(22) << "scenario"
              << std::setw(8) << "seed"
              << "started\n";
    for (const auto& r : runs)
        std::cout << std::left << std::setw(6) << r.id << std::setw(18) << r.kind << std::setw(13) << r.status << std::setw(22) << r.scenarioName
                  << std::setw(8) << r.seed << r.startedAt << "\n";
    if (runs.empty()) std::cout << "(no runs in " << store->path() << ")\n";
    return kExitOk;
}

int show(const Argv& a) {
    Args args;
    std::string err;
    if (!args.parse(a, {{"--db", "", true}}, err)) return usageError("runs show", err);
    int64_t id = 0;
    if (args.positional().size() != 1 || !parseRunId(args.positional()[0], id)) return usageError("runs show", "give one RUN id");
    auto store = openForReading(args, err);
    if (!store) {
        return fail("runs show", err);
    }
    Status read;
    auto r = store->run(id, &read);
    if (!r) {
        return fail("runs show", (read ? "no run " + std::to_string(id) + " in " + store->path() : read.error));
    }
    std::cout << "run " << r->id << " (" << r->kind << ", " << r->status << ")\n"
              << "scenario:  " << r->scenarioName << "\n"
              << "seed:      " << r->seed << "\n"
              << "started:   " << r->startedAt << "\n"
              << "finished:  " << (r->finishedAt.empty() ? "-" : r->finishedAt) << "\n"
              << "version:   " << r->programVersion << "\n"
              << "config:    " << r->config << "\n";
    if (!r->message.empty()) std::cout << "message:   " << r->message << "\n";
    for (const auto& [k, v] : store->params(id)) std::cout << "param " << k << " = " << v << "\n";
    Status readable;
    const auto stored = loadStoredEvaluation(*store, id, readable);
    if (!stored) {
        return fail("runs show", readable.error);
    }
    size_t episodes = 0;
    for (const auto& p : stored->planners) episodes += p.episodes.size();
    std::cout << "episodes:  " << episodes << "\n";
    if (stored->unreadable)
        std::cout << "unreadable: " << stored->unreadable << " episodes' metrics (skipped; the first: " << stored->firstProblem << ")\n";
    for (const auto& p : stored->planners) {
        std::cout << "\n" << p.planner << ":\n";
        for (Metric m : {Metric::SuccessRate, Metric::EpisodeSuccess, Metric::PathLength, Metric::Steps, Metric::ObstacleHits,
                         Metric::HitPercentSteps, Metric::DecisionMsPerStep, Metric::PlanningMs}) {
            std::vector<double> v;
            for (const auto& e : p.episodes) v.push_back(e[m]);
            const Stat st = summarize(v);
            std::cout << "  " << std::left << std::setw(22) << metricName(m) << std::fixed << std::setprecision(4) << st.mean << "  ±" << st.stddev
                      << std::defaultfloat << "\n";
        }
    }
    const auto keys = store->metricKeys(id);
    if (!keys.empty()) {
        std::cout << "\nmetric series:";
        for (const auto& k : keys) std::cout << " " << k;
        std::cout << "\n";
    }
    return kExitOk;
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string o = "\"";
    for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
    return o + "\"";
}

// A run's episodes as CSV: one row each, a column for every metric any of them has.
void writeRunCsv(std::ostream& out, const RunRecord& run, const std::vector<EpisodeRecord>& eps) {
    std::vector<std::string> keys;
    for (const auto& e : eps) {
        const auto m = nlohmann::ordered_json::parse(e.metrics, nullptr, false);
        for (auto it = m.begin(); m.is_object() && it != m.end(); ++it)
            if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
    }
    out << "run_id,planner,episode,seed";
    for (const auto& k : keys) out << "," << k;
    out << "\n";
    for (const auto& e : eps) {
        const auto m = nlohmann::json::parse(e.metrics, nullptr, false);
        out << run.id << "," << csvField(e.planner) << "," << e.index << "," << e.seed;
        for (const auto& k : keys) {
            out << ",";
            if (m.is_object() && m.contains(k)) out << (m[k].is_string() ? m[k].get<std::string>() : m[k].dump());
        }
        out << "\n";
    }
}

// A run whole as JSON (format seeker-run 1): the run, its parameters, episodes and metric series.
void writeRunJson(std::ostream& out, Store& store, int64_t id, const RunRecord& run, const std::vector<EpisodeRecord>& eps) {
    nlohmann::ordered_json j;
    j["format"] = "seeker-run";
    j["version"] = 1;
    j["run"] = {{"id", run.id},
                {"kind", run.kind},
                {"status", run.status},
                {"scenario", run.scenarioName},
                {"seed", run.seed},
                {"started_at", run.startedAt},
                {"finished_at", run.finishedAt},
                {"program_version", run.programVersion},
                {"config", nlohmann::json::parse(run.config, nullptr, false)},
                {"message", run.message}};
    j["params"] = store.params(id);
    nlohmann::ordered_json e = nlohmann::ordered_json::array();
    for (const auto& ep : eps)
        e.push_back(
            {{"planner", ep.planner}, {"episode", ep.index}, {"seed", ep.seed}, {"metrics", nlohmann::json::parse(ep.metrics, nullptr, false)}});
    j["episodes"] = e;
    nlohmann::ordered_json series = nlohmann::ordered_json::object();
    for (const auto& k : store.metricKeys(id)) {
        nlohmann::ordered_json pts = nlohmann::ordered_json::array();
        for (const auto& p : store.metricSeries(id, k))
            pts.push_back({p.step, std::isfinite(p.value) ? nlohmann::ordered_json(p.value) : nlohmann::ordered_json(nonFiniteWord(p.value))});
        series[k] = pts;
    }
    j["metric_series"] = series;
    out << j.dump(2) << "\n";
}

int exportRun(const Argv& a) {
    Args args;
    std::string err;
    if (!args.parse(a, {{"--db", "", true}, {"--csv", "", false}, {"--json", "", false}, {"--output", "-o", true}}, err))
        return usageError("runs export", err);
    int64_t id = 0;
    if (args.positional().size() != 1 || !parseRunId(args.positional()[0], id)) return usageError("runs export", "give one RUN id");
    if (args.has("--csv") == args.has("--json")) return usageError("runs export", "choose one of --csv and --json");
    auto store = openForReading(args, err);
    if (!store) {
        return fail("runs export", err);
    }
    Status read;
    auto r = store->run(id, &read);
    if (!r) {
        return fail("runs export", (read ? "no run " + std::to_string(id) : read.error));
    }
    const auto eps = store->episodes(id);
    std::ostringstream out;
    if (args.has("--csv"))
        writeRunCsv(out, *r, eps);
    else
        writeRunJson(out, *store, id, *r, eps);
    if (auto file = args.value("--output")) {
        if (Status st = writeFileAtomic(*file, out.str()); !st) {
            return fail("runs export", *file, ": ", st.error);
        }
        std::cerr << "wrote " << *file << "\n";
    } else {
        std::cout << out.str();
    }
    return kExitOk;
}

}  // namespace

int cmdRuns(const Argv& a) {
    if (a.empty() || a[0] == "--help" || a[0] == "-h") {
        (a.empty() ? std::cerr : std::cout) << kRunsHelp;
        return a.empty() ? kExitUsage : kExitOk;
    }
    Argv rest(a.begin() + 1, a.end());
    if (wantsHelp(rest)) {
        std::cout << kRunsHelp;
        return kExitOk;
    }
    if (a[0] == "list") return list(rest);
    if (a[0] == "show") return show(rest);
    if (a[0] == "export") return exportRun(rest);
    return usageError("runs", "unknown subcommand '" + a[0] + "'");
}

}  // namespace seeker::cli
