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
struct FlightOptions;
struct Preflight;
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
    // A point in a table's few characters: "52.46935, 13.39621" (latitude, longitude in
    // degrees, south and west negative) when geo-referenced, else "x, y" in map units.
    QString placeText(const QPointF& world) const;

    // The flight on the map (the document's flight()): planned by flying one simulated episode
    // of a planner, checked, written as edited. Planning is an undoable command.
    // The flight of a planner by name, or with policyFile given, of that trained policy (a per-map
    // checkpoint or a generalist file) under the name shown.
    bool planFlight(const QString& planner, quint64 seed, QString& error, const QString& policyFile = {});
    void planFlightInBackground(const QString& planner, quint64 seed, const QString& policyFile = {});  // flightPlanned when done
    // Why no flight can be planned or exported now (no geo-reference, an invalid map); empty when one can.
    QString flightRefusal() const;
    Preflight flightChecks(const FlightOptions& options) const;
    // checks: the ones shown to the operator (made here when not given).
    bool writeFlight(const QString& path, const QString& format, const FlightOptions& options, QString& error, const Preflight* checks = nullptr);
    // File > Export flight plan: the format and file asked, the checks shown, the plan written.
    void exportDialog(const FlightOptions& options);
    // The pre-flight checks as lines ("✓  distance ..."), obstacles numbered from 1.
    static QString checksText(const Preflight& p);

    // The steps behind the menu items, for tests: false with the sentence in error.
    bool importGis(const QString& path, double metresPerUnit, int targets, double simplifyMetres, QString& error, QString& notes);
    // A base map under the map: a GeoTIFF, an MBTiles file or a folder of XYZ tiles (read over the
    // map and a margin only), remembered for the mission's file and brought back when it opens.
    bool loadBackground(const QString& path, QString& error);
    void clearBackground();
    const QString& backgroundPath() const { return backgroundPath_; }

signals:
    void status(const QString& text);
    void flightPlanned(bool ok, const QString& message);

private:
    void syncGeo();
    void importDialog();
    void backgroundDialog(bool folder);
    void rememberBackground();
    void restoreBackground();
    void georeferenceDialog();

    QWidget* window_;
    ScenarioDocument* doc_;
    MapScene* scene_;
    MapView* view_;
    std::unique_ptr<GeoTransform> transform_;
    std::unique_ptr<GeoReference> ref_;
    QString backgroundPath_;  // the base map shown, empty for none
};

}  // namespace seeker::ui
