#pragma once
// The desktop's geo features over the engine's geo library: File > Import GIS, File > Export
// flight plan, File > Geo-reference, View > Background image, Tools > Measure distance, and the
// latitude/longitude under the cursor. One object owns the map's transform and keeps the view's
// scale in step with the document.
#include <QObject>
#include <QPointF>
#include <QString>

#include <memory>

class QMenu;
class QWidget;
class QAction;
template <typename T> class QFutureWatcher;

namespace seeker {
class GeoTransform;
struct GeoReference;
}  // namespace seeker

namespace seeker::ui {

class ScenarioDocument;
class MapScene;
class MapView;

class GeoActions : public QObject {
    Q_OBJECT
public:
    GeoActions(QWidget* window, ScenarioDocument* doc, MapScene* scene, MapView* view);
    ~GeoActions() override;

    void addFileActions(QMenu* file);
    void addViewActions(QMenu* view);
    QAction* addToolActions(QMenu* tools);

    // "x 12.34  y 56.78" and, when geo-referenced, "  52.471234 N, 13.401234 E".
    QString cursorText(const QPointF& world) const;

    // The steps behind the menu items, for tests: false with the sentence in error.
    bool importGis(const QString& path, double metresPerUnit, int targets, double simplifyMetres, QString& error, QString& notes);
    bool loadBackground(const QString& path, QString& error);
    bool exportFlight(const QString& path, const QString& planner, quint64 seed, const QString& format, QString& error);

signals:
    void status(const QString& text);

private:
    void syncGeo();
    void importDialog();
    void exportDialog();
    void backgroundDialog();
    void georeferenceDialog();

    QWidget* window_;
    ScenarioDocument* doc_;
    MapScene* scene_;
    MapView* view_;
    std::unique_ptr<GeoTransform> transform_;
    std::unique_ptr<GeoReference> ref_;
};

}  // namespace seeker::ui
