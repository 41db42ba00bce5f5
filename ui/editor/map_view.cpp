#include "editor/map_view.h"

#include <QDragEnterEvent>
#include <QMimeData>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>

#include "geo/geo_transform.h"
#include "editor/map_scene.h"

namespace seeker::ui {

MapView::MapView(MapScene* scene, QWidget* parent) : QGraphicsView(scene, parent), map_(scene) {
    setRenderHint(QPainter::Antialiasing);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setDragMode(QGraphicsView::RubberBandDrag);
    setMouseTracking(true);
    // The scale bar and the measure are drawn over the view: no scrolled stale copies of them.
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    setAcceptDrops(true);
    setTransform(QTransform::fromScale(10, -10));  // y up, as in the model
    connect(this, &QGraphicsView::rubberBandChanged, this, [this](QRect viewRect, QPointF from, QPointF to) {
        if (!viewRect.isNull()) {
            band_ = QRectF(from, to).normalized();
            return;
        }
        if (!band_.isNull()) map_->selectInRect(band_, false);  // the band was released
        band_ = QRectF();
    });
}

void MapView::fitWorld() {
    autoFit_ = true;
    const QRectF r = map_->sceneRect();
    fitInView(r.adjusted(r.width() / 12, r.height() / 12, -r.width() / 12, -r.height() / 12), Qt::KeepAspectRatio);
}

void MapView::zoomBy(double f) {
    const double s = std::fabs(transform().m11());
    if ((s > 400 && f > 1) || (s < 0.5 && f < 1)) return;
    autoFit_ = false;  // the user's zoom is kept through resizes
    scale(f, f);
}

void MapView::resizeEvent(QResizeEvent* e) {
    QGraphicsView::resizeEvent(e);
    // The whole map stays in sight as the window or the docks change size, until the user zooms.
    if (autoFit_) fitWorld();
}

void MapView::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    zoomBy(std::pow(1.2, steps));
    e->accept();
}

void MapView::setMetresPerUnit(double m) {
    metresPerUnit_ = m > 0 ? m : 0.0;
    viewport()->update();
}

void MapView::setMeasuring(bool on) {
    if (on == measuring_) return;
    measuring_ = on;
    measureDrag_ = false;
    hasMeasure_ = false;
    // The editing tool's drag mode comes back when measuring ends.
    if (on) dragModeBefore_ = dragMode();
    setDragMode(on ? QGraphicsView::NoDrag : dragModeBefore_);
    setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
    viewport()->update();
}

void MapView::setGeoReference(const GeoReference* g) {
    geo_.reset();
    if (g) geo_ = *g;
    setMetresPerUnit(g ? g->metresPerUnit : 0.0);
}

QString MapView::measureText(const QPointF& from, const QPointF& to) const {
    const QLineF l(from, to);
    const QString d = distanceText(l.length());
    if (l.length() <= 1e-9) return d;
    const Vec2 dir(to.x() - from.x(), to.y() - from.y());
    if (geo_) return QString("%1, bearing %2\u00b0").arg(d).arg(std::lround(bearingOf(*geo_, dir)) % 360, 3, 10, QChar('0'));
    const double deg = std::atan2(dir.y(), dir.x()) * 180.0 / kPi;
    return QString("%1, %2\u00b0 from the x axis").arg(d).arg(deg < 0 ? deg + 360.0 : deg, 0, 'f', 0);
}

QString MapView::distanceText(double units) const {
    if (metresPerUnit_ <= 0) return QString("%1 units").arg(units, 0, 'f', 2);
    const double m = units * metresPerUnit_;
    const QString metres = m >= 1000 ? QString("%1 km").arg(m / 1000, 0, 'f', 3) : QString("%1 m").arg(m, 0, 'f', 1);
    return QString("%1 (%2 units)").arg(metres).arg(units, 0, 'f', 2);
}

double MapView::scaleBarUnits(double pixelsPerUnit, double metresPerUnit, QString& label) {
    // The longest 1, 2 or 5 x 10^k (metres, or units) that fits in about 140 pixels.
    const double perUnit = metresPerUnit > 0 ? metresPerUnit : 1.0;
    const double want = 140.0 / pixelsPerUnit * perUnit;
    double nice = std::pow(10.0, std::floor(std::log10(want)));
    for (double f : {5.0, 2.0})
        if (nice * f <= want) {
            nice *= f;
            break;
        }
    if (metresPerUnit > 0)
        label = nice >= 1000 ? QString("%1 km").arg(nice / 1000) : QString("%1 m").arg(nice);
    else
        label = QString("%1 units").arg(nice);
    return nice / perUnit;
}

void MapView::drawForeground(QPainter* p, const QRectF& rect) {
    QGraphicsView::drawForeground(p, rect);
    p->save();
    p->resetTransform();
    p->setRenderHint(QPainter::Antialiasing);
    drawScaleBar(p);
    drawMeasure(p);
    p->restore();
}

void MapView::drawScaleBar(QPainter* p) {
    const double ppu = std::fabs(transform().m11());
    if (ppu <= 0) return;
    QString label;
    const double units = scaleBarUnits(ppu, metresPerUnit_, label);
    const double px = units * ppu;
    const QPointF o(16, viewport()->height() - 18);
    p->setPen(Qt::NoPen);
    p->setBrush(QColor(255, 255, 255, 210));
    p->drawRoundedRect(QRectF(o.x() - 8, o.y() - 24, px + 16 + p->fontMetrics().horizontalAdvance(label) + 8, 34), 4, 4);
    p->setPen(QPen(QColor(30, 30, 30), 2));
    p->drawLine(o, o + QPointF(px, 0));
    p->drawLine(o, o - QPointF(0, 6));
    p->drawLine(o + QPointF(px, 0), o + QPointF(px, -6));
    p->drawText(QPointF(o.x() + px + 8, o.y() + 1), label);
}

void MapView::drawMeasure(QPainter* p) {
    if (!hasMeasure_) return;
    const QPointF a = mapFromScene(measureFrom_), b = mapFromScene(measureTo_);
    p->setPen(QPen(QColor(200, 30, 120), 2, Qt::DashLine));
    p->drawLine(a, b);
    p->setBrush(QColor(200, 30, 120));
    p->drawEllipse(a, 3.5, 3.5);
    p->drawEllipse(b, 3.5, 3.5);
    const QString text = measureText(measureFrom_, measureTo_);
    const QRectF box(b + QPointF(10, -26), QSizeF(p->fontMetrics().horizontalAdvance(text) + 12, 22));
    p->setPen(Qt::NoPen);
    p->setBrush(QColor(255, 255, 255, 230));
    p->drawRoundedRect(box, 4, 4);
    p->setPen(QColor(120, 10, 70));
    p->drawText(box, Qt::AlignCenter, text);
}

void MapView::mousePressEvent(QMouseEvent* e) {
    if (measuring_ && e->button() == Qt::LeftButton) {
        measureFrom_ = measureTo_ = mapToScene(e->pos());
        measureDrag_ = hasMeasure_ = true;
        viewport()->update();
        e->accept();
        return;
    }
    if (e->button() == Qt::MiddleButton || (spaceHeld_ && e->button() == Qt::LeftButton)) {
        panning_ = true;
        autoFit_ = false;  // a panned view stays where the user put it
        panFrom_ = e->pos();
        setCursor(Qt::ClosedHandCursor);
        e->accept();
        return;
    }
    QGraphicsView::mousePressEvent(e);
}

void MapView::mouseMoveEvent(QMouseEvent* e) {
    emit cursorMoved(mapToScene(e->pos()));
    if (measureDrag_) {
        measureTo_ = mapToScene(e->pos());
        viewport()->update();
        e->accept();
        return;
    }
    if (panning_) {
        const QPoint d = e->pos() - panFrom_;
        panFrom_ = e->pos();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
        e->accept();
        return;
    }
    QGraphicsView::mouseMoveEvent(e);
}

void MapView::mouseReleaseEvent(QMouseEvent* e) {
    if (measureDrag_ && e->button() == Qt::LeftButton) {
        measureDrag_ = false;
        emit measured("Distance: " + measureText(measureFrom_, measureTo_));
        e->accept();
        return;
    }
    if (panning_) {
        panning_ = false;
        setCursor(Qt::ArrowCursor);
        e->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(e);
}

void MapView::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
        spaceHeld_ = true;
        setCursor(Qt::OpenHandCursor);
        return;
    }
    QGraphicsView::keyPressEvent(e);
}

void MapView::keyReleaseEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
        spaceHeld_ = false;
        setCursor(Qt::ArrowCursor);
        return;
    }
    QGraphicsView::keyReleaseEvent(e);
}

void MapView::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MapView::dragMoveEvent(QDragMoveEvent* e) {
    if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MapView::dropEvent(QDropEvent* e) {
    for (const QUrl& u : e->mimeData()->urls())
        if (u.isLocalFile()) {
            emit fileDropped(u.toLocalFile());
            break;
        }
    e->acceptProposedAction();
}

}  // namespace seeker::ui
