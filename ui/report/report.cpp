#include "report/report.h"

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
#include <map>

#include <nlohmann/json.hpp>

#include "agent/session.h"
#include "core/file_io.h"
#include "render/axis.h"
#include "eval/evaluate.h"
#include "eval/compare.h"
#include "geometry/shape.h"
#include "scenario/scenario_io.h"
#include "seeker_version.h"
#include "eval/seed_table.h"
#include "store/store.h"
#include "world/world.h"

namespace seeker::ui {

namespace {

QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

// The scenario (and flown paths) drawn into an image, y up.
QImage mapImage(const Scenario& s, const std::vector<std::pair<std::vector<Vec2>, QColor>>& paths, int px = 520) {
    QImage img(px, px, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const double k = (px - 20) / std::max(s.world.width, s.world.height);
    p.translate(10, px - 10);
    p.scale(k, -k);
    p.fillRect(QRectF(0, 0, s.world.width, s.world.height), QColor(251, 251, 248));
    p.setPen(QPen(QColor(50, 50, 50), 0));
    p.drawRect(QRectF(0, 0, s.world.width, s.world.height));
    p.setBrush(QColor(44, 160, 44, 50));
    {
        QPolygonF prior;
        for (const auto& v : s.targets.prior.outline()) prior << QPointF(v.x(), v.y());
        p.drawPolygon(prior);
    }
    p.setBrush(QColor(127, 127, 127));
    for (const auto& o : s.obstacles) {
        if (auto c = std::get_if<CircleObstacle>(&o)) {
            p.drawEllipse(QPointF(c->center.x(), c->center.y()), c->radius, c->radius);
        } else {
            QPolygonF poly;
            for (const auto& v : obstacleOutline(o)) poly << QPointF(v.x(), v.y());
            p.drawPolygon(poly);
        }
    }
    p.setBrush(Qt::NoBrush);
    for (const auto& [pts, color] : paths) {
        if (pts.size() < 2) continue;
        QPainterPath path;
        path.moveTo(pts[0].x(), pts[0].y());
        for (size_t i = 1; i < pts.size(); ++i) path.lineTo(pts[i].x(), pts[i].y());
        p.setPen(QPen(color, 0.35));
        p.drawPath(path);
    }
    p.setBrush(QColor(255, 127, 14));
    p.setPen(QPen(QColor(160, 64, 0), 0));
    p.drawEllipse(QPointF(s.uav.start.x(), s.uav.start.y()), 0.8, 0.8);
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
        return QPointF(area.left() + (x - xs.min) / (xs.max - xs.min) * area.width(), area.bottom() - (y - ys.min) / (ys.max - ys.min) * area.height());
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

}  // namespace

bool writeReport(const QString& databasePath, qint64 runId, const QString& outPath, QString& error) {
    std::string err;
    auto store = Store::open(databasePath.toStdString(), Store::Mode::ReadOnly, err);
    if (!store) return error = QString::fromStdString(err), false;
    auto run = store->run(runId, &err);
    if (!run) return error = err.empty() ? QString("no run %1 in %2").arg(runId).arg(databasePath) : QString::fromStdString(err), false;
    Scenario scenario;
    if (auto content = store->scenarioContent(run->scenarioId)) {
        auto s = parseScenario(*content, "stored scenario");
        if (s.ok()) scenario = *s.value;
    }
    // Per planner: the means of the stored episodes' metrics, and their first trajectory.
    std::map<std::string, std::map<std::string, std::vector<double>>> cols;
    std::map<std::string, std::vector<Vec2>> firstPath;
    std::vector<std::string> planners;
    for (const auto& e : store->episodes(runId)) {
        if (std::find(planners.begin(), planners.end(), e.planner) == planners.end()) planners.push_back(e.planner);
        const auto m = nlohmann::json::parse(e.metrics, nullptr, false);
        for (auto it = m.begin(); m.is_object() && it != m.end(); ++it)
            if (it->is_number()) cols[e.planner][it.key()].push_back(it->get<double>());
        if (!firstPath.count(e.planner))
            if (auto t = store->trajectory(e.id)) {
                const auto j = nlohmann::json::parse(*t, nullptr, false);
                std::vector<Vec2> pts;
                if (j.is_object() && j.contains("uav"))
                    for (const auto& p : j["uav"]) pts.emplace_back(p[0].get<double>(), p[1].get<double>());
                firstPath[e.planner] = pts;
            }
    }
    Table table;
    table.header = {"planner", "success %", "all found %", "path length", "steps", "hits / episode", "hit % steps", "episodes"};
    auto mean = [](const std::vector<double>& v) {
        double s = 0;
        for (double x : v) s += x;
        return v.empty() ? 0.0 : s / double(v.size());
    };
    for (const auto& p : planners) {
        auto& c = cols[p];
        table.rows.push_back({QString::fromStdString(p), QString::number(mean(c["success_rate"]), 'f', 1),
                              QString::number(100 * mean(c["episode_success"]), 'f', 1), QString::number(mean(c["path_length"]), 'f', 2),
                              QString::number(mean(c["steps"]), 'f', 1), QString::number(mean(c["obstacle_hits"]), 'f', 2),
                              QString::number(mean(c["hit_percent_steps"]), 'f', 2), QString::number(c["steps"].size())});
    }
    const auto paper = paperRowFor(scenario);
    if (paper && !planners.empty()) {
        table.rows.push_back({"paper DDPG", QString::number(paper->successDdpg), "-", QString::number(paper->pathDdpg),
                              QString::number(paper->stepsDdpg), QString::number(paper->hitsDdpg), "-", "20"});
        table.rows.push_back({"paper benchmark", QString::number(paper->successBench), "-", QString::number(paper->pathBench),
                              QString::number(paper->stepsBench), QString::number(paper->hitsBench), "-", "20"});
    }
    const QString suffix = QFileInfo(outPath).suffix().toLower();
    if (suffix == "csv") {
        QString csv = table.header.join(',') + "\n";
        for (const auto& r : table.rows) csv += r.join(',') + "\n";
        if (!writeFileAtomic(outPath.toStdString(), csv.toStdString(), err)) return error = outPath + ": " + QString::fromStdString(err), false;
        return true;
    }
    if (suffix != "pdf" && suffix != "html" && suffix != "htm") return error = outPath + ": the report's name must end in .pdf, .html or .csv", false;

    // Images, named for both HTML (inline data) and the PDF (document resources).
    std::vector<std::pair<QString, QImage>> images;
    images.push_back({"scenario", mapImage(scenario, {})});
    const QColor colors[] = {QColor(214, 39, 40), QColor(44, 160, 44), QColor(255, 127, 14)};
    std::vector<std::pair<std::vector<Vec2>, QColor>> flown;
    int ci = 0;
    for (const auto& p : planners)
        if (!firstPath[p].empty()) flown.push_back({firstPath[p], colors[ci++ % 3]});
    if (!flown.empty()) images.push_back({"trajectories", mapImage(scenario, flown)});
    struct Chart {
        const char *key, *title, *yTitle;
        bool percent;
    };
    for (const Chart& c : {Chart{"episode_reward", "Reward per training episode", "reward", false},
                           Chart{"eval_success", "Evaluation: targets visited", "targets visited (%)", true},
                           Chart{"critic_loss", "Critic loss", "loss", false}, Chart{"epsilon", "Exploration", "epsilon", false}}) {
        const auto series = store->metricSeries(runId, c.key);
        if (!series.empty()) images.push_back({c.key, plot(c.title, c.yTitle, series, c.percent)});
    }
    const bool html = suffix != "pdf";
    auto imgTag = [&](const QString& name, int width) {
        for (const auto& [n, img] : images)
            if (n == name)
                return html ? QString("<img width=\"%1\" src=\"data:image/png;base64,%2\">").arg(width).arg(QString::fromLatin1(png(img).toBase64()))
                            : QString("<img width=\"%1\" src=\"seeker://%2\">").arg(width).arg(name);
        return QString();
    };
    QString h;
    h += "<html><head><meta charset=\"utf-8\"><title>Seeker report, run " + QString::number(runId) + "</title>"
         "<style>body{font-family:sans-serif} table{border-collapse:collapse} td,th{border:1px solid #999;padding:3px 8px}"
         " th{background:#eee}</style></head><body>";
    h += QString("<h1>Seeker report: run %1</h1>").arg(runId);
    h += QString("<p>%1 run of scenario <b>%2</b>, status <b>%3</b>, seed %4; started %5, finished %6.</p>")
             .arg(esc(run->kind), esc(scenario.name.empty() ? run->scenarioName : scenario.name), esc(run->status))
             .arg(run->seed)
             .arg(esc(run->startedAt), esc(run->finishedAt.empty() ? std::string("-") : run->finishedAt));
    h += "<h2>Scenario</h2><p>" + imgTag("scenario", 360) + "</p>";
    h += QString("<p>World %1 x %2, %3 obstacles, %4 targets, T = %5; scenario hash %6.</p>")
             .arg(scenario.world.width)
             .arg(scenario.world.height)
             .arg(scenario.obstacles.size())
             .arg(scenario.targets.count)
             .arg(scenario.episode.maxSteps)
             .arg(QString::fromStdString(scenarioHash(scenario)).left(16));
    h += "<h2>Configuration</h2><table><tr><th>parameter</th><th>value</th></tr>";
    auto params = store->params(runId);
    if (params.empty()) {
        const auto cfg = nlohmann::json::parse(run->config, nullptr, false);
        for (auto it = cfg.begin(); cfg.is_object() && it != cfg.end(); ++it)
            params[it.key()] = it->is_string() ? it->get<std::string>() : it->dump();
    }
    for (const auto& [k, v] : params) h += "<tr><td>" + esc(k) + "</td><td>" + esc(v) + "</td></tr>";
    h += "</table>";
    if (!table.rows.empty()) {
        h += "<h2>Results (Table II layout)</h2><table><tr>";
        for (const auto& c : table.header) h += "<th>" + esc(c) + "</th>";
        h += "</tr>";
        for (const auto& r : table.rows) {
            h += "<tr>";
            for (const auto& c : r) h += "<td>" + esc(c) + "</td>";
            h += "</tr>";
        }
        h += "</table>";
        if (paper) h += QString("<p>Paper rows: Table %1 (%2), measured on the paper's own maps.</p>").arg(paper->table, paper->label);
        if (!flown.empty()) {
            QString legend;
            for (size_t i = 0; i < planners.size() && i < 3; ++i)
                legend += (i ? ", " : "") + QString::fromStdString(planners[i]) + QString(" (%1)").arg(i == 0 ? "red" : i == 1 ? "green" : "orange");
            h += "<h2>Trajectories (first episode)</h2><p>" + imgTag("trajectories", 360) + "</p><p>" + esc(legend) + "</p>";
        }
    }
    if (const auto seeds = seedTableForRun(*store, runId); seeds && seeds->seeds > 1) {
        auto ci = [](const SeedStatistics& st, int d) {
            return QString("%1 [%2, %3]<br><small>median %4, IQM %5</small>")
                .arg(st.mean, 0, 'f', d).arg(st.meanCi.lo, 0, 'f', d).arg(st.meanCi.hi, 0, 'f', d).arg(st.median, 0, 'f', d).arg(st.iqm, 0, 'f', d);
        };
        h += QString("<h2>Across %1 training seeds</h2><p>The runs of sweep <b>%2</b> on this scenario with this run's training settings but "
                     "other seeds: each seed's mean over its evaluation episodes, then the mean with its 95 % bootstrap interval over the seeds.</p>")
                 .arg(seeds->seeds).arg(esc(seeds->sweep));
        h += "<table><tr><th>planner</th><th>all found %</th><th>success %</th><th>steps</th><th>path length</th></tr>";
        for (const auto& r : seeds->rows)
            h += "<tr><td>" + esc(r.planner) + "</td><td>" + ci(r.foundAll, 1) + "</td><td>" + ci(r.success, 1) + "</td><td>" + ci(r.steps, 1) +
                 "</td><td>" + ci(r.path, 2) + "</td></tr>";
        h += "</table>";
    }
    bool curves = false;
    for (const char* key : {"episode_reward", "eval_success", "critic_loss", "epsilon"}) {
        const QString tag = imgTag(key, 480);
        if (tag.isEmpty()) continue;
        if (!curves) h += "<h2>Training curves</h2>";
        curves = true;
        h += "<p>" + tag + "</p>";
    }
    h += QString("<h2>Provenance</h2><p>Seeker %1 (this run: %2), Qt %3, LibTorch %4, Box2D %5, SQLite %6. Report written %7 from %8.</p>")
             .arg(SEEKER_VERSION, esc(run->programVersion), qVersion(), QString::fromStdString(torchVersion()),
                  QString::fromStdString(box2dVersion()), QString::fromStdString(Store::sqliteVersion()),
                  QDateTime::currentDateTimeUtc().toString(Qt::ISODate), esc(databasePath));
    h += "</body></html>";
    if (html) {
        if (!writeFileAtomic(outPath.toStdString(), h.toStdString(), err)) return error = outPath + ": " + QString::fromStdString(err), false;
        return true;
    }
    QTextDocument doc;
    for (const auto& [name, img] : images) doc.addResource(QTextDocument::ImageResource, QUrl("seeker://" + name), img);
    doc.setHtml(h);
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
    if (!writeFileAtomic(outPath.toStdString(), pdfBytes.toStdString(), err)) return error = outPath + ": " + QString::fromStdString(err), false;
    return true;
}

}  // namespace seeker::ui
