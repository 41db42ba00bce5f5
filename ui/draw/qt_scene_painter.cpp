#include "draw/qt_scene_painter.h"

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

void QtScenePainter::cell(const Vec2& ll, double side, const Rgba& color) { p_.fillRect(QRectF(ll.x(), ll.y(), side, side), qcolor(color)); }

}  // namespace seeker::ui
