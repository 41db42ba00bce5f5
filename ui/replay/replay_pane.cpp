#include "replay/replay_pane.h"

#include <QGraphicsScene>
#include <QGraphicsView>
#include <QLabel>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include <algorithm>

#include "draw/scene_items.h"
#include "label_lines.h"
#include "sensing/detection.h"

namespace seeker::ui {

namespace {
// A view that keeps its whole scene in sight as it is resized (a dock dragged, a splitter moved).
class FitView : public QGraphicsView {
public:
    using QGraphicsView::QGraphicsView;

protected:
    void resizeEvent(QResizeEvent* e) override {
        QGraphicsView::resizeEvent(e);
        if (scene() && !scene()->sceneRect().isEmpty()) fitInView(scene()->sceneRect(), Qt::KeepAspectRatio);
    }
};
}  // namespace

ReplayPane::ReplayPane(const QString& title, int readoutLines, QWidget* parent) : QWidget(parent) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    titleText_ = title;
    title_ = new QLabel("<b>" + title.toHtmlEscaped() + "</b>");
    v->addWidget(title_);
    scene_ = new QGraphicsScene(this);
    view_ = new FitView(scene_);
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setTransform(QTransform::fromScale(6, -6));
    view_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    view_->setInteractive(false);
    view_->setMinimumSize(160, 110);
    v->addWidget(view_, 1);
    readout_ = new LinesLabel("No episode.", readoutLines);
    v->addWidget(readout_);
}

void ReplayPane::setTitle(const QString& title) {
    titleText_ = title;
    title_->setText("<b>" + title.toHtmlEscaped() + "</b>");
}

int ReplayPane::steps() const { return trace_.uav.empty() ? 0 : int(trace_.uav.size()) - 1; }

void ReplayPane::clear() {
    ++generation_;
    trace_ = EpisodeTrace{};
    outcome_ = EpisodeOutcome{};
    belief_ = BeliefFrames{};
    scene_->clear();
    sceneItem_ = nullptr;
    episodeItem_ = nullptr;
    readout_->setText(placeholder_);
}

void ReplayPane::setPlaceholder(const QString& text) {
    placeholder_ = text;
    if (!hasEpisode()) readout_->setText(text);
}

void ReplayPane::watch(QFuture<ReplayedEpisode> f, std::optional<Scenario> episodeScenario) {
    const int gen = generation_;
    ++pending_;
    auto* w = new QFutureWatcher<ReplayedEpisode>(this);
    connect(w, &QFutureWatcher<ReplayedEpisode>::finished, this, [this, w, gen, episodeScenario] {
        --pending_;
        w->deleteLater();
        if (gen != generation_) return;  // a newer episode is shown
        ReplayedEpisode r = w->result();
        belief_ = std::move(r.belief);
        if (episodeScenario) {
            scenario_ = *episodeScenario;  // the shown episode's until then
            outcome_ = std::move(r.outcome);
            trace_ = std::move(r.trace);
            build();
            emit episodeReady();
        } else {
            showStep(shownStep_);
        }
        emit beliefReady();
    });
    w->setFuture(f);
}

void ReplayPane::setEpisode(const Scenario& s, const EpisodeOutcome& outcome, const EpisodeTrace& trace) {
    ++generation_;
    scenario_ = s;
    outcome_ = outcome;
    trace_ = trace;
    belief_ = BeliefFrames{};
    build();
    // The belief frames: the episode flown again from its seed and moves, in the background.
    // A team's: every UAV's moves.
    if (!trace.teamActions.empty())
        watch(QtConcurrent::run([s, seed = outcome.seed, moves = trace.teamActions] { return replayTeamEpisode(s, seed, moves); }), std::nullopt);
    else
        watch(QtConcurrent::run([s, seed = outcome.seed, actions = trace.actions] { return replayEpisode(s, seed, actions); }), std::nullopt);
}

void ReplayPane::setRecordedEpisode(const Scenario& s, uint64_t seed, const std::vector<Action>& actions) {
    ++generation_;
    watch(QtConcurrent::run([s, seed, actions] { return replayEpisode(s, seed, actions); }), s);
}

void ReplayPane::build() {
    scene_->clear();
    const Scenario& s = scenario_;
    // The scene (its heat layer the belief), then the episode over it.
    SceneLayers layers;
    layers.fieldOfObservation = false;
    layers.uavMarker = false;
    sceneItem_ = new SceneItem(s, layers);
    scene_->addItem(sceneItem_);
    episodeItem_ = new EpisodeItem(s, trace_, outcome_.visitedStep);
    episodeItem_->setZValue(1);
    scene_->addItem(episodeItem_);
    scene_->setSceneRect(-1, -1, s.world.width + 2, s.world.height + 2);
    view_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
    showStep(0);
}

void ReplayPane::setShowBelief(bool on) {
    showBelief_ = on;
    if (hasEpisode()) showStep(shownStep_);
}

void ReplayPane::showStep(int t) {
    if (!hasEpisode() || !episodeItem_) {
        readout_->setText(pending_ ? "Flying the episode again..." : placeholder_);
        return;
    }
    const auto& tr = trace_;
    t = std::clamp(t, 0, int(tr.uav.size()) - 1);
    if (showBelief_ && !belief_.frames.empty())
        sceneItem_->setHeat(&belief_.frames[std::min(size_t(t), belief_.frames.size() - 1)], belief_.nx, belief_.ny, belief_.cell);
    else
        sceneItem_->setHeat(nullptr, 0, 0, 1);
    shownStep_ = t;
    episodeItem_->setStep(t);
    double flown = 0;
    for (int k = 1; k <= t; ++k) flown += (tr.uav[size_t(k)] - tr.uav[size_t(k - 1)]).norm();
    const Vec2 u = tr.uav[size_t(t)];
    const size_t h = tr.targets.empty() ? 0 : tr.targets[0].size();
    int visited = 0;
    double nearest = -1;  // the nearest unvisited target's distance
    for (size_t i = 0; i < h; ++i) {
        const int vs = i < outcome_.visitedStep.size() ? outcome_.visitedStep[i] : -1;
        const bool seen = vs >= 0 && vs <= t;
        visited += seen;
        const double d = (tr.targets[size_t(t)][i] - u).norm();
        if (!seen && (nearest < 0 || d < nearest)) nearest = d;
    }
    const int hits = int(std::count_if(tr.hitSteps.begin(), tr.hitSteps.end(), [t](int hs) { return hs <= t; }));
    // In the operator's terms: how far the nearest target still to find is, and how close a
    // visit needs to be (the detector's visit distance), not the model's raw confidence.
    const Detector det(scenario_.sensing);
    readout_->setText(
        QString("step %1: flown %2, visited %3/%4, hits %5%6")
            .arg(t)
            .arg(flown, 0, 'f', 1)
            .arg(visited)
            .arg(h)
            .arg(hits)
            .arg(nearest < 0
                     ? QString()
                     : QString(", nearest target to find %1 away (a visit within %2)").arg(nearest, 0, 'f', 1).arg(det.visitDistance(), 0, 'f', 1)));
}

QString ReplayPane::readout() const { return readout_->text(); }

}  // namespace seeker::ui
