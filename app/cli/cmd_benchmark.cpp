// seeker-cli benchmark: every planner on the same seeds of one or more scenarios, one table.
#include <cctype>
#include <cmath>
#include <algorithm>
#include <iomanip>
#include <QGuiApplication>

#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <unistd.h>

#include "agent/session.h"
#include "cli/args.h"
#include "report/png.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "eval/benchmark.h"
#include "eval/record.h"
#include "render/curves.h"
#include "scenario_io/scenario_io.h"
#include "store/store.h"

namespace seeker::cli {

namespace {

const char* kBenchmarkHelp = R"(Usage: seeker-cli benchmark SCENARIO... [--planners LIST] [--policy CHECKPOINT]
                            [--generalist FILE] [--episodes N] [--seed S] [--json | --csv]
                            [--plot FILE.svg|FILE.png]
                            [--db PATH | --no-store]

Flies every planner on the same seeds (episode k uses seed S + k) of each scenario and prints
one table per scenario: found-all % (episodes with every target visited), success % (targets
visited), median and p90 steps to the last visit (T when not all), mean path, obstacle hits per
episode, the median first sighting, the median ratio to the oracle's steps (when an oracle is in
the list), the decision time per step, the time-discounted score (the mean over targets of
1 - t_found / T, 0 when not found) and the % of episodes lost (a required return to launch not
made). The best planner that does not know everything is marked with *: found-all at least as
high and median steps lower than every other. --json adds each row's curves: found_all_curve
(P(all found by t), % per step 0..T) and pos_curve (POS(t): the mean % of targets found by t).

  --planners LIST   comma-separated (default oracle,dijkstra,lawnmower,expanding-square,belief-greedy,
                    random; belief-lookahead, tours over the belief, is there to add, and the
                    learned generalist and generalist-lookahead, the look-ahead planner guided by
                    it); oracle knows everything and takes the fewest steps (a lower bound where
                    its plan is exact), dijkstra is the paper's perfect-knowledge benchmark
  --policy FILE     adds a trained policy (a checkpoint) as a row
  --generalist FILE the generalist file that generalist and generalist-lookahead fly (default the
                    shipped one; refused when --planners lists neither)
  --episodes N      seeds per scenario (default 200)
  --plot FILE       per planner, P(all found by t) (solid) and POS(t) (dashed), as SVG or PNG by the name's ending
                    (one file per scenario: with several scenarios, FILE-NAME.svg or .png)
  --db, --no-store  where the runs are recorded (one run per scenario, kind "benchmark")

A team mission (a scenario with "uavs") is flown by the team planners (default lawnmower,
expanding-square, belief-greedy, belief-lookahead; also random, generalist and
generalist-lookahead, each UAV on its own observation): the lawnmower and expanding square on a
partition of the area, the belief planners with sequential allocation. Its table adds the
episodes without a separation hit (two UAVs closer than their body radii plus 0.5), the speed-up
over the first UAV alone (the same planner, the same seeds) and the median ratio to the team
lower bound (exact over assignments of targets to UAVs up to 8 targets on the oracle's fine
grid, else a straight-line relaxation; the table says how many seeds were exact).
)";

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

std::string num(double v, int digits) {
    if (std::isnan(v)) return "-";
    std::ostringstream os;
    os << std::fixed << std::setprecision(digits) << v;
    return os.str();
}

// One column of the table: right-aligned in width, always after a space (a value wider than its
// column widens the row instead of running into its neighbour).
struct Column {
    const char* title;
    int width;
};
constexpr Column kColumns[] = {{"found-all", 10}, {"success", 9}, {"median", 8},  {"p90", 8},   {"path", 8}, {"hits", 8},
                               {"1st seen", 10},  {"/oracle", 9}, {"ms/step", 9}, {"score", 7}, {"lost", 6}};

void cellOut(std::ostream& os, const std::string& text, int width) { os << ' ' << std::right << std::setw(width - 1) << text; }

constexpr Column kTeamColumns[] = {{"found-all", 10}, {"success", 9}, {"median", 8}, {"p90", 8},     {"path", 8}, {"hits", 8},
                                   {"no sep.", 9},    {"x solo", 8},  {"/bound", 8}, {"ms/step", 9}, {"lost", 6}};

void printTeamBenchmark(std::ostream& os, const BenchmarkTable& t) {
    os << "scenario " << t.scenario << ", a team of " << t.uavs << " UAVs, " << t.episodes << " seeds from " << t.seed << ", T = " << t.maxSteps
       << "\n";
    os << "  " << std::left << std::setw(23) << "planner";
    for (const Column& c : kTeamColumns) cellOut(os, c.title, c.width);
    os << "\n";
    for (size_t k = 0; k < t.rows.size(); ++k) {
        const PlannerSummary& r = t.rows[k];
        os << "  " << std::left << std::setw(23) << (r.planner + (int(k) == t.best ? " *" : ""));
        const std::string cells[] = {num(r.foundAllPercent, 1),
                                     num(r.successPercent, 1),
                                     num(r.medianSteps, 1),
                                     num(r.p90Steps, 1),
                                     num(r.meanPath, 1),
                                     num(r.hitsPerEpisode, 2),
                                     num(r.separationFreePercent, 1),
                                     num(r.speedUp, 2),
                                     num(r.medianRatioToBound, 2),
                                     num(r.decisionMsPerStep, 3),
                                     num(r.lostPercent, 1)};
        for (size_t c = 0; c < std::size(kTeamColumns); ++c) cellOut(os, cells[c], kTeamColumns[c].width);
        os << "\n";
    }
    std::vector<double> bounds;
    for (int b : t.teamBound)
        if (b >= 0) bounds.push_back(b);
    std::sort(bounds.begin(), bounds.end());
    if (!bounds.empty())
        os << "  team lower bound: median " << num(bounds[bounds.size() / 2], 1) << " steps, exact on " << t.exactBounds << " of "
           << t.teamBound.size() << " seeds (the rest: every target's straight-line reach by its nearest UAV)\n";
    os << "  (path: every UAV's, summed; no sep.: % of episodes without a separation hit; x solo: the first UAV alone's median steps over the "
          "team's)\n";
    if (t.best < 0) os << "  (no planner found every target on any seed: none is the best)\n";
    os << "  (* the best team planner; wall time " << num(t.wallSeconds, 1) << " s)\n";
}

void printBenchmark(std::ostream& os, const BenchmarkTable& t) {
    if (t.uavs > 1) return printTeamBenchmark(os, t);
    os << "scenario " << t.scenario << ", " << t.episodes << " seeds from " << t.seed << ", T = " << t.maxSteps << "\n";
    os << "  " << std::left << std::setw(23) << "planner";
    for (const Column& c : kColumns) cellOut(os, c.title, c.width);
    os << "\n";
    for (size_t k = 0; k < t.rows.size(); ++k) {
        const PlannerSummary& r = t.rows[k];
        std::string name = r.planner + (int(k) == t.best ? " *" : "") + (isPerfectKnowledge(r.planner) ? " (knows all)" : "");
        os << "  " << std::left << std::setw(23) << name;
        const std::string cells[] = {
            num(r.foundAllPercent, 1),   num(r.successPercent, 1),  num(r.medianSteps, 1),         num(r.p90Steps, 1),
            num(r.meanPath, 1),          num(r.hitsPerEpisode, 2),  num(r.firstSightingMedian, 1), num(r.medianRatioToOracle, 2),
            num(r.decisionMsPerStep, 3), num(r.discountedScore, 3), num(r.lostPercent, 1)};
        for (size_t c = 0; c < std::size(kColumns); ++c) cellOut(os, cells[c], kColumns[c].width);
        os << "\n";
    }
    if (t.best < 0) os << "  (no planner that does not know everything found every target on any seed: none is the best)\n";
    os << "  (* the best planner that does not know everything; wall time " << num(t.wallSeconds, 1) << " s)\n";
}

// With several scenarios, FILE-NAME.svg: the name in characters a file name takes (a '/' in a
// scenario's name must not choose the folder), and a second scenario of the same name -2, -3, ...
// so that no plot overwrites another.
std::string plotPath(const std::string& plot, const std::string& name, bool several, std::set<std::string>& used) {
    if (!several) return plot;
    std::string label;
    for (unsigned char c : name) label += std::isalnum(c) || c == '-' || c == '_' || c == '.' ? char(c) : '_';
    if (label.empty() || label == "." || label == "..") label = "scenario";
    const std::string base = label;
    for (int n = 2; !used.insert(label).second; ++n) label = base + "-" + std::to_string(n);
    const size_t dot = plot.rfind('.');
    return plot.substr(0, dot) + "-" + label + plot.substr(dot);
}

}  // namespace

namespace {

// The found-all curves of one scenario's table as FILE.svg or FILE.png; false (said on stderr) when not written.
bool writePlot(const BenchmarkTable& t, const Scenario& s, const std::string& out, bool png, long long episodes) {
    std::string err;
    std::vector<Curve> curves;
    for (const auto& r : t.rows) {
        curves.push_back({r.planner, foundAllCurve(r, t.maxSteps)});
        if (auto pos = posCurve(r, t.maxSteps); !pos.empty()) curves.push_back({r.planner + " POS", pos, true});
    }
    std::string drawing = foundAllCurvesSvg(curves, s.name + ": P(all found by t) solid, POS(t) dashed, " + std::to_string(episodes) + " seeds",
                                            "share found by step t (%)");
    if (Status st = !png || ui::svgToPng(std::string(drawing), 1200, drawing, err) ? writeFileAtomic(out, drawing) : Status::failure(err); !st) {
        std::cerr << "seeker-cli benchmark: error: " << out << ": " << st.error << "\n";
        return false;
    }
    return true;
}

nlohmann::ordered_json tableJson(const BenchmarkTable& t, const Scenario& s, uint64_t seed, long long episodes) {
    const bool team = t.uavs > 1;
    nlohmann::ordered_json j = {{"scenario", s.name},
                                {"scenario_hash", scenarioHash(s)},
                                {"seed", seed},
                                {"episodes", episodes},
                                {"max_steps", t.maxSteps},
                                {"wall_seconds", t.wallSeconds},
                                {"rows", nlohmann::ordered_json::array()}};
    for (size_t k = 0; k < t.rows.size(); ++k) {
        nlohmann::ordered_json row = plannerSummaryJson(t.rows[k], int(k) == t.best, team);
        row["found_all_curve"] = foundAllCurve(t.rows[k], t.maxSteps);
        row["pos_curve"] = posCurve(t.rows[k], t.maxSteps);
        j["rows"].push_back(std::move(row));
    }
    if (team) {
        j["uavs"] = t.uavs;
        j["team_bound"] = t.teamBound;
        j["exact_bounds"] = t.exactBounds;
    }
    return j;
}

// team: the team columns on every row (when any scenario of the run is a team mission).
void printCsvRows(const BenchmarkTable& t, const Scenario& s, bool team) {
    for (size_t k = 0; k < t.rows.size(); ++k) {
        const auto j = plannerSummaryJson(t.rows[k], int(k) == t.best, team);
        std::cout << s.name;
        for (auto it = j.begin(); it != j.end(); ++it)
            std::cout << "," << (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
        std::cout << "\n";
    }
}

// A team mission's table: the team planners, the same planners flown by the first UAV alone on
// the same seeds (the speed-up), and the team lower bound on every seed.
BenchmarkTable teamBenchmark(const Scenario& s, Environment& env, const std::vector<std::string>& names, const std::string& generalist,
                             const EvalConfig& cfg, const BenchmarkProgress& progress) {
    std::vector<std::unique_ptr<TeamPolicy>> teams;
    std::vector<TeamPolicy*> flying;
    for (const auto& n : names) {
        Status why;
        teams.push_back(makeAnyTeamPlanner(n, env, why, generalist));  // each was made on the probe
        flying.push_back(teams.back().get());
    }
    BenchmarkTable t = runTeamBenchmark(s, env, flying, cfg, {}, progress);
    const Scenario solo = s.memberView(0);
    Environment soloEnv(solo);
    std::vector<std::unique_ptr<Policy>> alone;
    std::vector<Policy*> soloFlying;
    for (const auto& n : names) {
        Status why;
        if (auto p = makeAnyPlanner(n, soloEnv, why, generalist)) alone.push_back(std::move(p)), soloFlying.push_back(alone.back().get());
    }
    const BenchmarkTable one = runBenchmark(solo, soloEnv, soloFlying, cfg, {}, [&](const std::string& planner, int done, int total) {
        if (progress) progress(planner + " (UAV 1 alone)", done, total);
    });
    addSpeedUps(t, one);
    if (progress) progress("team lower bound", 0, cfg.episodes);
    addTeamBounds(t, s);
    return t;
}

}  // namespace

namespace {

// What a benchmark run was asked for, read and checked before anything flies.
struct BenchmarkRequest {
    std::vector<std::string> names, teamNames;  // the planners of a one-UAV mission and of a team's
    std::string generalist;                     // --generalist (empty: the shipped file)
    std::optional<std::string> policy, plot;
    bool png = false, json = false, csv = false;
    long long episodes = 200;
    unsigned long long seed = 1;
    std::vector<Scenario> scenarios;
    bool anyTeam() const {
        return std::any_of(scenarios.begin(), scenarios.end(), [](const Scenario& sc) { return sc.teamSize() > 1; });
    }
};

// The flags into r; an exit status when they are not usable.
std::optional<int> readRequest(const Args& args, BenchmarkRequest& r) {
    std::string err;
    if (args.positional().empty()) return usageError("benchmark", "give one or more SCENARIO files");
    if (args.has("--json") && args.has("--csv")) return usageError("benchmark", "give --json or --csv, not both");
    if (!args.integer("--episodes", r.episodes, 1, 100000, err) || !args.unsignedInt("--seed", r.seed, err)) return usageError("benchmark", err);
    r.json = args.has("--json"), r.csv = args.has("--csv");
    r.plot = args.value("--plot");
    r.png = r.plot && r.plot->size() >= 5 && r.plot->substr(r.plot->size() - 4) == ".png";
    if (r.plot && !r.png && (r.plot->size() < 5 || r.plot->substr(r.plot->size() - 4) != ".svg"))
        return usageError("benchmark", "--plot takes FILE.svg or FILE.png");
    r.names = splitList(args.value("--planners").value_or("oracle,dijkstra,lawnmower,expanding-square,belief-greedy,random"));
    r.teamNames = splitList(args.value("--planners").value_or("lawnmower,expanding-square,belief-greedy,belief-lookahead"));
    if (r.names.empty()) return usageError("benchmark", "--planners is empty");
    // Before anything runs: a planner listed twice would fly twice and then fail to be stored.
    for (size_t i = 0; i < r.names.size(); ++i)
        if (std::find(r.names.begin(), r.names.begin() + std::ptrdiff_t(i), r.names[i]) != r.names.begin() + std::ptrdiff_t(i))
            return usageError("benchmark", "planner '" + r.names[i] + "' is listed twice in --planners: each flies once");
    r.generalist = args.value("--generalist").value_or("");
    std::vector<std::string> listed = r.names;  // a file no listed planner flies would be taken silently
    listed.insert(listed.end(), r.teamNames.begin(), r.teamNames.end());
    if (const std::string e = generalistFileMisuse(args, listed, "--planners", false); !e.empty()) return usageError("benchmark", e);
    r.policy = args.value("--policy");
    return std::nullopt;
}

// Every scenario loads, and every planner can fly it, before anything runs.
std::optional<int> loadAndProbe(const Args& args, BenchmarkRequest& r) {
    for (const auto& f : args.positional()) {
        auto loaded = loadScenarioFile(f);
        if (reportFailure(loaded)) return kExitFailure;
        r.scenarios.push_back(*loaded.value);
    }
    for (const Scenario& sc : r.scenarios) {
        Environment probe(sc);
        if (sc.teamSize() > 1) {
            if (r.policy)
                return usageError("benchmark", sc.name + " is a team mission: a team flies generalist files (--generalist FILE), not --policy");
            for (const auto& n : r.teamNames) {
                Status why;
                if (!makeAnyTeamPlanner(n, probe, why, r.generalist))
                    return isLearnedPlanner(n) ? fail("benchmark", why.error) : usageError("benchmark", sc.name + ": " + why.error);
            }
            continue;
        }
        for (const auto& n : r.names) {
            Status why;
            if (!makeAnyPlanner(n, probe, why, r.generalist)) {
                if (isLearnedPlanner(n)) return fail("benchmark", why.error);
                return usageError("benchmark", "unknown planner '" + n + "' (available: " + plannerNameList() +
                                                   ", generalist, generalist-lookahead; trained policies with --policy FILE)");
            }
        }
    }
    return std::nullopt;
}

void printCsvHeader(bool team) {
    std::cout << "scenario,planner,perfect_knowledge,best,episodes,found_all_percent,success_percent,median_steps,p90_steps,mean_path,"
                 "hits_per_episode,first_sighting_median,median_ratio_to_oracle,decision_ms_per_step,discounted_score,lost_percent"
              << (team ? ",separation_free_percent,speed_up,median_ratio_to_bound" : "") << "\n";
}

// One scenario's table: its planners (or a team's) on the request's seeds; null with the exit
// status when the --policy file cannot fly it.
std::optional<BenchmarkTable> flyScenario(const BenchmarkRequest& r, const Scenario& s, int& status) {
    Environment env(s);
    EvalConfig cfg;
    cfg.episodes = int(r.episodes);
    cfg.seed = r.seed;
    const bool tty = ::isatty(2);
    auto progress = [&](const std::string& planner, int done, int total) {
        if (tty) std::cerr << "\r" << s.name << ": " << planner << " " << done << "/" << total << "\033[K" << std::flush;
    };
    if (s.teamSize() > 1) {
        BenchmarkTable t = teamBenchmark(s, env, r.teamNames, r.generalist, cfg, progress);
        if (tty) std::cerr << "\r\033[K";
        return t;
    }
    std::vector<std::unique_ptr<Policy>> policies;
    for (const auto& n : r.names) {
        Status why;
        policies.push_back(makeAnyPlanner(n, env, why, r.generalist));  // each was made on the probe
    }
    if (r.policy) {
        Status opened;
        auto p = plannerFor("", *r.policy, env, opened);
        if (!p) return status = fail("benchmark", opened.error), std::nullopt;
        policies.push_back(std::move(p));
    }
    std::vector<Policy*> flying;
    for (auto& p : policies) flying.push_back(p.get());
    BenchmarkTable t = runBenchmark(s, env, flying, cfg, {}, progress);
    if (tty) std::cerr << "\r\033[K";
    for (Policy* p : flying)
        if (const std::string n = p->notice(); !n.empty()) std::cerr << "seeker-cli benchmark: note: " << s.name << ": " << n << "\n";
    return t;
}

// The table stored as a run; false (said on stderr) when it is not fully stored.
bool storeTable(Store& store, const BenchmarkRequest& r, const Scenario& s, const std::string& file, const BenchmarkTable& t) {
    int64_t runId = 0;
    nlohmann::ordered_json config = {
        {"planners", s.teamSize() > 1 ? r.teamNames : r.names}, {"episodes", r.episodes}, {"seed", r.seed}, {"scenario_file", file}};
    if (!storeEvaluation("benchmark", store, s, RunKind::Benchmark, r.seed, config.dump(), t.results, runId)) return false;
    if (!r.json && !r.csv) std::cout << "stored as run " << runId << "\n";
    return true;
}

}  // namespace

int cmdBenchmark(const Argv& a) {
    Args args;
    if (auto done = openCommand(a, "benchmark", kBenchmarkHelp,
                                {{"--planners", "", true},
                                 {"--policy", "", true},
                                 {"--generalist", "", true},
                                 {"--episodes", "-n", true},
                                 {"--seed", "", true},
                                 {"--json", "", false},
                                 {"--csv", "", false},
                                 {"--plot", "", true},
                                 {"--db", "", true},
                                 {"--no-store", "", false}},
                                args))
        return *done;
    BenchmarkRequest r;
    if (auto exit = readRequest(args, r)) return *exit;
    std::unique_ptr<QGuiApplication> gui;  // PNG drawing needs one
    int qargc = 1;
    char qname[] = "seeker-cli";
    char* qargv[] = {qname, nullptr};
    if (r.png) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        gui = std::make_unique<QGuiApplication>(qargc, qargv);
    }
    if (auto exit = loadAndProbe(args, r)) return *exit;
    std::unique_ptr<Store> store;
    if (!openStoreUnlessNoStore(args, "benchmark", store)) return kExitFailure;
    int status = kExitOk;
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    const bool teamColumns = r.anyTeam();  // the CSV's columns, one header for every scenario
    if (r.csv) printCsvHeader(teamColumns);
    std::set<std::string> plotLabels;
    for (size_t si = 0; si < r.scenarios.size(); ++si) {
        const Scenario& s = r.scenarios[si];
        const std::optional<BenchmarkTable> t = flyScenario(r, s, status);
        if (!t) return status;
        if (store && !storeTable(*store, r, s, args.positional()[si], *t)) status = kExitFailure;
        if (r.plot && !writePlot(*t, s, plotPath(*r.plot, s.name, r.scenarios.size() > 1, plotLabels), r.png, r.episodes)) status = kExitFailure;
        if (r.json)
            all.push_back(tableJson(*t, s, r.seed, r.episodes));
        else if (r.csv)
            printCsvRows(*t, s, teamColumns);
        else
            printBenchmark(std::cout, *t), std::cout << "\n";
    }
    if (r.json) std::cout << all.dump(2) << "\n";
    return status;
}

}  // namespace seeker::cli
