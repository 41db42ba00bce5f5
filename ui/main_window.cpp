#include "main_window.h"
#include "run_time.h"

#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDir>
#include <QVBoxLayout>
#include <QTextBrowser>
#include <QFile>
#include <QDialog>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoView>

#include <algorithm>

#include <nlohmann/json.hpp>
#include <signal.h>
#include <unistd.h>

#include "agent/session.h"
#include "core/file_io.h"
#include "core/install_paths.h"
#include "json/json_reader.h"
#include "editor/generator_dialog.h"
#include "editor/map_scene.h"
#include "editor/flight_panel.h"
#include "editor/geo_actions.h"
#include "editor/map_view.h"
#include "editor/property_panel.h"
#include "editor/scenario_document.h"
#include "library/library_panel.h"
#include "training/training_panel.h"
#include "compare/benchmark_view.h"
#include "generalist_setting.h"
#include "guide_browser.h"
#include "compare/compare_view.h"
#include "report/report.h"
#include "scenario/describe.h"
#include "scenario_io/scenario_io.h"
#include "seeker_version.h"
#include "store/store.h"
#include "world/world.h"

namespace seeker::ui {

namespace {
constexpr int kMaxRecent = 8;
}

MainWindow::MainWindow(const MainWindowOptions& opt, QWidget* parent) : QMainWindow(parent), opt_(opt) {
    setObjectName("MainWindow");
    doc_ = new ScenarioDocument(this);
    scene_ = new MapScene(doc_, this);
    view_ = new MapView(scene_);
    setCentralWidget(view_);
    props_ = new PropertyPanel(doc_, scene_);
    library_ = new LibraryPanel(doc_);
    const QString dbPath = opt.databasePath.isEmpty() ? QString::fromStdString(Store::defaultPath()) : opt.databasePath;
    training_ = new TrainingPanel(doc_, dbPath);
    connect(training_, &TrainingPanel::trailChanged, scene_, &MapScene::setTrail);
    compare_ = new CompareView(doc_, dbPath);
    benchmark_ = new BenchmarkView(doc_, dbPath);
    connect(training_, &TrainingPanel::policyChosen, compare_, &CompareView::setPolicyFile);
    connect(training_, &TrainingPanel::policyTrained, compare_, &CompareView::offerPolicy);
    geo_ = new GeoActions(this, doc_, scene_, view_);
    connect(geo_, &GeoActions::status, this, [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    flight_ = new FlightPanel(doc_, scene_, geo_);
    connect(flight_, &FlightPanel::status, this, [this](const QString& m) { statusBar()->showMessage(m, 8000); });
    buildDocks();
    buildActions();
    cursorLabel_ = new QLabel;
    validityLabel_ = new QLabel;
    statusBar()->addPermanentWidget(validityLabel_);
    statusBar()->addPermanentWidget(cursorLabel_);
    connect(view_, &MapView::cursorMoved, this, [this](const QPointF& p) { cursorLabel_->setText(geo_->cursorText(p)); });
    connect(view_, &MapView::fileDropped, this, [this](const QString& path) {
        if (maybeSave()) openFile(path);
    });
    connect(scene_, &MapScene::statusMessage, this, [this](const QString& m) { statusBar()->showMessage(m, 6000); });
    doc_->setReplaceGuard([this] { return maybeSave(); });
    connect(doc_, &ScenarioDocument::changed, this, &MainWindow::updateValidation);
    connect(doc_, &ScenarioDocument::modifiedChanged, this, &MainWindow::updateTitle);
    connect(doc_, &ScenarioDocument::filePathChanged, this, &MainWindow::updateTitle);
    QString err;
    if (!library_->openDatabase(dbPath, err)) statusBar()->showMessage("Scenario library unavailable: " + err, 10000);
    QStringList refused;
    if (const int n = library_->addShippedScenariosIfFresh(refused); n > 0)
        statusBar()->showMessage(QString("Welcome: the library holds the %1 shipped scenarios; double-click one to open it.").arg(n), 12000);
    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    if (!settings.contains("window/state")) {
        // First start: fit the screen (a laptop's too), then give the docks their share once the
        // window is laid out; before that, resizeDocks can leave the map a sliver.
        // a laptop's screen is used whole, a large one up to 1600 x 1000
        const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1500, 950);
        if (avail.width() <= 1440)
            resize(avail.size());
        else
            resize(std::min(1600, avail.width() * 9 / 10), std::min(1000, avail.height() * 9 / 10));
        QTimer::singleShot(0, this, &MainWindow::applyDefaultLayout);
    }
    updateTitle();
    updateValidation();
    autosave_.setInterval(opt.autosaveSeconds * 1000);
    connect(&autosave_, &QTimer::timeout, this, &MainWindow::autosaveNow);
    autosave_.start();
    if (opt.offerRecovery) QTimer::singleShot(0, this, &MainWindow::offerRecovery);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
    auto dock = [&](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    auto* propDock = dock("Properties", "dock.properties", props_, Qt::RightDockWidgetArea);
    auto* history = dock("History", "dock.history", new QUndoView(doc_->undoStack()), Qt::RightDockWidgetArea);
    tabifyDockWidget(propDock, history);
    problems_ = new QListWidget;
    problems_->setObjectName("problems");
    dock("Validation", "dock.validation", problems_, Qt::BottomDockWidgetArea);
    dock("Scenario library", "dock.library", library_, Qt::LeftDockWidgetArea);
    // The tall panels scroll inside their docks: the bottom area's height must not be the tallest
    // tab's minimum, or on a laptop screen the map shrinks to a sliver.
    auto scrolling = [](QWidget* w) {
        auto* area = new QScrollArea;
        area->setWidget(w);
        area->setWidgetResizable(true);
        area->setFrameShape(QFrame::NoFrame);
        return area;
    };
    // A tab resized while hidden keeps its panel at the old size until told again: re-fit the
    // panel to the visible height each time its tab comes up.
    auto refitOnShow = [](QDockWidget* d) {
        auto* area = qobject_cast<QScrollArea*>(d->widget());
        connect(d, &QDockWidget::visibilityChanged, area, [area](bool visible) {
            if (visible) QTimer::singleShot(0, area, [area] { area->setWidgetResizable(true); });
        });
    };
    auto* flightDock = dock("Flight", "dock.flight", scrolling(flight_), Qt::RightDockWidgetArea);
    refitOnShow(flightDock);
    tabifyDockWidget(history, flightDock);
    propDock->raise();
    auto* trainDock = dock("Training", "dock.training", scrolling(training_), Qt::BottomDockWidgetArea);
    refitOnShow(trainDock);
    tabifyDockWidget(findChild<QDockWidget*>("dock.validation"), trainDock);
    auto* compareDock = dock("Comparison", "dock.comparison", scrolling(compare_), Qt::BottomDockWidgetArea);
    refitOnShow(compareDock);
    tabifyDockWidget(trainDock, compareDock);
    auto* plannersDock = dock("Planners", "dock.planners", scrolling(benchmark_), Qt::BottomDockWidgetArea);
    refitOnShow(plannersDock);
    tabifyDockWidget(compareDock, plannersDock);
    findChild<QDockWidget*>("dock.validation")->raise();
    connect(problems_, &QListWidget::itemActivated, this, [this](QListWidgetItem* it) {
        // Select what the problem is about.
        const std::string path = it->data(Qt::UserRole).toString().toStdString();
        if (path.rfind("obstacles[", 0) == 0)
            scene_->setSelection({{Part::Obstacle, std::atoi(path.c_str() + 10)}});
        else if (path.rfind("start_zone", 0) == 0)
            scene_->setSelection({{Part::StartZone, -1}});
        else if (path.rfind("uavs[", 0) == 0) {
            const int k = std::atoi(path.c_str() + 5);
            doc_->setActiveUav(k);
            scene_->setSelection({{Part::Uav, k == 0 ? -1 : k}});
        } else if (path.rfind("uav", 0) == 0)
            scene_->setSelection({{Part::Uav, -1}});
        else if (path.rfind("goal", 0) == 0)
            scene_->setSelection({{Part::Goal, -1}});
    });
}

namespace {
// A menu entry with a shortcut, connected to fn.
template <class Fn> QAction* addEntry(QMenu* m, QObject* owner, const QString& text, const QKeySequence& key, Fn fn) {
    QAction* a = m->addAction(text);
    a->setShortcut(key);
    QObject::connect(a, &QAction::triggered, owner, fn);
    return a;
}
}  // namespace

void MainWindow::buildActions() {
    buildFileMenu();
    QAction* snap = buildEditAndViewMenus();
    buildToolsMenu(snap);
    buildHelpMenu();
    // View > Panels: every dock and tool bar, so a closed one comes back from a visible menu.
    QMenu* panels = viewMenu_->addMenu("&Panels");
    panels->setObjectName("menu.panels");
    for (QDockWidget* d : findChildren<QDockWidget*>()) panels->addAction(d->toggleViewAction());
    for (QToolBar* t : findChildren<QToolBar*>()) panels->addAction(t->toggleViewAction());
    addEntry(viewMenu_, this, "&Reset layout", QKeySequence(), [this] { applyDefaultLayout(); });
}

bool MainWindow::openExample(const QString& path) {
    // An example opens as a new, untitled document: saving asks where, the shipped file stays.
    auto r = loadScenarioFile(path.toStdString());
    if (!r.ok()) {
        QMessageBox::critical(this, "Cannot open the example", QString::fromStdString(r.errors.front().message));
        return false;
    }
    doc_->reset(*r.value, {});
    statusBar()->showMessage("Opened the example " + QFileInfo(path).completeBaseName() + "; Save as keeps your changes in a file of your own.",
                             8000);
    QTimer::singleShot(0, view_, &MapView::fitWorld);
    return true;
}

void MainWindow::openStartingMission() {
    if (doc_->isModified() || !doc_->filePath().isEmpty()) return;  // recovered work, or a file already open
    for (const QString& p : QSettings().value("recent").toStringList())
        if (QFileInfo(p).isFile() && openFile(p, false)) {
            statusBar()->showMessage("Opened the last mission, " + QFileInfo(p).fileName() + ".", 8000);
            return;
        }
    openExample(QString::fromStdString(shippedDirectory(ShippedData::Scenarios)) + "/search1.json");
}

QString MainWindow::runLabel(const RunRecord& r) {
    const QString kind = QString::fromStdString(runKindInWords(r.kind));
    const QString when = runTimeText(r.startedAt);
    QString name = r.label.empty() ? kind : QString::fromStdString(r.label);
    // Who flew against whom: a comparison's policy and planner, a benchmark's planners.
    const auto cfg = nlohmann::json::parse(r.config, nullptr, false);
    if (cfg.is_object()) {
        const std::string policy = jsonStringField(cfg, "policy"), planner = jsonStringField(cfg, "planner");
        if (r.is(RunKind::Compare) && !planner.empty())
            name += QString(" (%1 against %2)")
                        .arg(policy.empty() ? QString("a policy") : QFileInfo(QString::fromStdString(policy)).fileName(),
                             QString::fromStdString(planner));
        else if (r.is(RunKind::Benchmark) && cfg.contains("planners") && cfg["planners"].is_array()) {
            QStringList names;
            for (const auto& p : cfg["planners"])
                if (p.is_string()) names << QString::fromStdString(p.get<std::string>());
            if (!names.isEmpty()) name += " (" + names.join(", ") + ")";
        }
    }
    return QString("%1 of %2, %3 (%4, run %5)").arg(name, QString::fromStdString(r.scenarioName), when, QString::fromStdString(r.status)).arg(r.id);
}

void MainWindow::applyDefaultLayout() {
    // The map in the middle, properties and library at the sides, the bottom panels tall enough
    // for Start, the charts and the replay controls (about 40 % of the window).
    for (QDockWidget* d : findChildren<QDockWidget*>()) d->show();
    // On a small screen (1024 x 600) the panels give up some of their share: the map keeps half
    // the width and more than half the height; they scroll.
    const bool small = width() < 1200 || height() < 700;
    resizeDocks({findChild<QDockWidget*>("dock.properties"), findChild<QDockWidget*>("dock.library")},
                {std::clamp(width() * 3 / 10, small ? 325 : 380, 460), std::clamp(width() / 8, small ? 130 : 150, 240)}, Qt::Horizontal);
    resizeDocks({findChild<QDockWidget*>("dock.training")}, {small ? std::max(220, height() * 36 / 100) : std::max(290, height() * 40 / 100)},
                Qt::Vertical);
    findChild<QDockWidget*>("dock.training")->raise();  // the problems count stays in the status bar
    QTimer::singleShot(0, view_, &MapView::fitWorld);   // the map's final size is known now
}

void MainWindow::showUserGuide() {
    const QDir docs(QString::fromStdString(shippedDirectory(ShippedData::Docs)));
    QFile f(docs.filePath("user-guide.md"));
    if (!f.open(QIODevice::ReadOnly)) {
        QMessageBox::warning(this, "User guide", "The user guide is not installed (looked for " + f.fileName() + ").");
        return;
    }
    auto* dlg = new QDialog(this);
    dlg->setAttribute(Qt::WA_DeleteOnClose);
    dlg->setObjectName("dialog.userGuide");
    dlg->setWindowTitle("Seeker user guide");
    auto* text = new GuideBrowser(dlg);
    text->setOpenExternalLinks(true);
    text->setSearchPaths({docs.absolutePath()});
    text->setMarkdown(QString::fromUtf8(f.readAll()));
    auto* layout = new QVBoxLayout(dlg);
    layout->addWidget(text);
    dlg->resize(std::min(900, width() * 9 / 10), std::min(800, height() * 9 / 10));
    dlg->show();
}

void MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu("&File");
    auto act = [&](QMenu* m, const QString& text, const QKeySequence& key, auto fn) { return addEntry(m, this, text, key, fn); };
    act(file, "&New", QKeySequence::New, [this] {
        if (maybeSave()) doc_->reset(Scenario{}, {});
    });
    act(file, "&Open...", QKeySequence::Open, [this] {
        if (!maybeSave()) return;
        const QString p = QFileDialog::getOpenFileName(this, "Open scenario", {}, "Seeker scenarios (*.json);;All files (*)");
        if (!p.isEmpty()) openFile(p);
    });
    QMenu* examples = file->addMenu("Open e&xample");
    examples->setObjectName("menu.examples");
    for (const QString& path : LibraryPanel::shippedScenarioFiles()) {
        QAction* a = examples->addAction(QFileInfo(path).completeBaseName());
        connect(a, &QAction::triggered, this, [this, path] {
            if (maybeSave()) openExample(path);
        });
    }
    examples->setEnabled(!examples->isEmpty());
    recentMenu_ = file->addMenu("Open &recent");
    rebuildRecentMenu();
    act(file, "&Save", QKeySequence::Save, [this] { save(); });
    act(file, "Save &as...", QKeySequence::SaveAs, [this] { saveAs(); });
    file->addSeparator();
    act(file, "&Export report...", QKeySequence("Ctrl+E"), [this] { exportReport(); });
    file->addSeparator();
    geo_->addFileActions(file);
    act(file, "&Plan flight...", QKeySequence(), [this] {
        auto* d = findChild<QDockWidget*>("dock.flight");
        d->show();
        d->raise();
    });
    act(file, "Export &flight plan...", QKeySequence(), [this] { flight_->exportPlan(); });
    file->addSeparator();
    act(file, "&Quit", QKeySequence::Quit, [this] { close(); });
}

void MainWindow::exportReport() {
    // The runs by name, scenario and date, the newest first.
    std::vector<RunRecord> runs;
    if (library_->store()) runs = library_->store()->runs();
    // A generalist's training has no mission to report (the report refuses it, saying why).
    runs.erase(std::remove_if(runs.begin(), runs.end(), [](const RunRecord& r) { return r.is(RunKind::TrainGeneralist); }), runs.end());
    if (runs.empty()) {
        QMessageBox::information(this, "Export report", "There is no run in the database yet: train or compare first.");
        return;
    }
    QStringList items;
    for (auto it = runs.rbegin(); it != runs.rend(); ++it) items << runLabel(*it);
    bool ok = false;
    const QString chosen = QInputDialog::getItem(this, "Export report", "Run to report:", items, 0, false, &ok);
    if (!ok) return;
    const RunRecord& run = runs[size_t(runs.size() - 1 - size_t(items.indexOf(chosen)))];
    const QString path =
        QFileDialog::getSaveFileName(this, "Export report", QString("seeker-%1-run-%2.pdf").arg(QString::fromStdString(run.scenarioName)).arg(run.id),
                                     "PDF (*.pdf);;HTML (*.html);;CSV of the tables (*.csv)");
    if (path.isEmpty()) return;
    QString err;
    if (!writeReport(QString::fromStdString(library_->store()->path()), run.id, path, err))
        QMessageBox::critical(this, "Report not written", err);
    else
        statusBar()->showMessage("Wrote " + path, 6000);
}

QAction* MainWindow::buildEditAndViewMenus() {
    auto act = [&](QMenu* m, const QString& text, const QKeySequence& key, auto fn) { return addEntry(m, this, text, key, fn); };
    QMenu* edit = menuBar()->addMenu("&Edit");
    QAction* undo = doc_->undoStack()->createUndoAction(this, "&Undo");
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = doc_->undoStack()->createRedoAction(this, "&Redo");
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    act(edit, "Undo library change", QKeySequence(), [this] { library_->undoStack()->undo(); });
    edit->addSeparator();
    act(edit, "&Copy", QKeySequence::Copy, [this] {
        const QString t = scene_->copySelection();
        if (!t.isEmpty()) QApplication::clipboard()->setText(t);
    });
    act(edit, "&Paste", QKeySequence::Paste, [this] {
        QString err;
        if (!scene_->paste(QApplication::clipboard()->text(), err)) statusBar()->showMessage("Nothing to paste: " + err, 6000);
    });
    act(edit, "&Duplicate", QKeySequence("Ctrl+D"), [this] { scene_->duplicateSelection(); });
    act(edit, "De&lete", QKeySequence::Delete, [this] { scene_->deleteSelection(); });
    act(edit, "Select &all", QKeySequence::SelectAll, [this] { scene_->selectAll(); });

    QMenu* viewMenu = menuBar()->addMenu("&View");
    act(viewMenu, "&Fit to world", QKeySequence("F"), [this] { view_->fitWorld(); });
    act(viewMenu, "Zoom &in", QKeySequence::ZoomIn, [this] { view_->zoomBy(1.25); });
    act(viewMenu, "Zoom &out", QKeySequence::ZoomOut, [this] { view_->zoomBy(0.8); });
    viewMenu->addSeparator();
    QSettings settings;
    auto toggle = [&](const QString& text, const QString& key, bool def, const QKeySequence& ks, auto fn) {
        QAction* a = viewMenu->addAction(text);
        a->setCheckable(true);
        a->setShortcut(ks);
        a->setChecked(settings.value(key, def).toBool());
        fn(a->isChecked());
        connect(a, &QAction::toggled, this, [key, fn](bool on) {
            QSettings().setValue(key, on);
            fn(on);
        });
        return a;
    };
    toggle("Field of &observation", "view/fo", true, QKeySequence("Ctrl+1"), [this](bool on) { scene_->setShowFieldOfObservation(on); });
    toggle("Detection &confidence map", "view/confidence", false, QKeySequence("Ctrl+2"), [this](bool on) { scene_->setShowConfidenceMap(on); });
    toggle("Target &routes", "view/routes", true, QKeySequence("Ctrl+3"), [this](bool on) { scene_->setShowRoutes(on); });
    toggle("Planned &flight", "view/flight", true, QKeySequence("Ctrl+4"), [this](bool on) { scene_->setShowFlight(on); });
    QAction* snap = toggle("&Snap to grid", "view/snap", true, QKeySequence("Ctrl+G"), [this](bool on) {
        scene_->setSnap(on);
        scene_->update();
    });
    scene_->setGridSize(settings.value("view/grid", 0.5).toDouble());
    act(viewMenu, "&Grid size...", QKeySequence(), [this] {
        bool ok = false;
        const double g = QInputDialog::getDouble(this, "Grid size", "Grid size (world units):", scene_->gridSize(), 0.05, 10, 2, &ok);
        if (ok) {
            scene_->setGridSize(g);
            QSettings().setValue("view/grid", g);
        }
    });
    geo_->addViewActions(viewMenu);
    act(viewMenu, "Preview &seed...", QKeySequence(), [this] {
        bool ok = false;
        const int s = QInputDialog::getInt(this, "Route preview", "Episode seed whose target routes are drawn:", int(doc_->previewSeed()), 0,
                                           2000000000, 1, &ok);
        if (ok) doc_->setPreviewSeed(uint64_t(s));
    });

    viewMenu->addSeparator();
    viewMenu_ = viewMenu;
    return snap;
}

void MainWindow::buildToolsMenu(QAction* snap) {
    auto act = [&](QMenu* m, const QString& text, const QKeySequence& key, auto fn) { return addEntry(m, this, text, key, fn); };
    QMenu* toolsMenu = menuBar()->addMenu("&Tools");
    QToolBar* bar = addToolBar("Tools");
    bar->setObjectName("toolbar.tools");
    tools_ = new QActionGroup(this);
    struct ToolDef {
        const char* text;
        const char* key;
        Tool tool;
        const char* tip;
    };
    const ToolDef defs[] = {
        {"Select", "V", Tool::Select, "Select, move (drag, arrow keys), resize and rotate (handles)"},
        {"Circle", "C", Tool::Circle, "Drag from the centre out to the radius"},
        {"Rectangle", "R", Tool::Rect, "Drag from corner to corner"},
        {"Polygon", "P", Tool::Polygon, "Click the corners, double-click to close (any shape that does not cross itself)"},
        {"Start zone", "Z", Tool::StartZone, "Drag the box where the targets may start (the prior area as a rectangle)"},
        {"Prior area", "A", Tool::PriorPolygon, "Click the corners of the area where the targets may start, double-click to close"},
        {"Goal area", "O", Tool::Goal, "Click the centre of the targets' end points, drag out to 3 sigma"},
        {"Goal polygon", "Shift+O", Tool::GoalPolygon, "Click the corners of the area the targets head for, double-click to close"},
        {"UAV start", "U", Tool::Uav, "Click where the UAV starts"},
        {"UAV start area", "Shift+U", Tool::UavArea, "Click the corners of the area the UAV starts anywhere in, double-click to close"}};
    for (const auto& d : defs) {
        QAction* a = toolsMenu->addAction(d.text);
        a->setCheckable(true);
        a->setShortcut(QKeySequence(d.key));
        a->setToolTip(QString("%1 (%2): %3").arg(d.text, d.key, d.tip));
        a->setObjectName(QString("tool.") + d.text);
        tools_->addAction(a);
        bar->addAction(a);
        const Tool t = d.tool;
        connect(a, &QAction::triggered, this, [this, t] {
            scene_->setTool(t);
            view_->setDragMode(t == Tool::Select ? QGraphicsView::RubberBandDrag : QGraphicsView::NoDrag);
        });
        if (d.tool == Tool::Select) a->setChecked(true);
    }
    bar->addSeparator();
    QAction* measure = geo_->addToolActions(toolsMenu);
    tools_->addAction(measure);  // one tool at a time: measuring or editing
    bar->addAction(measure);
    bar->addAction(snap);
    toolsMenu->addSeparator();
    QAction* gen = act(toolsMenu, "&Generate clutter...", QKeySequence("Ctrl+Shift+G"), [this] {
        GeneratorDialog dlg(doc_->scenario(), this);
        if (dlg.exec() == QDialog::Accepted && dlg.result()) {
            Scenario s = doc_->scenario();
            s.obstacles = dlg.result()->obstacles;
            doc_->apply("Generate clutter", s);
        }
    });
    bar->addAction(gen);
    toolsMenu->addSeparator();
    buildGeneralistEntries(toolsMenu);
}

// Which generalist file the learned planners fly (as the CLI's --generalist FILE): the shipped one,
// or one the user chose; said in the menu, the Flight panel's tooltips and the status bar.
void MainWindow::buildGeneralistEntries(QMenu* menu) {
    QAction* choose = menu->addAction("Generalist &file for the learned planners...");
    choose->setObjectName("tools.generalistFile");
    QAction* shipped = menu->addAction("Learned planners fly the &shipped generalist");
    shipped->setObjectName("tools.shippedGeneralist");
    auto said = [this, choose, shipped] {
        const bool own = !generalistFileSetting().isEmpty();
        choose->setToolTip("generalist and generalist-lookahead fly " + generalistLabel() + (own ? " (" + generalistFileSetting() + ")" : QString()));
        shipped->setEnabled(own);
        if (flight_) flight_->learnedFileChanged();
    };
    // A generalist just trained, taken from the Comparison dock's offer.
    connect(compare_, &CompareView::learnedFileChosen, this, [this, said] {
        said();
        statusBar()->showMessage("generalist and generalist-lookahead now fly " + generalistLabel(), 8000);
    });
    connect(choose, &QAction::triggered, this, [this, said] {
        const QString f = QFileDialog::getOpenFileName(this, "The generalist file the learned planners fly", generalistFileSetting(),
                                                       "Generalist files (*.policy *.gckpt);;All files (*)");
        if (f.isEmpty()) return;
        QString why;
        if (!chooseGeneralistFile(f, why))
            return void(QMessageBox::warning(
                this, "Not a generalist file",
                QFileInfo(f).fileName() + " cannot be flown by the learned planners:\n\n" + why + "\n\nThey still fly " + generalistLabel() + "."));
        said();
        statusBar()->showMessage("generalist and generalist-lookahead now fly " + generalistLabel(), 8000);
    });
    connect(shipped, &QAction::triggered, this, [this, said] {
        useShippedGeneralist();
        said();
        statusBar()->showMessage("generalist and generalist-lookahead fly the shipped generalist again", 8000);
    });
    said();
}

void MainWindow::buildHelpMenu() {
    auto act = [&](QMenu* m, const QString& text, const QKeySequence& key, auto fn) { return addEntry(m, this, text, key, fn); };
    QMenu* help = menuBar()->addMenu("&Help");
    act(help, "&User guide", QKeySequence::HelpContents, [this] { showUserGuide(); });
    act(help, "&About Seeker", QKeySequence(), [this] {
        QMessageBox::about(this, "About Seeker",
                           QString("<h3>Seeker %1</h3><p>UAV multi-target search planner: DDPG against a Dijkstra benchmark with "
                                   "perfect knowledge.</p><p>Qt %2<br>LibTorch %3<br>Box2D %4<br>SQLite %5</p>")
                               .arg(SEEKER_VERSION, qVersion(), QString::fromStdString(torchVersion()), QString::fromStdString(box2dVersion()),
                                    QString::fromStdString(Store::sqliteVersion())));
    });
}

void MainWindow::updateTitle() {
    setWindowTitle(doc_->displayName() + "[*] \u2014 Seeker");
    setWindowModified(doc_->isModified());
}

void MainWindow::updateValidation() {
    problems_->clear();
    for (const auto& d : doc_->problems()) {
        auto* it = new QListWidgetItem(QString::fromStdString(operatorMessage(doc_->scenario(), d)));
        it->setToolTip(QString::fromStdString(d.path));  // the field, for those who edit the file
        it->setData(Qt::UserRole, QString::fromStdString(d.path));
        it->setForeground(QColor(180, 30, 30));
        problems_->addItem(it);
    }
    if (doc_->problems().empty()) {
        problems_->addItem("The scenario is valid.");
        validityLabel_->setText("valid");
        validityLabel_->setStyleSheet("color: #2a7d2a;");
    } else {
        validityLabel_->setText(QString("%1 problem%2").arg(doc_->problems().size()).arg(doc_->problems().size() == 1 ? "" : "s"));
        validityLabel_->setStyleSheet("color: #b41e1e; font-weight: bold;");
    }
}

bool MainWindow::openFile(const QString& path, bool showErrors) {
    QString err;
    if (!doc_->open(path, err)) {
        if (showErrors) QMessageBox::critical(this, "Cannot open " + QFileInfo(path).fileName(), err);
        statusBar()->showMessage("Not opened: " + err.section('\n', 0, 0), 10000);
        return false;
    }
    addRecent(path);
    view_->fitWorld();
    statusBar()->showMessage("Opened " + path, 4000);
    return true;
}

bool MainWindow::save() {
    if (doc_->filePath().isEmpty()) return saveAs();
    QString err;
    if (!doc_->save(err)) {
        QMessageBox::critical(this, "Not saved", err + "\n\nThe file on disk is unchanged.");
        return false;
    }
    addRecent(doc_->filePath());
    removeAutosave();
    return true;
}

bool MainWindow::saveAs() {
    const QString p = QFileDialog::getSaveFileName(
        this, "Save scenario", doc_->filePath().isEmpty() ? doc_->displayName() + ".json" : doc_->filePath(), "Seeker scenarios (*.json)");
    if (p.isEmpty()) return false;
    QString err;
    if (!doc_->saveAs(p, err)) {
        QMessageBox::critical(this, "Not saved", err + "\n\nThe file on disk is unchanged.");
        return false;
    }
    addRecent(p);
    removeAutosave();
    return true;
}

bool MainWindow::maybeSave() {
    if (!doc_->isModified()) return true;
    const auto r = QMessageBox::warning(this, "Unsaved changes", doc_->displayName() + " has unsaved changes. Save them?",
                                        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (r == QMessageBox::Save) return save();
    return r == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    // A training run stops cleanly: checkpoint written, run row finished.
    training_->shutdown();
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    removeAutosave();
    e->accept();
}

void MainWindow::addRecent(const QString& path) {
    QSettings settings;
    QStringList r = settings.value("recent").toStringList();
    r.removeAll(path);
    r.prepend(QFileInfo(path).absoluteFilePath());
    while (r.size() > kMaxRecent) r.removeLast();
    settings.setValue("recent", r);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList r = QSettings().value("recent").toStringList();
    for (const QString& p : r)
        recentMenu_->addAction(QFileInfo(p).fileName() + "  (" + QFileInfo(p).path() + ")", this, [this, p] {
            if (maybeSave()) openFile(p);
        });
    recentMenu_->setEnabled(!r.isEmpty());
}

QString MainWindow::autosaveDirectory() { return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/autosave"; }

QString MainWindow::autosavePath() const { return autosaveDirectory() + QString("/autosave-%1.json").arg(::getpid()); }

bool MainWindow::autosaveNow() {
    if (!doc_->isModified()) return true;
    QDir().mkpath(autosaveDirectory());
    // The side file holds the scenario; the .origin beside it names the file it came from.
    if (Status st = writeFileAtomic(autosavePath().toStdString(), scenarioToText(doc_->scenario())); !st) {
        statusBar()->showMessage("Autosave failed: " + QString::fromStdString(st.error), 8000);
        return false;
    }
    if (Status st = writeFileAtomic((autosavePath() + ".origin").toStdString(), doc_->filePath().toStdString()); !st) {
        statusBar()->showMessage("Autosave failed: " + QString::fromStdString(st.error), 8000);
        return false;
    }
    return true;
}

void MainWindow::removeAutosave() {
    QFile::remove(autosavePath());
    QFile::remove(autosavePath() + ".origin");
}

QList<QPair<QString, QString>> MainWindow::orphanedAutosaves() {
    QList<QPair<QString, QString>> out;
    const QDir dir(autosaveDirectory());
    for (const QFileInfo& f : dir.entryInfoList({"autosave-*.json"}, QDir::Files)) {
        const qint64 pid = f.completeBaseName().section('-', 1).toLongLong();
        if (pid > 0 && (::kill(pid_t(pid), 0) == 0) && pid != ::getpid()) continue;  // its Seeker still runs
        if (pid == ::getpid()) continue;
        QFile origin(f.absoluteFilePath() + ".origin");
        QString originalPath;
        if (origin.open(QIODevice::ReadOnly)) originalPath = QString::fromUtf8(origin.readAll());
        out << qMakePair(f.absoluteFilePath(), originalPath);
    }
    return out;
}

bool MainWindow::recover(const QString& autosaveFile, const QString& originalPath) {
    // Work in progress comes back as it was, finished or not.
    auto r = loadScenarioFile(autosaveFile.toStdString(), ScenarioChecks::Draft);
    if (!r.ok()) return false;
    doc_->reset(*r.value, originalPath, /*modified=*/true);
    QFile::remove(autosaveFile);
    QFile::remove(autosaveFile + ".origin");
    autosaveNow();  // now under this process's name
    return true;
}

void MainWindow::offerRecovery() {
    for (const auto& [file, original] : orphanedAutosaves()) {
        const QString what = original.isEmpty() ? "an unsaved scenario" : QFileInfo(original).fileName();
        const auto answer = QMessageBox::question(this, "Recover unsaved work",
                                                  "Seeker did not close properly last time. Recover the unsaved changes of " + what + "?",
                                                  QMessageBox::Yes | QMessageBox::Discard);
        if (answer == QMessageBox::Yes && recover(file, original)) return;
        QFile::remove(file);
        QFile::remove(file + ".origin");
    }
}

}  // namespace seeker::ui
