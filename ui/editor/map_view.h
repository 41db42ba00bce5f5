#pragma once
// The map's view: world coordinates with y up, zoom at the cursor with the wheel, pan with the
// middle button (or Space + drag), fit to the world, rubber-band selection, file drops.
#include <QGraphicsView>

namespace seeker::ui {

class MapScene;

class MapView : public QGraphicsView {
    Q_OBJECT
public:
    explicit MapView(MapScene* scene, QWidget* parent = nullptr);
    void fitWorld();
    void zoomBy(double factor);

signals:
    void cursorMoved(const QPointF& world);
    void fileDropped(const QString& path);

protected:
    void wheelEvent(QWheelEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void keyReleaseEvent(QKeyEvent* e) override;
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dragMoveEvent(QDragMoveEvent* e) override;
    void dropEvent(QDropEvent* e) override;
    void resizeEvent(QResizeEvent* e) override;

private:
    MapScene* map_;
    bool panning_ = false, spaceHeld_ = false, fitted_ = false;
    QPoint panFrom_;
    QRectF band_;
};

}  // namespace seeker::ui
