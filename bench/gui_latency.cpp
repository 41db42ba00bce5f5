// seeker-bench-gui: the GUI event loop's lateness (a 10 ms timer) while training runs in its
// worker thread, offscreen, as JSON. Two loads, each measured in this one run:
//   map:        a policy for env4 trains (the per-map DDPG), its episodes in the live view;
//   generalist: the generalist trains on random missions (its episodes flown again in the live
//               view with the belief) while the comparison replays search3's episodes with the
//               belief overlay at 25 steps/s, a new episode (its belief flown again) at each end.
//   drag:       a waypoint of a 60-waypoint flight dragged over geo-tempelhof (the Flight panel's
//               table, the map and the throttled pre-flight checks following every move): each
//               move's time, its events handled.
// Bars: p99 under 50 ms (map) and under 16 ms, one frame at 60 Hz (generalist, drag).
#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "compare/compare_view.h"
#include "core/install_paths.h"
#include "editor/scenario_document.h"
#include "main_window.h"
#include "replay/replay_pane.h"
#include "training/training_panel.h"

namespace {

using seeker::ui::MainWindow;

// The q-quantile of sorted samples (0 without any).
double quantile(const std::vector<double>& sorted, double q) {
    return sorted.empty() ? 0.0 : sorted[std::min(sorted.size() - 1, size_t(q * double(sorted.size())))];
}

// Samples in ms against a bar on their p99: NAME_ms_p50, _p99 and _max, the bar and the bar over p99.
void putLatencies(nlohmann::ordered_json& j, const std::string& name, std::vector<double> s, double bar) {
    std::sort(s.begin(), s.end());
    j[name + "_ms_p50"] = quantile(s, 0.5);
    j[name + "_ms_p99"] = quantile(s, 0.99);
    j[name + "_ms_max"] = s.empty() ? 0.0 : s.back();
    j["requirement_p99_ms"] = bar;
    j["ratio_requirement_to_p99"] = bar / std::max(quantile(s, 0.99), 0.01);
}

nlohmann::ordered_json summary(const std::vector<double>& s, double seconds, double bar) {
    nlohmann::ordered_json j;
    j["seconds"] = seconds;
    j["timer_interval_ms"] = 10;
    j["samples"] = s.size();
    putLatencies(j, "lateness", s, bar);
    return j;
}

void runFor(QApplication& app, double seconds) {
    QTimer::singleShot(int(seconds * 1000), &app, &QApplication::quit);
    app.exec();
}

// A window on its own database with a shipped scenario open (nullptr when it cannot open).
std::unique_ptr<MainWindow> window(const QString& database, const QString& scenario) {
    seeker::ui::MainWindowOptions opt;
    opt.databasePath = database;
    opt.offerRecovery = false;
    auto w = std::make_unique<MainWindow>(opt);
    w->show();
    if (!w->openFile(QString(SEEKER_SCENARIO_DIR) + "/" + scenario, false)) return nullptr;
    return w;
}

bool mapLoad(QApplication& app, const QString& dir, double seconds, nlohmann::ordered_json& out) {
    auto win = window(dir + "/map.db", "env4.json");
    if (!win) return false;
    MainWindow& w = *win;
    seeker::TrainConfig cfg;
    cfg.episodes = 1000000;
    QString err;
    if (!w.training()->start(cfg, dir + "/p.ckpt", err)) return std::cerr << err.toStdString() << "\n", false;
    int episodes = 0;
    QObject::connect(w.training(), &seeker::ui::TrainingPanel::progressed, [&](const seeker::TrainProgress& p) { episodes = p.episode; });
    runFor(app, seconds);
    out = summary(w.training()->latencySamplesMs(), seconds, 50);
    out["scenario"] = "env4";
    out["training_episodes_during_measurement"] = episodes;
    w.training()->shutdown();
    return true;
}

bool generalistLoad(QApplication& app, const QString& dir, double seconds, nlohmann::ordered_json& out) {
    auto win = window(dir + "/generalist.db", "search3.json");
    if (!win) return false;
    MainWindow& w = *win;
    // The comparison first (its batch runs before the measurement), then its replay during it.
    auto* cmp = w.comparison();
    cmp->setPlanner("belief-greedy");
    QString err;
    if (!cmp->compare(QString::fromStdString(seeker::shippedGeneralistPolicy()), 1, 10, err, true))
        return std::cerr << err.toStdString() << "\n", false;
    seeker::GeneralistConfig cfg;
    cfg.steps = 100000000;
    cfg.maxHours = 1;
    if (!w.training()->startGeneralist(cfg, dir + "/g.policy", false, err, dir + "/g.gckpt")) return std::cerr << err.toStdString() << "\n", false;
    int64_t steps = 0;
    int liveEpisodes = 0, replayedEpisodes = 0, episode = 0;
    QObject::connect(w.training(), &seeker::ui::TrainingPanel::generalistProgressed, [&](const seeker::GeneralistProgress& p) { steps = p.steps; });
    QObject::connect(w.training()->liveView(), &seeker::ui::ReplayPane::episodeReady, [&] { ++liveEpisodes; });
    QTimer replay;
    QObject::connect(&replay, &QTimer::timeout, [&] {
        if (cmp->step() < cmp->stepCount()) return cmp->setStep(cmp->step() + 1);
        episode = (episode + 1) % 10;
        cmp->showEpisode(episode);
        ++replayedEpisodes;
    });
    replay.start(40);
    runFor(app, seconds);
    replay.stop();
    out = summary(w.training()->latencySamplesMs(), seconds, 16);
    out["scenario"] = "search3 (replay) and random missions (training)";
    out["generalist_steps_during_measurement"] = steps;
    out["live_training_episodes_shown"] = liveEpisodes;
    out["replayed_episodes"] = replayedEpisodes;
    out["replay_has_belief"] = cmp->pane(0)->hasBelief();
    w.training()->shutdown();
    return true;
}

// Each move of a waypoint's drag as the map scene makes it (the document's flight edited under one
// merge id, its events handled), timed.
bool dragLoad(const QString& dir, int moves, nlohmann::ordered_json& out) {
    auto win = window(dir + "/drag.db", "geo-tempelhof.json");
    if (!win) return false;
    seeker::ui::ScenarioDocument* doc = win->document();
    const seeker::Scenario& s = doc->scenario();
    seeker::FlownEpisode f;
    f.planner = "bench";
    for (int k = 0; k < 60; ++k)  // a lawnmower's rows over the map
        f.path.push_back(seeker::Vec2(s.world.width * (0.1 + 0.8 * (k % 10) / 9.0), s.world.height * (0.1 + 0.8 * (k / 10) / 5.0)));
    doc->applyFlight("Plan", f);
    QApplication::processEvents();
    std::vector<double> ms;
    QElapsedTimer t;
    for (int k = 0; k < moves; ++k) {
        t.start();
        seeker::FlownEpisode g = *doc->flight();
        g.path[5] += seeker::Vec2(0.05, 0.03);
        doc->applyFlight("Move waypoint 5", g, 1);
        QApplication::processEvents();
        ms.push_back(double(t.nsecsElapsed()) / 1e6);
    }
    out["scenario"] = "geo-tempelhof, 60 waypoints";
    out["moves"] = moves;
    putLatencies(out, "move", ms, 16);
    out["undo_commands"] = doc->undoStack()->count();  // the drag is one edit
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
    const std::string only = argc > 2 ? argv[2] : "";
    QTemporaryDir tmp;
    nlohmann::ordered_json j;
    j["benchmark"] = "gui_latency";
    nlohmann::ordered_json m, g, d;
    if (only.empty() || only == "map") {
        if (!mapLoad(app, tmp.path(), seconds, m)) return 1;
        j["map_training"] = m;
    }
    if (only.empty() || only == "generalist") {
        if (!generalistLoad(app, tmp.path(), seconds, g)) return 1;
        j["generalist_training_and_belief_replay"] = g;
    }
    if (only.empty() || only == "drag") {
        if (!dragLoad(tmp.path(), 300, d)) return 1;
        j["waypoint_drag"] = d;
    }
    std::cout << j.dump(2) << "\n";
    return 0;
}
