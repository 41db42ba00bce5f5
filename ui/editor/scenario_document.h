#pragma once
// The open scenario: the engine's Scenario, its file, its undo history, and what the engine
// says of it (validation problems, the targets' routes). Every edit is one undoable command;
// consecutive edits with the same merge id (a drag, a spin box held down) merge into one.
#include <QObject>
#include <QString>
#include <QUndoStack>

#include <functional>
#include <optional>
#include <vector>

#include "core/diagnostic.h"
#include "geo/flown_episode.h"
#include "scenario/scenario.h"
#include "targets/targets.h"

namespace seeker::ui {

class ScenarioDocument : public QObject {
    Q_OBJECT
public:
    explicit ScenarioDocument(QObject* parent = nullptr);

    const Scenario& scenario() const { return scenario_; }
    QUndoStack* undoStack() { return &undo_; }

    // Pushes an edit: `after` becomes the scenario; undo restores the one before.
    void apply(const QString& text, const Scenario& after, int mergeId = -1);
    // A fresh merge id for one continuous gesture (drag, wheel on a spin box).
    int newMergeId() { return ++mergeSerial_; }

    // Replaces the whole document (new, open, recover): history cleared, generation() advanced,
    // replaced() emitted so that whatever showed the previous mission (a training trail, a
    // background image, a comparison) lets go of it.
    void reset(const Scenario& s, const QString& filePath, bool modified = false);
    // Which mission this is: a new number on every reset, never on an edit.
    quint64 generation() const { return generation_; }
    // Asked before a mission replaces this one from anywhere (library, GIS import, menus): the
    // main window's "Save the unsaved changes?". True when there is none, or it says go on.
    void setReplaceGuard(std::function<bool()> guard) { replaceGuard_ = std::move(guard); }
    bool mayReplace() const { return !replaceGuard_ || replaceGuard_(); }
    // Opens a file; on failure the current document is untouched and error holds the engine's
    // messages (file, line, column, field, problem), one per line.
    bool open(const QString& path, QString& error);
    bool saveAs(const QString& path, QString& error);
    bool save(QString& error) { return saveAs(filePath_, error); }
    // Saved somewhere that is not a file (the library) as `saved` (this scenario, perhaps
    // renamed): the rename is an edit, and the document is no longer modified.
    void markSavedAs(const Scenario& saved);

    const QString& filePath() const { return filePath_; }
    QString displayName() const;
    bool isModified() const { return !undo_.isClean() || forcedModified_; }

    const std::vector<Diagnostic>& problems() const { return problems_; }
    bool isValid() const { return problems_.empty(); }
    // The preview routes (targets of episode seed previewSeed()); empty when invalid.
    const std::optional<TargetPlan>& routes() const { return routes_; }
    uint64_t previewSeed() const { return previewSeed_; }
    // Where the UAV takes off in the preview episode: uav.start, or the free point of its start
    // area that episode draws (the area's centre while the mission is invalid).
    Vec2 previewStart() const { return previewStart_; }
    void setPreviewSeed(uint64_t s);

    // The UAV of a team that the properties' uav fields and the map's UAV tools edit (0: UAV 1,
    // always 0 for one UAV; kept within the team when undo shrinks it). Not part of the history.
    int activeUav() const { return activeUav_; }
    void setActiveUav(int k);

    // The flight planned on the map (the Flight panel): one simulated episode's waypoints, edited
    // on the map and in the panel, every edit an undoable command beside the mission's (a
    // drag with one merge id is one command). A new mission lets it go; saving the mission does
    // not store it (the exported plan does).
    const std::optional<FlownEpisode>& flight() const { return flight_; }
    void applyFlight(const QString& text, const std::optional<FlownEpisode>& after, int mergeId = -1);

    // Internal: sets the scenario and the flight (used by the undo commands).
    void setScenario(const Scenario& s);
    void setFlight(const std::optional<FlownEpisode>& f);

signals:
    void changed();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);
    void replaced();
    void activeUavChanged(int k);
    void flightChanged();

private:
    void analyse();

    Scenario scenario_;
    std::optional<FlownEpisode> flight_;
    QUndoStack undo_;
    QString filePath_;
    bool forcedModified_ = false;
    int mergeSerial_ = 1000;
    std::vector<Diagnostic> problems_;
    std::optional<TargetPlan> routes_;
    uint64_t previewSeed_ = 1;
    Vec2 previewStart_{0, 0};
    int activeUav_ = 0;
    quint64 generation_ = 0;
    std::function<bool()> replaceGuard_;
};

}  // namespace seeker::ui
