// The editor as a user drives it, offscreen: tools by mouse, commands, undo, files, library,
// autosave recovery.
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QLabel>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <QProcess>
#include <QTimer>
#include <csignal>

#include "geo/geo_transform.h"
#include "editor/generator_dialog.h"
#include "editor/geo_actions.h"
#include "editor/map_scene.h"
#include "editor/map_view.h"
#include "editor/property_panel.h"
#include "editor/scenario_document.h"
#include "library/library_panel.h"
#include "main_window.h"
#include "replay/replay_pane.h"
#include "training/training_panel.h"
#include "compare/compare_view.h"
#include "eval/compare.h"
#include "report/report.h"
#include "agent/session.h"
#include <QHeaderView>
#include <QTableWidget>
#include "scenario_io/scenario_io.h"
#include "store/store.h"
#include "editor/flight_panel.h"
#include <nlohmann/json.hpp>
#include "geo/geo_transform.h"
#include "core/install_paths.h"
#include "env/environment.h"
#include "world/world.h"
#include "engine/fs_faults.h"
#include "agent/train_config.h"

using namespace seeker;
using namespace seeker::ui;

namespace {
QString shipped(const char* name) { return QString(SEEKER_SCENARIO_DIR) + "/" + name; }
}  // namespace

class EditorTest : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;
    std::unique_ptr<MainWindow> w_;

    QPoint at(double x, double y) { return w_->view()->mapFromScene(QPointF(x, y)); }
    QWidget* viewport() { return w_->view()->viewport(); }
    void useTool(Tool t, QGraphicsView::DragMode mode = QGraphicsView::NoDrag) {
        w_->scene()->setTool(t);
        w_->view()->setDragMode(mode);
    }
    void drag(QPointF from, QPointF to) {
        QTest::mousePress(viewport(), Qt::LeftButton, {}, at(from.x(), from.y()));
        QTest::mouseMove(viewport(), at((from.x() + to.x()) / 2, (from.y() + to.y()) / 2));
        QTest::mouseMove(viewport(), at(to.x(), to.y()));
        QTest::mouseRelease(viewport(), Qt::LeftButton, {}, at(to.x(), to.y()));
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QDir(MainWindow::autosaveDirectory()).removeRecursively();  // test mode: a test-only folder
    }

    void init() {
        MainWindowOptions opt;
        opt.databasePath = tmp_.filePath("seeker.db");
        opt.offerRecovery = false;
        w_ = std::make_unique<MainWindow>(opt);
        w_->resize(1200, 800);
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
        w_->document()->reset(Scenario{}, {});
        w_->view()->fitWorld();
        QApplication::processEvents();
    }

    void cleanup() {
        w_->document()->undoStack()->setClean();
        w_.reset();
    }

    void drawEachShapeWithTheMouse() {
        ScenarioDocument* doc = w_->document();
        const Scenario before = doc->scenario();
        useTool(Tool::Circle);
        drag({12, 40}, {14, 40});
        QCOMPARE(doc->scenario().obstacles.size(), size_t(1));
        auto* c = std::get_if<CircleObstacle>(&doc->scenario().obstacles[0]);
        QVERIFY(c);
        QCOMPARE(c->center, Vec2(12, 40));
        QCOMPARE(c->radius, 2.0);
        useTool(Tool::Rect);
        drag({30, 30}, {34, 32});
        QCOMPARE(doc->scenario().obstacles.size(), size_t(2));
        auto* r = std::get_if<RectObstacle>(&doc->scenario().obstacles[1]);
        QVERIFY(r);
        QCOMPARE(r->center, Vec2(32, 31));
        QCOMPARE(r->halfSize, Vec2(2, 1));
        useTool(Tool::Polygon);
        for (auto p : {QPointF(40, 20), QPointF(44, 20), QPointF(42, 24)}) QTest::mouseClick(viewport(), Qt::LeftButton, {}, at(p.x(), p.y()));
        QTest::mouseDClick(viewport(), Qt::LeftButton, {}, at(42, 24));
        QCOMPARE(doc->scenario().obstacles.size(), size_t(3));
        QVERIFY(std::holds_alternative<PolygonObstacle>(doc->scenario().obstacles[2]));
        QCOMPARE(std::get<PolygonObstacle>(doc->scenario().obstacles[2]).points.size(), size_t(3));
        useTool(Tool::StartZone);
        drag({1, 1}, {5, 7});
        QCOMPARE(doc->scenario().targets.prior.min, Vec2(1, 1));
        QCOMPARE(doc->scenario().targets.prior.max, Vec2(5, 7));
        useTool(Tool::Goal);
        drag({50, 50}, {53, 50});
        QCOMPARE(doc->scenario().goal.mean, Vec2(50, 50));
        QCOMPARE(doc->scenario().goal.sigma, 1.0);
        useTool(Tool::Uav);
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, at(20, 12));
        QCOMPARE(doc->scenario().uav.start, Vec2(20, 12));
        QVERIFY(doc->isModified());
        const Scenario after = doc->scenario();
        // Undo to the start and redo to the end: the very same scenarios.
        while (doc->undoStack()->canUndo()) doc->undoStack()->undo();
        QVERIFY(doc->scenario() == before);
        while (doc->undoStack()->canRedo()) doc->undoStack()->redo();
        QVERIFY(doc->scenario() == after);
        QCOMPARE(doc->undoStack()->count(), 6);
    }

    void dragMovesMergeIntoOneCommand() {
        ScenarioDocument* doc = w_->document();
        w_->scene()->addObstacle(CircleObstacle{Vec2(20, 30), 1.5}, "Add circle");
        const int commands = doc->undoStack()->count();
        useTool(Tool::Select, QGraphicsView::RubberBandDrag);
        drag({20, 30}, {25, 33});
        QCOMPARE(std::get<CircleObstacle>(doc->scenario().obstacles[0]).center, Vec2(25, 33));
        QCOMPARE(doc->undoStack()->count(), commands + 1);  // the whole drag is one command
        // Arrow keys nudge by a grid step.
        QTest::keyClick(viewport(), Qt::Key_Left);
        QCOMPARE(std::get<CircleObstacle>(doc->scenario().obstacles[0]).center, Vec2(24.5, 33));
        // Radius handle.
        drag({26, 33}, {27, 33});
        QCOMPARE(std::get<CircleObstacle>(doc->scenario().obstacles[0]).radius, 2.5);
        doc->undoStack()->undo();
        QCOMPARE(std::get<CircleObstacle>(doc->scenario().obstacles[0]).radius, 1.5);
    }

    void rubberBandCopyPasteDuplicateDelete() {
        MapScene* scene = w_->scene();
        ScenarioDocument* doc = w_->document();
        scene->addObstacle(CircleObstacle{Vec2(20, 30), 1}, "a");
        scene->addObstacle(CircleObstacle{Vec2(24, 30), 1}, "b");
        scene->addObstacle(CircleObstacle{Vec2(40, 40), 1}, "c");
        scene->selectInRect(QRectF(QPointF(15, 25), QPointF(30, 35)), false);
        QCOMPARE(scene->selectedObstacles().size(), size_t(2));
        const QString text = scene->copySelection();
        QVERIFY(text.contains("seeker-obstacles"));
        QString err;
        QVERIFY(scene->paste(text, err));
        QCOMPARE(doc->scenario().obstacles.size(), size_t(5));
        scene->duplicateSelection();
        QCOMPARE(doc->scenario().obstacles.size(), size_t(7));
        scene->deleteSelection();
        QCOMPARE(doc->scenario().obstacles.size(), size_t(5));
        QVERIFY(!scene->paste("not obstacles", err));
        QVERIFY(!err.isEmpty());
    }

    void invalidPlacementsAreFlagged() {
        ScenarioDocument* doc = w_->document();
        QVERIFY(doc->isValid());
        QVERIFY(doc->routes().has_value());
        w_->scene()->addObstacle(CircleObstacle{Vec2(27, 10), 2}, "cover the UAV");
        QVERIFY(!doc->isValid());
        QCOMPARE(QString::fromStdString(doc->problems()[0].path), QString("uav.start"));
        QVERIFY(!doc->routes().has_value());
        auto* list = w_->findChild<QListWidget*>("problems");
        // In the operator's words, the field path in the tooltip.
        QVERIFY2(list->item(0)->text().contains("The UAV start: lies inside obstacle 1 (circle at 27.0, 10.0, radius 2.0)"),
                 qPrintable(list->item(0)->text()));
        QCOMPARE(list->item(0)->toolTip(), QString("uav.start"));
        // An obstacle reaching out of the world, and a polygon that crosses itself.
        doc->undoStack()->undo();
        w_->scene()->addObstacle(CircleObstacle{Vec2(54, 30), 3}, "outside");
        QVERIFY(doc->problems()[0].message.find("outside the world") != std::string::npos);
        doc->undoStack()->undo();
        QVERIFY(doc->isValid());
        useTool(Tool::Polygon);
        for (auto p : {QPointF(20, 20), QPointF(30, 30), QPointF(30, 20), QPointF(20, 30)})
            QTest::mouseClick(viewport(), Qt::LeftButton, {}, at(p.x(), p.y()));
        QString err;
        QVERIFY(!w_->scene()->finishPolygon(err));
        QVERIFY2(err.startsWith("the polygon crosses itself (edge from point") && err.count("crosses itself") == 1, qPrintable(err));
        QCOMPARE(doc->scenario().obstacles.size(), size_t(0));
        // The properties number obstacles as the Validation panel does: from 1.
        w_->scene()->addObstacle(CircleObstacle{Vec2(10, 10), 1}, "first");
        w_->scene()->setSelection({Selected{Part::Obstacle, 0}});
        QApplication::processEvents();
        auto* title = w_->properties()->findChild<QLabel*>("properties.obstacle");
        QVERIFY(title);
        QCOMPARE(title->text(), QString("Obstacle 1: circle"));
    }

    void parametersEditAndReset() {
        ScenarioDocument* doc = w_->document();
        QVERIFY(w_->properties()->setParameter("sensing.fo_radius", 8));
        QCOMPARE(doc->scenario().sensing.foRadius, 8.0);
        QVERIFY(w_->properties()->setParameter("targets.count", 5));
        QCOMPARE(doc->scenario().targets.count, 5);
        QVERIFY(w_->properties()->resetParameter("sensing.fo_radius"));
        QCOMPARE(doc->scenario().sensing.foRadius, 10.0);
        doc->undoStack()->undo();
        QCOMPARE(doc->scenario().sensing.foRadius, 8.0);
        QVERIFY(!w_->properties()->setParameter("no.such.field", 1));
        // Endurance (SCALE.md) is in the panel too, undoable like the rest.
        QVERIFY(w_->properties()->setParameter("uav.endurance", 400));
        QCOMPARE(doc->scenario().uav.endurance, 400.0);
        doc->undoStack()->undo();
        QVERIFY(std::isinf(doc->scenario().uav.endurance));
    }

    // A team is made, edited UAV by UAV, and undone in the editor (issue 28): Add UAV, the UAV
    // picker, the uav fields and the map's UAV tool acting on the UAV shown, picking a UAV on the
    // map, Remove, and every step undoable.
    void teamEditedUavByUav() {
        ScenarioDocument* doc = w_->document();
        PropertyPanel* props = w_->properties();
        useTool(Tool::Uav);
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, at(20, 12));
        QCOMPARE(doc->scenario().uav.start, Vec2(20, 12));
        QString err;
        QVERIFY2(props->addUav(err), qPrintable(err));
        QCOMPARE(doc->scenario().teamSize(), 2);
        QCOMPARE(doc->activeUav(), 1);
        const Vec2 second = doc->scenario().uavAt(1).start;
        QVERIFY((second - Vec2(20, 12)).norm() >= 2 * teamSeparation(doc->scenario().uav, doc->scenario().uav) - 1e-9);
        QVERIFY2(doc->isValid(), doc->problems().empty() ? "" : doc->problems().front().str().c_str());
        // The uav fields are UAV 2's now: its step changes, UAV 1's does not.
        const double l1 = doc->scenario().uav.maxStep;
        QVERIFY(props->setParameter("uav.max_step", 3.5));
        QCOMPARE(doc->scenario().uavAt(1).maxStep, 3.5);
        QCOMPARE(doc->scenario().uav.maxStep, l1);
        auto* pick = props->findChild<QComboBox*>("properties.uav");
        QVERIFY(pick);
        QCOMPARE(pick->count(), 2);
        QCOMPARE(pick->currentIndex(), 1);
        auto* step = props->findChild<QDoubleSpinBox*>("param:uav.max_step");
        QVERIFY(step);
        QCOMPARE(step->value(), 3.5);
        // The UAV tool places the UAV shown; the file keeps UAV 1 where it was.
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, at(30, 40));
        QCOMPARE(doc->scenario().uavAt(1).start, Vec2(30, 40));
        QCOMPARE(doc->scenario().uav.start, Vec2(20, 12));
        // Picking UAV 1 in the list shows its fields.
        pick->setCurrentIndex(0);
        QCOMPARE(doc->activeUav(), 0);
        QCOMPARE(step->value(), l1);
        // Clicking UAV 2 on the map (Select tool) shows it again.
        useTool(Tool::Select);
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, at(30, 40));
        QCOMPARE(doc->activeUav(), 1);
        QVERIFY(w_->scene()->selection().count(Selected{Part::Uav, 1}));
        // The team's radio: a range, then back to sharing at once, each undoable.
        auto* comms = props->findChild<QDoubleSpinBox*>("param:comms.range");
        QVERIFY(comms);
        QVERIFY(comms->isEnabled());
        comms->setValue(40);
        QVERIFY(doc->scenario().comms.has_value());
        QCOMPARE(doc->scenario().comms->range, 40.0);
        comms->setValue(0);
        QVERIFY(!doc->scenario().comms.has_value());
        doc->undoStack()->undo();
        QCOMPARE(doc->scenario().comms->range, 40.0);
        QCOMPARE(comms->value(), 40.0);
        // Saved and read back: the "uavs" list.
        const QString out = tmp_.filePath("team.json");
        QVERIFY(doc->saveAs(out, err));
        auto back = loadScenarioFile(out.toStdString());
        QVERIFY(back.ok());
        QCOMPARE(back.value->teamSize(), 2);
        QCOMPARE(back.value->uavAt(1).start, Vec2(30, 40));
        QCOMPARE(back.value->comms->range, 40.0);
        // Remove UAV 2; undo brings it back, undo again takes the team back to one UAV.
        QVERIFY(props->removeUav(err));
        QCOMPARE(doc->scenario().teamSize(), 1);
        QCOMPARE(doc->activeUav(), 0);
        QVERIFY(!props->removeUav(err));
        QVERIFY(!err.isEmpty());
        doc->undoStack()->undo();
        QCOMPARE(doc->scenario().teamSize(), 2);
        for (int i = 0; i < 4; ++i) doc->undoStack()->undo();  // the range, the move, the step, the added UAV
        QCOMPARE(doc->scenario().teamSize(), 1);
        QCOMPARE(doc->activeUav(), 0);
        QCOMPARE(pick->count(), 1);
    }

    void saveReloadAndBadFiles() {
        ScenarioDocument* doc = w_->document();
        QVERIFY(w_->openFile(shipped("env4.json"), false));
        QCOMPARE(doc->scenario().obstacles.size(), size_t(24));
        QVERIFY(!doc->isModified());
        w_->scene()->addObstacle(CircleObstacle{Vec2(45, 10), 1}, "add");
        QVERIFY(doc->isModified());
        QVERIFY(w_->windowTitle().contains("[*]"));
        QString err;
        const QString out = tmp_.filePath("saved.json");
        QVERIFY(doc->saveAs(out, err));
        QVERIFY(!doc->isModified());
        ScenarioDocument other;
        QVERIFY(other.open(out, err));
        QVERIFY(other.scenario() == doc->scenario());
        // A bad file opens nothing: the open document stays as it was.
        const Scenario keep = doc->scenario();
        QVERIFY(!w_->openFile(QString(SEEKER_TEST_DATA_DIR) + "/bad/negative-radius.json", false));
        QVERIFY(doc->scenario() == keep);
        QCOMPARE(doc->filePath(), out);
        QVERIFY(!doc->open(QString(SEEKER_TEST_DATA_DIR) + "/bad/truncated.json", err));
        QVERIFY(err.contains("truncated.json:"));
    }

    void libraryOperations() {
        LibraryPanel* lib = w_->library();
        QVERIFY(lib->store());
        QString err;
        // The first start filled the library with the shipped examples: start from an empty one.
        for (qint64 id : lib->entryIds()) QVERIFY(lib->deleteEntry(id, err));
        lib->undoStack()->clear();
        w_->document()->reset(*loadScenarioFile(shipped("env2.json").toStdString()).value, {});
        QVERIFY(lib->saveCurrent("mine", err));
        QCOMPARE(lib->entryIds().size(), 1);
        const qint64 id = lib->entryIds()[0];
        QVERIFY(lib->duplicateEntry(id, "mine copy", err));
        QCOMPARE(lib->entryIds().size(), 2);
        QVERIFY(!lib->renameEntry(id, "mine copy", err));
        QVERIFY(err.contains("already in the library"));
        QVERIFY(lib->renameEntry(id, "renamed", err));
        lib->setFilter("ren");
        QCOMPARE(lib->entryIds().size(), 1);
        lib->setFilter("");
        QVERIFY(lib->deleteEntry(id, err));
        QCOMPARE(lib->entryIds().size(), 1);
        lib->undoStack()->undo();  // the deletion is undoable
        QCOMPARE(lib->entryIds().size(), 2);
        QStringList errors;
        const int n = lib->importFiles({shipped("env1.json"), shipped("env3.json"), QString(SEEKER_TEST_DATA_DIR) + "/bad/no-route.json"}, errors);
        QCOMPARE(n, 2);
        QCOMPARE(errors.size(), 1);
        QVERIFY(errors[0].contains("no-route.json"));
        QCOMPARE(lib->entryIds().size(), 4);
        const QString out = tmp_.filePath("exported.json");
        qint64 env1 = 0;
        for (qint64 e : lib->entryIds())
            if (lib->entryName(e) == "env1") env1 = e;
        QVERIFY(lib->exportEntry(env1, out, err));
        QVERIFY(loadScenarioFile(out.toStdString()).value == loadScenarioFile(shipped("env1.json").toStdString()).value);
        QVERIFY(lib->openEntry(env1, err));
        QCOMPARE(QString::fromStdString(w_->document()->scenario().name), QString("env1"));
    }

    // Issue 29: opening a library scenario after editing another asks first; the previous
    // mission's training trail and background image are not shown over the next one; saving an
    // untitled map into the library is said and makes it saved work.
    void oneDocumentAtATime() {
        ScenarioDocument* doc = w_->document();
        QVERIFY(w_->openFile(shipped("env1.json"), false));
        w_->scene()->addObstacle(CircleObstacle{Vec2(40, 30), 1.25}, "unsaved work");
        const Scenario edited = doc->scenario();
        w_->scene()->setTrail({Vec2(1, 1), Vec2(5, 5)});
        QImage img(4, 4, QImage::Format_RGBA8888);
        img.fill(Qt::green);
        w_->scene()->setBackgroundImage(img, QTransform());
        QStringList refused;
        w_->library()->importFiles({shipped("env2.json")}, refused);  // there already, or now
        w_->library()->setFilter("");
        auto* list = w_->library()->findChild<QListWidget*>();
        QVERIFY(list);
        QListWidgetItem* env2 = nullptr;
        for (int i = 0; i < list->count(); ++i)
            if (list->item(i)->text() == "env2") env2 = list->item(i);
        QVERIFY(env2);
        auto answer = [](QMessageBox::StandardButton b) {
            QTimer::singleShot(0, [b] {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                QVERIFY(box);
                QVERIFY(box->text().contains("unsaved changes"));
                box->button(b)->click();
            });
        };
        answer(QMessageBox::Cancel);
        emit list->itemDoubleClicked(env2);
        QVERIFY(doc->scenario() == edited);  // kept, as asked
        QVERIFY(doc->isModified());
        QCOMPARE(w_->scene()->trail().size(), size_t(2));
        answer(QMessageBox::Discard);
        emit list->itemDoubleClicked(env2);
        QCOMPARE(QString::fromStdString(doc->scenario().name), QString("env2"));
        QVERIFY(!doc->isModified());
        QVERIFY(w_->scene()->trail().empty());
        QVERIFY(!w_->scene()->hasBackgroundImage());
        // An untitled map saved into the library: said, no longer unsaved, titled with its name.
        doc->reset(Scenario{}, {});
        w_->scene()->addObstacle(CircleObstacle{Vec2(10, 10), 1.0}, "work");
        QVERIFY(doc->isModified());
        QString err;
        QVERIFY2(w_->library()->saveCurrent("my field", err), qPrintable(err));
        QVERIFY(!doc->isModified());
        QCOMPARE(QString::fromStdString(doc->scenario().name), QString("my field"));
        QVERIFY2(w_->windowTitle().contains("my field") && !w_->windowTitle().contains("untitled"), qPrintable(w_->windowTitle()));
        bool said = false;
        for (auto* l : w_->library()->findChildren<QLabel*>()) said = said || l->text().contains("Saved \u201cmy field\u201d into the library");
        QVERIFY(said);
        doc->undoStack()->undo();  // the rename is an edit like any other
        QVERIFY(doc->isModified());
    }

    // Issue 29: on search3 (a start area) the UAV was drawn at the area's reference point, inside
    // obstacle 11, and the properties offered a start point and the goal's mean and sigma.
    void anAreaMissionShowsItsAreasNotPoints() {
        QVERIFY(w_->openFile(shipped("search3.json"), false));
        ScenarioDocument* doc = w_->document();
        const Scenario& s = doc->scenario();
        QVERIFY(s.uav.startArea && s.goal.isArea);
        World world(s);
        QVERIFY(world.isFree(doc->previewStart(), s.uav.bodyRadius));
        Environment env(s);
        env.reset(doc->previewSeed());
        QVERIFY((env.uavStart() - doc->previewStart()).norm() < 1e-12);  // where the preview episode takes off
        QApplication::processEvents();
        auto* start = w_->properties()->findChild<QLabel*>("area:uav.start");
        auto* goal = w_->properties()->findChild<QLabel*>("area:goal");
        QVERIFY(start && goal);
        QVERIFY2(start->text().startsWith("an area: ") && start->text().contains("free point"), qPrintable(start->text()));
        QVERIFY(goal->text().startsWith("an area: "));
        QVERIFY(!w_->properties()->findChild<QWidget*>("param:uav.start")->isVisibleTo(w_->properties()));
        QVERIFY(!w_->properties()->findChild<QWidget*>("param:goal.sigma")->isVisibleTo(w_->properties()));
        // A point placed with the UAV start tool replaces the area; the fields come back.
        Scenario fixed = s;
        fixed.uav.startArea.reset();
        doc->apply("fixed start", fixed);
        QApplication::processEvents();
        QVERIFY(!start->isVisibleTo(w_->properties()));
        QVERIFY(w_->properties()->findChild<QWidget*>("param:uav.start")->isVisibleTo(w_->properties()));
        QCOMPARE(doc->previewStart(), fixed.uav.start);
    }

    // Issue 29: the policy went loose into $HOME and a second Start overwrote it.
    void trainingAsksBeforeReplacingAPolicy() {
        QVERIFY(w_->openFile(shipped("env1.json"), false));
        QLineEdit* field = nullptr;
        for (auto* e : w_->training()->findChildren<QLineEdit*>())
            if (e->text().endsWith("seeker-policy.ckpt")) field = e;
        QVERIFY(field);
        QCOMPARE(QFileInfo(field->text()).absolutePath(), QString::fromStdString(userFolder(UserFolder::Policies)));
        const QString existing = tmp_.filePath("existing.ckpt");
        {
            QFile f(existing);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("keep");
        }
        field->setText(existing);
        QPushButton* start = nullptr;
        for (auto* b : w_->training()->findChildren<QPushButton*>())
            if (b->text() == "Start") start = b;
        QVERIFY(start);
        QString asked;
        QTimer::singleShot(0, [&asked] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            QVERIFY(box);
            asked = box->text();
            box->button(QMessageBox::Cancel)->click();
        });
        start->click();
        QVERIFY2(asked.contains("A policy is already at") && asked.contains("existing.ckpt"), qPrintable(asked));
        QVERIFY(!w_->training()->isRunning());
        QFile f(existing);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("keep"));
    }

    void autosaveIsRecoveredAfterACrash() {
        ScenarioDocument* doc = w_->document();
        QVERIFY(w_->openFile(shipped("env1.json"), false));
        w_->scene()->addObstacle(CircleObstacle{Vec2(40, 30), 1.25}, "unsaved work");
        const Scenario unsaved = doc->scenario();
        QVERIFY(w_->autosaveNow());
        // Pretend the process that wrote it died: rename it to a pid that does not run.
        const QString mine = MainWindow::autosaveDirectory() + QString("/autosave-%1.json").arg(QCoreApplication::applicationPid());
        const QString dead = MainWindow::autosaveDirectory() + "/autosave-999999999.json";
        QFile::remove(dead);
        QFile::remove(dead + ".origin");
        QVERIFY(QFile::rename(mine, dead));
        QVERIFY(QFile::rename(mine + ".origin", dead + ".origin"));
        const auto orphans = MainWindow::orphanedAutosaves();
        QCOMPARE(orphans.size(), 1);
        QCOMPARE(orphans[0].second, shipped("env1.json"));
        MainWindowOptions opt;
        opt.databasePath = tmp_.filePath("seeker.db");
        opt.offerRecovery = false;
        MainWindow next(opt);
        QVERIFY(next.recover(orphans[0].first, orphans[0].second));
        QVERIFY(next.document()->scenario() == unsaved);
        QVERIFY(next.document()->isModified());
        QCOMPARE(next.document()->filePath(), shipped("env1.json"));
        QVERIFY(!QFile::exists(dead));
        next.document()->undoStack()->setClean();
        next.document()->reset(Scenario{}, {});
    }

    void killedMidEditTheAutosaveBringsTheWorkBack() {
        // A real Seeker window in another process, edited continuously, killed with SIGKILL.
        QProcess child;
        child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        child.start(QCoreApplication::applicationFilePath(), {"--edit-until-killed", tmp_.filePath("child.db")});
        QVERIFY(child.waitForStarted());
        const QString file = MainWindow::autosaveDirectory() + QString("/autosave-%1.json").arg(child.processId());
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(file), 30000);
        QTest::qWait(1700);  // more edits, another autosave or two, then the kill lands mid-edit
        ::kill(pid_t(child.processId()), SIGKILL);
        QVERIFY(child.waitForFinished(10000));  // reaped: a zombie would still count as running
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QString origin;
        bool found = false;
        for (const auto& [f, o] : MainWindow::orphanedAutosaves())
            if (f == file) found = true, origin = o;
        QVERIFY2(found, qPrintable(file));
        QCOMPARE(origin, shipped("env1.json"));
        MainWindowOptions opt;
        opt.databasePath = tmp_.filePath("seeker.db");
        opt.offerRecovery = false;
        MainWindow next(opt);
        QVERIFY(next.recover(file, origin));
        const Scenario& back = next.document()->scenario();
        const size_t before = loadScenarioFile(shipped("env1.json").toStdString()).value->obstacles.size();
        QVERIFY2(back.obstacles.size() >= before + 3, qPrintable(QString::number(back.obstacles.size())));
        QVERIFY(next.document()->isModified());
        QCOMPARE(next.document()->filePath(), shipped("env1.json"));
        // The first edit covered the UAV's start: an unfinished scene comes back all the same.
        QVERIFY(!next.document()->isValid());
        QVERIFY(!QFile::exists(file));
        next.document()->undoStack()->setClean();
        next.document()->reset(Scenario{}, {});
    }

    void anUnfinishedSceneSavesAndReopens() {
        ScenarioDocument* doc = w_->document();
        QVERIFY(w_->openFile(shipped("env1.json"), false));
        const Vec2 start = doc->scenario().uav.start;
        w_->scene()->addObstacle(CircleObstacle{start, 1.0}, "over the start");
        QVERIFY(!doc->isValid());
        QString err;
        QVERIFY2(doc->saveAs(tmp_.filePath("draft.json"), err), qPrintable(err));
        QVERIFY2(w_->openFile(tmp_.filePath("draft.json"), false), "a draft the editor saved must reopen in it");
        QVERIFY(!doc->isValid());
        // Tools that fly it still refuse it, naming the problem.
        QVERIFY(!loadScenarioFile(tmp_.filePath("draft.json").toStdString()).ok());
    }

    void trainsFromThePanelWithLiveCurves() {
        QVERIFY(w_->openFile(shipped("env1.json"), false));
        TrainingPanel* t = w_->training();
        QSignalSpy finished(t, &TrainingPanel::trainingFinished);
        QSignalSpy trail(t, &TrainingPanel::trailChanged);
        TrainConfig c;
        c.episodes = 12;
        c.hiddenUnits = 32;
        c.evalEvery = 6;
        c.evalEpisodes = 3;
        QString err;
        QVERIFY2(t->start(c, tmp_.filePath("panel.ckpt"), err), qPrintable(err));
        QVERIFY(t->isRunning());
        QVERIFY(!t->start(c, tmp_.filePath("again.ckpt"), err));  // one run at a time
        QVERIFY(finished.wait(120000));
        const auto o = finished.takeFirst().at(0).value<seeker::TrainOutcome>();
        QCOMPARE(int(o.status), int(TrainStatus::Completed));
        QCOMPARE(t->pointCount("episode reward"), 12);
        QCOMPARE(t->pointCount("evaluation success %"), 2);
        QVERIFY(trail.count() > 0);
        // Its episodes were flown again in the live view (env1 has no belief to draw).
        QTRY_VERIFY_WITH_TIMEOUT(t->liveView()->hasEpisode(), 10000);
        QVERIFY(t->liveView()->readout().startsWith("step "));
        // When the run ends the episode on show plays to its end and says so (it stayed on a
        // half-shown "episode 1" before).
        QTRY_VERIFY_WITH_TIMEOUT(t->liveView()->title().endsWith("(training completed)"), 10000);
        QCOMPARE(t->liveView()->shownStep(), t->liveView()->steps());
        QVERIFY(!t->isRunning());
        QVERIFY(QFile::exists(tmp_.filePath("panel.ckpt")));
        Status serr;
        auto store = Store::open(tmp_.filePath("seeker.db").toStdString(), Store::Mode::ReadOnly, serr);
        QVERIFY(store);
        auto run = store->run(o.runId);
        QVERIFY(run.has_value());
        QCOMPARE(QString::fromStdString(run->status), QString("completed"));
        QCOMPARE(store->metricSeries(o.runId, Series::EpisodeReward).size(), size_t(12));
        // A past run's curves come back from the database, and its policy can be flown.
        QVERIFY(t->showRun(o.runId));
        QCOMPARE(t->pointCount("episode reward"), 12);
        QCOMPARE(t->policyOfRun(o.runId), tmp_.filePath("panel.ckpt"));
        // Offered to the comparison when training ended, not swapped in: the field keeps what it had
        // until the operator accepts.
        QVERIFY(w_->comparison()->policyFile() != tmp_.filePath("panel.ckpt"));
        QCOMPARE(w_->comparison()->offeredPolicy(), tmp_.filePath("panel.ckpt"));
        QVERIFY(w_->comparison()->offerButton()->isVisibleTo(w_->comparison()));
        QVERIFY(!w_->comparison()->offerLearnedButton()->isVisibleTo(w_->comparison()));  // a per-map policy: not for the learned planners
        w_->comparison()->offerButton()->click();
        QCOMPARE(w_->comparison()->policyFile(), tmp_.filePath("panel.ckpt"));
        QVERIFY(!w_->comparison()->offerButton()->isVisibleTo(w_->comparison()));
    }

    void cancelAndPauseAreCleanAndPrompt() {
        QVERIFY(w_->openFile(shipped("env4.json"), false));
        TrainingPanel* t = w_->training();
        QSignalSpy finished(t, &TrainingPanel::trainingFinished);
        QSignalSpy progressed(t, &TrainingPanel::progressed);
        TrainConfig c;
        c.episodes = 1000000;
        c.hiddenUnits = 32;
        QString err;
        QVERIFY(t->start(c, tmp_.filePath("cancel.ckpt"), err));
        QVERIFY(progressed.wait(60000));
        t->setPaused(true);
        QTest::qWait(300);
        const int during = progressed.count();
        QTest::qWait(500);
        QCOMPARE(progressed.count(), during);  // paused: no episode finishes
        t->setPaused(false);
        QVERIFY(progressed.wait(60000));
        t->cancel();
        QVERIFY(finished.wait(10000));
        const auto o = finished.takeFirst().at(0).value<seeker::TrainOutcome>();
        QCOMPARE(int(o.status), int(TrainStatus::Cancelled));
        QVERIFY(QFile::exists(tmp_.filePath("cancel.ckpt")));
    }

    void closingTheWindowMidTrainingLosesNothing() {
        QVERIFY(w_->openFile(shipped("env2.json"), false));
        TrainingPanel* t = w_->training();
        QSignalSpy progressed(t, &TrainingPanel::progressed);
        TrainConfig c;
        c.episodes = 1000000;
        c.hiddenUnits = 32;
        QString err;
        QVERIFY(t->start(c, tmp_.filePath("closed.ckpt"), err));
        while (progressed.count() < 15) QVERIFY(progressed.wait(60000));
        w_->close();  // the document is unmodified: no question asked
        QVERIFY(!t->isRunning());
        Status serr;
        auto store = Store::open(tmp_.filePath("seeker.db").toStdString(), Store::Mode::ReadWrite, serr);
        QVERIFY(store);
        QCOMPARE(QString::fromStdString(store->integrityCheck()), QString("ok"));
        const auto runs = store->runs();
        QVERIFY(!runs.empty());
        const auto& last = runs.back();
        QCOMPARE(QString::fromStdString(last.status), QString("cancelled"));
        QVERIFY(store->metricSeries(last.id, "episode_reward").size() >= 15);  // every finished episode was kept
        QVERIFY(QFile::exists(tmp_.filePath("closed.ckpt")));
    }

    void comparisonMatchesTheEngineAndReplaysDeterministically() {
        QVERIFY(w_->openFile(shipped("env1.json"), false));
        TrainConfig c;
        c.episodes = 40;
        c.hiddenUnits = 32;
        c.evalEvery = 20;
        c.evalEpisodes = 3;
        const QString policy = tmp_.filePath("cmp.ckpt");
        TrainingSession session(w_->document()->scenario(), c, policy.toStdString());
        QCOMPARE(int(session.run().status), int(TrainStatus::Completed));
        CompareView* v = w_->comparison();
        QString err;
        QVERIFY2(v->compare(policy, 5, 4, err, /*wait=*/true), qPrintable(err));
        QVERIFY(v->result().has_value());
        // The same numbers as the engine's evaluation (what seeker-cli compare prints) on seeds 5..8.
        Environment env(w_->document()->scenario());
        Status serr;
        auto ddpg = makeTrainedPolicy(policy.toStdString(), env, serr);
        QVERIFY(ddpg);
        auto bench = makePlanner("dijkstra", env);
        EvalConfig ec;
        ec.episodes = 4;
        ec.seed = 5;
        const auto sd = evaluate(env, *ddpg, ec).summary(), sb = evaluate(env, *bench, ec).summary();
        QTableWidget* t = v->summaryTable();
        QCOMPARE(t->item(0, 0)->text(), QString("ddpg"));
        QCOMPARE(t->item(0, 3)->text(), QString::number(sd.pathLength.mean, 'f', 2));
        QCOMPARE(t->item(1, 0)->text(), QString("dijkstra"));
        QCOMPARE(t->item(1, 3)->text(), QString::number(sb.pathLength.mean, 'f', 2));
        QCOMPARE(t->item(1, 1)->text(), QString::number(sb.successRate.mean, 'f', 1));
        QCOMPARE(t->item(2, 0)->text(), QString("paper DDPG"));  // env1 is one of the paper's scenarios
        QCOMPARE(v->episodeTable()->rowCount(), 4);
        QCOMPARE(v->episodeTable()->item(2, 0)->text(), QString("7"));
        // The verdict says who did better, as the engine's judge does.
        const Verdict verdict = judge(summarizePlanner(v->result()->ddpg), summarizePlanner(v->result()->bench));
        QCOMPARE(v->verdictText(), QString::fromStdString(verdict.sentence + seedNoiseClause(v->result()->ddpg, v->result()->bench)));
        QVERIFY(v->verdictText().contains("seed noise"));
        QVERIFY(v->verdictText().contains("did better") || v->verdictText().startsWith("Neither"));
        // Replaying an episode is deterministic, and its last step shows the outcome.
        v->showEpisode(1);
        v->setStep(2);
        const QString a = v->readout(1);
        v->setStep(0);
        v->setStep(2);
        QCOMPARE(v->readout(1), a);
        v->setStep(v->stepCount());
        const int visited = v->result()->bench.episodes[1].outcome.visited;
        QVERIFY(v->readout(1).contains(QString("visited %1/3").arg(visited)));
        // The comparison was stored as a run.
        auto store = Store::open(tmp_.filePath("seeker.db").toStdString(), Store::Mode::ReadOnly, serr);
        QVERIFY(store);
        qint64 compareRun = 0;
        for (const auto& r : store->runs())
            if (r.kind == "compare") compareRun = r.id;
        QVERIFY(compareRun > 0);
        // Its report: the table's values in the HTML, two pages or more in the PDF.
        QVERIFY2(writeReport(tmp_.filePath("seeker.db"), compareRun, tmp_.filePath("r.html"), err), qPrintable(err));
        QFile html(tmp_.filePath("r.html"));
        QVERIFY(html.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(html.readAll());
        QVERIFY(text.contains("<td>" + t->item(0, 3)->text() + "</td>"));
        QVERIFY(text.contains("<td>" + t->item(1, 3)->text() + "</td>"));
        QVERIFY(text.contains("paper DDPG"));
        QVERIFY(text.contains("<h2>Verdict</h2>"));  // the title page says who did better
        QVERIFY(text.contains("did better") || text.contains("Neither"));
        // The same verdict as the dock's, with its seed-noise interval, and the settings say which
        // planner it was measured against and on how many episodes.
        QVERIFY2(text.contains("95 % interval") && text.contains("seed noise"), qPrintable(text.left(4000)));
        QVERIFY2(text.contains(v->verdictText().toHtmlEscaped()), qPrintable(v->verdictText()));
        QVERIFY2(text.contains("<tr><td>planner</td><td>" + v->planner() + "</td></tr>"), qPrintable(text.left(4000)));
        QVERIFY(text.contains(QString("<tr><td>evaluation episodes</td><td>%1</td></tr>").arg(v->result()->ddpg.episodes.size())));
        QVERIFY2(writeReport(tmp_.filePath("seeker.db"), compareRun, tmp_.filePath("r.pdf"), err), qPrintable(err));
        QFile pdf(tmp_.filePath("r.pdf"));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        const QByteArray bytes = pdf.readAll();
        QVERIFY(bytes.startsWith("%PDF"));
        QVERIFY(bytes.count("/Type /Page\n") + bytes.count("/Type /Page\r") + bytes.count("/Type /Page ") >= 2);
        // No page whose text is only a heading (each section starts a page; pdftotext reads them).
        QProcess info;
        info.start("pdfinfo", {tmp_.filePath("r.pdf")});
        QVERIFY2(info.waitForFinished(30000) && info.exitCode() == 0, "pdfinfo (poppler-utils) is needed");
        const int pages = QString::fromUtf8(info.readAllStandardOutput()).section("Pages:", 1).trimmed().section('\n', 0, 0).toInt();
        QVERIFY(pages >= 2);
        for (int page = 1; page <= pages; ++page) {
            QProcess text;
            text.start("pdftotext", {"-f", QString::number(page), "-l", QString::number(page), tmp_.filePath("r.pdf"), "-"});
            QVERIFY(text.waitForFinished(30000));
            QStringList lines;
            for (const QString& l : QString::fromUtf8(text.readAllStandardOutput()).split('\n'))
                if (!l.trimmed().isEmpty()) lines << l.trimmed();
            QVERIFY2(lines.size() >= 3, qPrintable(QString("page %1 holds only: %2").arg(page).arg(lines.join(" / "))));
        }
        QVERIFY(QString::fromUtf8(bytes).size() > 0);
        // The disk fills during an export: a clear error naming the file, the older report intact.
        QVERIFY2(writeReport(tmp_.filePath("seeker.db"), compareRun, tmp_.filePath("r.csv"), err), qPrintable(err));
        for (const char* name : {"r.pdf", "r.html", "r.csv"}) {
            QFile before(tmp_.filePath(name));
            QVERIFY(before.open(QIODevice::ReadOnly));
            const QByteArray old = before.readAll();
            before.close();
            bool written = true;
            {
                seeker::test::FileSizeCap disk(64);
                written = writeReport(tmp_.filePath("seeker.db"), compareRun, tmp_.filePath(name), err);
            }
            QVERIFY2(!written, name);
            QVERIFY2(err.contains(name) && err.contains("write failed"), qPrintable(err));
            QFile after(tmp_.filePath(name));
            QVERIFY(after.open(QIODevice::ReadOnly));
            QCOMPARE(after.readAll(), old);
            QVERIFY(!QFile::exists(tmp_.filePath(name) + ".tmp-" + QString::number(QCoreApplication::applicationPid())));
        }
        // Another mission opened: the comparison of env1 is not shown over it (issue 29: the last
        // comparison's replays and verdict stayed on screen for a different map).
        QVERIFY(w_->openFile(shipped("env2.json"), false));
        QVERIFY(!v->result().has_value());
        QCOMPARE(v->summaryTable()->rowCount(), 0);
        QCOMPARE(v->episodeTable()->rowCount(), 0);
        QVERIFY(v->verdictText().isEmpty());
        // One still running when another mission opens is stored, not shown.
        QVERIFY(w_->openFile(shipped("env1.json"), false));
        QVERIFY2(v->compare(policy, 9, 2, err), qPrintable(err));
        QVERIFY(w_->openFile(shipped("env2.json"), false));
        QSignalSpy finished(v, &CompareView::comparisonFinished);
        QTRY_VERIFY_WITH_TIMEOUT(!v->running(), 120000);
        QVERIFY(!v->result().has_value());
        QCOMPARE(finished.count(), 0);
        QVERIFY2(v->statusText().contains("The previous mission's comparison finished, stored as run"), qPrintable(v->statusText()));
        // A read-only folder: refused with the system's reason, the older report untouched.
        QDir().mkpath(tmp_.filePath("ro"));
        QVERIFY2(writeReport(tmp_.filePath("seeker.db"), compareRun, tmp_.filePath("ro/r.pdf"), err), qPrintable(err));
        {
            seeker::test::ReadOnlyDir ro(tmp_.filePath("ro").toStdString());
            QVERIFY(!writeReport(tmp_.filePath("seeker.db"), compareRun, tmp_.filePath("ro/r.pdf"), err));
        }
        QVERIFY2(err.contains("ro/r.pdf") && err.contains("Permission denied"), qPrintable(err));
        QFile kept(tmp_.filePath("ro/r.pdf"));
        QVERIFY(kept.open(QIODevice::ReadOnly) && kept.readAll().startsWith("%PDF"));
        QVERIFY(!writeReport(tmp_.filePath("seeker.db"), 999999, tmp_.filePath("x.pdf"), err));
        QVERIFY(err.contains("no run 999999"));
        // Against another planner: its row and its title; no paper rows, which are Dijkstra's.
        v->setPlanner("lawnmower");
        QCOMPARE(v->planner(), QString("lawnmower"));
        QVERIFY2(v->compare(policy, 5, 2, err, /*wait=*/true), qPrintable(err));
        QCOMPARE(t->item(1, 0)->text(), QString("lawnmower"));
        QCOMPARE(t->rowCount(), 2);
        // An edited env1 is not the paper's map: no paper rows beside Dijkstra either.
        v->setPlanner("dijkstra");
        Scenario edited = w_->document()->scenario();
        edited.episode.maxSteps = 150;
        QVERIFY(!paperRowFor(edited));
        QVERIFY(paperRowFor(w_->document()->scenario()));
    }

    void tallPanelsDoNotForceTheBottomDocksTall() {
        // The training and comparison panels scroll inside their docks, so the bottom dock area
        // (and with it the window) need not be as tall as they are: a laptop screen keeps its map.
        for (const char* name : {"dock.training", "dock.comparison"}) {
            auto* dock = w_->findChild<QDockWidget*>(name);
            QVERIFY(dock);
            QVERIFY2(dock->minimumSizeHint().height() < 200, qPrintable(QString("%1: %2").arg(name).arg(dock->minimumSizeHint().height())));
        }
        QVERIFY(w_->minimumSizeHint().height() < 700);
    }

    void generatorDialogAppliesClutter() {
        GeneratorDialog dlg(w_->document()->scenario());
        dlg.setLevelAndSeed(3, 7);
        QVERIFY(dlg.result().has_value());
        QCOMPARE(dlg.result()->obstacles.size(), size_t(16));
        dlg.setLevelAndSeed(4, 7);
        QCOMPARE(dlg.result()->obstacles.size(), size_t(24));
    }

    // Issue 13's desktop: a GIS import, the background image, latitude and longitude under the
    // cursor, the scale bar in metres, the measure tool, and a flight plan written.
    void geoReferencedMapsInTheEditor() {
        GeoActions* geo = w_->geo();
        QVERIFY(!geo->cursorText(QPointF(1, 2)).contains(" N,"));  // abstract units: no latitude
        QString err, notes;
        const QString gis = QString(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof.geojson";
        QVERIFY2(geo->importGis(gis, 10, 3, 0, err, notes), qPrintable(err));
        const Scenario& s = w_->document()->scenario();
        QVERIFY(s.geo.has_value());
        QCOMPARE(s.obstacles.size(), size_t(7));
        QVERIFY(w_->document()->isModified());  // an import is new, unsaved work
        QCOMPARE(w_->view()->metresPerUnit(), 10.0);
        const QString at = geo->cursorText(QPointF(0, 0));
        QVERIFY2(at.contains("52.4688") && at.contains(" N,") && at.contains(" E"), qPrintable(at));
        // A refused import leaves the document as it was and says why in words.
        QVERIFY(!geo->importGis(QString(SEEKER_TEST_DATA_DIR) + "/determinism.json", 10, 3, 0, err, notes));
        QVERIFY2(err.contains("GDAL cannot read") || err.contains("no "), qPrintable(err));
        QCOMPARE(w_->document()->scenario().obstacles.size(), size_t(7));
        // The background GeoTIFF (UTM 33N) lands on the map where the map is.
        QVERIFY2(geo->loadBackground(QString(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof-basemap.tif", err), qPrintable(err));
        QVERIFY(w_->scene()->hasBackgroundImage());
        QVERIFY(!geo->loadBackground(gis, err));  // vector data is no image
        // Scale bar: 1, 2 or 5 x 10^k metres; the measure reads metres and units.
        QString label;
        const double units = MapView::scaleBarUnits(2.0, 10.0, label);  // 2 px a unit: 140 px = 700 m
        QCOMPARE(label, QString("500 m"));
        QCOMPARE(units, 50.0);
        MapView::scaleBarUnits(0.05, 10.0, label);
        QCOMPARE(label, QString("20 km"));
        MapView::scaleBarUnits(10.0, 0.0, label);
        QCOMPARE(label, QString("10 units"));
        QCOMPARE(w_->view()->distanceText(93.22), QString("932.2 m (93.22 units)"));
        w_->view()->setMeasuring(true);
        QSignalSpy measured(w_->view(), &MapView::measured);
        drag(QPointF(20, 20), QPointF(50, 60));
        QCOMPARE(measured.count(), 1);
        const QString said = measured.at(0).at(0).toString();  // "Distance: 499.7 m (49.97 units)": 50 units, to a pixel
        const double metres = said.section(' ', 1, 1).toDouble();
        QVERIFY2(std::fabs(metres - 500.0) < 5.0 && said.contains(" m (") && said.contains(" units)"), qPrintable(said));
        // and the compass bearing of the line, as the geo-reference turns the map's axes.
        const QString bearing = said.section("bearing ", 1, 1).left(3);
        const double expect = bearingOf(*s.geo, Vec2(30, 40));
        QVERIFY2(std::fabs(bearing.toDouble() - expect) <= 1.0 || std::fabs(bearing.toDouble() - expect) >= 359.0,
                 qPrintable(said + " against " + QString::number(expect)));
        QCOMPARE(s.obstacles.size(), size_t(7));  // measuring edits nothing
        w_->view()->setMeasuring(false);
        QCOMPARE(w_->view()->dragMode(), QGraphicsView::RubberBandDrag);
        const QString plan = tmp_.filePath("t.plan");
        QVERIFY2(geo->planFlight("expanding-square", 2, err), qPrintable(err));
        QVERIFY2(geo->writeFlight(plan, "plan", FlightOptions{}, err), qPrintable(err));
        QVERIFY(QFile(plan).size() > 1000);
        // Without a geo-reference there is nothing to export, and the user is told how to add one.
        w_->document()->reset(Scenario{}, {});
        QVERIFY(!geo->planFlight("lawnmower", 1, err));
        QVERIFY(err.contains("Import GIS"));
        QVERIFY(!geo->writeFlight(tmp_.filePath("n.plan"), "plan", FlightOptions{}, err));
        QVERIFY(!QFile::exists(tmp_.filePath("n.plan")));
    }

    // Issue 29, item 9: a polygon's vertices are edited after drawing: an obstacle's and an
    // area's, each drag one undoable command.
    void aPolygonsVerticesAreDraggedAfterDrawing() {
        w_->document()->reset(Scenario{}, {});
        w_->view()->fitWorld();
        QApplication::processEvents();
        useTool(Tool::Select, QGraphicsView::RubberBandDrag);
        w_->scene()->addObstacle(PolygonObstacle{{{20, 20}, {30, 20}, {30, 28}, {22, 30}}}, "Add polygon");
        w_->scene()->setSelection({{Part::Obstacle, 0}});
        ScenarioDocument* doc = w_->document();
        const int before = doc->undoStack()->index();
        drag(QPointF(30, 28), QPointF(34, 31));
        const auto& pts = std::get<PolygonObstacle>(doc->scenario().obstacles[0]).points;
        QCOMPARE(pts[2], Vec2(34, 31));
        QCOMPARE(pts[0], Vec2(20, 20));  // the others stay
        QCOMPARE(doc->undoStack()->index(), before + 1);
        doc->undoStack()->undo();
        QCOMPARE(std::get<PolygonObstacle>(doc->scenario().obstacles[0]).points[2], Vec2(30, 28));
        // The targets' prior area drawn as a polygon: its vertex dragged the same way.
        Scenario s = doc->scenario();
        s.targets.prior = Area::polygon({{5, 40}, {15, 40}, {15, 50}, {5, 50}});
        doc->apply("Set the prior", s);
        w_->scene()->setSelection({{Part::StartZone, -1}});
        drag(QPointF(15, 50), QPointF(18, 52));
        QCOMPARE(doc->scenario().targets.prior.points[2], Vec2(18, 52));
        // A rectangle has no vertices to drag: pressing its corner moves it as before.
        QCOMPARE(w_->scene()->vertexAt(QPointF(1000, 1000)), -1);
    }

    // Issue 29: a geo mission's selection in real units: lengths in metres, the centre in
    // latitude and longitude, typed to move it (one undoable edit); nonsense refused in place.
    void aGeoMissionsObstacleIsEditedInMetresAndLatitudeLongitude() {
        QVERIFY(w_->openFile(shipped("geo-tempelhof.json"), false));
        ScenarioDocument* doc = w_->document();
        const Scenario& s = doc->scenario();
        int circle = -1;
        for (int i = 0; i < int(s.obstacles.size()) && circle < 0; ++i)
            if (std::holds_alternative<CircleObstacle>(s.obstacles[size_t(i)])) circle = i;
        QVERIFY(circle >= 0);
        w_->scene()->setSelection({{Part::Obstacle, circle}});
        QApplication::processEvents();
        const double mpu = s.geo->metresPerUnit, r = std::get<CircleObstacle>(s.obstacles[size_t(circle)]).radius;
        auto* radius = w_->findChild<QDoubleSpinBox*>("selection:radius");
        QVERIFY(radius);
        QCOMPARE(radius->suffix(), QString(" m"));
        QVERIFY(std::fabs(radius->value() - r * mpu) < 0.06);
        radius->setValue(r * mpu + 20);  // 20 m more
        QVERIFY(std::fabs(std::get<CircleObstacle>(doc->scenario().obstacles[size_t(circle)]).radius - (r + 20 / mpu)) < 1e-6);
        QApplication::processEvents();
        auto* place = w_->findChild<QLineEdit*>("selection:position");
        QVERIFY(place);
        QVERIFY2(place->text().contains(" N, ") && place->text().contains(" E"), qPrintable(place->text()));
        const int before = doc->undoStack()->index();
        place->setText("52.4712, 13.4031");
        emit place->editingFinished();
        Status err;
        const auto t = GeoTransform::make(*doc->scenario().geo, err);
        const Vec2 want = t->toMap({52.4712, 13.4031});
        QVERIFY((std::get<CircleObstacle>(doc->scenario().obstacles[size_t(circle)]).center - want).norm() < 1e-6);
        QCOMPARE(doc->undoStack()->index(), before + 1);
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        place = w_->findChild<QLineEdit*>("selection:position");
        place->setText("north of here");
        emit place->editingFinished();
        QCOMPARE(doc->undoStack()->index(), before + 1);  // nothing moved
        QVERIFY(place->toolTip().contains("Not a place"));
        // A length parameter in metres: the sensor's radius, typed in metres, stored in units.
        auto* fo = w_->findChild<QDoubleSpinBox*>("param:sensing.fo_radius");
        QVERIFY(fo);
        QCOMPARE(fo->suffix(), QString(" m"));
        QVERIFY(std::fabs(fo->value() - doc->scenario().sensing.foRadius * mpu) < 1e-3);
        fo->setValue(300.0);
        QVERIFY(std::fabs(doc->scenario().sensing.foRadius - 300.0 / mpu) < 1e-9);
        auto* k = w_->findChild<QDoubleSpinBox*>("param:sensing.d_min");
        QVERIFY(k);
        QCOMPARE(k->suffix(), QString());  // not a length
        // A point parameter (the UAV's start, once it is a point): its latitude and longitude typed.
        Scenario point = doc->scenario();
        point.uav.startArea.reset();
        point.uav.start = Vec2(10, 10);
        doc->apply("UAV start as a point", point);
        QApplication::processEvents();
        auto* start = w_->findChild<QLineEdit*>("place:uav.start");
        QVERIFY(start && start->isVisibleTo(w_.get()));
        QCOMPARE(start->text(), QString::fromStdString(formatLatLon(t->toWgs84(Vec2(10, 10)))));
        start->setText("52.4701 N, 13.3990 E");
        emit start->editingFinished();
        QVERIFY((doc->scenario().uav.start - t->toMap({52.4701, 13.3990})).norm() < 1e-6);
        doc->undoStack()->undo();
        QCOMPARE(doc->scenario().uav.start, Vec2(10, 10));
        QCOMPARE(start->text(), QString::fromStdString(formatLatLon(t->toWgs84(Vec2(10, 10)))));
        // A map without a geo-reference: map units, no place row.
        QVERIFY(w_->openFile(shipped("env1.json"), false));
        w_->scene()->setSelection({{Part::Obstacle, 0}});
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);  // the previous selection's editors
        QVERIFY(!w_->findChild<QLineEdit*>("selection:position"));
        QCOMPARE(w_->findChild<QDoubleSpinBox*>("selection:centre x")->suffix(), QString());
        QVERIFY(!w_->findChild<QLineEdit*>("place:uav.start")->isVisibleTo(w_.get()));
        fo = w_->findChild<QDoubleSpinBox*>("param:sensing.fo_radius");
        QVERIFY(fo);
        QCOMPARE(fo->suffix(), QString());
        QVERIFY(std::fabs(fo->value() - w_->document()->scenario().sensing.foRadius) < 1e-4);
    }

    // Issue 29: offline base maps (an MBTiles file here; tile folders share the reader, tested in
    // the geo tests) remembered for the mission's file and brought back when it opens again.
    void aBaseMapIsRememberedWithItsMission() {
        const QString mission = tmp_.filePath("base.json"), tiles = tmp_.filePath("base.mbtiles");
        QFile::remove(mission);
        QVERIFY(QFile::copy(shipped("geo-tempelhof.json"), mission));
        QProcess gdal;
        gdal.start("gdal_translate", {"-q", "-of", "MBTiles", QString(SEEKER_TEST_DATA_DIR) + "/gis/tempelhof-basemap.tif", tiles});
        QVERIFY(gdal.waitForFinished(60000) && gdal.exitCode() == 0);
        QVERIFY(w_->openFile(mission, false));
        QString err;
        QVERIFY2(w_->geo()->loadBackground(tiles, err), qPrintable(err));
        QVERIFY(w_->scene()->hasBackgroundImage());
        QVERIFY(w_->openFile(shipped("field1.json"), false));
        QVERIFY(!w_->scene()->hasBackgroundImage());  // not carried over to another mission
        QVERIFY(w_->openFile(mission, false));
        QVERIFY(w_->scene()->hasBackgroundImage());  // and back with its own
        QCOMPARE(w_->geo()->backgroundPath(), QFileInfo(tiles).absoluteFilePath());
        // A base map that is not there on opening: said, and still remembered for when it is.
        QVERIFY(QFile::rename(tiles, tiles + ".away"));
        QSignalSpy said(w_->geo(), &GeoActions::status);
        QVERIFY(w_->openFile(mission, false));
        QVERIFY(!w_->scene()->hasBackgroundImage());
        QVERIFY(!said.isEmpty() && said.last().at(0).toString().contains("was not shown"));
        QVERIFY(QFile::rename(tiles + ".away", tiles));
        QVERIFY(w_->openFile(mission, false));
        QVERIFY(w_->scene()->hasBackgroundImage());
        // Cleared: forgotten.
        w_->geo()->clearBackground();
        QVERIFY(w_->openFile(mission, false));
        QVERIFY(!w_->scene()->hasBackgroundImage());
    }

    // A trained policy file flies the flight as a planner does: chosen as "Policy file: NAME" (one
    // entry, the newest choice), flown in the background, named in the summary with its file; a
    // file that is not a policy plans nothing and says why.
    void theFlightPanelFliesAPolicyFile() {
        QVERIFY(w_->openFile(shipped("geo-tempelhof.json"), false));
        ScenarioDocument* doc = w_->document();
        auto* panel = w_->findChild<FlightPanel*>();
        auto* planner = w_->findChild<QComboBox*>("flight.planner");
        auto* summary = w_->findChild<QLabel*>("flight.summary");
        QVERIFY(panel && planner && summary);
        QVERIFY(planner->findText("Trained policy file...") >= 0);
        QVERIFY(panel->policyFile().isEmpty());
        const QString policy = QString::fromStdString(shippedGeneralistPolicy());
        panel->setPolicyFile(policy);
        QCOMPARE(planner->currentText(), QString("Policy file: generalist.policy"));
        QCOMPARE(panel->policyFile(), policy);
        panel->plan();
        QTRY_VERIFY_WITH_TIMEOUT(doc->flight().has_value(), 60000);
        QCOMPARE(QString::fromStdString(doc->flight()->planner), QString("generalist from generalist.policy"));
        QTRY_VERIFY_WITH_TIMEOUT(summary->text().startsWith("generalist from generalist.policy, seed 1:"), 10000);
        // Another file replaces the entry; a scenario is no policy: nothing flown, the reason said.
        const QString scenario = shipped("geo-tempelhof.json");
        panel->setPolicyFile(scenario);
        QCOMPARE(planner->findText("Policy file: generalist.policy"), -1);
        QCOMPARE(planner->currentText(), QString("Policy file: geo-tempelhof.json"));
        const int before = doc->undoStack()->index();
        panel->plan();
        QTRY_VERIFY_WITH_TIMEOUT(summary->text().startsWith("No flight planned: "), 30000);
        QCOMPARE(doc->undoStack()->index(), before);  // the flight before it stays
        QVERIFY(doc->flight().has_value());
        // A planner by name again: no file passed.
        planner->setCurrentText("lawnmower");
        QVERIFY(panel->policyFile().isEmpty());
    }

    // Issue 29: the flight on the map before export, its waypoints dragged, inserted, deleted and
    // given their altitude, every edit undoable, the checks kept up to date, written as edited.
    void theFlightOnTheMapIsEditedUndoneAndExportedAsEdited() {
        QVERIFY(w_->openFile(shipped("geo-tempelhof.json"), false));
        ScenarioDocument* doc = w_->document();
        auto* panel = w_->findChild<FlightPanel*>();
        QVERIFY(panel);
        auto* table = w_->findChild<QTableWidget*>("flight.waypoints");
        auto* checks = w_->findChild<QLabel*>("flight.checks");
        QVERIFY(table && checks);
        QString err;
        QVERIFY2(w_->geo()->planFlight("lawnmower", 1, err), qPrintable(err));
        QVERIFY(doc->flight().has_value());
        const FlownEpisode planned = *doc->flight();
        QVERIFY(planned.path.size() > 8);
        QCOMPARE(table->rowCount(), int(planned.path.size()));
        // The narrow columns fit their contents once filled (sized once a refresh, not at each cell).
        for (int c : {0, 2, 3}) {
            QCOMPARE(table->horizontalHeader()->sectionResizeMode(c), QHeaderView::ResizeToContents);
            int widest = 0;
            for (int r = 0; r < table->rowCount(); ++r) widest = std::max(widest, table->fontMetrics().horizontalAdvance(table->item(r, c)->text()));
            QVERIFY(table->horizontalHeader()->sectionSize(c) > widest);
        }
        QVERIFY2(checks->text().contains("Pre-flight checks"), qPrintable(checks->text()));
        const int base = doc->undoStack()->index();
        // Zoomed in so that the waypoints are far apart on screen, as an operator would.
        useTool(Tool::Select, QGraphicsView::RubberBandDrag);
        w_->view()->setTransform(QTransform::fromScale(40, -40));
        const Vec2 w3 = planned.path[3];
        w_->view()->centerOn(w3.x(), w3.y());
        QApplication::processEvents();
        const QPointF to = w_->scene()->snapped(QPointF(w3.x() + 1.0, w3.y() + 1.5));  // the grid's snap, as any drag
        drag(QPointF(w3.x(), w3.y()), to);
        QCOMPARE(doc->undoStack()->index(), base + 1);  // the drag is one command, and one edit
        QCOMPARE(doc->flight()->edits, 1);
        QCOMPARE(doc->flight()->path[3], Vec2(to.x(), to.y()));
        QCOMPARE(w_->scene()->selectedWaypoint(), 3);
        QCOMPARE(table->currentRow(), 3);  // the table follows the map
        // A double-click on a leg inserts a waypoint there; Delete removes the selected one.
        const Vec2 a = doc->flight()->path[3], b = doc->flight()->path[4], mid = 0.5 * (a + b);
        QVERIFY((b - a).norm() * 40 > 20);
        QTest::mouseDClick(viewport(), Qt::LeftButton, {}, at(mid.x(), mid.y()));
        QCOMPARE(doc->flight()->path.size(), planned.path.size() + 1);
        QCOMPARE(w_->scene()->selectedWaypoint(), 4);
        QVERIFY((doc->flight()->path[4] - mid).norm() < 0.5);  // snapped to the grid
        QTest::keyClick(viewport(), Qt::Key_Delete);
        QCOMPARE(doc->flight()->path.size(), planned.path.size());
        // View > Planned flight hides it (nothing to drag then) and shows it again.
        QAction* show = nullptr;
        for (QAction* act : w_->findChildren<QAction*>())
            if (act->text() == "Planned &flight") show = act;
        QVERIFY(show && show->isChecked());
        const QPointF w2(doc->flight()->path[2].x(), doc->flight()->path[2].y());
        QCOMPARE(w_->scene()->waypointAt(w2), 2);
        show->trigger();
        QVERIFY(!w_->scene()->showFlight());
        QCOMPARE(w_->scene()->waypointAt(w2), -1);
        show->trigger();
        QVERIFY(w_->scene()->showFlight());
        QCOMPARE(w_->scene()->waypointAt(w2), 2);
        // An altitude typed into the table: the checks say the range; too high a one names its waypoint.
        table->item(2, 2)->setData(Qt::EditRole, 80.0);
        QCOMPARE(waypointAltitude(*doc->flight(), 2, 0), 80.0);
        // Edits in quick succession are checked at most every 150 ms (the last one always).
        QTRY_VERIFY2(checks->text().contains("50 to 80 m above take-off"), qPrintable(checks->text()));
        table->item(5, 2)->setData(Qt::EditRole, 300.0);
        QTRY_VERIFY2(checks->text().contains("FAILED") && checks->text().contains("at waypoint 5 of"), qPrintable(checks->text()));
        doc->undoStack()->undo();
        QTRY_VERIFY2(!checks->text().contains("FAILED"), qPrintable(checks->text()));
        // The throttle itself, its interval made long enough to watch: an edit within it of the
        // last checks is not checked at once (a check on every edit would show it now), but when
        // the interval ends.
        panel->setChecksInterval(2000);
        table->item(5, 2)->setData(Qt::EditRole, 300.0);
        QVERIFY2(!checks->text().contains("FAILED"), qPrintable(checks->text()));
        QTRY_VERIFY2_WITH_TIMEOUT(checks->text().contains("at waypoint 5 of"), qPrintable(checks->text()), 10000);
        doc->undoStack()->undo();
        QTRY_VERIFY2_WITH_TIMEOUT(!checks->text().contains("FAILED"), qPrintable(checks->text()), 10000);
        panel->setChecksInterval(FlightPanel::kChecksMs);
        // The plan as edited: the moved waypoint where it was dragged, the altitude given.
        const QString plan = tmp_.filePath("edited.plan");
        QVERIFY2(w_->geo()->writeFlight(plan, "plan", panel->options(), err), qPrintable(err));
        QFile f(plan);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const auto j = nlohmann::json::parse(f.readAll().toStdString());
        const auto& items = j["mission"]["items"];
        Status st;
        const auto t = GeoTransform::make(*doc->scenario().geo, st);
        const LatLon want = t->toWgs84(Vec2(to.x(), to.y()));
        QCOMPARE(double(items[3]["params"][4]), want.lat);
        QCOMPARE(double(items[3]["params"][5]), want.lon);
        QCOMPARE(double(items[2]["Altitude"]), 80.0);
        QVERIFY(std::string(j["description"]).find("Edited by the operator") != std::string::npos);
        // Every edit undone: the flight as planned; the planning itself undone: no flight.
        while (doc->undoStack()->index() > base) doc->undoStack()->undo();
        QCOMPARE(doc->flight()->path, planned.path);
        QCOMPARE(doc->flight()->edits, 0);
        doc->undoStack()->undo();
        QVERIFY(!doc->flight().has_value());
        QCOMPARE(table->rowCount(), 0);
        // Another mission lets the flight go.
        doc->undoStack()->redo();
        QVERIFY(doc->flight().has_value());
        QVERIFY(w_->openFile(shipped("field1.json"), false));
        QVERIFY(!doc->flight().has_value());
        QCOMPARE(table->rowCount(), 0);
    }
};

namespace {
// The child of killedMidEditTheAutosaveBringsTheWorkBack: Seeker's main window on env1, an
// obstacle added every 40 ms through the editor's undoable command, autosaving every second,
// until the parent kills it.
int editUntilKilled(QApplication& app, const QString& database) {
    QStandardPaths::setTestModeEnabled(true);
    MainWindowOptions opt;
    opt.databasePath = database;
    opt.offerRecovery = false;
    opt.autosaveSeconds = 1;
    MainWindow w(opt);
    w.show();
    if (!w.openFile(shipped("env1.json"), false)) return 3;
    w.scene()->addObstacle(CircleObstacle{w.document()->scenario().uav.start, 1.0}, "over the start");
    int n = 0;
    QTimer edits;
    QObject::connect(&edits, &QTimer::timeout, &w, [&] {
        ++n;
        w.scene()->addObstacle(CircleObstacle{Vec2(5 + (n * 7) % 45, 30 + (n * 3) % 20), 0.5}, "edit");
    });
    edits.start(40);
    return app.exec();
}
}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    app.setAttribute(Qt::AA_Use96Dpi, true);  // as QTEST_MAIN does
    if (argc == 3 && QString(argv[1]) == "--edit-until-killed") return editUntilKilled(app, argv[2]);
    EditorTest t;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&t, argc, argv);
}
#include "test_editor.moc"
