#pragma once
// One flown episode drawn at a chosen step, all through render/scene_draw.h and the Qt painter:
// the scene with the belief over the targets as a heat map (drawScene), then the UAV with its
// field of observation, its path, the targets with their trails and the hits (drawEpisode). The belief (and, for a
// recorded episode, the whole trace) is computed by flying the episode again from its seed and
// applied moves, off the GUI thread; the pane redraws when it arrives. Used by the comparison
// (two panes in lockstep) and by training's live view.
#include <QFutureWatcher>
#include <QWidget>

#include <optional>
#include <vector>

#include "env/rollout.h"

class QGraphicsView;
class QGraphicsScene;
class QLabel;

namespace seeker::ui {

class SceneItem;
class EpisodeItem;

class ReplayPane : public QWidget {
    Q_OBJECT
public:
    // readoutLines: the lines of text under the map (the step's figures).
    explicit ReplayPane(const QString& title, int readoutLines = 2, QWidget* parent = nullptr);
    // An episode whose trace is known (the comparison's); its belief follows (beliefReady).
    void setEpisode(const Scenario& s, const EpisodeOutcome& outcome, const EpisodeTrace& trace);
    // An episode known by its seed and applied moves (a training episode): flown again in the
    // background, shown when ready (episodeReady, then beliefReady).
    void setRecordedEpisode(const Scenario& s, uint64_t seed, const std::vector<Action>& actions);
    void clear();
    // What the pane says while it has no episode.
    void setPlaceholder(const QString& text);
    void setTitle(const QString& title);
    QString title() const { return titleText_; }
    void showStep(int t);
    // The belief over the targets as a heat map under the paths (on by default).
    void setShowBelief(bool on);
    bool hasBelief() const { return !belief_.frames.empty(); }
    bool hasEpisode() const { return !trace_.uav.empty(); }
    bool busy() const { return pending_ > 0; }
    QString readout() const;
    int steps() const;
    int shownStep() const { return shownStep_; }

signals:
    void episodeReady();
    void beliefReady();

private:
    void build();
    // The background result: the belief only, or (with its scenario) the whole episode.
    void watch(QFuture<ReplayedEpisode> f, std::optional<Scenario> episodeScenario);

    QGraphicsScene* scene_;
    QGraphicsView* view_;
    QLabel* title_;
    QString titleText_;
    QLabel* readout_;
    Scenario scenario_;
    EpisodeOutcome outcome_;
    EpisodeTrace trace_;
    BeliefFrames belief_;
    SceneItem* sceneItem_ = nullptr;
    EpisodeItem* episodeItem_ = nullptr;
    bool showBelief_ = true;
    int shownStep_ = 0;
    int generation_ = 0;  // a newer episode makes older background results stale
    int pending_ = 0;
    QString placeholder_ = "No episode.";
};

}  // namespace seeker::ui
