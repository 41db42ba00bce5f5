#include "replay/replay_pane.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QLabel>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include <algorithm>

#include "draw/qt_scene_painter.h"
#include "label_lines.h"
#include "sensing/detection.h"

namespace seeker::ui {

namespace {
QPointF qp(const Vec2& v) { return {v.x(), v.y()}; }
const QColor kTargetColors[] = {qcolor(palette::route), qcolor(palette::route2)};
}  // namespace

ReplayPane::ReplayPane(const QString& title, QWidget* parent) : QWidget(parent) {
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    title_ = new QLabel("<b>" + title.toHtmlEscaped() + "</b>");
    v->addWidget(title_);
    scene_ = new QGraphicsScene(this);
    view_ = new QGraphicsView(scene_);
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setTransform(QTransform::fromScale(6, -6));
    view_->setInteractive(false);
    view_->setMinimumSize(160, 110);
    v->addWidget(view_, 1);
    readout_ = new LinesLabel("No episode.", 2);
    v->addWidget(readout_);
}

ReplayPane::~ReplayPane() { ++generation_; }

void ReplayPane::setTitle(const QString& title) { title_->setText("<b>" + title.toHtmlEscaped() + "</b>"); }

int ReplayPane::steps() const { return trace_.uav.empty() ? 0 : int(trace_.uav.size()) - 1; }

void ReplayPane::clear() {
    ++generation_;
    trace_ = EpisodeTrace{};
    outcome_ = EpisodeOutcome{};
    belief_ = BeliefFrames{};
    scene_->clear();
    sceneItem_ = nullptr;
    path_ = nullptr, fo_ = nullptr, uav_ = nullptr;
    trails_.clear(), targets_.clear(), hits_.clear();
    readout_->setText(placeholder_);
}

void ReplayPane::setPlaceholder(const QString& text) {
    placeholder_ = text;
    if (!hasEpisode()) readout_->setText(text);
}

void ReplayPane::watch(QFuture<ReplayedEpisode> f, bool wholeEpisode) {
    const int gen = generation_;
    ++pending_;
    auto* w = new QFutureWatcher<ReplayedEpisode>(this);
    connect(w, &QFutureWatcher<ReplayedEpisode>::finished, this, [this, w, gen, wholeEpisode] {
        --pending_;
        w->deleteLater();
        if (gen != generation_) return;  // a newer episode is shown
        ReplayedEpisode r = w->result();
        belief_ = std::move(r.belief);
        if (wholeEpisode) {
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
    watch(QtConcurrent::run([s, seed = outcome.seed, actions = trace.actions] {
              ReplayedEpisode r;
              r.belief = beliefFrames(s, seed, actions);
              return r;
          }),
          false);
}

void ReplayPane::setRecordedEpisode(const Scenario& s, uint64_t seed, const std::vector<Action>& actions) {
    ++generation_;
    scenario_ = s;
    watch(QtConcurrent::run([s, seed, actions] { return replayEpisode(s, seed, actions); }), true);
}

void ReplayPane::build() {
    scene_->clear();
    trails_.clear();
    targets_.clear();
    hits_.clear();
    const Scenario& s = scenario_;
    // The scene's one drawing (render/scene_draw.h), the belief as its heat layer under the
    // areas and obstacles; the moving items below show the UAV and its field of observation.
    SceneLayers layers;
    layers.fieldOfObservation = false;
    layers.uavMarker = false;
    sceneItem_ = new SceneItem(s, layers);
    sceneItem_->setZValue(-1);
    scene_->addItem(sceneItem_);
    QColor fo = qcolor(palette::uav);
    fo.setAlphaF(0.08f);
    fo_ = scene_->addEllipse(QRectF(), QPen(qcolor(palette::uav), 0, Qt::DotLine), QBrush(fo));
    path_ = scene_->addPath(QPainterPath(), QPen(qcolor(palette::path), 0.3));
    path_->setZValue(3);
    const size_t h = trace_.targets.empty() ? 0 : trace_.targets[0].size();
    for (size_t i = 0; i < h; ++i) {
        const QColor c = kTargetColors[i == 0 ? 0 : 1];
        trails_.push_back(scene_->addPath(QPainterPath(), QPen(c, 0.15)));
        targets_.push_back(scene_->addEllipse(QRectF(-0.5, -0.5, 1, 1), QPen(c.darker(), 0), QBrush(c)));
        targets_.back()->setZValue(4);
    }
    QPolygonF tri;
    tri << QPointF(0, 1.0) << QPointF(-0.8, -0.7) << QPointF(0.8, -0.7);
    uav_ = scene_->addPolygon(tri, QPen(qcolor(palette::uavEdge), 0), QBrush(qcolor(palette::uav)));
    uav_->setZValue(5);
    scene_->setSceneRect(-1, -1, s.world.width + 2, s.world.height + 2);
    view_->fitInView(scene_->sceneRect(), Qt::KeepAspectRatio);
    showStep(0);
}

void ReplayPane::setShowBelief(bool on) {
    showBelief_ = on;
    if (hasEpisode()) showStep(shownStep_);
}

void ReplayPane::drawHits(int t) {
    for (auto* h : hits_) {
        scene_->removeItem(h);
        delete h;
    }
    hits_.clear();
    for (int hs : trace_.hitSteps)
        if (hs <= t) {
            const Vec2 m = trace_.uav[size_t(hs)];
            QPainterPath x;
            x.moveTo(m.x() - 0.7, m.y() - 0.7);
            x.lineTo(m.x() + 0.7, m.y() + 0.7);
            x.moveTo(m.x() - 0.7, m.y() + 0.7);
            x.lineTo(m.x() + 0.7, m.y() - 0.7);
            hits_.push_back(scene_->addPath(x, QPen(qcolor(palette::hit), 0.35)));  // not the path's red
            hits_.back()->setZValue(6);
        }
}

void ReplayPane::showStep(int t) {
    if (!hasEpisode() || !path_) {
        readout_->setText(pending_ ? "Flying the episode again..." : placeholder_);
        return;
    }
    const auto& tr = trace_;
    t = std::clamp(t, 0, int(tr.uav.size()) - 1);
    if (showBelief_ && !belief_.frames.empty())
        sceneItem_->setHeat(&belief_.frames[std::min(size_t(t), belief_.frames.size() - 1)], belief_.nx, belief_.ny, belief_.cell);
    else sceneItem_->setHeat(nullptr, 0, 0, 1);
    shownStep_ = t;
    QPainterPath p;
    p.moveTo(qp(tr.uav[0]));
    double flown = 0;
    for (int k = 1; k <= t; ++k) {
        p.lineTo(qp(tr.uav[size_t(k)]));
        flown += (tr.uav[size_t(k)] - tr.uav[size_t(k - 1)]).norm();
    }
    path_->setPath(p);
    const Vec2 u = tr.uav[size_t(t)];
    uav_->setPos(qp(u));
    const double r = scenario_.sensing.foRadius;
    fo_->setRect(QRectF(u.x() - r, u.y() - r, 2 * r, 2 * r));
    int visited = 0;
    double nearest = -1;  // the nearest unvisited target's distance
    for (size_t i = 0; i < targets_.size(); ++i) {
        QPainterPath trail;
        trail.moveTo(qp(tr.targets[0][i]));
        for (int k = 1; k <= t; ++k) trail.lineTo(qp(tr.targets[size_t(k)][i]));
        trails_[i]->setPath(trail);
        const Vec2 at = tr.targets[size_t(t)][i];
        targets_[i]->setPos(qp(at));
        const int vs = i < outcome_.visitedStep.size() ? outcome_.visitedStep[i] : -1;
        const bool seen = vs >= 0 && vs <= t;
        visited += seen;
        // Visited targets turn hollow.
        targets_[i]->setBrush(seen ? QBrush(Qt::white) : QBrush(kTargetColors[i == 0 ? 0 : 1]));
        if (!seen && (nearest < 0 || (at - u).norm() < nearest)) nearest = (at - u).norm();
    }
    drawHits(t);
    const int hits = int(std::count_if(tr.hitSteps.begin(), tr.hitSteps.end(), [t](int hs) { return hs <= t; }));
    // In the operator's terms: how far the nearest target still to find is, and how close a
    // visit needs to be (the detector's visit distance), not the model's raw confidence.
    const Detector det(scenario_.sensing);
    readout_->setText(QString("step %1: flown %2, visited %3/%4, hits %5%6")
                          .arg(t)
                          .arg(flown, 0, 'f', 1)
                          .arg(visited)
                          .arg(targets_.size())
                          .arg(hits)
                          .arg(nearest < 0 ? QString() : QString(", nearest target to find %1 away (a visit within %2)")
                                                                 .arg(nearest, 0, 'f', 1)
                                                                 .arg(det.visitDistance(), 0, 'f', 1)));
}

QString ReplayPane::readout() const { return readout_->text(); }

}  // namespace seeker::ui
