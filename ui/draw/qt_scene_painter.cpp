#include "draw/qt_scene_painter.h"

#include "sensing/detection.h"

#include <QPainterPath>
#include <QPolygonF>

namespace seeker::ui {

void QtScenePainter::use(const Pen& pen, const Brush& brush) {
    QPen q(qcolor(pen.color), pen.width);
    q.setCosmetic(pen.width <= 0);
    if (pen.dashed) q.setStyle(Qt::DashLine);
    p_.setPen(q);
    p_.setBrush(brush.none ? QBrush(Qt::NoBrush) : QBrush(qcolor(brush.color)));
}

void QtScenePainter::polygon(const std::vector<Vec2>& points, const Pen& pen, const Brush& brush, const std::string&) {
    QPolygonF poly;
    for (const auto& v : points) poly << QPointF(v.x(), v.y());
    use(pen, brush);
    p_.drawPolygon(poly);
}

void QtScenePainter::circle(const Vec2& c, double r, const Pen& pen, const Brush& brush) {
    use(pen, brush);
    p_.drawEllipse(QPointF(c.x(), c.y()), r, r);
}

void QtScenePainter::polyline(const std::vector<Vec2>& points, const Pen& pen) {
    if (points.size() < 2) return;
    QPainterPath path;
    path.moveTo(points[0].x(), points[0].y());
    for (size_t i = 1; i < points.size(); ++i) path.lineTo(points[i].x(), points[i].y());
    use(pen, Brush::empty());
    p_.drawPath(path);
}

void QtScenePainter::cell(const Vec2& ll, double side, const Rgba& color) {
    p_.fillRect(QRectF(ll.x(), ll.y(), side, side), qcolor(color));
}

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
