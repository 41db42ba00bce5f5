#pragma once
// The map's view: world coordinates with y up, zoom at the cursor with the wheel, pan with the
// middle button (or Space + drag), fit to the world, rubber-band selection, file drops; a scale
// bar (in metres when the map is geo-referenced) and a distance-measuring mode.
#include <QGraphicsView>
#include <optional>

#include "scenario/scenario.h"

namespace seeker::ui {

class MapScene;

class MapView : public QGraphicsView {
    Q_OBJECT
public:
    explicit MapView(MapScene* scene, QWidget* parent = nullptr);
    void fitWorld();
    void zoomBy(double factor);
    // Ground metres per map unit (0: the map is in abstract units): the scale bar and measures.
    void setMetresPerUnit(double m);
    // The map's geo-reference (null: none): metres and compass bearings in the measure.
    void setGeoReference(const GeoReference* g);
    double metresPerUnit() const { return metresPerUnit_; }
    // Measuring: a left drag draws a line and its length (the editor's tools pause meanwhile).
    void setMeasuring(bool on);
    bool measuring() const { return measuring_; }
    // "123.4 m (12.34 units)", or "12.34 units" without a geo-reference.
    QString distanceText(double units) const;
    // A measured line: "123.4 m (12.34 units), bearing 047 deg" with a geo-reference, else
    // "12.34 units, 37 deg from the x axis" (counter-clockwise, as the model's headings).
    QString measureText(const QPointF& from, const QPointF& to) const;
    // The scale bar's length in map units and its label, for a view scale in pixels per unit.
    static double scaleBarUnits(double pixelsPerUnit, double metresPerUnit, QString& label);

signals:
    void cursorMoved(const QPointF& world);
    void fileDropped(const QString& path);
    void measured(const QString& text);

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
    void drawForeground(QPainter* p, const QRectF& rect) override;

private:
    MapScene* map_;
    bool panning_ = false, spaceHeld_ = false, autoFit_ = true;
    QPoint panFrom_;
    QRectF band_;
    double metresPerUnit_ = 0.0;
    std::optional<GeoReference> geo_;
    bool measuring_ = false, measureDrag_ = false;
    QPointF measureFrom_, measureTo_;
    bool hasMeasure_ = false;
    DragMode dragModeBefore_ = QGraphicsView::RubberBandDrag;
    void drawScaleBar(QPainter* p);
    void drawMeasure(QPainter* p);
};

}  // namespace seeker::ui
