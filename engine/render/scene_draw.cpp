#include "render/scene_draw.h"

#include <algorithm>
#include <cmath>

#include "scenario/obstacle.h"
#include "sensing/detection.h"

namespace seeker {

namespace {

void heat(ScenePainter& p, const SceneLayers& l) {
    if (!l.heat || l.heatNx <= 0 || l.heatNy <= 0 || l.heat->size() < size_t(l.heatNx) * size_t(l.heatNy)) return;
    float top = 0;
    for (float v : *l.heat) top = std::max(top, v);
    if (top <= 0) return;
    p.beginLayer("belief");
    for (int j = 0; j < l.heatNy; ++j)
        for (int i = 0; i < l.heatNx; ++i) {
            const float v = (*l.heat)[size_t(j) * size_t(l.heatNx) + size_t(i)];
            if (v <= top * 0.002f) continue;
            // Square root: faint mass stays visible.
            p.cell(Vec2(i * l.heatCell, j * l.heatCell), l.heatCell, palette::belief.withAlpha(0.8 * std::sqrt(double(v / top))));
        }
    p.endLayer();
}

void uavTriangle(ScenePainter& p, const Vec2& u, const Pen& pen, const Brush& brush) {
    p.polygon({u + Vec2(0, 0.9), u + Vec2(-0.7, -0.6), u + Vec2(0.7, -0.6)}, pen, brush, "UAV");
}

bool has(const std::vector<int>& v, int i) { return std::find(v.begin(), v.end(), i) != v.end(); }

// A part's outline: red when it has a problem, wider when selected.
Pen outlinePen(const Rgba& normal, bool selected, bool invalid, bool dashed = false) {
    return {invalid ? palette::invalid : normal, selected ? 0.25 : 0.0, dashed};
}

void areas(const Scenario& s, ScenePainter& p, const SceneMarks& m) {
    p.polygon(s.targets.prior.outline(), outlinePen(palette::prior, m.priorSelected, m.priorInvalid), {palette::prior.withAlpha(0.18)},
              "targets' prior area");
    const Pen goal = outlinePen(palette::goal, m.goalSelected, m.goalInvalid, true);
    if (s.goal.isArea)
        p.polygon(s.goal.area.outline(), goal, {palette::goal.withAlpha(0.08)}, "goal area");
    else
        p.circle(s.goal.mean, std::max(3 * s.goal.sigma, 0.3), goal, {palette::goal.withAlpha(0.18)});
    // A selected UAV's start area is outlined in the selection's colour.
    if (s.uav.startArea)
        p.polygon(s.uav.startArea->outline(), m.uavSelected ? Pen{palette::selected, 0.8} : Pen{palette::uav, 0}, {palette::uav.withAlpha(0.15)},
                  "UAV start area");
    // A team's other UAVs' start areas, each in its colour (a shared launch area drawn once).
    for (int k = 1; k < s.teamSize(); ++k) {
        const UavConfig& u = s.uavAt(k);
        if (!u.startArea) continue;
        bool drawn = false;
        for (int j = 0; j < k && !drawn; ++j) drawn = s.uavAt(j).startArea && s.uavAt(j).startArea->outline() == u.startArea->outline();
        const Rgba c = has(m.invalidTeam, k) ? palette::invalid : palette::team[size_t(k) % 8];
        if (!drawn || has(m.selectedTeam, k))
            p.polygon(u.startArea->outline(), has(m.selectedTeam, k) ? Pen{palette::selected, 0.8} : Pen{c, 0}, {c.withAlpha(0.15)},
                      "UAV " + std::to_string(k + 1) + " start area");
    }
}

void obstacles(const Scenario& s, ScenePainter& p, const SceneMarks& m) {
    for (int i = 0; i < int(s.obstacles.size()); ++i) {
        const Obstacle& ob = s.obstacles[size_t(i)];
        const bool bad = has(m.invalidObstacles, i), sel = has(m.selectedObstacles, i);
        const Pen pen{bad ? palette::invalid : palette::obstacleEdge, bad ? 0.25 : 0.0};
        const Brush brush{sel ? palette::selected : bad ? palette::invalidFill : palette::obstacle};
        if (auto c = std::get_if<CircleObstacle>(&ob))
            p.circle(c->center, c->radius, pen, brush);
        else
            p.polygon(obstacleOutline(ob), pen, brush, "obstacle");
    }
}

}  // namespace

void drawUav(ScenePainter& p, const Vec2& u) { uavTriangle(p, u, {palette::uavEdge, 0}, {palette::uav}); }

void drawTeamUav(ScenePainter& p, const Vec2& u, int k) { uavTriangle(p, u, {palette::teamEdge[size_t(k) % 8], 0}, {palette::team[size_t(k) % 8]}); }

void drawRoutes(ScenePainter& p, const TargetPlan& plan) {
    for (size_t i = 0; i < plan.routes.size(); ++i) {
        const Rgba c = i == 0 ? palette::route : palette::route2;
        const auto& pts = plan.routes[i].points();
        if (pts.size() >= 2) p.polyline(pts, {c, 0, true});
        if (i < plan.starts.size()) p.circle(plan.starts[i], 0.25, {c, 0}, {c});
        if (i < plan.ends.size()) p.circle(plan.ends[i], 0.25, {c, 0}, Brush::empty());
    }
}

void drawFieldOfObservation(ScenePainter& p, const Vec2& u, double r) { p.circle(u, r, {palette::uav, 0, true}, {palette::uav.withAlpha(0.07)}); }

void drawHit(ScenePainter& p, const Vec2& m) {
    const Pen pen{palette::hit, 0.35};
    p.polyline({m + Vec2(-0.7, -0.7), m + Vec2(0.7, 0.7)}, pen);
    p.polyline({m + Vec2(-0.7, 0.7), m + Vec2(0.7, -0.7)}, pen);
}

void drawScene(const Scenario& s, ScenePainter& p, const SceneLayers& l) {
    static const SceneMarks none;
    const SceneMarks& m = l.marks ? *l.marks : none;
    const double X = s.world.width, Y = s.world.height;
    p.polygon({{0, 0}, {X, 0}, {X, Y}, {0, Y}}, {palette::frame, 0}, l.worldFill ? Brush{palette::world} : Brush::empty(), "world");
    heat(p, l);
    areas(s, p, m);
    obstacles(s, p, m);
    if (l.routes) drawRoutes(p, *l.routes);
    const Vec2 u = l.uavGiven ? l.uav : s.uav.start;
    if (l.fieldOfObservation) drawFieldOfObservation(p, u, Detector(s.sensing).radius());
    if (!l.uavMarker) return;
    for (int k = 1; k < s.teamSize(); ++k) {  // a team's other UAVs where they take off (an area's reference point)
        const UavConfig& o = s.uavAt(k);
        const Vec2 at = o.startArea ? o.startArea->centroid() : o.start;
        const bool bad = has(m.invalidTeam, k);
        uavTriangle(p, at, {bad ? palette::invalid : palette::teamEdge[size_t(k) % 8], has(m.selectedTeam, k) ? 0.2 : 0.0},
                    {bad ? palette::invalid : palette::team[size_t(k) % 8]});
    }
    if (!l.marks) return drawUav(p, u);
    uavTriangle(p, u, {m.uavInvalid ? palette::invalid : palette::uavEdge, m.uavSelected ? 0.2 : 0.0},
                {m.uavInvalid ? palette::invalid : palette::uav});
}

void drawPath(ScenePainter& p, const std::vector<Vec2>& points, int index, double width) {
    if (points.size() < 2) return;
    p.polyline(points, {palette::paths[size_t(std::max(0, index)) % 4], width});
}

void drawEpisode(ScenePainter& p, const EpisodeTrace& tr, const std::vector<int>& visitedStep, int t, double foRadius, int pathIndex) {
    if (tr.uav.empty()) return;
    t = std::clamp(t, 0, int(tr.uav.size()) - 1);
    const size_t n = size_t(t) + 1;
    const size_t h = tr.targets.empty() ? 0 : tr.targets[0].size();
    for (size_t i = 0; i < h; ++i) {
        const Rgba c = i == 0 ? palette::route : palette::route2;
        std::vector<Vec2> trail;
        for (size_t k = 0; k < n && k < tr.targets.size(); ++k) trail.push_back(tr.targets[k][i]);
        if (trail.size() >= 2) p.polyline(trail, {c, 0.15});
        const int vs = i < visitedStep.size() ? visitedStep[i] : -1;
        const bool visited = vs >= 0 && vs <= t;
        p.circle(trail.back(), 0.5, {c, 0}, visited ? Brush{{255, 255, 255}} : Brush{c});  // hollow once visited
    }
    if (!tr.team.empty() && tr.team.size() == tr.uav.size()) {
        // A team: every UAV's path, sensor and marker in its colour.
        const size_t m = tr.team[0].size();
        for (size_t k = 0; k < m; ++k) {
            std::vector<Vec2> path;
            for (size_t s = 0; s < n; ++s) path.push_back(tr.team[s][k]);
            if (path.size() >= 2) p.polyline(path, {palette::team[k % 8], 0.3});
        }
        for (const auto& [hs, k] : tr.teamHits)
            if (hs <= t && hs < int(tr.team.size()) && size_t(k) < m) drawHit(p, tr.team[size_t(hs)][size_t(k)]);
        for (size_t k = 0; k < m; ++k) {
            drawFieldOfObservation(p, tr.team[size_t(t)][k], foRadius);
            drawTeamUav(p, tr.team[size_t(t)][k], int(k));
        }
        return;
    }
    drawPath(p, std::vector<Vec2>(tr.uav.begin(), tr.uav.begin() + std::ptrdiff_t(n)), pathIndex, 0.3);
    for (int hs : tr.hitSteps)
        if (hs <= t && hs < int(tr.uav.size())) drawHit(p, tr.uav[size_t(hs)]);
    drawFieldOfObservation(p, tr.uav[size_t(t)], foRadius);
    drawUav(p, tr.uav[size_t(t)]);
}

}  // namespace seeker
