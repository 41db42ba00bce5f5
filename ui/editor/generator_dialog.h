#pragma once
// The clutter generator: level 1-4 and a seed, previewed, then applied to the open scenario
// (its world, zones and parameters are kept; only the obstacles change, as one undoable edit).
#include <QDialog>

#include <optional>

#include "scenario/scenario.h"

class QSpinBox;
class QLabel;
namespace seeker::ui {
class MapView;
}

namespace seeker::ui {

class ScenarioDocument;
class MapScene;

class GeneratorDialog : public QDialog {
    Q_OBJECT
public:
    GeneratorDialog(const Scenario& base, QWidget* parent = nullptr);
    const std::optional<Scenario>& result() const { return result_; }
    void setLevelAndSeed(int level, int seed);

private:
    void regenerate();
    Scenario base_;
    std::optional<Scenario> result_;
    QSpinBox* level_;
    QSpinBox* seed_;
    QLabel* info_;
    ScenarioDocument* previewDoc_;
    MapScene* previewScene_;
    MapView* previewView_;
};

}  // namespace seeker::ui
