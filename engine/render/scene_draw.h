#pragma once
// One drawing of a mission, behind a small painter interface (Box2D's b2Draw is the model):
// drawScene walks the scenario in a fixed order with one palette, and each front end implements
// ScenePainter: the SVG writer (render/svg.cpp, `seeker-cli render`), Qt's QPainter
// (ui/draw/qt_scene_painter.h: the replay, the reports' pictures, the editor's palette).
// Coordinates are world units, y up; widths are world units, 0 a hairline.
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec.h"
#include "env/rollout.h"
#include "scenario/scenario.h"
#include "targets/targets.h"

namespace seeker {

struct Rgba {
    uint8_t r = 0, g = 0, b = 0;
    double a = 1.0;
    Rgba withAlpha(double alpha) const { return {r, g, b, alpha}; }
};

struct Pen {
    Rgba color;
    double width = 0.0;  // world units; 0: a hairline
    bool dashed = false;
};

struct Brush {
    Rgba color;
    bool none = false;
    static Brush empty() { return {{}, true}; }
};

// The palette: every front end draws the mission in these.
namespace palette {
constexpr Rgba world{251, 251, 248}, frame{50, 50, 50};
constexpr Rgba obstacle{127, 127, 127}, obstacleEdge{68, 68, 68};
constexpr Rgba prior{44, 160, 44}, goal{148, 103, 189}, uav{255, 127, 14}, uavEdge{160, 64, 0};
constexpr Rgba route{31, 119, 180}, route2{23, 190, 207};
constexpr Rgba path{214, 39, 40}, hit{120, 0, 120}, belief{148, 40, 189};
constexpr Rgba paths[] = {{214, 39, 40}, {44, 160, 44}, {31, 119, 180}, {255, 127, 14}};
constexpr Rgba selected{70, 110, 190}, invalid{214, 39, 40}, invalidFill{230, 140, 140};  // the editor's states
// A team's UAVs, one colour each (UAV 1 the single UAV's orange), and their paths.
constexpr Rgba team[] = {{255, 127, 14},  {31, 119, 180}, {44, 160, 44},   {214, 39, 40},
                         {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {23, 190, 207}};
constexpr Rgba teamEdge[] = {{160, 64, 0}, {16, 60, 110}, {20, 90, 20}, {130, 20, 20}, {80, 50, 120}, {80, 45, 40}, {140, 60, 115}, {10, 110, 120}};
}  // namespace palette

class ScenePainter {
public:
    virtual ~ScenePainter() = default;
    virtual void polygon(const std::vector<Vec2>& points, const Pen& pen, const Brush& brush, const std::string& title) = 0;
    virtual void circle(const Vec2& center, double radius, const Pen& pen, const Brush& brush) = 0;
    virtual void polyline(const std::vector<Vec2>& points, const Pen& pen) = 0;
    // A square cell of the heat map (the belief), lower-left corner and side.
    virtual void cell(const Vec2& lowerLeft, double side, const Rgba& color) = 0;
    // A named group of primitives (e.g. "belief"); front ends may ignore it.
    virtual void beginLayer(const std::string& name) { (void)name; }
    virtual void endLayer() {}
};

// What the editor marks on the scene: the selection and the parts with a validation problem.
struct SceneMarks {
    std::vector<int> selectedObstacles, invalidObstacles;
    bool priorSelected = false, priorInvalid = false;
    bool goalSelected = false, goalInvalid = false;
    bool uavSelected = false, uavInvalid = false;
    std::vector<int> selectedTeam, invalidTeam;  // a team's UAVs 2..N by index k (1..N-1)
};

struct SceneLayers {
    bool worldFill = true;  // false: the front end fills the world itself (under a grid, an image)
    bool fieldOfObservation = true;
    bool uavMarker = true;  // false: the caller draws a moving UAV itself
    Vec2 uav{0, 0};
    bool uavGiven = false;                     // false: the scenario's start
    const std::vector<float>* heat = nullptr;  // a heat map under the rest: row-major cells from (0, 0)
    int heatNx = 0, heatNy = 0;
    double heatCell = 1.0;
    const SceneMarks* marks = nullptr;   // the editor's selection and problems
    const TargetPlan* routes = nullptr;  // the targets' routes of one episode, over the obstacles
};

// The world, the heat map, the prior, goal and UAV start areas, the obstacles, the targets'
// routes, the UAV's field of observation and the UAV, in that order.
void drawScene(const Scenario& s, ScenePainter& p, const SceneLayers& layers = {});

// Flown paths over the scene, in the palette's path colours by index.
void drawPath(ScenePainter& p, const std::vector<Vec2>& points, int index, double width = 0.3);

// The UAV as a small triangle at position.
void drawUav(ScenePainter& p, const Vec2& position);

// The targets' routes (dashed; the leader's in the route colour), their starts and ends.
void drawRoutes(ScenePainter& p, const TargetPlan& plan);

// The field of observation around the UAV.
void drawFieldOfObservation(ScenePainter& p, const Vec2& uav, double radius);
// UAV k of a team (k = 0: as drawUav), in its colour.
void drawTeamUav(ScenePainter& p, const Vec2& uav, int k);

// A hit: a cross at the position, in the hit colour (not a path's).
void drawHit(ScenePainter& p, const Vec2& at);

// A flown episode at step t, over its scene: the targets' trails and positions (hollow once
// visited, by visitedStep), the UAV's path so far (in the path colour of pathIndex), the hits so
// far, the field of observation of radius foRadius and the UAV.
void drawEpisode(ScenePainter& p, const EpisodeTrace& trace, const std::vector<int>& visitedStep, int t, double foRadius, int pathIndex = 0);

}  // namespace seeker
