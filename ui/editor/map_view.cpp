#include "editor/map_view.h"

#include <QDragEnterEvent>
#include <QMimeData>
#include <QScrollBar>
#include <QWheelEvent>

#include "editor/map_scene.h"

namespace seeker::ui {

MapView::MapView(MapScene* scene, QWidget* parent) : QGraphicsView(scene, parent), map_(scene) {
    setRenderHint(QPainter::Antialiasing);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setDragMode(QGraphicsView::RubberBandDrag);
    setMouseTracking(true);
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
    const QRectF r = map_->sceneRect();
    fitInView(r.adjusted(r.width() / 12, r.height() / 12, -r.width() / 12, -r.height() / 12), Qt::KeepAspectRatio);
}

void MapView::zoomBy(double f) {
    const double s = std::fabs(transform().m11());
    if ((s > 400 && f > 1) || (s < 0.5 && f < 1)) return;
    scale(f, f);
}

void MapView::resizeEvent(QResizeEvent* e) {
    QGraphicsView::resizeEvent(e);
    if (!fitted_) {
        fitWorld();
        fitted_ = true;
    }
}

void MapView::wheelEvent(QWheelEvent* e) {
    const double steps = e->angleDelta().y() / 120.0;
    zoomBy(std::pow(1.2, steps));
    e->accept();
}

void MapView::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::MiddleButton || (spaceHeld_ && e->button() == Qt::LeftButton)) {
        panning_ = true;
        panFrom_ = e->pos();
        setCursor(Qt::ClosedHandCursor);
        e->accept();
        return;
    }
    QGraphicsView::mousePressEvent(e);
}

void MapView::mouseMoveEvent(QMouseEvent* e) {
    emit cursorMoved(mapToScene(e->pos()));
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
