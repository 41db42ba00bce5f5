// The desktop as an operator meets it (issue 15): the first start, the menus that bring things
// back, a layout with everything in sight at 1280 x 720, and charts that read like figures.
#include <QApplication>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QLineEdit>
#include <QToolButton>
#include <QDialog>
#include <QFileInfo>
#include <QListWidget>
#include <QTabWidget>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>

#include <algorithm>
#include <QDockWidget>
#include <QMenu>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QSplitter>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>

#include "compare/benchmark_view.h"
#include "editor/flight_panel.h"
#include "generalist_setting.h"
#include "compare/compare_view.h"
#include "core/install_paths.h"
#include "sensing/detection.h"
#include "editor/map_scene.h"
#include "editor/map_view.h"
#include "editor/scenario_document.h"
#include "library/library_panel.h"
#include "editor/geo_actions.h"
#include "main_window.h"
#include "replay/replay_pane.h"
#include "report/report.h"
#include "run_time.h"
#include "store/store.h"
#include "guide_browser.h"
#include "scenario_io/scenario_io.h"
#include "render/axis.h"
#include "training/chart_frame.h"
#include "training/train_metatypes.h"
#include "training/training_panel.h"

using namespace seeker;
using namespace seeker::ui;

namespace {

// The widget's whole rectangle is inside the window and not scrolled out of any scroll area.
QString outOfSight(QWidget* w, QWidget* window) {
    if (!w->isVisible()) return w->objectName() + " is hidden";
    const QRect inWindow(w->mapTo(window, QPoint(0, 0)), w->size());
    if (!window->rect().contains(inWindow))
        return QString("%1 at %2,%3 %4x%5 is outside the %6x%7 window")
            .arg(w->metaObject()->className())
            .arg(inWindow.x())
            .arg(inWindow.y())
            .arg(inWindow.width())
            .arg(inWindow.height())
            .arg(window->width())
            .arg(window->height());
    for (QWidget* p = w->parentWidget(); p; p = p->parentWidget())
        if (auto* area = qobject_cast<QScrollArea*>(p)) {
            const QRect inViewport(w->mapTo(area->viewport(), QPoint(0, 0)), w->size());
            if (!area->viewport()->rect().contains(inViewport))
                return QString("%1 is scrolled out of sight (%2,%3 %4x%5 in a %6x%7 view)")
                    .arg(w->metaObject()->className())
                    .arg(inViewport.x())
                    .arg(inViewport.y())
                    .arg(inViewport.width())
                    .arg(inViewport.height())
                    .arg(area->viewport()->width())
                    .arg(area->viewport()->height());
        }
    return {};
}

// The data rows of a test run at the two screen sizes the layout is checked at.
void bothScreenSizes() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1280x720") << QSize(1280, 720);
    QTest::newRow("1920x1080") << QSize(1920, 1080);
}

// The sizes the user guide shows: a laptop's 1024 x 600 too.
void threeScreenSizes() {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1024x600") << QSize(1024, 600);
    QTest::newRow("1280x720") << QSize(1280, 720);
    QTest::newRow("1920x1080") << QSize(1920, 1080);
}

bool readsAsPlainNumber(const QString& s) { return !s.contains('e') && !s.contains('E') && !s.isEmpty(); }

}  // namespace

class DesktopTest : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

    std::unique_ptr<MainWindow> window(const QString& db, QSize size) {
        MainWindowOptions opt;
        opt.databasePath = tmp_.filePath(db);
        opt.offerRecovery = false;
        auto w = std::make_unique<MainWindow>(opt);
        w->resize(size);
        w->show();
        if (!QTest::qWaitForWindowExposed(w.get())) return nullptr;
        w->applyDefaultLayout();
        QTest::qWait(50);
        return w;
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theFirstStartHasTheShippedScenarios() {
        auto w = window("fresh.db", QSize(1280, 720));
        QVERIFY(w);
        const QStringList shipped = LibraryPanel::shippedScenarioFiles();
        QVERIFY2(shipped.size() >= 8, qPrintable(QString::number(shipped.size())));
        QCOMPARE(w->library()->entryIds().size(), shipped.size());
        QStringList names;
        for (qint64 id : w->library()->entryIds()) names << w->library()->entryName(id);
        for (const char* n : {"env1", "env2", "env3", "env4", "search1", "search2", "search3", "search4"}) QVERIFY2(names.contains(n), n);
        // File > Open example lists them and opens one as an untitled document.
        auto* examples = w->findChild<QMenu*>("menu.examples");
        QVERIFY(examples);
        QCOMPARE(examples->actions().size(), shipped.size());
        for (QAction* a : examples->actions())
            if (a->text() == "search3") a->trigger();
        QCOMPARE(QString::fromStdString(w->document()->scenario().name), QString("search3"));
        QVERIFY(w->document()->filePath().isEmpty());
        // A database in use is not refilled: a second start with the entries deleted stays empty.
        QString err;
        for (qint64 id : w->library()->entryIds()) QVERIFY(w->library()->deleteEntry(id, err));
        w.reset();
        auto again = window("fresh.db", QSize(1280, 720));
        QVERIFY(again);
        QCOMPARE(again->library()->entryIds().size(), 0);
    }

    void closedPanelsComeBackFromViewPanels() {
        auto w = window("panels.db", QSize(1280, 720));
        QVERIFY(w);
        auto* panels = w->findChild<QMenu*>("menu.panels");
        QVERIFY(panels);
        const auto docks = w->findChildren<QDockWidget*>();
        QVERIFY(docks.size() >= 6);
        for (QDockWidget* d : docks) {
            d->close();
            QVERIFY(!d->isVisible());
            QAction* toggle = nullptr;
            for (QAction* a : panels->actions())
                if (a == d->toggleViewAction()) toggle = a;
            QVERIFY2(toggle, qPrintable(d->windowTitle()));
            toggle->trigger();
            QVERIFY2(d->isVisible(), qPrintable(d->windowTitle()));
        }
    }

    void everyPropertyFieldFitsTheDockOnAGeoMission_data() {
        QTest::addColumn<QSize>("size");
        QTest::newRow("1024x600") << QSize(1024, 600);
        QTest::newRow("1280x720") << QSize(1280, 720);
        QTest::newRow("1920x1080") << QSize(1920, 1080);
    }

    // Issue 29, item 9: at the default width no field, spin-box arrow or reset button of the
    // properties runs off the dock's right edge (geo-tempelhof's widened the panel past it).
    void everyPropertyFieldFitsTheDockOnAGeoMission() {
        QFETCH(QSize, size);
        auto w = window("props.db", size);
        QVERIFY(w);
        QVERIFY(w->openFile(QString(SEEKER_SCENARIO_DIR) + "/geo-tempelhof.json", false));
        w->scene()->setSelection({{Part::Obstacle, 2}});
        QTest::qWait(50);
        auto* dock = w->findChild<QDockWidget*>("dock.properties");
        QVERIFY(dock);
        int checked = 0;
        for (QWidget* c : dock->findChildren<QWidget*>()) {
            if (!c->isVisible() || !(qobject_cast<QAbstractSpinBox*>(c) || qobject_cast<QLineEdit*>(c) || qobject_cast<QToolButton*>(c))) continue;
            if (qobject_cast<QLineEdit*>(c) && qobject_cast<QAbstractSpinBox*>(c->parentWidget())) continue;  // a spin box's own editor
            for (QWidget* p = c->parentWidget(); p; p = p->parentWidget())
                if (auto* area = qobject_cast<QScrollArea*>(p)) {
                    const int right = c->mapTo(area->viewport(), QPoint(c->width(), 0)).x();
                    QVERIFY2(right <= area->viewport()->width(), qPrintable(QString("%1 '%2' ends at %3 in a %4 px wide dock")
                                                                                .arg(c->metaObject()->className(), c->objectName())
                                                                                .arg(right)
                                                                                .arg(area->viewport()->width())));
                    ++checked;
                    break;
                }
        }
        QVERIFY(checked > 20);
    }

    void theDefaultLayoutKeepsStartChartsAndReplayInSight_data() { bothScreenSizes(); }

    void theDefaultLayoutKeepsStartChartsAndReplayInSight() {
        QFETCH(QSize, size);
        auto w = window("layout.db", size);
        QVERIFY(w);
        w->findChild<QDockWidget*>("dock.training")->raise();
        QTest::qWait(50);
        QPushButton* start = nullptr;
        for (auto* b : w->training()->findChildren<QPushButton*>())
            if (b->text() == "Start") start = b;
        QVERIFY(start);
        QString why = outOfSight(start, w.get());
        QVERIFY2(why.isEmpty(), qPrintable(why));
        const auto charts = w->training()->findChildren<QChartView*>();
        QCOMPARE(charts.size(), 4);
        for (auto* c : charts) {
            why = outOfSight(c, w.get());
            QVERIFY2(why.isEmpty(), qPrintable(c->chart()->objectName() + ": " + why));
        }
        if (const QByteArray dir = qgetenv("SEEKER_SCREENSHOT_DIR"); !dir.isEmpty())
            QVERIFY(w->grab().save(QString::fromUtf8(dir) + QString("/first-start-%1.png").arg(size.width())));
        w->findChild<QDockWidget*>("dock.comparison")->raise();
        QTest::qWait(50);
        auto* timeline = w->comparison()->findChild<QSlider*>();
        QVERIFY(timeline);
        why = outOfSight(timeline, w.get());
        QVERIFY2(why.isEmpty(), qPrintable(why));
        for (auto* b : w->comparison()->findChildren<QPushButton*>())
            if (b->text() == "Play") {
                why = outOfSight(b, w.get());
                QVERIFY2(why.isEmpty(), qPrintable(why));
            }
        // The map is in sight too, and not a sliver.
        QVERIFY2(w->view()->height() >= size.height() / 3, qPrintable(QString::number(w->view()->height())));
    }

    void searchMissionAreasAreDrawnWithTheMouse_data() { threeScreenSizes(); }

    void searchMissionAreasAreDrawnWithTheMouse() {
        QFETCH(QSize, size);
        auto w = window(QString("areas-%1.db").arg(size.width()), size);
        QVERIFY(w);
        w->document()->reset(Scenario{}, {});
        w->view()->fitWorld();
        QApplication::processEvents();
        QWidget* vp = w->view()->viewport();
        auto at = [&](double x, double y) { return w->view()->mapFromScene(QPointF(x, y)); };
        auto polygon = [&](Tool t, const std::vector<QPointF>& pts) {
            w->scene()->setTool(t);
            for (const auto& p : pts) QTest::mouseClick(vp, Qt::LeftButton, {}, at(p.x(), p.y()));
            QTest::mouseDClick(vp, Qt::LeftButton, {}, at(pts.back().x(), pts.back().y()));
        };
        // A non-convex (L-shaped) prior area, a goal polygon and a UAV start area.
        const std::vector<QPointF> ell = {{10, 30}, {30, 30}, {30, 35}, {15, 35}, {15, 45}, {10, 45}};
        polygon(Tool::PriorPolygon, ell);
        const Scenario& s = w->document()->scenario();
        QVERIFY(!s.targets.prior.isRect());
        QCOMPARE(s.targets.prior.points.size(), ell.size());
        QVERIFY(s.targets.prior.contains(Vec2(12, 40)));
        QVERIFY(!s.targets.prior.contains(Vec2(25, 40)));  // the notch is outside
        polygon(Tool::GoalPolygon, {{40, 40}, {50, 40}, {50, 50}, {40, 50}});
        QVERIFY(w->document()->scenario().goal.isArea);
        QVERIFY(w->document()->scenario().goal.area.contains(Vec2(45, 45)));
        polygon(Tool::UavArea, {{20, 2}, {34, 2}, {34, 8}, {20, 8}});
        QVERIFY(w->document()->scenario().uav.startArea);
        QVERIFY(w->document()->scenario().uav.startArea->contains(w->document()->scenario().uav.start));
        if (const QByteArray dir = qgetenv("SEEKER_SCREENSHOT_DIR"); !dir.isEmpty()) {
            w->scene()->setTool(Tool::Polygon);  // an obstacle half drawn, as an operator sees it
            for (const auto& p : std::vector<QPointF>{{35, 15}, {45, 15}, {45, 25}, {40, 20}})
                QTest::mouseClick(vp, Qt::LeftButton, {}, at(p.x(), p.y()));
            QTest::qWait(50);
            QVERIFY(w->grab().save(QString::fromUtf8(dir) + QString("/search-mission-drawn-%1.png").arg(size.width())));
            QTest::keyClick(vp, Qt::Key_Escape);
        }
        // A polygon that crosses itself is refused, nothing changes.
        const Scenario before = w->document()->scenario();
        polygon(Tool::PriorPolygon, {{10, 10}, {20, 20}, {20, 10}, {10, 20}});
        QVERIFY(w->document()->scenario().targets.prior == before.targets.prior);
        // Each area is one undoable command.
        w->document()->undoStack()->undo();
        QVERIFY(!w->document()->scenario().uav.startArea);
        w->document()->undoStack()->undo();
        QVERIFY(!w->document()->scenario().goal.isArea);
        w->document()->undoStack()->undo();
        QVERIFY(w->document()->scenario().targets.prior.isRect());
        // An obstacle may be non-convex too.
        polygon(Tool::Polygon, ell);
        QCOMPARE(w->document()->scenario().obstacles.size(), size_t(1));
        w->document()->undoStack()->setClean();
    }

    // The shipped generalist is the comparison's default and flies a search mission beside
    // belief-greedy; the verdict names both and says whether the difference is beyond seed
    // noise; the replay shows the belief. With SEEKER_SCREENSHOT_DIR set, the window is saved.
    void theComparisonFliesTheShippedGeneralistWithAVerdict_data() { threeScreenSizes(); }

    void theComparisonFliesTheShippedGeneralistWithAVerdict() {
        QFETCH(QSize, size);
        auto w = window(QString("compare-%1.db").arg(size.width()), size);
        QVERIFY(w);
        QCOMPARE(w->comparison()->policyFile(), QString::fromStdString(shippedGeneralistPolicy()));
        QVERIFY(w->openExample(QString(SEEKER_SCENARIO_DIR) + "/search3.json"));
        w->comparison()->setPlanner("belief-greedy");
        QString err;
        QVERIFY2(w->comparison()->compare(w->comparison()->policyFile(), 1, 8, err, true), qPrintable(err));
        const QString v = w->comparison()->verdictText();
        QVERIFY2(v.contains("generalist") && v.contains("belief-greedy") && v.contains("seed noise"), qPrintable(v));
        // The belief frames are flown again off the GUI thread and arrive a moment later.
        QTRY_VERIFY_WITH_TIMEOUT(w->comparison()->pane(0)->hasBelief(), 10000);
        w->findChild<QDockWidget*>("dock.comparison")->raise();
        w->comparison()->setStep(6);
        QTest::qWait(100);
        // The readout in the operator's terms: the path flown, the visits, the nearest target
        // still to find and the visit distance; never the detector's raw confidence.
        const QString r = w->comparison()->readout(0);
        QVERIFY2(r.startsWith("step 6: flown ") && r.contains("visited ") && !r.contains("confidence"), qPrintable(r));
        const EvaluatedEpisode& e0 = w->comparison()->result()->ddpg.episodes[0];
        const bool allFoundBy6 = std::all_of(e0.outcome.visitedStep.begin(), e0.outcome.visitedStep.end(), [](int s) { return s >= 0 && s <= 6; });
        QVERIFY2(
            allFoundBy6 ||
                (r.contains("nearest target to find") &&
                 r.contains(QString("(a visit within %1)").arg(Detector(w->comparison()->result()->scenario.sensing).visitDistance(), 0, 'f', 1))),
            qPrintable(r));
        // The divider between the summary and the per-episode table moves (item 5: it did not).
        auto* tables = w->comparison()->findChild<QSplitter*>("compare.tables");
        QVERIFY(tables && tables->count() == 2);
        const int total = tables->sizes()[0] + tables->sizes()[1];
        tables->setSizes({total / 5, total - total / 5});
        QApplication::processEvents();
        QVERIFY2(tables->sizes()[1] > tables->sizes()[0], qPrintable(QString("%1 / %2").arg(tables->sizes()[0]).arg(tables->sizes()[1])));
        if (const QByteArray dir = qgetenv("SEEKER_SCREENSHOT_DIR"); !dir.isEmpty())
            QVERIFY(w->grab().save(QString::fromUtf8(dir) + QString("/comparison-search3-%1.png").arg(size.width())));
    }

    // Issue 29, item 5: the replays as large as the operator wants, in a window of their own that
    // follows the dock's episode and step (the dock's are as tall as a short dock).
    void theReplaysOpenLargeAndFollowTheDock() {
        auto w = window("compare-large.db", QSize(1280, 720));
        QVERIFY(w);
        QVERIFY(w->openExample(QString(SEEKER_SCENARIO_DIR) + "/search3.json"));
        w->comparison()->setPlanner("belief-greedy");
        QString err;
        QVERIFY2(w->comparison()->compare(w->comparison()->policyFile(), 1, 3, err, true), qPrintable(err));
        w->comparison()->openLargeReplays();
        QWidget* large = w->comparison()->largeReplays();
        QVERIFY(large && large->isVisible() && large->isWindow());
        QTest::qWait(50);
        for (int i : {0, 1}) {
            QVERIFY(w->comparison()->largePane(i)->hasEpisode());
            QCOMPARE(w->comparison()->largePane(i)->title(), w->comparison()->pane(i)->title());
            QVERIFY2(w->comparison()->largePane(i)->height() > 2 * w->comparison()->pane(i)->height(),
                     qPrintable(QString("%1 against %2 px").arg(w->comparison()->largePane(i)->height()).arg(w->comparison()->pane(i)->height())));
        }
        w->comparison()->setStep(5);
        QCOMPARE(w->comparison()->largePane(0)->shownStep(), 5);
        QCOMPARE(w->comparison()->largePane(1)->shownStep(), 5);
        QVERIFY(large->windowTitle().contains("search3"));
        // Another mission lets the replays go, there too.
        QVERIFY(w->openExample(QString(SEEKER_SCENARIO_DIR) + "/search1.json"));
        QVERIFY(!w->comparison()->largePane(0)->hasEpisode());
        if (const QByteArray dir = qgetenv("SEEKER_SCREENSHOT_DIR"); !dir.isEmpty()) {
            QVERIFY(w->openExample(QString(SEEKER_SCENARIO_DIR) + "/search3.json"));
            QVERIFY(w->comparison()->compare(w->comparison()->policyFile(), 1, 3, err, true));
            QTRY_VERIFY_WITH_TIMEOUT(w->comparison()->largePane(0)->hasBelief(), 10000);
            w->comparison()->setStep(8);
            QVERIFY(large->grab().save(QString::fromUtf8(dir) + "/replays-large-1280.png"));
        }
    }

    void theFlightOnTheMapAndItsChecksAreInSight_data() { threeScreenSizes(); }

    // Issue 29: the planned flight on the map with its pre-flight checks, at every size: the Plan
    // button, the checks and the waypoint table in the Flight tab's sight (it scrolls).
    void theFlightOnTheMapAndItsChecksAreInSight() {
        QFETCH(QSize, size);
        auto w = window(QString("flight-%1.db").arg(size.width()), size);
        QVERIFY(w);
        QVERIFY(w->openFile(QString(SEEKER_SCENARIO_DIR) + "/geo-tempelhof.json", false));
        auto* dock = w->findChild<QDockWidget*>("dock.flight");
        QVERIFY(dock);
        dock->raise();
        QString err;
        QVERIFY2(w->geo()->planFlight("belief-lookahead", 1, err), qPrintable(err));
        QTest::qWait(100);
        auto* checks = w->findChild<QLabel*>("flight.checks");
        auto* plan = w->findChild<QPushButton*>("flight.plan");
        QVERIFY(checks && plan);
        QVERIFY2(checks->text().contains("Pre-flight checks: passed"), qPrintable(checks->text()));
        QVERIFY(plan->isVisible() && checks->isVisible());
        QVERIFY2(checks->width() <= dock->width(), qPrintable(QString("%1 in %2").arg(checks->width()).arg(dock->width())));
        if (const QByteArray dir = qgetenv("SEEKER_SCREENSHOT_DIR"); !dir.isEmpty())
            QVERIFY(w->grab().save(QString::fromUtf8(dir) + QString("/flight-plan-%1.png").arg(size.width())));
    }

    // A comparison flies one UAV: on a team mission it says so, in the engine's one sentence, and
    // points to the Planners dock (it flew UAV 1 alone before round 3).
    void aComparisonOfATeamMissionSaysWhatFliesATeam() {
        auto w = window("compare-team.db", QSize(1280, 720));
        QVERIFY(w);
        QVERIFY(w->openFile(QString(SEEKER_SCENARIO_DIR) + "/field-team2.json", false));
        w->comparison()->setPlanner("belief-greedy");
        QString err;
        QVERIFY(!w->comparison()->compare(w->comparison()->policyFile(), 1, 4, err, true));
        QVERIFY2(err.contains("is a team of 2 UAVs; a comparison flies one UAV") && err.contains("Planners dock"), qPrintable(err));
        QVERIFY(!w->comparison()->result() || w->comparison()->result()->ddpg.episodes.empty());  // nothing flown
    }

    // Hovering an obstacle names it in words, with its problem; the drawing marks the problem.
    void obstaclesReadInWordsUnderThePointer() {
        auto w = window("hover.db", QSize(1280, 720));
        QVERIFY(w);
        Scenario s;
        s.obstacles.push_back(CircleObstacle{Vec2(30, 30), 2.0});
        s.obstacles.push_back(CircleObstacle{Vec2(0.5, 30), 2.0});  // partly outside the world: a problem
        w->document()->reset(s, {});
        w->view()->fitWorld();
        QApplication::processEvents();
        QWidget* vp = w->view()->viewport();
        auto hover = [&](const Vec2& at) {
            const QPoint p = w->view()->mapFromScene(QPointF(at.x(), at.y()));
            QHelpEvent e(QEvent::ToolTip, p, vp->mapToGlobal(p));
            QApplication::sendEvent(vp, &e);
            return QToolTip::text();
        };
        QTRY_COMPARE(hover(Vec2(30, 30)), QString("Obstacle 1 (circle at 30.0, 30.0, radius 2.0)"));
        const QString bad = hover(Vec2(1.0, 30));
        QVERIFY2(bad.startsWith("Obstacle 2 (circle at 0.5, 30.0") && bad.contains("\n") && bad.contains("outside the world"), qPrintable(bad));
        QVERIFY2(!bad.contains("obstacles["), qPrintable(bad));
    }

    void chartAxesHaveTitlesAndPlainTicks() {
        // The values training produces: losses near 0 with noise, rewards in the thousands,
        // percentages that reach 100, a loss of 190 000.
        QChart chart;
        ChartFrame percent(&chart, "episode", "targets visited (%)", true);
        for (double v : {0.0, 33.3, 100.0}) percent.include(12, v);
        // Labelled 0 to 100, with a margin so that a curve at 0 % or 100 % is not hidden by the frame.
        QVERIFY(percent.y()->min() < 0.0 && percent.y()->min() > -10.0);
        QVERIFY(percent.y()->max() > 100.0 && percent.y()->max() < 110.0);
        QCOMPARE(percent.y()->categoriesLabels(), QStringList({"0", "50", "100"}));
        // As many x labels as the plot's width holds (five read "..." in a narrow one).
        QCOMPARE(ChartFrame::xTicksFor(100), 2);
        QCOMPARE(ChartFrame::xTicksFor(180), 3);
        QCOMPARE(ChartFrame::xTicksFor(600), 5);
        QChart other;
        ChartFrame loss(&other, "episode", "loss", false);
        for (double v : {-1e-9, -3.33e-10, 2e-9, 190000.0}) loss.include(1500, v);
        for (QCategoryAxis* a : {percent.x(), percent.y(), loss.x(), loss.y()}) {
            QVERIFY(!a->titleText().isEmpty());
            QVERIFY(a->categoriesLabels().size() >= 2);
            for (const QString& l : a->categoriesLabels()) QVERIFY2(readsAsPlainNumber(l), qPrintable(l));
        }
        QVERIFY(loss.y()->categoriesLabels().contains("200k"));
        // A new run starts from its own range.
        loss.reset();
        QCOMPARE(loss.x()->max(), 10.0);
        // The panel's own charts are titled on both axes.
        auto w = window("charts.db", QSize(1280, 720));
        QVERIFY(w);
        for (auto* view : w->training()->findChildren<QChartView*>())
            for (auto* axis : view->chart()->axes()) QVERIFY2(!axis->titleText().isEmpty(), qPrintable(view->chart()->objectName()));
        // The evaluation series is sparse: drawn as markers, so that a single evaluation shows
        // (item 4: "best validation 91.7 %" beside an empty chart).
        {
            auto w = window("eval-points.db", QSize(1280, 720));
            QVERIFY(w);
            QLineSeries* eval = nullptr;
            for (auto* view : w->training()->findChildren<QChartView*>())
                for (auto* series : view->chart()->series())
                    if (series->name().startsWith("evaluation")) eval = qobject_cast<QLineSeries*>(series);
            QVERIFY(eval);
            QVERIFY(eval->pointsVisible());
        }
        // Before any data, at any size, the empty charts keep plain ticks: no "-0" (a resize of an
        // empty chart re-labelled its y axis around nothing).
        for (const QSize size : {QSize(1024, 600), QSize(1280, 720)}) {
            auto small = window(QString("charts-%1.db").arg(size.width()), size);
            QVERIFY(small);
            QTest::qWait(100);
            for (auto* view : small->training()->findChildren<QChartView*>())
                for (auto* axis : view->chart()->axes())
                    if (auto* c = qobject_cast<QCategoryAxis*>(axis))
                        for (const QString& l : c->categoriesLabels()) QVERIFY2(l != "-0" && readsAsPlainNumber(l), qPrintable(l));
        }
        QCOMPARE(QString::fromStdString(tickLabel(2.5, 0.5)), QString("2.5"));
        QCOMPARE(QString::fromStdString(tickLabel(-1e-12, 0.2)), QString("0"));
        QCOMPARE(QString::fromStdString(tickLabel(1.2e6, 2e5)), QString("1.2M"));
    }

    void trainingTheGeneralistShowsItsEpisodesWithTheBelief() {
        for (const QSize size : {QSize(1024, 600), QSize(1280, 720), QSize(1920, 1080)}) {
            auto w = window(QString("generalist-%1.db").arg(size.width()), size);
            QVERIFY(w);
            QVERIFY(w->openExample(QString(SEEKER_SCENARIO_DIR) + "/search3.json"));
            TrainingPanel* t = w->training();
            GeneralistConfig cfg;
            cfg.steps = 1000000;
            cfg.threads = 1;
            const QString policy = tmp_.filePath(QString("g-%1.policy").arg(size.width())), ckpt = policy + ".gckpt";
            QString err;
            QVERIFY2(!t->startGeneralist(cfg, policy, true, err, ckpt) && err.contains("no checkpoint"), qPrintable(err));
            QVERIFY2(t->startGeneralist(cfg, policy, false, err, ckpt), qPrintable(err));
            QCOMPARE(t->mode(), TrainMode::Generalist);
            // Its training episodes (random missions) are flown again in the live view, the
            // belief over the targets drawn as a heat map, and the charts say what they show.
            QTRY_VERIFY_WITH_TIMEOUT(t->liveView()->hasEpisode() && t->liveView()->hasBelief(), 60000);
            QTRY_VERIFY_WITH_TIMEOUT(t->liveView()->shownStep() >= 3, 10000);
            QTRY_VERIFY_WITH_TIMEOUT(t->pointCount("teacher's share %") > 1, 20000);
            QStringList yTitles;
            for (auto* view : t->findChildren<QChartView*>())
                for (auto* axis : view->chart()->axes(Qt::Vertical)) yTitles << axis->titleText();
            for (const char* y : {"found (%)", "found all (%)", "imitation loss", "teacher (%)"})
                QVERIFY2(yTitles.contains(y), qPrintable(yTitles.join(", ")));
            QVERIFY2(t->liveView()->readout().startsWith("step "), qPrintable(t->liveView()->readout()));
            QVERIFY2(outOfSight(t->findChild<QComboBox*>("training.mode"), w.get()).isEmpty(), "the mode");
            // On a 1024 x 600 screen the bottom panels scroll (the map keeps half the window): scrolled
            // to, most of the live view is in sight (its map and readout); at larger sizes all of it.
            if (size.height() < 700) {
                QScrollArea* area = nullptr;
                for (QWidget* p = t->liveView()->parentWidget(); p && !area; p = p->parentWidget()) area = qobject_cast<QScrollArea*>(p);
                QVERIFY(area);
                area->ensureWidgetVisible(t->liveView(), 0, 0);
                QApplication::processEvents();
                const QRect in(t->liveView()->mapTo(area->viewport(), QPoint(0, 0)), t->liveView()->size());
                const QRect seen = in.intersected(area->viewport()->rect());
                QVERIFY2(seen.height() >= in.height() * 7 / 10 && seen.width() == in.width(),
                         qPrintable(QString("%1 of %2 px in sight").arg(seen.height()).arg(in.height())));
            } else {
                QVERIFY2(outOfSight(t->liveView(), w.get()).isEmpty(), qPrintable(outOfSight(t->liveView(), w.get())));
            }
            if (const QByteArray dir = qgetenv("SEEKER_SCREENSHOT_DIR"); !dir.isEmpty())
                QVERIFY(w->grab().save(QString::fromUtf8(dir) + QString("/training-generalist-%1.png").arg(size.width())));
            // Paused: no step is taken until it resumes.
            int64_t stepsSeen = 0;
            auto conn = connect(t, &TrainingPanel::generalistProgressed, [&](const GeneralistProgress& p) { stepsSeen = p.steps; });
            t->setPaused(true);
            QTest::qWait(400);
            const int64_t atPause = stepsSeen;
            QTest::qWait(600);
            QCOMPARE(stepsSeen, atPause);
            t->setPaused(false);
            QTRY_VERIFY_WITH_TIMEOUT(stepsSeen > atPause, 20000);
            disconnect(conn);
            // Cancelled: the checkpoint is written, and the same run continues from it.
            t->cancel();
            QTRY_VERIFY_WITH_TIMEOUT(!t->isRunning(), 60000);
            QVERIFY(QFileInfo::exists(ckpt));
            // The closing validation, by family (the mixed family's two).
            const QString said = t->findChild<QLabel*>("training.status")->text();
            QVERIFY2(said.contains("; best validation ") && said.contains("; last ") && said.contains("(55 x 55 ") && said.contains("real-scale "),
                     qPrintable(said));
            // The run is in the list of past runs, its curves come back, its policy flies.
            auto* runs = t->findChild<QTabWidget*>("training.tabs")->widget(1)->findChild<QListWidget*>();
            if (!runs) runs = qobject_cast<QListWidget*>(t->findChild<QTabWidget*>("training.tabs")->widget(1));
            QVERIFY(runs && runs->count() >= 1);
            QVERIFY2(runs->item(0)->text().contains("generalist") && runs->item(0)->text().contains("cancelled"), qPrintable(runs->item(0)->text()));
            const qint64 id = runs->item(0)->data(Qt::UserRole).toLongLong();
            QCOMPARE(t->policyOfRun(id), policy);
            QVERIFY(t->showRun(id));
            QVERIFY(t->pointCount("training episodes: targets found %") >= 1);
            // It has no mission to report: the report says so rather than describe an empty map.
            QString reportErr;
            QVERIFY(!writeReport(tmp_.filePath(QString("generalist-%1.db").arg(size.width())), id, tmp_.filePath("g.pdf"), reportErr));
            QVERIFY2(reportErr.contains("no mission to report"), qPrintable(reportErr));
            QVERIFY(!QFileInfo::exists(tmp_.filePath("g.pdf")));
            QVERIFY2(t->startGeneralist(cfg, policy, true, err, ckpt), qPrintable(err));
            t->shutdown();
        }
        // A policy file that cannot be written: the run fails at once and says why.
        auto w = window("generalist-bad.db", QSize(1280, 720));
        QVERIFY(w);
        QSignalSpy finished(w->training(), &TrainingPanel::trainingFinished);
        QString err;
        QVERIFY2(w->training()->startGeneralist(GeneralistConfig{}, "/proc/seeker-nowhere/g.policy", false, err, tmp_.filePath("bad.gckpt")),
                 qPrintable(err));
        QVERIFY(finished.wait(30000));
        const auto o = finished.takeFirst().at(0).value<seeker::TrainOutcome>();
        QCOMPARE(int(o.status), int(TrainStatus::Failed));
        QVERIFY2(QString::fromStdString(o.message).contains("/proc/seeker-nowhere"), o.message.c_str());
    }

    // Help > User guide: the screenshots (1280 and 1920 pixels wide) fit the dialog's width.
    void theUserGuidesImagesFitItsWindow() {
        auto w = window("guide.db", QSize(1280, 720));
        QVERIFY(w);
        w->showUserGuide();
        auto* dlg = w->findChild<QDialog*>("dialog.userGuide");
        QVERIFY(dlg);
        QTest::qWait(100);
        auto* text = dlg->findChild<QTextBrowser*>();
        QVERIFY(text);
        auto* guide = static_cast<GuideBrowser*>(text);
        const double widest = guide->fitImages();
        QVERIFY2(widest > 200, qPrintable(QString::number(widest)));  // the images were found
        QVERIFY2(widest <= text->viewport()->width(), qPrintable(QString("%1 > %2").arg(widest).arg(text->viewport()->width())));
        dlg->close();
    }

    // The first start shows a mission, not an empty untitled map: the last one opened, else the
    // shipped search1; a missing recent file is passed over.
    void theFirstStartOpensTheLastMissionOrAnExample() {
        QSettings settings;
        const QVariant before = settings.value("recent");
        const QString mine = tmp_.filePath("mine.json");
        {
            QFile f(mine);
            QVERIFY(f.open(QIODevice::WriteOnly));
            auto loaded = loadScenarioFile(std::string(SEEKER_SCENARIO_DIR) + "/search2.json");
            QVERIFY(loaded.ok());
            Scenario s = *loaded.value;
            s.name = "my-mission";
            f.write(QByteArray::fromStdString(scenarioToText(s)));
        }
        settings.setValue("recent", QStringList{tmp_.filePath("gone.json"), mine});
        {
            auto w = window("start1.db", QSize(1024, 600));
            QVERIFY(w);
            w->openStartingMission();
            QCOMPARE(QString::fromStdString(w->document()->scenario().name), QString("my-mission"));
            QCOMPARE(w->document()->filePath(), mine);
        }
        settings.setValue("recent", QStringList{});
        {
            auto w = window("start2.db", QSize(1024, 600));
            QVERIFY(w);
            w->openStartingMission();
            QCOMPARE(QString::fromStdString(w->document()->scenario().name), QString("search1"));
            QVERIFY(!w->document()->isModified());
        }
        settings.setValue("recent", before);
    }

    // Several planners at once (the Planners dock): the benchmark's rows for the checked planners on
    // the same seeds, the best marked, stored as a run; any two replayed side by side; a run of a
    // mission no longer open is not shown over the new one.
    void severalPlannersAtOnceWithTwoReplayedSideBySide_data() { threeScreenSizes(); }

    void severalPlannersAtOnceWithTwoReplayedSideBySide() {
        QFETCH(QSize, size);
        auto w = window(QString("planners-%1.db").arg(size.width()), size);
        QVERIFY(w);
        QVERIFY(w->openExample(QString(SEEKER_SCENARIO_DIR) + "/search1.json"));
        BenchmarkView* b = w->benchmark();
        b->setPlanners({"lawnmower", "belief-greedy", "generalist"});
        QCOMPARE(b->planners(), QStringList({"lawnmower", "belief-greedy", "generalist"}));
        QString err;
        QVERIFY2(b->run(1000000, 4, err, true), qPrintable(err));
        QCOMPARE(b->table()->rowCount(), 3);
        int best = 0;
        for (int r = 0; r < 3; ++r) best += b->table()->item(r, 0)->text().endsWith(" *");
        QCOMPARE(best, 1);
        QVERIFY2(b->statusText().contains("stored as run"), qPrintable(b->statusText()));
        // The same figures as the engine's benchmark for the same seeds (one implementation).
        QCOMPARE(b->table()->item(1, 1)->text(), QString::number(b->outcome()->table.rows[1].foundAllPercent, 'f', 1));
        QVERIFY(b->replay(2, 0, 3));
        QVERIFY(b->pane(0)->hasEpisode() && b->pane(1)->hasEpisode());
        QVERIFY2(b->pane(0)->title().startsWith("generalist, seed 1000003"), qPrintable(b->pane(0)->title()));
        if (const QByteArray dir = qgetenv("SEEKER_SCREENSHOT_DIR"); !dir.isEmpty()) {
            w->findChild<QDockWidget*>("dock.planners")->raise();
            QTRY_VERIFY_WITH_TIMEOUT(b->pane(0)->hasBelief(), 10000);
            b->pane(0)->showStep(6), b->pane(1)->showStep(6);
            QTest::qWait(100);
            QVERIFY(w->grab().save(QString::fromUtf8(dir) + QString("/planners-search1-%1.png").arg(size.width())));
        }
        QVERIFY(!b->replay(0, 7, 0));  // no such row
        // Nothing checked: said, not run.
        b->setPlanners({});
        QVERIFY(!b->run(1, 2, err, true));
        QVERIFY2(err.contains("check at least one planner"), qPrintable(err));
        // A run still flying when another mission opens lands stored, not shown over it.
        b->setPlanners({"belief-greedy"});
        QVERIFY2(b->run(1000000, 30, err), qPrintable(err));
        QVERIFY(w->openExample(QString(SEEKER_SCENARIO_DIR) + "/search2.json"));
        QTRY_VERIFY_WITH_TIMEOUT(!b->running(), 60000);
        QCOMPARE(b->table()->rowCount(), 0);
        QVERIFY2(b->statusText().contains("previous mission"), qPrintable(b->statusText()));
    }

    // The learned planners fly the generalist file the user chose (Tools > Generalist file..., as the
    // CLI's --generalist FILE): a file that is not one is refused and nothing kept; the benchmark
    // flies the chosen one to its end and says so, the Flight panel's entries name it, a file gone
    // since is said, not flown; back to the shipped file, the same episodes as the copy's.
    void theLearnedPlannersFlyTheChosenGeneralistFile() {
        QSettings settings;  // the user's choice, put back at the end
        const QVariant before = settings.value("planners/generalist");
        useShippedGeneralist();
        auto w = window("generalist.db", QSize(1280, 720));
        QVERIFY(w);
        QVERIFY(w->findChild<QAction*>("tools.generalistFile"));
        QString why;
        const QString junk = tmp_.filePath("junk.policy");
        {
            QFile f(junk);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray(3000, 'x'));
        }
        QVERIFY(!chooseGeneralistFile(junk, why));
        QVERIFY2(why.contains("not a Seeker policy file"), qPrintable(why));
        QVERIFY(generalistFileSetting().isEmpty());  // nothing kept
        const QString mine = tmp_.filePath("mine.policy");
        QFile::remove(mine);
        QVERIFY(QFile::copy(QString::fromStdString(shippedGeneralistPolicy()), mine));
        QVERIFY2(chooseGeneralistFile(mine, why), qPrintable(why));
        QCOMPARE(generalistLabel(), QString("mine.policy"));
        auto* flight = w->findChild<FlightPanel*>();
        QVERIFY(flight);
        flight->learnedFileChanged();
        auto* planners = w->findChild<QComboBox*>("flight.planner");
        QVERIFY(planners);
        const QString tip = planners->itemData(planners->findText("generalist-lookahead"), Qt::ToolTipRole).toString();
        QVERIFY2(tip.contains("flies mine.policy"), qPrintable(tip));
        QVERIFY(w->openExample(QString(SEEKER_SCENARIO_DIR) + "/search1.json"));
        BenchmarkView* b = w->benchmark();
        b->setPlanners({"belief-greedy", "generalist-lookahead"});
        QVERIFY2(b->run(1, 3, why, true), qPrintable(why));
        QCOMPARE(QString::fromStdString(b->outcome()->generalist), QFileInfo(mine).absoluteFilePath());
        QVERIFY2(b->statusText().contains("the learned planners flying mine.policy"), qPrintable(b->statusText()));
        const std::vector<int> steps = b->outcome()->table.rows[1].stepsToAll;
        // The Comparison dock measures a policy against the learned planners too, flying the same file.
        CompareView* c = w->comparison();
        c->setPlanner("generalist-lookahead");
        QCOMPARE(c->planner(), QString("generalist-lookahead"));
        QVERIFY2(c->compare(QString::fromStdString(shippedGeneralistPolicy()), 1, 2, why, true), qPrintable(why));
        QCOMPARE(QString::fromStdString(c->result()->bench.planner), QString("generalist-lookahead"));
        QCOMPARE(QString::fromStdString(c->result()->generalist), QFileInfo(mine).absoluteFilePath());
        QFile::remove(mine);
        QVERIFY(!b->run(1, 3, why, true));
        QVERIFY2(why.contains("mine.policy") && why.contains("cannot open"), qPrintable(why));
        useShippedGeneralist();
        QVERIFY(generalistFileSetting().isEmpty());
        b->setPlanners({"lawnmower"});  // no learned planner: no file read, none recorded
        QVERIFY2(b->run(1, 3, why, true), qPrintable(why));
        QVERIFY(b->outcome()->generalist.empty());
        b->setPlanners({"belief-greedy", "generalist-lookahead"});
        QVERIFY2(b->run(1, 3, why, true), qPrintable(why));
        QVERIFY(b->outcome()->generalist.empty());
        QVERIFY2(!b->statusText().contains("flying"), qPrintable(b->statusText()));
        QVERIFY(b->outcome()->table.rows[1].stepsToAll == steps);
        // A generalist just trained is offered to the learned planners too (a per-map one is not:
        // tests/ui/test_editor.cpp); taking it is the menu's choice.
        QVERIFY(QFile::copy(QString::fromStdString(shippedGeneralistPolicy()), mine));
        QSignalSpy chosen(w->comparison(), &CompareView::learnedFileChosen);
        w->comparison()->offerPolicy(mine);
        QVERIFY(w->comparison()->offerLearnedButton()->isVisibleTo(w->comparison()));
        w->comparison()->offerLearnedButton()->click();
        QCOMPARE(chosen.count(), 1);
        QCOMPARE(generalistFileSetting(), QFileInfo(mine).absoluteFilePath());
        QVERIFY(!w->comparison()->offerLearnedButton()->isVisibleTo(w->comparison()));
        QVERIFY2(w->statusBar()->currentMessage().contains("now fly mine.policy"), qPrintable(w->statusBar()->currentMessage()));
        useShippedGeneralist();
        if (before.isValid()) settings.setValue("planners/generalist", before);
    }

    // Stored UTC times read as the user's local time in the user's format, never as raw ISO text.
    void runTimesAreLocalNotRawIso() {
        const QString shown = runTimeText("2026-12-22T06:05:01.508Z");
        const QDateTime local = QDateTime(QDate(2026, 12, 22), QTime(6, 5, 1, 508), Qt::UTC).toLocalTime();
        QCOMPARE(shown, QLocale().toString(local, QLocale::ShortFormat));
        QVERIFY2(!shown.contains('T') && !shown.contains('Z'), qPrintable(shown));
        QCOMPARE(runTimeText("2026-12-22T06:05:01Z"),
                 QLocale().toString(QDateTime(QDate(2026, 12, 22), QTime(6, 5, 1), Qt::UTC).toLocalTime(), QLocale::ShortFormat));
        QCOMPARE(runTimeText("not a time"), QString("not a time"));  // what the database holds, when it cannot be read
        // The run list names who flew against whom.
        RunRecord r;
        r.id = 7;
        r.kind = runKindName(RunKind::Compare);
        r.status = "completed";
        r.scenarioName = "search3";
        r.startedAt = "2026-12-22T06:05:01Z";
        r.config = R"({"policy": "/home/op/policies/g.policy", "planner": "belief-greedy", "episodes": 20})";
        QVERIFY2(MainWindow::runLabel(r).contains("(g.policy against belief-greedy) of search3"), qPrintable(MainWindow::runLabel(r)));
        r.kind = runKindName(RunKind::Benchmark);
        r.config = R"({"planners": ["lawnmower", "belief-lookahead"], "episodes": 20})";
        QVERIFY2(MainWindow::runLabel(r).contains("(lawnmower, belief-lookahead) of search3"), qPrintable(MainWindow::runLabel(r)));
        r.config = "{not json";
        QVERIFY(MainWindow::runLabel(r).contains("of search3"));  // a damaged config: the label without it
    }
};

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    app.setAttribute(Qt::AA_Use96Dpi, true);
    DesktopTest t;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&t, argc, argv);
}
#include "test_desktop.moc"
