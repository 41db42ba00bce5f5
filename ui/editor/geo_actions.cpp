#include "editor/geo_actions.h"

#include <QAction>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QCryptographicHash>
#include <QMenu>
#include <QMessageBox>
#include <QSpinBox>
#include <QtConcurrent>

#include "core/file_io.h"
#include "editor/map_scene.h"
#include "editor/map_view.h"
#include "editor/scenario_document.h"
#include "env/rollout.h"
#include "agent/session.h"
#include "eval/evaluate.h"
#include "generalist_setting.h"
#include "geo/flight_export.h"
#include "geo/geo_image.h"
#include "geo/gis_import.h"
#include "geo/preflight.h"
#include "scenario_io/validate.h"

namespace seeker::ui {

namespace {

// One simulated flight: thread-safe (everything is its own); put on the map afterwards on the
// GUI thread.
struct PlannedFlight {
    QString error;  // nothing flown
    FlownEpisode flight;
    quint64 generation = 0;  // the mission it was flown on
};

// generalist: the file a learned planner flies (empty: the shipped one).
PlannedFlight flyFlight(Scenario s, QString planner, QString policyFile, QString generalist, quint64 seed, quint64 generation) {
    Status err;
    Environment env(s);
    auto p = policyFile.isEmpty() ? makeAnyPlanner(planner.toStdString(), env, err, generalist.toStdString())
                                  : makeTrainedPolicy(policyFile.toStdString(), env, err);
    if (!p) return {QString::fromStdString(err.error), {}, generation};
    FlownEpisode f = flyEpisode(env, *p, seed);
    if (!policyFile.isEmpty()) f.planner += " from " + QFileInfo(policyFile).fileName().toStdString();  // which file flew it
    if (policyFile.isEmpty() && !generalist.isEmpty()) f.planner += " with " + QFileInfo(generalist).fileName().toStdString();
    return {{}, std::move(f), generation};
}

// The generalist file the named planner flies when it is a learned one (Tools > Generalist file...).
QString learnedFile(const QString& planner) { return QString::fromStdString(generalistFileFor({planner.toStdString()})); }

QString planText(const FlownEpisode& e) { return QString("Plan flight: %1, seed %2").arg(QString::fromStdString(e.planner)).arg(e.seed); }

}  // namespace

QString GeoActions::checksText(const Preflight& p) {
    QString out;
    for (const auto& i : p.items) out += QString(i.passed ? "\u2713  " : "\u2717  FAILED: ") + QString::fromStdString(i.text) + "\n";
    // Obstacles numbered as the Validation panel and the properties number them (from 1).
    static const QRegularExpression field("obstacles\\[(\\d+)\\]");
    QString words;
    qsizetype from = 0;
    for (auto it = field.globalMatch(out); it.hasNext();) {
        const auto m = it.next();
        words += out.mid(from, m.capturedStart() - from) + "obstacle " + QString::number(m.captured(1).toLongLong() + 1);
        from = m.capturedEnd();
    }
    return words + out.mid(from);
}

namespace {

QDoubleSpinBox* spin(double lo, double hi, double value, int decimals, const QString& suffix = {}) {
    auto* b = new QDoubleSpinBox;
    b->setRange(lo, hi);
    b->setDecimals(decimals);
    b->setValue(value);
    b->setSuffix(suffix);
    return b;
}

QDialogButtonBox* addOkCancel(QFormLayout* form, QDialog& dlg, QDialogButtonBox::StandardButtons extra = {}) {
    auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | extra);
    form->addRow(bb);
    QObject::connect(bb, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    QObject::connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    return bb;
}

}  // namespace

GeoActions::GeoActions(QWidget* window, ScenarioDocument* doc, MapScene* scene, MapView* view)
    : QObject(window), window_(window), doc_(doc), scene_(scene), view_(view) {
    connect(doc_, &ScenarioDocument::changed, this, &GeoActions::syncGeo);
    connect(view_, &MapView::measured, this, &GeoActions::status);
    // The scene lets the previous mission's base map go first (it connected before); then the
    // one remembered for the mission opened comes back.
    connect(doc_, &ScenarioDocument::replaced, this, &GeoActions::restoreBackground);
    connect(doc_, &ScenarioDocument::filePathChanged, this, &GeoActions::rememberBackground);
    syncGeo();
}

GeoActions::~GeoActions() = default;

void GeoActions::syncGeo() {
    const auto& g = doc_->scenario().geo;
    if (g && ref_ && *g == *ref_) return;
    transform_.reset();
    ref_.reset();
    if (g) {
        Status err;  // an unplaceable reference leaves no transform: the cursor shows map units only
        transform_ = GeoTransform::make(*g, err);
        ref_ = std::make_unique<GeoReference>(*g);
    }
    view_->setGeoReference(g ? &*g : nullptr);
}

QString GeoActions::cursorText(const QPointF& p) const {
    QString t = QString("x %1  y %2").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2);
    if (transform_) t += "   " + QString::fromStdString(formatLatLon(transform_->toWgs84(Vec2(p.x(), p.y()))));
    return t;
}

QString GeoActions::placeText(const QPointF& p) const {
    if (transform_) {
        const LatLon ll = transform_->toWgs84(Vec2(p.x(), p.y()));
        return QString("%1, %2").arg(ll.lat, 0, 'f', 5).arg(ll.lon, 0, 'f', 5);  // 1 m
    }
    return QString("%1, %2").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2);
}

void GeoActions::addFileActions(QMenu* file) {
    file->addAction("&Import GIS...", this, &GeoActions::importDialog);
    file->addAction("&Geo-reference...", this, &GeoActions::georeferenceDialog);
}

void GeoActions::addViewActions(QMenu* view) {
    view->addAction("&Background image...", this, [this] { backgroundDialog(false); });
    view->addAction("Background &tile folder (XYZ)...", this, [this] { backgroundDialog(true); });
    view->addAction("&Clear background image", this, &GeoActions::clearBackground);
}

QAction* GeoActions::addToolActions(QMenu* tools) {
    QAction* a = tools->addAction("&Measure distance");
    a->setCheckable(true);
    a->setShortcut(QKeySequence("M"));
    a->setToolTip("Measure distance (M): drag on the map; metres when the map is geo-referenced");
    a->setObjectName("tool.Measure");
    connect(a, &QAction::toggled, view_, &MapView::setMeasuring);
    return a;
}

bool GeoActions::importGis(const QString& path, double metresPerUnit, int targets, double simplifyMetres, QString& error, QString& notes) {
    GisImportOptions o;
    o.metresPerUnit = metresPerUnit;
    o.targets = targets;
    o.simplifyMetres = simplifyMetres;
    o.name = QFileInfo(path).completeBaseName().toStdString();
    const GisImport r = seeker::importGis(path.toStdString(), o);
    if (!r.ok()) {
        QStringList lines;
        for (size_t i = 0; i < r.errors.size() && i < 12; ++i) {
            const auto& d = r.errors[i];
            lines << QString::fromStdString((d.path.empty() ? "" : d.path + ": ") + d.message);
        }
        if (r.errors.size() > 12) lines << QString("... and %1 more").arg(r.errors.size() - 12);
        error = lines.join("\n");
        return false;
    }
    QStringList n;
    for (const auto& s : r.notes) n << QString::fromStdString(s);
    notes = n.join("\n");
    doc_->reset(*r.scenario, {}, true);
    return true;
}

void GeoActions::importDialog() {
    if (!doc_->mayReplace()) return;  // an import replaces the mission: unsaved edits first
    const QString path =
        QFileDialog::getOpenFileName(window_, "Import GIS", {}, "GIS files (*.geojson *.json *.kml *.kmz *.shp *.gpkg *.gml);;All files (*)");
    if (path.isEmpty()) return;
    QDialog dlg(window_);
    dlg.setWindowTitle("Import " + QFileInfo(path).fileName());
    auto* form = new QFormLayout(&dlg);
    auto* mpu = spin(0.01, 1000, 10, 2, " m per unit");
    auto* targets = new QSpinBox;
    targets->setRange(1, ScenarioLimits::maxTargets);
    targets->setValue(3);
    auto* simplify = spin(0, 1000, 0, 2, " m");
    form->addRow("Scale:", mpu);
    form->addRow("Targets:", targets);
    form->addRow("Simplify outlines by:", simplify);
    form->addRow(
        new QLabel("Features take their role from seeker_role (obstacle, prior, goal, uav_start);\n"
                   "polygons without one are obstacles. See the user guide."));
    addOkCancel(form, dlg);
    if (dlg.exec() != QDialog::Accepted) return;
    QString err, notes;
    if (!importGis(path, mpu->value(), targets->value(), simplify->value(), err, notes)) {
        QMessageBox::warning(window_, "Nothing imported", QFileInfo(path).fileName() + " was not imported:\n\n" + err);
        return;
    }
    emit status("Imported " + QFileInfo(path).fileName() + (notes.isEmpty() ? "" : ": " + notes.section('\n', 0, 0)));
}

QString GeoActions::flightRefusal() const {
    if (!doc_->scenario().geo)
        return "The map has no geo-reference: import it from a GIS file (File > Import GIS) or set one (File > Geo-reference).";
    if (!transform_) return "The map's geo-reference cannot be placed on the Earth: correct it (File > Geo-reference).";
    if (!doc_->isValid()) return "The map has problems (see the Validation panel): fix them before planning a flight.";
    return {};
}

bool GeoActions::planFlight(const QString& planner, quint64 seed, QString& error, const QString& policyFile) {
    if (error = flightRefusal(); !error.isEmpty()) return false;
    const PlannedFlight f = flyFlight(doc_->scenario(), planner, policyFile, learnedFile(planner), seed, doc_->generation());
    if (!f.error.isEmpty()) return error = f.error, false;
    doc_->applyFlight(planText(f.flight), f.flight);
    return true;
}

void GeoActions::planFlightInBackground(const QString& planner, quint64 seed, const QString& policyFile) {
    if (const QString why = flightRefusal(); !why.isEmpty()) return void(emit flightPlanned(false, why));
    emit status("Flying seed " + QString::number(seed) + " with " + (policyFile.isEmpty() ? planner : QFileInfo(policyFile).fileName()) + "...");
    auto* watcher = new QFutureWatcher<PlannedFlight>(this);
    connect(watcher, &QFutureWatcher<PlannedFlight>::finished, this, [this, watcher] {
        const PlannedFlight f = watcher->result();
        watcher->deleteLater();
        // A flight of a mission no longer open is not drawn over the new one.
        if (f.generation != doc_->generation())
            return void(emit flightPlanned(false, "The mission changed while the flight was planned: plan it again."));
        if (!f.error.isEmpty()) return void(emit flightPlanned(false, f.error));
        doc_->applyFlight(planText(f.flight), f.flight);
        emit flightPlanned(true, planText(f.flight));
    });
    watcher->setFuture(QtConcurrent::run(flyFlight, doc_->scenario(), planner, policyFile, learnedFile(planner), seed, doc_->generation()));
}

Preflight GeoActions::flightChecks(const FlightOptions& options) const {
    const auto& f = doc_->flight();
    if (!f || !transform_ || !doc_->scenario().geo) return Preflight{{{PreflightCheck::Distance, false, "no flight to check"}}};
    return preflightChecks(doc_->scenario(), *transform_, *f, options);
}

bool GeoActions::writeFlight(const QString& path, const QString& format, const FlightOptions& options, QString& error, const Preflight* checks) {
    if (error = flightRefusal(); !error.isEmpty()) return false;
    const auto& f = doc_->flight();
    if (!f) return error = "No flight planned: plan one in the Flight panel first.", false;
    const auto fmt = flightFormatNamed(format.toStdString());
    if (!fmt) return error = "unknown flight format '" + format + "' (one of " + flightFormatNames() + ")", false;
    const std::string text = checks ? seeker::exportFlight(doc_->scenario(), *transform_, *f, *fmt, options, *checks)
                                    : seeker::exportFlight(doc_->scenario(), *transform_, *f, *fmt, options);
    if (Status st = writeFileAtomic(path.toStdString(), text); !st) return error = path + ": " + QString::fromStdString(st.error), false;
    return true;
}

void GeoActions::exportDialog(const FlightOptions& options) {
    QString err = flightRefusal();
    if (err.isEmpty() && !doc_->flight())
        err = "No flight planned yet: plan one in the Flight panel (File > Plan flight), look at it on the map, then export it.";
    if (!err.isEmpty()) return void(QMessageBox::information(window_, "Export flight plan", err));
    QDialog dlg(window_);
    dlg.setWindowTitle("Export flight plan");
    auto* form = new QFormLayout(&dlg);
    auto* format = new QComboBox;
    format->addItem("QGroundControl plan (.plan)", "plan");
    format->addItem("QGC WPL 110 (.waypoints)", "wpl");
    format->addItem("KML (.kml)", "kml");
    format->addItem("GeoJSON (.geojson)", "geojson");
    form->addRow("Format:", format);
    const FlownEpisode& f = *doc_->flight();
    form->addRow(new QLabel(QString("The flight on the map: %1, seed %2, %3 waypoints%4.\n"
                                    "It replays one simulated episode, open loop: where the UAV flew\n"
                                    "against simulated targets, not the closed-loop planner.")
                                .arg(QString::fromStdString(f.planner))
                                .arg(f.seed)
                                .arg(f.path.size() - 1)
                                .arg(f.edits ? QString(", edited (%1 edits)").arg(f.edits) : QString())));
    addOkCancel(form, dlg);
    if (dlg.exec() != QDialog::Accepted) return;
    const QString fmt = format->currentData().toString();
    const QString ext = fmt == "wpl" ? "waypoints" : fmt;
    const QString path = QFileDialog::getSaveFileName(window_, "Export flight plan", QString::fromStdString(doc_->scenario().name) + "." + ext);
    if (path.isEmpty()) return;
    // The pre-flight checks before anything is written; a failed one asks first.
    const Preflight p = flightChecks(options);
    const QString checks = checksText(p);
    if (!p.passed()) {
        QMessageBox ask(QMessageBox::Warning, "Pre-flight checks failed",
                        QString::number(p.failures()) + " pre-flight check(s) failed for " + QFileInfo(path).fileName() + ":\n\n" + checks +
                            "\nWrite the plan anyway? Its description will say what failed.",
                        QMessageBox::NoButton, window_);
        QPushButton* write = ask.addButton("Write anyway", QMessageBox::AcceptRole);
        ask.addButton(QMessageBox::Cancel);
        ask.setDefaultButton(QMessageBox::Cancel);
        ask.exec();
        if (ask.clickedButton() != write) return void(emit status("Flight plan not written: pre-flight checks failed"));
    }
    if (QString e; !writeFlight(path, fmt, options, e, &p)) return void(QMessageBox::critical(window_, "Flight plan not written", e));
    emit status("Wrote " + path + (p.passed() ? ": pre-flight checks passed" : ": pre-flight checks FAILED"));
    if (p.passed()) QMessageBox::information(window_, "Flight plan written", "Wrote " + path + "\n\nPre-flight checks:\n" + checks);
}

namespace {
// Where the base map of a mission's file is remembered
// (this computer's settings; keys hold no slashes, so the file's path is hashed).
QString backgroundKey(const QString& missionFile) {
    const QByteArray path = QFileInfo(missionFile).absoluteFilePath().toUtf8();
    return "backgrounds/" + QString::fromLatin1(QCryptographicHash::hash(path, QCryptographicHash::Sha1).toHex());
}
}  // namespace

void GeoActions::rememberBackground() {
    // Only the base map shown is written: one that did not open stays remembered (its drive may
    // come back); Clear background image forgets it.
    if (!doc_->filePath().isEmpty() && !backgroundPath_.isEmpty()) QSettings().setValue(backgroundKey(doc_->filePath()), backgroundPath_);
}

void GeoActions::restoreBackground() {
    backgroundPath_.clear();
    if (doc_->filePath().isEmpty()) return;
    const QString remembered = QSettings().value(backgroundKey(doc_->filePath())).toString();
    if (remembered.isEmpty()) return;
    QString err;
    if (!loadBackground(remembered, err)) {
        backgroundPath_.clear();  // kept in the settings: the drive may come back
        emit status("The mission's base map " + remembered + " was not shown: " + err);
    } else {
        emit status("Base map: " + QFileInfo(remembered).fileName());
    }
}

void GeoActions::clearBackground() {
    scene_->setBackgroundImage({}, {});
    backgroundPath_.clear();
    if (!doc_->filePath().isEmpty()) QSettings().remove(backgroundKey(doc_->filePath()));
}

bool GeoActions::loadBackground(const QString& path, QString& error) {
    GeoImage img;
    // The map and a tenth of it around: a city's tiles are read for this map, not whole.
    const Scenario& s = doc_->scenario();
    const Vec2 margin(0.1 * s.world.width, 0.1 * s.world.height);
    const MapWindow window{-margin, Vec2(s.world.width, s.world.height) + margin};
    if (Status st = readGeoImage(path.toStdString(), transform_.get(), img, &window); !st) return error = QString::fromStdString(st.error), false;
    QImage q(img.rgba.data(), img.width, img.height, img.width * 4, QImage::Format_RGBA8888);
    // Pixel (i, j) -> topLeft + i/w (topRight - topLeft) + j/h (bottomLeft - topLeft).
    const Vec2 ex = (img.topRight - img.topLeft) / img.width, ey = (img.bottomLeft - img.topLeft) / img.height;
    scene_->setBackgroundImage(q.copy(), QTransform(ex.x(), ex.y(), ey.x(), ey.y(), img.topLeft.x(), img.topLeft.y()));
    backgroundPath_ = QFileInfo(path).absoluteFilePath();
    rememberBackground();
    return true;
}

void GeoActions::backgroundDialog(bool folder) {
    const QString path = folder ? QFileDialog::getExistingDirectory(window_, "Background tile folder (z/x/y.png)")
                                : QFileDialog::getOpenFileName(window_, "Background image", {},
                                                               "Base maps (*.tif *.tiff *.mbtiles *.png *.jpg *.jpeg);;All files (*)");
    if (path.isEmpty()) return;
    QString err;
    if (!loadBackground(path, err))
        QMessageBox::warning(window_, "No background image", QFileInfo(path).fileName() + ": " + err);
    else
        emit status("Background: " + QFileInfo(path).fileName());
}

void GeoActions::georeferenceDialog() {
    const Scenario& cur = doc_->scenario();
    const GeoReference g = cur.geo ? *cur.geo : GeoReference{};
    QDialog dlg(window_);
    dlg.setWindowTitle("Geo-reference");
    auto* form = new QFormLayout(&dlg);
    auto* lat = spin(-85, 85, g.latitude, 7, " deg");
    auto* lon = spin(-180, 180, g.longitude, 7, " deg");
    auto* bearing = spin(-360, 360, g.xAxisBearing, 2, " deg");
    auto* mpu = spin(0.001, 10000, g.metresPerUnit, 3, " m");
    auto* alt = spin(1, 10000, g.altitude, 1, " m");
    form->addRow("Latitude of (0, 0):", lat);
    form->addRow("Longitude of (0, 0):", lon);
    form->addRow("Bearing of the x axis:", bearing);
    form->addRow("Metres per unit:", mpu);
    form->addRow("Cruise altitude:", alt);
    auto* bb = addOkCancel(form, dlg, QDialogButtonBox::Reset);
    bb->button(QDialogButtonBox::Reset)->setText("Remove");
    bool remove = false;
    connect(bb->button(QDialogButtonBox::Reset), &QPushButton::clicked, &dlg, [&] {
        remove = true;
        dlg.accept();
    });
    if (dlg.exec() != QDialog::Accepted) return;
    Scenario s = cur;
    if (remove) {
        s.geo.reset();
    } else {
        GeoReference n;
        n.latitude = lat->value();
        n.longitude = lon->value();
        n.xAxisBearing = bearing->value();
        n.metresPerUnit = mpu->value();
        n.altitude = alt->value();
        s.geo = n;
    }
    doc_->apply(remove ? "Remove geo-reference" : "Set geo-reference", s);
}

}  // namespace seeker::ui
