#include "draw/scene_items.h"

#include "sensing/detection.h"

namespace seeker::ui {

SceneItem::SceneItem(const Scenario& s, SceneLayers layers) : s_(s), layers_(layers) {
    layers_.marks = nullptr, layers_.routes = nullptr;  // set through setMarks and setRoutes, kept here
    bounds_ = QRectF(-1, -1, s.world.width + 2, s.world.height + 2);
    // The field of observation may reach past the world's edge.
    const Vec2 u = layers_.uavGiven ? layers_.uav : s.uav.start;
    const double r = Detector(s.sensing).radius() + 1;
    if (layers_.fieldOfObservation) bounds_ = bounds_.united(QRectF(u.x() - r, u.y() - r, 2 * r, 2 * r));
}

void SceneItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    QtScenePainter p(*painter);
    drawScene(s_, p, layers_);
}

EpisodeItem::EpisodeItem(const Scenario& s, const EpisodeTrace& trace, const std::vector<int>& visitedStep)
    : trace_(trace), visitedStep_(visitedStep), foRadius_(Detector(s.sensing).radius()) {
    const double r = foRadius_ + 1;
    bounds_ = QRectF(-r, -r, s.world.width + 2 * r, s.world.height + 2 * r);
}

void EpisodeItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    QtScenePainter p(*painter);
    drawEpisode(p, trace_, visitedStep_, t_, foRadius_);
}

}  // namespace seeker::ui
