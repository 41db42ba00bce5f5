#include "report/report.h"
#include "run_time.h"

#include <QBuffer>
#include <QDateTime>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QTextDocument>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "agent/session.h"
#include "core/file_io.h"
#include "draw/qt_scene_painter.h"
#include "render/axis.h"
#include "eval/evaluate.h"
#include "eval/compare.h"
#include "geometry/shape.h"
#include "scenario_io/scenario_io.h"
#include "seeker_version.h"
#include "eval/seed_table.h"
#include "eval/stored_run.h"
#include "eval/statistics.h"
#include "store/store.h"
#include "world/world.h"

namespace seeker::ui {

namespace {

QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

// The scenario (and flown paths) drawn into an image, y up: the scene's one drawing
// (render/scene_draw.h) through the Qt painter.
QImage mapImage(const Scenario& s, const std::vector<std::vector<Vec2>>& paths, int px = 520) {
    QImage img(px, px, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const double k = (px - 20) / std::max(s.world.width, s.world.height);
    p.translate(10, px - 10);
    p.scale(k, -k);
    QtScenePainter painter(p);
    SceneLayers layers;
    layers.fieldOfObservation = false;
    drawScene(s, painter, layers);
    for (size_t i = 0; i < paths.size(); ++i) drawPath(painter, paths[i], int(i), 0.35);
    return img;
}

// A small line plot of one metric series: nice ticks on both axes (render/axis.h), the axes
// titled, the percent axis from 0 to 100.
QImage plot(const QString& title, const QString& yTitle, const std::vector<MetricPoint>& pts, bool percent = false, int w = 520, int h = 240) {
    QImage img(w, h, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    p.drawText(QRect(0, 2, w, 18), Qt::AlignHCenter, title);
    const QRectF area(70, 26, w - 84, h - 70);
    std::vector<MetricPoint> f;
    for (const auto& q : pts)
        if (std::isfinite(q.value)) f.push_back(q);
    p.setPen(QColor(180, 180, 180));
    p.drawRect(area);
    if (f.empty()) {
        p.drawText(area, Qt::AlignCenter, "no data");
        return img;
    }
    double y0 = f[0].value, y1 = f[0].value;
    for (const auto& q : f) y0 = std::min(y0, q.value), y1 = std::max(y1, q.value);
    const AxisTicks xs = niceAxis(double(f.front().step), double(f.back().step), 6);
    const AxisTicks ys = percent ? niceAxis(0, 100, 5) : niceAxis(y0, y1, 5);
    auto map = [&](double x, double y) {
        return QPointF(area.left() + (x - xs.min) / (xs.max - xs.min) * area.width(),
                       area.bottom() - (y - ys.min) / (ys.max - ys.min) * area.height());
    };
    QFont small = p.font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    p.setFont(small);
    for (double v : ys.values) {
        const QPointF a = map(xs.min, v);
        p.setPen(QColor(230, 230, 230));
        p.drawLine(a, map(xs.max, v));
        p.setPen(Qt::black);
        p.drawText(QRectF(0, a.y() - 7, area.left() - 6, 14), Qt::AlignRight | Qt::AlignVCenter, QString::fromStdString(tickLabel(v, ys.step)));
    }
    for (double v : xs.values) {
        const QPointF a = map(v, ys.min);
        p.drawText(QRectF(a.x() - 40, area.bottom() + 3, 80, 14), Qt::AlignHCenter, QString::fromStdString(tickLabel(v, xs.step)));
    }
    p.drawText(QRectF(area.left(), area.bottom() + 18, area.width(), 16), Qt::AlignHCenter, "episode");
    p.save();
    p.translate(12, area.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-area.height() / 2, -8, area.height(), 16), Qt::AlignHCenter, yTitle);
    p.restore();
    QPainterPath path;
    path.moveTo(map(double(f[0].step), f[0].value));
    for (const auto& q : f) path.lineTo(map(double(q.step), q.value));
    p.setPen(QPen(QColor(31, 119, 180), 1.5));
    p.drawPath(path);
    return img;
}

QByteArray png(const QImage& img) {
    QByteArray b;
    QBuffer buf(&b);
    buf.open(QIODevice::WriteOnly);
    img.save(&buf, "PNG");
    return b;
}

struct Table {
    QStringList header;
    std::vector<QStringList> rows;
};

// What a report shows of a stored run.
struct RunData {
    std::unique_ptr<Store> store;
    RunRecord run;
    Scenario scenario;
    StoredEvaluation stored;            // each planner's episodes, typed
    BenchmarkTable table;               // their rows, as the live run summarised them
    std::vector<std::string> planners;  // in the order they were recorded
    std::map<std::string, std::vector<Vec2>> firstPath;
    std::optional<PaperRow> paper;
};

std::vector<Vec2> pathOf(const std::string& trajectoryJson) {
    const auto j = nlohmann::json::parse(trajectoryJson, nullptr, false);
    std::vector<Vec2> pts;
    if (j.is_object() && j.contains("uav") && j["uav"].is_array())
        for (const auto& p : j["uav"])
            if (p.is_array() && p.size() >= 2 && p[0].is_number() && p[1].is_number()) pts.emplace_back(p[0].get<double>(), p[1].get<double>());
    return pts;
}

bool loadRun(const QString& databasePath, qint64 runId, RunData& d, QString& error) {
    Status opened;
    d.store = Store::open(databasePath.toStdString(), Store::Mode::ReadOnly, opened);
    if (!d.store) return error = QString::fromStdString(opened.error), false;
    auto run = d.store->run(runId, &opened);
    if (!run) return error = opened ? QString("there is no run %1 in %2").arg(runId).arg(databasePath) : QString::fromStdString(opened.error), false;
    if (run->is(RunKind::TrainGeneralist))
        return error = QString(
                           "run %1 trained the generalist on random missions: it has no mission to report. Its curves are in the "
                           "Training dock's past runs; fly its policy in a comparison (or seeker-cli compare --policy) and report that run")
                           .arg(runId),
               false;
    d.run = *run;
    if (auto content = d.store->scenarioContent(run->scenarioId)) {
        auto s = parseScenario(*content, "stored scenario");
        if (s.ok()) d.scenario = *s.value;
    }
    auto stored = loadStoredEvaluation(*d.store, runId, opened);
    if (!stored) return error = QString::fromStdString(opened.error), false;
    d.stored = std::move(*stored);
    d.table = d.stored.table();
    for (const auto& sp : d.stored.planners) {
        if (sp.episodes.empty()) continue;
        d.planners.push_back(sp.planner);
        for (int64_t id : sp.episodeIds)
            if (auto t = d.store->trajectory(id)) {
                d.firstPath[sp.planner] = pathOf(*t);
                break;
            }
    }
    d.paper = paperRowFor(d.scenario);
    return true;
}

Table resultsTable(const RunData& d) {
    Table table;
    table.header = {"planner", "success %", "all found %", "path length", "steps", "hits / episode", "hit % steps", "episodes"};
    const bool team = d.scenario.teamSize() > 1;
    if (team) table.header.insert(table.header.end() - 1, "separation hits / episode");
    for (const auto& p : d.planners) {
        const auto& eps = d.stored.find(p)->episodes;
        auto col = [&](Metric m) {
            double sum = 0;
            for (const auto& e : eps) sum += e[m];
            return eps.empty() ? 0.0 : sum / double(eps.size());
        };
        table.rows.push_back({QString::fromStdString(p), QString::number(col(Metric::SuccessRate), 'f', 1),
                              QString::number(100 * col(Metric::EpisodeSuccess), 'f', 1), QString::number(col(Metric::PathLength), 'f', 2),
                              QString::number(col(Metric::Steps), 'f', 1), QString::number(col(Metric::ObstacleHits), 'f', 2),
                              QString::number(col(Metric::HitPercentSteps), 'f', 2), QString::number(eps.size())});
        if (team) table.rows.back().insert(table.rows.back().end() - 1, QString::number(col(Metric::SeparationHits), 'f', 2));
    }
    if (d.paper && !d.planners.empty()) {
        const auto& p = *d.paper;
        table.rows.push_back({"paper DDPG", QString::number(p.successDdpg), "-", QString::number(p.pathDdpg), QString::number(p.stepsDdpg),
                              QString::number(p.hitsDdpg), "-", "20"});
        table.rows.push_back({"paper benchmark", QString::number(p.successBench), "-", QString::number(p.pathBench), QString::number(p.stepsBench),
                              QString::number(p.hitsBench), "-", "20"});
    }
    return table;
}

// A planner's row of the stored run, as the live benchmark summarised it (eval/stored_run.h).
const PlannerSummary& storedSummary(const RunData& d, const std::string& planner) {
    for (const auto& r : d.table.rows)
        if (r.planner == planner) return r;
    static const PlannerSummary none;
    return none;
}

// The verdict in one paragraph: who did better on what, by how much (the engine's judge).
QString verdictParagraph(const RunData& d) {
    if (d.planners.size() < 2) {
        if (d.planners.empty()) return "This run recorded no evaluation episodes.";
        const PlannerSummary& a = storedSummary(d, d.planners[0]);
        return QString("%1 found every target in %2 % of %3 evaluation episodes, in a median of %4 steps, with %5 obstacle hits per episode.")
            .arg(esc(a.planner))
            .arg(a.foundAllPercent, 0, 'f', 1)
            .arg(a.episodes)
            .arg(a.medianSteps, 0, 'f', 1)
            .arg(a.hitsPerEpisode, 0, 'f', 2);
    }
    // The same sentence as the comparison's: the judge, then the per-seed difference with its interval.
    const Verdict v = judge(storedSummary(d, d.planners[0]), storedSummary(d, d.planners[1]));
    const std::string noise =
        seedNoiseClause(d.planners[0], d.stored.find(d.planners[0])->episodes, d.planners[1], d.stored.find(d.planners[1])->episodes);
    return esc(v.sentence + noise);
}

// The run's settings as words an operator reads ("training episodes", not "episodes").
std::vector<std::pair<QString, QString>> settingsInWords(const RunData& d) {
    static const std::map<std::string, const char*> words = {{"episodes", "training episodes"},
                                                             {"seed", "training seed"},
                                                             {"algorithm", "algorithm"},
                                                             {"reward", "reward"},
                                                             {"hidden_units", "hidden units per layer"},
                                                             {"actor_lr", "actor learning rate"},
                                                             {"critic_lr", "critic learning rate"},
                                                             {"epsilon_start", "exploration at the start"},
                                                             {"epsilon_min", "exploration at the end"},
                                                             {"epsilon_decay_fraction", "share of training over which exploration falls"},
                                                             {"warmup_steps", "random warm-up steps"},
                                                             {"eval_every", "evaluation every (episodes)"},
                                                             {"batch_size", "batch size"},
                                                             {"buffer_size", "replay buffer (transitions)"},
                                                             {"gamma", "discount"},
                                                             {"tau", "target network update rate"},
                                                             {"planner", "planner"},
                                                             {"policy", "policy file"},
                                                             {"generalist", "generalist file the learned planners flew"},
                                                             {"origin", "merged from"},
                                                             {"sweep", "sweep"}};
    auto params = d.store->params(d.run.id);
    if (params.empty()) {
        const auto cfg = nlohmann::json::parse(d.run.config, nullptr, false);
        for (auto it = cfg.begin(); cfg.is_object() && it != cfg.end(); ++it)
            params[it.key()] = it->is_string() ? it->get<std::string>() : it->dump();
    }
    std::vector<std::pair<QString, QString>> out;
    const bool training = d.run.is(RunKind::Train);
    for (const auto& [k, v] : params) {
        auto w = words.find(k);
        QString name = w != words.end() ? QString(w->second) : QString::fromStdString(k).replace('_', ' ');
        if (!training && k == "episodes") name = "evaluation episodes";
        if (!training && k == "seed") name = "first evaluation seed";
        out.push_back({name, QString::fromStdString(v)});
    }
    return out;
}

// The cumulative found-all curve: per planner, the share of episodes with every target found by
// each step (as seeker-cli benchmark --plot draws it).
QImage foundAllCurve(const RunData& d, int w = 620, int h = 300) {
    QImage img(w, h, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    // Text in pixels of the image, readable once the image is scaled to the page (the point
    // size of the screen's font read 5 pt in the PDF).
    QFont titleFont = p.font();
    titleFont.setPixelSize(17);
    p.setFont(titleFont);
    const QRectF area(70, 34, w - 220, h - 90);
    int T = std::max(1, d.scenario.episode.maxSteps);
    const AxisTicks xs = niceAxis(0, T, 6), ys = niceAxis(0, 100, 5);
    auto map = [&](double x, double y) {
        return QPointF(area.left() + (x - xs.min) / (xs.max - xs.min) * area.width(), area.bottom() - y / 100.0 * area.height());
    };
    p.drawText(QRect(0, 4, w, 24), Qt::AlignHCenter, "Episodes with every target found, by step");
    QFont small = p.font();
    small.setPixelSize(15);
    p.setFont(small);
    for (double v : ys.values) {
        p.setPen(QColor(230, 230, 230));
        p.drawLine(map(xs.min, v), map(xs.max, v));
        p.setPen(Qt::black);
        p.drawText(QRectF(0, map(0, v).y() - 10, area.left() - 6, 20), Qt::AlignRight | Qt::AlignVCenter,
                   QString::fromStdString(tickLabel(v, ys.step)));
    }
    for (double v : xs.values)
        p.drawText(QRectF(map(v, 0).x() - 30, area.bottom() + 4, 60, 20), Qt::AlignHCenter, QString::fromStdString(tickLabel(v, xs.step)));
    p.drawText(QRectF(area.left(), area.bottom() + 26, area.width(), 20), Qt::AlignHCenter, "step");
    p.save();
    p.translate(14, area.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-area.height() / 2, -10, area.height(), 20), Qt::AlignHCenter, "all found (%)");
    p.restore();
    int k = 0;
    for (const auto& planner : d.planners) {
        const std::vector<double> curve = seeker::foundAllCurve(storedSummary(d, planner), T);
        QPainterPath path;
        for (int t = 0; t <= T; ++t) {
            const QPointF q = map(t, curve[size_t(t)]);
            if (t == 0)
                path.moveTo(q);
            else
                path.lineTo(q);
        }
        const QColor col = qcolor(palette::paths[k % 4]);  // as the flights are drawn
        p.setPen(QPen(col, 2));
        p.drawPath(path);
        p.drawText(QRectF(area.right() + 10, area.top() + 22 * k, 140, 20), Qt::AlignLeft, QString::fromStdString(planner));
        ++k;
    }
    return img;
}

std::vector<std::pair<QString, QImage>> reportImages(const RunData& d) {
    std::vector<std::pair<QString, QImage>> images;
    images.push_back({"scenario", mapImage(d.scenario, {})});
    std::vector<std::vector<Vec2>> flown;
    for (const auto& p : d.planners)
        if (d.firstPath.count(p) && !d.firstPath.at(p).empty()) flown.push_back(d.firstPath.at(p));
    if (!flown.empty()) images.push_back({"trajectories", mapImage(d.scenario, flown)});
    if (!d.planners.empty()) images.push_back({"found_all", foundAllCurve(d)});
    struct Chart {
        const char *key, *title, *yTitle;
        bool percent;
    };
    for (const Chart& c : {Chart{"episode_reward", "Reward per training episode", "reward", false},
                           Chart{"eval_success", "Evaluation: targets visited", "targets visited (%)", true},
                           Chart{"critic_loss", "Critic loss", "loss", false}, Chart{"epsilon", "Exploration", "epsilon", false}}) {
        const auto series = d.store->metricSeries(d.run.id, c.key);
        if (!series.empty()) images.push_back({c.key, plot(c.title, c.yTitle, series, c.percent)});
    }
    return images;
}

QString kindInWords(const std::string& kind) {
    QString w = QString::fromStdString(runKindInWords(kind));
    if (!w.isEmpty()) w[0] = w[0].toUpper();
    return w;
}

// The training curves start a page, so no heading is left at the foot of one; the results follow
// the verdict on the title page, the settings the flights.
const char* kNewPage = " style=\"page-break-before: always\"";

QString titlePage(const RunData& d, const std::function<QString(const QString&, int)>& img) {
    const QString name = esc(d.scenario.name.empty() ? d.run.scenarioName : d.scenario.name);
    QString h = QString("<h1>%1 of %2</h1>").arg(kindInWords(d.run.kind), name);
    h += QString("<p>Seeker report of run %1, %2 (%3).</p>").arg(d.run.id).arg(esc(runTimeText(d.run.startedAt)), esc(d.run.status));
    h += "<p>" + img("scenario", 380) + "</p>";
    h += QString("<p>The mission: a %1 x %2 world with %3 obstacles, %4 targets, episodes of at most %5 steps.</p>")
             .arg(d.scenario.world.width)
             .arg(d.scenario.world.height)
             .arg(d.scenario.obstacles.size())
             .arg(d.scenario.targets.count)
             .arg(d.scenario.episode.maxSteps);
    if (const int n = d.scenario.teamSize(); n > 1)
        h += QString(
                 "<p>Flown by a team of %1 UAVs moving at once (%2): path length is every UAV's, summed; a hit counts for each "
                 "UAV hit, and two UAVs closer than their separation are a hit for both.</p>")
                 .arg(n)
                 .arg(d.scenario.comms ? QString("sharing sightings within %1 units").arg(d.scenario.comms->range)
                                       : QString("sharing every sighting"));
    h += "<h2>Verdict</h2><p>" + verdictParagraph(d) + "</p>";
    return h;
}

QString resultsSection(const RunData& d, const Table& table, const std::function<QString(const QString&, int)>& img) {
    if (table.rows.empty()) return {};
    // On the title page after the verdict (it left page 1 two-thirds blank on a page of its own).
    QString h = "<h2>Results</h2><table><tr>";
    for (const auto& c : table.header) h += "<th>" + esc(c) + "</th>";
    h += "</tr>";
    for (const auto& r : table.rows) {
        h += "<tr>";
        for (const auto& c : r) h += "<td>" + esc(c) + "</td>";
        h += "</tr>";
    }
    h += "</table>";
    if (d.paper) h += QString("<p>Paper rows: Table %1 (%2), measured on the paper's own maps.</p>").arg(d.paper->table, d.paper->label);
    h += "<p>" + img("found_all", 520) + "</p>";
    const QString traj = img("trajectories", 340);
    if (!traj.isEmpty()) {
        QString legend;
        for (size_t i = 0; i < d.planners.size() && i < 3; ++i)
            legend += (i ? ", " : "") + QString::fromStdString(d.planners[i]) + QString(" (%1)").arg(i == 0 ? "red" : i == 1 ? "green" : "blue");
        h += "<p>" + traj + "</p><p>The first episode's flights: " + esc(legend) + ".</p>";
    }
    return h;
}

QString seedsSection(const RunData& d) {
    const auto seeds = seedTableForRun(*d.store, d.run.id);
    if (!seeds || seeds->seeds <= 1) return {};
    auto ci = [](const SeedStatistics& st, int dp) {
        return QString("%1 [%2, %3]<br><small>median %4, IQM %5</small>")
            .arg(st.mean, 0, 'f', dp)
            .arg(st.meanCi.lo, 0, 'f', dp)
            .arg(st.meanCi.hi, 0, 'f', dp)
            .arg(st.median, 0, 'f', dp)
            .arg(st.iqm, 0, 'f', dp);
    };
    QString h = QString(
                    "<h2>Across %1 training seeds</h2><p>The runs of sweep <b>%2</b> on this scenario with this run's training settings but "
                    "other seeds: each seed's mean over its evaluation episodes, then the mean with its 95 % bootstrap interval over the seeds.</p>")
                    .arg(seeds->seeds)
                    .arg(esc(seeds->sweep));
    h += "<table><tr><th>planner</th><th>all found %</th><th>success %</th><th>steps</th><th>path length</th></tr>";
    for (const auto& r : seeds->rows)
        h += "<tr><td>" + esc(r.planner) + "</td><td>" + ci(r.foundAll, 1) + "</td><td>" + ci(r.success, 1) + "</td><td>" + ci(r.steps, 1) +
             "</td><td>" + ci(r.path, 2) + "</td></tr>";
    return h + "</table>";
}

QString settingsSection(const RunData& d) {
    // After the flights' picture (a page of its own otherwise, with one line of text).
    QString h = "<h2>Settings</h2><table><tr><th>setting</th><th>value</th></tr>";
    for (const auto& [k, v] : settingsInWords(d)) h += "<tr><td>" + esc(k) + "</td><td>" + esc(v) + "</td></tr>";
    return h + "</table>";
}

QString curvesSection(const std::function<QString(const QString&, int)>& img) {
    QString h;
    for (const char* key : {"episode_reward", "eval_success", "critic_loss", "epsilon"}) {
        const QString tag = img(key, 460);
        if (tag.isEmpty()) continue;
        if (h.isEmpty()) h += QString("<h2%1>Training curves</h2>").arg(kNewPage);
        h += "<p>" + tag + "</p>";
    }
    return h;
}

// When the report was written: for its reader in their time zone and locale, and exactly (UTC).
QString writtenAt(const QDateTime& utc) {
    return QLocale().toString(utc.toLocalTime(), QLocale::ShortFormat) + " (" + utc.toString(Qt::ISODate) + ")";
}

// Provenance closes the last section (no heading of its own to strand).
QString provenance(const RunData& d, const QString& databasePath) {
    return QString(
               "<p><small>Provenance: Seeker %1 (this run: %2), Qt %3, LibTorch %4, Box2D %5, SQLite %6; scenario hash %7; "
               "seed %8; report written %9 from %10.</small></p>")
        .arg(SEEKER_VERSION, esc(d.run.programVersion), qVersion(), QString::fromStdString(torchVersion()), QString::fromStdString(box2dVersion()),
             QString::fromStdString(Store::sqliteVersion()), QString::fromStdString(scenarioHash(d.scenario)).left(16))
        .arg(d.run.seed)
        .arg(esc(writtenAt(QDateTime::currentDateTimeUtc())), esc(databasePath));
}

bool writePdf(const QString& html, const std::vector<std::pair<QString, QImage>>& images, qint64 runId, const QString& outPath, QString& error) {
    QTextDocument doc;
    for (const auto& [name, img] : images) doc.addResource(QTextDocument::ImageResource, QUrl("seeker://" + name), img);
    doc.setHtml(html);
    // Rendered in memory and written through writeFileAtomic: QPdfWriter reports no write
    // errors, so a full disk would otherwise replace an older report with a truncated one.
    QByteArray pdfBytes;
    {
        QBuffer sink(&pdfBytes);
        sink.open(QIODevice::WriteOnly);
        QPdfWriter pdf(&sink);
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setResolution(110);
        pdf.setTitle("Seeker report, run " + QString::number(runId));
        pdf.setCreator(QString("Seeker ") + SEEKER_VERSION);
        doc.setPageSize(QSizeF(pdf.width(), pdf.height()));
        doc.print(&pdf);
    }
    if (pdfBytes.isEmpty()) return error = outPath + ": the PDF could not be rendered", false;
    if (Status st = writeFileAtomic(outPath.toStdString(), pdfBytes.toStdString()); !st)
        return error = outPath + ": " + QString::fromStdString(st.error), false;
    return true;
}

}  // namespace

bool writeReport(const QString& databasePath, qint64 runId, const QString& outPath, QString& error) {
    RunData d;
    if (!loadRun(databasePath, runId, d, error)) return false;
    const Table table = resultsTable(d);
    const QString suffix = QFileInfo(outPath).suffix().toLower();
    if (suffix == "csv") {
        QString csv = table.header.join(',') + "\n";
        for (const auto& r : table.rows) csv += r.join(',') + "\n";
        if (Status st = writeFileAtomic(outPath.toStdString(), csv.toStdString()); !st)
            return error = outPath + ": " + QString::fromStdString(st.error), false;
        return true;
    }
    if (suffix != "pdf" && suffix != "html" && suffix != "htm") return error = outPath + ": the report's name must end in .pdf, .html or .csv", false;
    const auto images = reportImages(d);
    const bool html = suffix != "pdf";
    // Images inline for HTML, as document resources for the PDF.
    auto img = [&](const QString& name, int width) {
        for (const auto& [n, im] : images)
            if (n == name)
                return html ? QString("<img width=\"%1\" src=\"data:image/png;base64,%2\">").arg(width).arg(QString::fromLatin1(png(im).toBase64()))
                            : QString("<img width=\"%1\" src=\"seeker://%2\">").arg(width).arg(name);
        return QString();
    };
    QString h = "<html><head><meta charset=\"utf-8\"><title>Seeker report, run " + QString::number(runId) +
                "</title>"
                "<style>body{font-family:sans-serif} table{border-collapse:collapse} td,th{border:1px solid #999;padding:3px 8px}"
                " th{background:#eee}</style></head><body>";
    h += titlePage(d, img) + resultsSection(d, table, img) + settingsSection(d) + seedsSection(d) + curvesSection(img);
    h += provenance(d, databasePath) + "</body></html>";
    if (html) {
        if (Status st = writeFileAtomic(outPath.toStdString(), h.toStdString()); !st)
            return error = outPath + ": " + QString::fromStdString(st.error), false;
        return true;
    }
    return writePdf(h, images, runId, outPath, error);
}

}  // namespace seeker::ui
