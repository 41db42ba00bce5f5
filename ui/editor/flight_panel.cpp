#include "editor/flight_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

#include "agent/session.h"
#include "editor/geo_actions.h"
#include "editor/map_scene.h"
#include "editor/scenario_document.h"
#include "eval/evaluate.h"
#include "generalist_setting.h"
#include "geo/preflight.h"

namespace seeker::ui {

namespace {
enum Column { kWaypoint, kPosition, kAltitude, kSpeed, kColumns };
// The planner list's entries that are not planners by name, told apart by their data.
const QString kChooseFile = "choose-file";
constexpr int kPathRole = Qt::UserRole + 1;  // a policy file entry's path
}  // namespace

FlightPanel::FlightPanel(ScenarioDocument* doc, MapScene* scene, GeoActions* geo, QWidget* parent)
    : QWidget(parent), doc_(doc), scene_(scene), geo_(geo) {
    auto* top = new QVBoxLayout(this);
    top->addLayout(buildForm());
    buildResults(top);
    top->addLayout(buildButtons());
    checksTimer_.setSingleShot(true);
    connect(&checksTimer_, &QTimer::timeout, this, &FlightPanel::updateChecks);
    connectButtons();
    connectSelection();
    connectDocument();
    recommend();
    refresh();
}

// The planner, its recommendation, the seed and the cruise speed.
QFormLayout* FlightPanel::buildForm() {
    auto* form = new QFormLayout;
    planner_ = new QComboBox;
    planner_->setObjectName("flight.planner");
    for (const auto& n : plannerNames()) planner_->addItem(QString::fromStdString(n));
    for (const auto& n : learnedPlannerNames()) planner_->addItem(QString::fromStdString(n));
    learnedFileChanged();
    planner_->insertSeparator(planner_->count());
    planner_->addItem("Trained policy file...", kChooseFile);
    planner_->setItemData(planner_->count() - 1,
                          "Fly a policy trained in the Training dock or by seeker-cli train (.ckpt), or a generalist file (.policy)",
                          Qt::ToolTipRole);
    planner_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);  // a long file name does not widen the dock
    planner_->setMinimumContentsLength(18);
    reason_ = new QLabel;
    reason_->setWordWrap(true);
    seed_ = new QSpinBox;
    seed_->setRange(0, 2000000000);
    seed_->setValue(1);
    cruise_ = new QDoubleSpinBox;
    cruise_->setObjectName("flight.cruise");
    cruise_->setRange(0.5, 100);
    cruise_->setDecimals(1);
    cruise_->setValue(FlightOptions{}.cruiseSpeed);
    cruise_->setSuffix(" m/s");
    form->addRow("Planner:", planner_);
    form->addRow(reason_);
    form->addRow("Episode seed:", seed_);
    form->addRow("Cruise speed:", cruise_);
    return form;
}

// Plan, what the flight is, its checks and its waypoints.
void FlightPanel::buildResults(QVBoxLayout* top) {
    planButton_ = new QPushButton("Plan flight");
    planButton_->setObjectName("flight.plan");
    planButton_->setToolTip("Fly one simulated episode of the planner and put its waypoints on the map");
    top->addWidget(planButton_);
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    summary_->setObjectName("flight.summary");
    top->addWidget(summary_);
    checks_ = new QLabel;
    checks_->setObjectName("flight.checks");
    checks_->setWordWrap(true);
    checks_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    top->addWidget(checks_);
    table_ = new QTableWidget(0, kColumns);
    table_->setObjectName("flight.waypoints");
    table_->setHorizontalHeaderLabels({"#", "Lat, lon", "Alt (m)", "m/s"});
    table_->verticalHeader()->hide();
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->horizontalHeader()->setSectionResizeMode(kPosition, QHeaderView::Stretch);
    sizeColumnsToContents(true);
    table_->setWordWrap(false);  // one row a waypoint; the position in full in its tooltip
    table_->setTextElideMode(Qt::ElideMiddle);
    table_->setMinimumHeight(140);
    top->addWidget(table_, 1);
}

QGridLayout* FlightPanel::buildButtons() {
    auto* buttons = new QGridLayout;  // two by two: they fit a laptop's narrow dock
    insert_ = new QPushButton("Insert after");
    insert_->setToolTip("A waypoint halfway along the next leg (on the map: double-click a leg)");
    delete_ = new QPushButton("Delete");
    delete_->setToolTip("Delete the selected waypoint (on the map: select it, press Delete)");
    discard_ = new QPushButton("Discard");
    discard_->setToolTip("Take the flight off the map (undoable)");
    export_ = new QPushButton("Export...");
    export_->setObjectName("flight.export");
    buttons->addWidget(insert_, 0, 0);
    buttons->addWidget(delete_, 0, 1);
    buttons->addWidget(discard_, 1, 0);
    buttons->addWidget(export_, 1, 1);
    return buttons;
}

void FlightPanel::connectButtons() {
    connect(planner_, &QComboBox::activated, this, [this](int k) {
        if (planner_->itemData(k).toString() == kChooseFile) return choosePolicyFile();
        lastPlanner_ = k;
    });
    connect(planButton_, &QPushButton::clicked, this, &FlightPanel::plan);
    connect(insert_, &QPushButton::clicked, this, &FlightPanel::insertAfterSelected);
    connect(delete_, &QPushButton::clicked, this, &FlightPanel::deleteSelected);
    connect(discard_, &QPushButton::clicked, this, &FlightPanel::discard);
    connect(export_, &QPushButton::clicked, this, &FlightPanel::exportPlan);
    connect(cruise_, &QDoubleSpinBox::valueChanged, this, &FlightPanel::refresh);
    connect(table_, &QTableWidget::cellChanged, this, &FlightPanel::cellEdited);
}

// A waypoint selected in the table is selected on the map, and the other way round.
void FlightPanel::connectSelection() {
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        if (filling_) return;
        const auto rows = table_->selectionModel()->selectedRows();
        scene_->setSelectedWaypoint(rows.isEmpty() ? -1 : rows.front().row());
    });
    connect(scene_, &MapScene::waypointSelected, this, [this](int k) {
        if (filling_) return;
        filling_ = true;
        if (k >= 0 && k < table_->rowCount()) {
            table_->selectRow(k);
            table_->scrollToItem(table_->item(k, kWaypoint));
        } else {
            table_->clearSelection();
        }
        filling_ = false;
        updateAvailability();
    });
}

void FlightPanel::connectDocument() {
    connect(doc_, &ScenarioDocument::flightChanged, this, &FlightPanel::refresh);
    connect(doc_, &ScenarioDocument::changed, this, [this] {
        scheduleChecks();  // the mission edited under the flight: checked against the mission as it is
        updateAvailability();
    });
    connect(doc_, &ScenarioDocument::replaced, this, &FlightPanel::recommend);
    connect(geo_, &GeoActions::flightPlanned, this, [this](bool ok, const QString& message) {
        planning_ = false;
        planButton_->setText("Plan flight");
        emit status(ok ? message : "No flight planned: " + message);
        if (!ok) summary_->setText("No flight planned: " + message);
        updateAvailability();
    });
}

void FlightPanel::recommend() {
    // The best measured for the mission's scale, and why; belief-lookahead without the table.
    Status why;
    const auto choice = recommendedPlanner(doc_->scenario(), why);
    planner_->setCurrentText(choice ? QString::fromStdString(choice->planner) : QString("belief-lookahead"));
    lastPlanner_ = planner_->currentIndex();
    // One line; the measurement behind it in the tooltip.
    reason_->setText(choice ? "Recommended for this scale: " + QString::fromStdString(choice->planner) : "No recommendation (hover for why)");
    reason_->setToolTip(QString::fromStdString(choice ? choice->why() : why.error));
}

void FlightPanel::choosePolicyFile() {
    const QString f = QFileDialog::getOpenFileName(this, "Trained policy to fly", policyFile(), "Trained policies (*.ckpt *.policy);;All files (*)");
    if (f.isEmpty()) return planner_->setCurrentIndex(lastPlanner_);
    setPolicyFile(f);
}

void FlightPanel::setPolicyFile(const QString& path) {
    int k = planner_->findData(QVariant(path), kPathRole);
    if (k < 0) {
        // One file entry at a time, after "Trained policy file...": the newest choice replaces it.
        const int last = planner_->count() - 1;
        if (!planner_->itemData(last, kPathRole).toString().isEmpty()) planner_->removeItem(last);
        planner_->addItem("Policy file: " + QFileInfo(path).fileName());
        k = planner_->count() - 1;
        planner_->setItemData(k, path, kPathRole);
        planner_->setItemData(k, path, Qt::ToolTipRole);
    }
    planner_->setCurrentIndex(k);
    lastPlanner_ = k;
}

void FlightPanel::learnedFileChanged() {
    for (const auto& n : learnedPlannerNames()) {
        const int k = planner_->findText(QString::fromStdString(n));
        if (k >= 0)
            planner_->setItemData(k, QString::fromStdString(n) + " flies " + generalistLabel() + " (Tools > Generalist file... to fly another)",
                                  Qt::ToolTipRole);
    }
}

QString FlightPanel::policyFile() const { return planner_->currentData(kPathRole).toString(); }

FlightOptions FlightPanel::options() const {
    FlightOptions o;
    o.cruiseSpeed = cruise_->value();
    return o;
}

void FlightPanel::plan() {
    if (planner_->currentData().toString() == kChooseFile) return choosePolicyFile();  // no file yet: ask for one
    planning_ = true;
    planButton_->setEnabled(false);
    planButton_->setText("Planning...");
    geo_->planFlightInBackground(planner_->currentText(), quint64(seed_->value()), policyFile());
}

void FlightPanel::exportPlan() { geo_->exportDialog(options()); }

void FlightPanel::insertAfterSelected() {
    const auto& f = doc_->flight();
    if (!f) return;
    const int k = std::max(0, scene_->selectedWaypoint());
    const Vec2 a = f->path[size_t(k)];
    const Vec2 b = size_t(k) + 1 < f->path.size() ? f->path[size_t(k) + 1] : f->path.front();  // after the last: towards launch
    scene_->insertWaypointAt(k + 1, QPointF(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y())));
}

void FlightPanel::deleteSelected() { scene_->deleteSelectedWaypoint(); }

void FlightPanel::discard() { doc_->applyFlight("Discard the flight", std::nullopt); }

void FlightPanel::sizeColumnsToContents(bool on) {
    for (int c : {kWaypoint, kAltitude, kSpeed})
        table_->horizontalHeader()->setSectionResizeMode(c, on ? QHeaderView::ResizeToContents : QHeaderView::Interactive);
}

void FlightPanel::refresh() {
    const auto& f = doc_->flight();
    filling_ = true;
    // Columns sized to their contents while the cells are set would measure every row at each
    // cell (a waypoint's drag refreshes at every mouse move): sized once, when they are all set.
    sizeColumnsToContents(false);
    table_->horizontalHeaderItem(kPosition)->setText(doc_->scenario().geo ? "Lat, lon" : "x, y (units)");
    table_->setRowCount(f ? int(f->path.size()) : 0);
    if (f) {
        const double alt = doc_->scenario().geo ? doc_->scenario().geo->altitude : 0.0;
        for (int k = 0; k < int(f->path.size()); ++k) {
            auto cell = [&](int c, const QVariant& v, bool editable) {
                auto* it = table_->item(k, c);
                if (!it) table_->setItem(k, c, it = new QTableWidgetItem);
                it->setData(Qt::EditRole, v);
                it->setFlags(editable ? it->flags() | Qt::ItemIsEditable : it->flags() & ~Qt::ItemIsEditable);
            };
            const Vec2& p = f->path[size_t(k)];
            cell(kWaypoint, k, false);
            table_->item(k, kWaypoint)->setToolTip(k == 0 ? "the take-off point" : QString("waypoint %1").arg(k));
            cell(kPosition, geo_->placeText(QPointF(p.x(), p.y())), false);
            table_->item(k, kPosition)->setToolTip(geo_->cursorText(QPointF(p.x(), p.y())));
            cell(kAltitude, waypointAltitude(*f, size_t(k), alt), true);
            cell(kSpeed, k == 0 ? QVariant() : QVariant(legSpeed(*f, size_t(k), cruise_->value())), k > 0);
        }
        const int sel = scene_->selectedWaypoint();
        if (sel >= 0 && sel < table_->rowCount()) table_->selectRow(sel);
        summary_->setText(QString("%1, seed %2: %3 waypoints, %4 of %5 simulated targets found%6.")
                              .arg(QString::fromStdString(f->planner))
                              .arg(f->seed)
                              .arg(f->path.size() - 1)
                              .arg(f->visited)
                              .arg(f->targets)
                              .arg(f->edits ? QString("; edited %1 since (drag waypoints on the map, double-click a leg to insert one)")
                                                  .arg(f->edits == 1 ? QString("once") : QString("%1 times").arg(f->edits))
                                            : QString("; drag waypoints on the map, double-click a leg to insert one")));
    }
    sizeColumnsToContents(true);
    filling_ = false;
    if (!f || f->edits == 0)
        updateChecks();  // a flight as planned is checked at once, its edits at most every checksMs_
    else
        scheduleChecks();
    updateAvailability();
}

void FlightPanel::scheduleChecks() {
    if (!checksClock_.isValid() || checksClock_.elapsed() >= checksMs_) return updateChecks();
    if (!checksTimer_.isActive()) checksTimer_.start(int(checksMs_ - checksClock_.elapsed()));
}

void FlightPanel::updateChecks() {
    checksTimer_.stop();
    checksClock_.start();
    if (!doc_->flight()) return checks_->clear();
    const Preflight p = geo_->flightChecks(options());
    QString html = QString("<b>Pre-flight checks: %1</b><br>").arg(p.passed() ? "passed" : QString("%1 FAILED").arg(p.failures()));
    for (const QString& line : GeoActions::checksText(p).split('\n', Qt::SkipEmptyParts))
        html += (line.contains("FAILED") ? "<span style='color:#b00000'>" + line.toHtmlEscaped() + "</span>" : line.toHtmlEscaped()) + "<br>";
    checks_->setText(html);
}

void FlightPanel::updateAvailability() {
    const QString why = geo_->flightRefusal();
    const bool has = doc_->flight().has_value();
    planButton_->setEnabled(!planning_ && why.isEmpty());
    planButton_->setToolTip(why.isEmpty() ? "Fly one simulated episode of the planner and put its waypoints on the map" : why);
    if (!has) summary_->setText(why.isEmpty() ? "No flight planned: choose a planner and plan one to see it on the map before export." : why);
    insert_->setEnabled(has);
    delete_->setEnabled(has && scene_->selectedWaypoint() >= 1);
    discard_->setEnabled(has);
    export_->setEnabled(has && why.isEmpty());
}

void FlightPanel::cellEdited(int row, int column) {
    if (filling_ || (column != kAltitude && column != kSpeed)) return;
    auto f = doc_->flight();
    if (!f || row >= int(f->path.size())) return;
    bool ok = false;
    const double v = table_->item(row, column)->data(Qt::EditRole).toDouble(&ok);
    if (!ok || !std::isfinite(v)) return refresh();
    const double alt = column == kAltitude ? v : waypointAltitude(*f, size_t(row), std::nan(""));
    const double speed = column == kSpeed ? v : legSpeed(*f, size_t(row), std::nan(""));
    if (!setWaypointLeg(*f, size_t(row), alt, speed)) return refresh();
    const QString what = column == kAltitude ? "altitude" : "speed";
    doc_->applyFlight(row == 0 ? "Set the take-off's " + what : QString("Set waypoint %1's %2").arg(row).arg(what), f);
}

}  // namespace seeker::ui
