#pragma once
// The map: draws a ScenarioDocument (obstacles, S0, goal area, UAV start, target routes,
// overlays) in world coordinates and turns mouse gestures of the current tool into
// document edits. Selection is kept by index, so it survives undo and redo.
#include <QGraphicsScene>
#include <QImage>
#include <QPointF>
#include <QTransform>

#include <optional>
#include <set>
#include <vector>

#include "editor/scenario_document.h"
#include "render/scene_draw.h"

namespace seeker::ui {

enum class Tool { Select, Circle, Rect, Polygon, StartZone, Goal, Uav, PriorPolygon, GoalPolygon, UavArea };

// The tools drawn by clicking vertices (double-click or Enter closes): an obstacle, the targets'
// prior area, the goal area, the UAV start area; any simple polygon, convex or not.
inline bool isPolygonTool(Tool t) { return t == Tool::Polygon || t == Tool::PriorPolygon || t == Tool::GoalPolygon || t == Tool::UavArea; }

// What can be selected: an obstacle (index >= 0) or one of the zones.
enum class Part { Obstacle, StartZone, Goal, Uav };
struct Selected {
    Part part = Part::Obstacle;
    int index = -1;
    bool operator<(const Selected& o) const { return part != o.part ? part < o.part : index < o.index; }
    bool operator==(const Selected& o) const { return part == o.part && index == o.index; }
};

class MapScene : public QGraphicsScene {
    Q_OBJECT
public:
    explicit MapScene(ScenarioDocument* doc, QObject* parent = nullptr);

    void setTool(Tool t);
    Tool tool() const { return tool_; }
    void setSnap(bool on) { snap_ = on; }
    bool snap() const { return snap_; }
    void setGridSize(double g) {
        grid_ = g > 0 ? g : 1.0;
        update();
    }
    double gridSize() const { return grid_; }
    void setShowFieldOfObservation(bool on) {
        showFo_ = on;
        rebuild();
    }
    void setShowConfidenceMap(bool on) {
        showConfidence_ = on;
        rebuild();
    }
    void setShowRoutes(bool on) {
        showRoutes_ = on;
        rebuild();
    }
    bool showFieldOfObservation() const { return showFo_; }
    bool showConfidenceMap() const { return showConfidence_; }

    // An image under the map (a geo-referenced background): pixels placed by a transform from
    // image pixels to map units. A null image removes it.
    void setBackgroundImage(const QImage& image, const QTransform& pixelsToMap);
    bool hasBackgroundImage() const { return !background_.isNull(); }

    // A flown path drawn over the map (the training run's current episode); empty hides it.
    void setTrail(const std::vector<Vec2>& points);
    const std::vector<Vec2>& trail() const { return trail_; }

    // The planned flight (the document's): drawn over the map, its waypoints dragged with the
    // Select tool, a double-click on a leg inserts one, Delete removes the one selected.
    void setShowFlight(bool on) {
        showFlight_ = on;
        rebuild();
    }
    bool showFlight() const { return showFlight_; }
    int selectedWaypoint() const { return waypoint_; }
    void setSelectedWaypoint(int k);
    // The waypoint (1..) within a few pixels of p, or the leg (its end waypoint) under p; -1.
    int waypointAt(const QPointF& p) const;
    int legAt(const QPointF& p) const;
    // The edits behind the gestures (undoable commands on the document).
    void moveWaypointTo(int k, const QPointF& p, int mergeId = -1);
    void insertWaypointAt(int k, const QPointF& p);
    void deleteSelectedWaypoint();
    // A single selected polygon's vertices (a polygon obstacle, or a polygon prior, goal or UAV
    // start area), dragged with the Select tool: the vertex within a few pixels of p, or -1; the
    // move as a command (a drag's moves merge into one).
    int vertexAt(const QPointF& p) const;
    void moveVertexTo(int k, const QPointF& p, int mergeId = -1);

    const std::set<Selected>& selection() const { return selection_; }
    std::vector<int> selectedObstacles() const;
    void setSelection(const std::set<Selected>& s);
    void selectInRect(const QRectF& worldRect, bool add);
    void selectAll();

    // Edits on the selection and the clipboard (each one undoable command); Delete takes the
    // selected waypoint of the flight when there is one.
    void deleteSelection();
    void nudgeSelection(double dx, double dy);
    QString copySelection() const;  // obstacle list text, empty when nothing is selected
    bool paste(const QString& text, QString& error, const QPointF& offset = QPointF(1, 1));
    void duplicateSelection();

    // The shapes the tools make, as commands (public so tests drive the command layer).
    void addObstacle(const Obstacle& o, const QString& what);
    bool finishPolygon(QString& error);
    int pendingPolygonPoints() const { return int(polygon_.size()); }

    QPointF snapped(const QPointF& p) const;
    // Index of the topmost obstacle containing p (within tolerance), or -1.
    int obstacleAt(const QPointF& p, double tolerance) const;

signals:
    void selectionChanged();
    void waypointSelected(int k);
    void statusMessage(const QString& text);

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* e) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* e) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* e) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void drawBackground(QPainter* p, const QRectF& rect) override;
    void helpEvent(QGraphicsSceneHelpEvent* e) override;

private:
    enum class Drag { None, Move, Radius, RectCorner, RectRotate, Create, Waypoint, Vertex };
    void rebuild();
    // rebuild's parts: the scene through drawScene, then the editor's own overlays.
    SceneMarks marks() const;
    void addSceneDrawing();
    void addConfidenceMap();
    void addPolygonInProgress();
    void addHandles();
    void addFlight();                                  // the flight's line and waypoints, kept in flightItems_
    void redrawFlight();                               // those alone drawn again (a waypoint dragged or picked), the rest kept
    std::vector<Vec2>* verticesOf(Scenario& s) const;  // the single selected polygon's, in s
    double pixels(double n) const;                     // n screen pixels in world units (the first view's scale)
    bool problemAt(const std::string& pathPrefix) const;
    Scenario translated(const Scenario& s, const std::set<Selected>& sel, double dx, double dy) const;
    void updatePreview(const QPointF& p);
    // mousePressEvent's parts: which handle or part is under p, and a press of the Select tool.
    Drag handleAt(const QPointF& p) const;
    std::optional<Selected> partAt(const QPointF& p) const;
    void pressSelect(QGraphicsSceneMouseEvent* e);

    ScenarioDocument* doc_;
    Tool tool_ = Tool::Select;
    bool snap_ = true;
    double grid_ = 0.5;
    bool showFo_ = true, showConfidence_ = false, showRoutes_ = true, showFlight_ = true;
    int waypoint_ = -1;
    int vertex_ = -1;  // the vertex being dragged
    std::set<Selected> selection_;

    Drag drag_ = Drag::None;
    QPointF dragStart_;
    Scenario dragScenario_;
    std::optional<FlownEpisode> dragFlight_;  // the flight at the press of a waypoint's drag
    int mergeId_ = -1;
    std::vector<QPointF> polygon_;
    QGraphicsItem* preview_ = nullptr;
    std::vector<Vec2> trail_;
    QImage background_;
    QTransform backgroundTransform_;
    class QGraphicsPathItem* trailItem_ = nullptr;
    std::vector<QGraphicsItem*> flightItems_;
    void drawTrail();
};

}  // namespace seeker::ui
