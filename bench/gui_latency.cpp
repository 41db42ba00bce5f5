// seeker-bench-gui: the GUI event loop's lateness (a 10 ms timer) while training runs in its
// worker thread, offscreen, as JSON. Bar: 99th percentile under 50 ms.
#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <iostream>

#include <nlohmann/json.hpp>

#include "editor/scenario_document.h"
#include "main_window.h"
#include "training/training_panel.h"

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
    QTemporaryDir tmp;
    seeker::ui::MainWindowOptions opt;
    opt.databasePath = tmp.filePath("seeker.db");
    opt.offerRecovery = false;
    seeker::ui::MainWindow w(opt);
    w.show();
    if (!w.openFile(QString(SEEKER_SCENARIO_DIR) + "/env4.json", false)) return 1;
    seeker::TrainConfig cfg;
    cfg.episodes = 1000000;
    QString err;
    if (!w.training()->start(cfg, tmp.filePath("p.ckpt"), err)) {
        std::cerr << err.toStdString() << "\n";
        return 1;
    }
    int episodes = 0;
    QObject::connect(w.training(), &seeker::ui::TrainingPanel::progressed, [&](const seeker::TrainProgress& p) { episodes = p.episode; });
    QTimer::singleShot(int(seconds * 1000), &app, &QApplication::quit);
    app.exec();
    std::vector<double> s = w.training()->latencySamplesMs();
    w.training()->shutdown();
    std::sort(s.begin(), s.end());
    auto pct = [&](double q) { return s.empty() ? 0.0 : s[std::min(s.size() - 1, size_t(q * double(s.size())))]; };
    nlohmann::ordered_json j;
    j["benchmark"] = "gui_latency";
    j["scenario"] = "env4";
    j["seconds"] = seconds;
    j["training_episodes_during_measurement"] = episodes;
    j["timer_interval_ms"] = 10;
    j["samples"] = s.size();
    j["lateness_ms_p50"] = pct(0.5);
    j["lateness_ms_p99"] = pct(0.99);
    j["lateness_ms_max"] = s.empty() ? 0.0 : s.back();
    j["requirement_p99_ms"] = 50;
    j["ratio_requirement_to_p99"] = 50.0 / std::max(pct(0.99), 0.01);
    std::cout << j.dump(2) << "\n";
    return 0;
}
