#include "render/scene_draw.h"

#include <algorithm>
#include <cmath>

#include "geometry/shape.h"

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

void areas(const Scenario& s, ScenePainter& p) {
    p.polygon(s.targets.prior.outline(), {palette::prior, 0}, {palette::prior.withAlpha(0.18)}, "targets' prior area");
    if (s.goal.isArea) p.polygon(s.goal.area.outline(), {palette::goal, 0, true}, {palette::goal.withAlpha(0.08)}, "goal area");
    else p.circle(s.goal.mean, std::max(3 * s.goal.sigma, 0.3), {palette::goal, 0, true}, {palette::goal.withAlpha(0.18)});
    if (s.uav.startArea) p.polygon(s.uav.startArea->outline(), {palette::uav, 0}, {palette::uav.withAlpha(0.15)}, "UAV start area");
}

}  // namespace

void drawUav(ScenePainter& p, const Vec2& u) {
    p.polygon({u + Vec2(0, 0.9), u + Vec2(-0.7, -0.6), u + Vec2(0.7, -0.6)}, {palette::uavEdge, 0}, {palette::uav}, "UAV");
}

void drawScene(const Scenario& s, ScenePainter& p, const SceneLayers& l) {
    const double X = s.world.width, Y = s.world.height;
    p.polygon({{0, 0}, {X, 0}, {X, Y}, {0, Y}}, {palette::frame, 0}, {palette::world}, "world");
    heat(p, l);
    areas(s, p);
    for (const auto& ob : s.obstacles) {
        if (auto c = std::get_if<CircleObstacle>(&ob)) p.circle(c->center, c->radius, {palette::obstacleEdge, 0}, {palette::obstacle});
        else p.polygon(obstacleOutline(ob), {palette::obstacleEdge, 0}, {palette::obstacle}, "obstacle");
    }
    const Vec2 u = l.uavGiven ? l.uav : s.uav.start;
    if (l.fieldOfObservation) p.circle(u, s.sensing.foRadius, {palette::uav, 0, true}, {palette::uav.withAlpha(0.07)});
    if (l.uavMarker) drawUav(p, u);
}

void drawPath(ScenePainter& p, const std::vector<Vec2>& points, int index, double width) {
    if (points.size() < 2) return;
    p.polyline(points, {palette::paths[size_t(std::max(0, index)) % 4], width});
}

}  // namespace seeker
