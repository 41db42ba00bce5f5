#pragma once
// Numeric editing: the selection (an obstacle's centre, size, angle) and every scenario
// parameter, grouped as in the file, each with MODEL.md's default and a reset button. The
// parameter form is generated from the config structs' fields() lists.
#include <QWidget>

#include <functional>
#include <map>
#include <string>

#include "editor/scenario_document.h"

class QFormLayout;
class QVBoxLayout;
class QLineEdit;
class QLabel;
class QComboBox;
class QDoubleSpinBox;
class QToolButton;

namespace seeker::ui {

class MapScene;

class PropertyPanel : public QWidget {
    Q_OBJECT
public:
    PropertyPanel(ScenarioDocument* doc, MapScene* scene, QWidget* parent = nullptr);

    // Sets a parameter by its file path ("sensing.fo_radius") as one undoable edit; for tests.
    // The uav group's paths ("uav.max_step") are the active UAV's (ScenarioDocument::activeUav).
    bool setParameter(const std::string& path, double value);
    bool resetParameter(const std::string& path);
    // The team's edits, each one undoable command: a new UAV like the active one (its start
    // area shared, or its start point set clear of the others), made active; the active one
    // removed (a team keeps at least one UAV).
    bool addUav(QString& error);
    bool removeUav(QString& error);

private:
    void buildParameters();
    void refreshParameters();
    void rebuildSelection();
    // A geo-referenced map's "centre at" row: the obstacle's centre in latitude and longitude,
    // typed to move it there.
    void addPlaceRow(QFormLayout* f, int idx);
    // rebuildSelection's parts: the old editors taken away, one number of obstacle idx as a spin
    // box (a length in metres on a geo-referenced map; each change one undoable edit, merged
    // under merge), and the numbers of its shape.
    void clearSelectionEditors();
    void addObstacleField(QFormLayout* f, int idx, int merge, const QString& label, double value, double lo, double hi,
                          std::function<void(Obstacle&, double)> set, bool length = true);
    void addShapeFields(QFormLayout* f, int idx, int merge, const Obstacle& o);
    QWidget* buildTeamRow();
    void refreshTeam();

    ScenarioDocument* doc_;
    MapScene* scene_;
    QWidget* selectionBox_;
    QVBoxLayout* selectionLayout_;
    QLineEdit* name_;
    QLineEdit* description_;
    QLabel* team_;         // which UAV the uav fields below are
    QComboBox* teamPick_;  // the active UAV
    QToolButton* addUav_;
    QToolButton* removeUav_;
    QDoubleSpinBox* comms_;  // the team's radio range; 0: sightings shared at once
    // One entry per parameter: how to show the document's value in its editor.
    std::map<std::string, std::function<void(const Scenario&)>> refreshers_;
    bool refreshing_ = false;
};

}  // namespace seeker::ui
