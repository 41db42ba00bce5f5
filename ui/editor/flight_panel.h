#pragma once
// The Flight panel: the flight of a planner or policy planned over the mission (one simulated
// episode), drawn on the map, its waypoints listed with their altitude and speed (editable),
// inserted and deleted here or on the map, every edit undoable, and the pre-flight checks in
// real units kept up to date; File > Export flight plan writes the plan as edited.
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "geo/flown_episode.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGridLayout;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QVBoxLayout;

namespace seeker::ui {

class ScenarioDocument;
class MapScene;
class GeoActions;

class FlightPanel : public QWidget {
    Q_OBJECT
public:
    FlightPanel(ScenarioDocument* doc, MapScene* scene, GeoActions* geo, QWidget* parent = nullptr);

    // The plan's options: the cruise speed set here, the altitude limit of the open category.
    FlightOptions options() const;
    // File > Export flight plan (the checks shown, the plan written as edited).
    void exportPlan();
    // A trained policy file (a per-map checkpoint or a generalist file) as the planner to fly: the
    // planner list's last entry, "Policy file: NAME" (what "Trained policy file..." asks for).
    void setPolicyFile(const QString& path);
    QString policyFile() const;  // the chosen one's path while it is selected; else empty
    // The learned planners' entries say which generalist file they fly (Tools > Generalist file...).
    void learnedFileChanged();
    // The buttons' steps, for tests.
    void plan();
    void insertAfterSelected();
    void deleteSelected();
    void discard();
    // The checks' interval while a flight is edited (kChecksMs), longer in a test that watches it.
    static constexpr int kChecksMs = 150;
    void setChecksInterval(int ms) { checksMs_ = ms; }

signals:
    void status(const QString& text);

private:
    QFormLayout* buildForm();
    void buildResults(QVBoxLayout* top);
    QGridLayout* buildButtons();
    void connectButtons();
    void connectSelection();
    void connectDocument();
    void recommend();                     // the planner measured best for the mission's scale, selected
    void choosePolicyFile();              // "Trained policy file...": a file dialog, then setPolicyFile
    void refresh();                       // the table, the summary and the checks from the document's flight
    void sizeColumnsToContents(bool on);  // the narrow columns' width: their contents' (on), or kept
    void updateChecks();
    // The checks (a World built and the flight checked against it) at most every checksMs_ while
    // waypoints are dragged: at once when the last ran longer ago, else when the interval ends.
    void scheduleChecks();
    void updateAvailability();
    void cellEdited(int row, int column);

    ScenarioDocument* doc_;
    MapScene* scene_;
    GeoActions* geo_;
    QComboBox* planner_ = nullptr;
    QLabel* reason_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QDoubleSpinBox* cruise_ = nullptr;
    QPushButton* planButton_ = nullptr;
    QLabel* summary_ = nullptr;
    QTableWidget* table_ = nullptr;
    QPushButton *insert_ = nullptr, *delete_ = nullptr, *discard_ = nullptr, *export_ = nullptr;
    QLabel* checks_ = nullptr;
    bool filling_ = false;
    int checksMs_ = kChecksMs;
    QTimer checksTimer_;
    QElapsedTimer checksClock_;
    bool planning_ = false;  // a flight being flown in the background: Plan waits for it
    int lastPlanner_ = 0;    // the entry selected before "Trained policy file..." (kept if the dialog is cancelled)
};

}  // namespace seeker::ui
