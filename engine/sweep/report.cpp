#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "sweep/sweep.h"

namespace seeker {

namespace {

struct Group {
    std::string scenario, overrides;
    std::map<std::string, std::vector<CellMetrics>> byPlanner;  // one entry per finished seed
    std::vector<std::string> order;                             // planners in cell order
};

template <class F> std::vector<double> column(const std::vector<CellMetrics>& ms, F f) {
    std::vector<double> v;
    for (const auto& m : ms) v.push_back(f(m));
    return v;
}

std::string fmt(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::string cell(const SeedStatistics& s, int d) {
    return fmt(s.mean, d) + " [" + fmt(s.meanCi.lo, d) + ", " + fmt(s.meanCi.hi, d) + "] / " + fmt(s.median, d) + " / " + fmt(s.iqm, d);
}

}  // namespace

SweepReport sweepReport(const SweepSpec& spec, const std::vector<SweepCell>& cells) {
    SweepReport rep;
    rep.name = spec.name;
    rep.cellsTotal = int(cells.size());
    std::vector<Group> groups;
    std::map<std::pair<size_t, size_t>, size_t> at;
    double train = 0, total = 0;
    for (const auto& c : cells) {
        CellResult r;
        if (Status st = readCellResult(spec, c, r); !st) {
            if (st.kind == ErrorKind::Damaged) rep.damaged.push_back(st.error);
            continue;
        }
        ++rep.cellsDone;
        train += r.trainSeconds;
        total += r.trainSeconds + r.evalSeconds;
        const auto k = std::make_pair(c.scenario, c.config);
        if (!at.count(k)) {
            at[k] = groups.size();
            groups.push_back({spec.scenarios[c.scenario].name, c.overrides, {}, {}});
        }
        Group& g = groups[at[k]];
        for (const auto& m : r.planners) {
            if (!g.byPlanner.count(m.planner)) g.order.push_back(m.planner);
            g.byPlanner[m.planner].push_back(m);
        }
    }
    if (rep.cellsDone) rep.trainSecondsMean = train / rep.cellsDone, rep.cellSecondsMean = total / rep.cellsDone;
    for (const auto& g : groups) {
        for (const auto& p : g.order) {
            const auto& ms = g.byPlanner.at(p);
            rep.rows.push_back({g.scenario, g.overrides, p, seedStatistics(column(ms, [](const CellMetrics& m) { return m.foundAll; })),
                                seedStatistics(column(ms, [](const CellMetrics& m) { return m.success; })),
                                seedStatistics(column(ms, [](const CellMetrics& m) { return m.steps; })),
                                seedStatistics(column(ms, [](const CellMetrics& m) { return m.path; })),
                                seedStatistics(column(ms, [](const CellMetrics& m) { return m.hits; }))});
        }
        // The trained policy is each cell's first entry.
        if (g.order.empty()) continue;
        const auto& pol = g.byPlanner.at(g.order[0]);
        for (size_t i = 1; i < g.order.size(); ++i) {
            const auto& other = g.byPlanner.at(g.order[i]);
            rep.improvements.push_back({g.scenario, g.overrides, g.order[0], g.order[i],
                                        probabilityOfImprovement(column(pol, [](const CellMetrics& m) { return m.foundAll; }),
                                                                 column(other, [](const CellMetrics& m) { return m.foundAll; }), true),
                                        probabilityOfImprovement(column(pol, [](const CellMetrics& m) { return m.steps; }),
                                                                 column(other, [](const CellMetrics& m) { return m.steps; }), false)});
        }
    }
    return rep;
}

std::string sweepReportMarkdown(const SweepReport& r) {
    std::ostringstream o;
    o << "Sweep " << r.name << ": " << r.cellsDone << " of " << r.cellsTotal << " cells finished; one cell (training and comparison) took "
      << fmt(r.cellSecondsMean, 0) << " s on average (training " << fmt(r.trainSecondsMean, 0) << " s).\n\n"
      << "Over training seeds, each a cell's mean over its evaluation episodes: mean [95 % bootstrap CI of the mean] / median / IQM "
         "(percentile bootstrap, "
      << kBootstrapResamples << " resamples, seed " << kBootstrapSeed << ").\n\n";
    if (!r.damaged.empty()) {
        o << r.damaged.size() << " damaged cell" << (r.damaged.size() > 1 ? "s are" : " is")
          << " left out (`sweep run` moves a damaged cell aside and runs it again):\n\n";
        for (const auto& d : r.damaged) o << "- " << d << "\n";
        o << "\n";
    }
    o << "| scenario | configuration | planner | seeds | found-all % | success % | steps | path | hits |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& row : r.rows)
        o << "| " << row.scenario << " | " << (row.overrides.empty() ? "base" : row.overrides) << " | " << row.planner << " | " << row.foundAll.n
          << " | " << cell(row.foundAll, 1) << " | " << cell(row.success, 1) << " | " << cell(row.steps, 2) << " | " << cell(row.path, 2) << " | "
          << cell(row.hits, 2) << " |\n";
    if (!r.improvements.empty()) {
        o << "\nProbability of improvement P(policy beats planner) over pairs of training seeds (ties one half), with its 95 % bootstrap CI:\n\n"
          << "| scenario | configuration | policy | over | on found-all | on steps (fewer) |\n|---|---|---|---|---|---|\n";
        for (const auto& i : r.improvements)
            o << "| " << i.scenario << " | " << (i.overrides.empty() ? "base" : i.overrides) << " | " << i.policy << " | " << i.over << " | "
              << fmt(i.foundAll.probability, 2) << " [" << fmt(i.foundAll.ci.lo, 2) << ", " << fmt(i.foundAll.ci.hi, 2) << "] | "
              << fmt(i.steps.probability, 2) << " [" << fmt(i.steps.ci.lo, 2) << ", " << fmt(i.steps.ci.hi, 2) << "] |\n";
    }
    return o.str();
}

namespace {
nlohmann::ordered_json finite(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }
nlohmann::ordered_json intervalJson(const Interval& i) { return nlohmann::ordered_json::array({finite(i.lo), finite(i.hi)}); }
nlohmann::ordered_json statJson(const SeedStatistics& s) {
    return {{"seeds", s.n},         {"mean", finite(s.mean)},           {"mean_ci95", intervalJson(s.meanCi)}, {"median", finite(s.median)},
            {"iqm", finite(s.iqm)}, {"iqm_ci95", intervalJson(s.iqmCi)}};
}
}  // namespace

nlohmann::ordered_json sweepReportJson(const SweepReport& r) {
    nlohmann::ordered_json j;
    j["sweep"] = r.name;
    j["cells_done"] = r.cellsDone;
    j["cells_total"] = r.cellsTotal;
    j["cells_damaged"] = r.damaged;
    j["cell_seconds_mean"] = finite(r.cellSecondsMean);
    j["train_seconds_mean"] = finite(r.trainSecondsMean);
    j["bootstrap"] = {{"resamples", kBootstrapResamples}, {"seed", kBootstrapSeed}};
    j["rows"] = nlohmann::ordered_json::array();
    for (const SweepRow& row : r.rows)
        j["rows"].push_back({{"scenario", row.scenario},
                             {"configuration", row.overrides.empty() ? "base" : row.overrides},
                             {"planner", row.planner},
                             {"found_all_percent", statJson(row.foundAll)},
                             {"success_percent", statJson(row.success)},
                             {"steps", statJson(row.steps)},
                             {"path", statJson(row.path)},
                             {"hits", statJson(row.hits)}});
    j["improvements"] = nlohmann::ordered_json::array();
    for (const SweepImprovement& i : r.improvements)
        j["improvements"].push_back({{"scenario", i.scenario},
                                     {"configuration", i.overrides.empty() ? "base" : i.overrides},
                                     {"policy", i.policy},
                                     {"over", i.over},
                                     {"found_all", {{"probability", finite(i.foundAll.probability)}, {"ci95", intervalJson(i.foundAll.ci)}}},
                                     {"steps", {{"probability", finite(i.steps.probability)}, {"ci95", intervalJson(i.steps.ci)}}}});
    return j;
}

}  // namespace seeker
