#pragma once
// Seeker's main window: the map editor in the middle; properties, validation, library and
// history in docks (room for training and comparison panels); files with atomic saves, recent
// files, drag and drop, autosave and crash recovery.
#include <QMainWindow>
#include <QTimer>

class QAction;
class QActionGroup;
class QLabel;
class QListWidget;
class QMenu;

namespace seeker {
struct RunRecord;
}

namespace seeker::ui {

class ScenarioDocument;
class MapScene;
class MapView;
class PropertyPanel;
class LibraryPanel;
class TrainingPanel;
class CompareView;
class BenchmarkView;
class GeoActions;
class FlightPanel;

struct MainWindowOptions {
    QString databasePath;       // empty: the default database
    bool offerRecovery = true;  // ask about autosaves left by a crash
    int autosaveSeconds = 60;
};

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const MainWindowOptions& opt = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    ScenarioDocument* document() const { return doc_; }
    MapScene* scene() const { return scene_; }
    MapView* view() const { return view_; }
    PropertyPanel* properties() const { return props_; }
    LibraryPanel* library() const { return library_; }
    TrainingPanel* training() const { return training_; }
    CompareView* comparison() const { return compare_; }
    BenchmarkView* benchmark() const { return benchmark_; }
    GeoActions* geo() const { return geo_; }

    // Opens a file; a bad file opens nothing and shows the engine's message.
    bool openFile(const QString& path, bool showErrors = true);
    // A shipped example as a new, untitled document (File > Open example).
    bool openExample(const QString& path);
    // The first mission on screen when none was named: the last one opened (the recent list's
    // first that still opens), else the shipped search1; nothing when work was recovered.
    void openStartingMission();
    // Help > User guide (F1): the guide in a dialog, its screenshots fitted to its width.
    void showUserGuide();
    // The default layout: every panel shown, the map, the controls and the charts in sight.
    void applyDefaultLayout();
    // "training of search3, 2026-12-15 10:20 (completed, run 12)": a run as the operator reads it.
    static QString runLabel(const RunRecord& r);
    // Writes the autosave file now (the timer does it every minute while there are changes).
    bool autosaveNow();
    static QString autosaveDirectory();
    // Autosaves left by Seeker processes that no longer run: (file, original path).
    static QList<QPair<QString, QString>> orphanedAutosaves();
    bool recover(const QString& autosaveFile, const QString& originalPath);

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void buildActions();
    void buildFileMenu();
    QAction* buildEditAndViewMenus();  // returns the snap toggle (the tool bar shows it)
    void buildToolsMenu(QAction* snap);
    void buildGeneralistEntries(QMenu* menu);
    void buildHelpMenu();
    void exportReport();
    void buildDocks();
    void updateTitle();
    void updateValidation();
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    bool maybeSave();
    bool saveAs();
    bool save();
    void offerRecovery();
    void removeAutosave();
    QString autosavePath() const;

    ScenarioDocument* doc_;
    MapScene* scene_;
    MapView* view_;
    PropertyPanel* props_;
    LibraryPanel* library_;
    TrainingPanel* training_;
    CompareView* compare_;
    BenchmarkView* benchmark_;
    GeoActions* geo_;
    FlightPanel* flight_ = nullptr;
    QListWidget* problems_;
    QLabel* cursorLabel_;
    QLabel* validityLabel_;
    QMenu* recentMenu_;
    QMenu* viewMenu_ = nullptr;
    QActionGroup* tools_;
    QTimer autosave_;
    MainWindowOptions opt_;
};

}  // namespace seeker::ui
