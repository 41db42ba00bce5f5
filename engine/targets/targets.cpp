#include "targets/targets.h"

#include <algorithm>
#include <cmath>

namespace seeker {

namespace {
// Random streams of one episode seed, each for one purpose.
constexpr uint64_t kStreamTargets = 1;
}

TargetPlanner::TargetPlanner(const Scenario& s, const World& world)
    : s_(s), world_(world), grid_(world, s.targets.route.gridCell, s.targets.route.clearance) {}

Vec2 TargetPlanner::sampleStart(Rng& rng, const std::vector<Vec2>& taken) {
    Aabb zone{s_.startZone.min.cwiseMax(Vec2(0, 0)), s_.startZone.max.cwiseMin(Vec2(world_.width(), world_.height()))};
    const double clearance = s_.targets.route.clearance;
    double sep = s_.targets.formation.startSeparation;
    // Crowded zones relax the separation rather than fail.
    for (int round = 0; round < 8; ++round, sep *= 0.5) {
        for (int attempt = 0; attempt < 200; ++attempt) {
            Vec2 p(rng.uniform(zone.lo.x(), zone.hi.x()), rng.uniform(zone.lo.y(), zone.hi.y()));
            if (!world_.isFree(p, clearance)) continue;
            if (grid_.blocked(grid_.cellOf(p))) continue;
            bool apart = true;
            for (const auto& q : taken) apart = apart && (p - q).norm() >= sep;
            if (apart) return p;
        }
    }
    int c = grid_.nearestFree(0.5 * (zone.lo + zone.hi));
    return c >= 0 ? grid_.center(c) : 0.5 * (zone.lo + zone.hi);
}

Vec2 TargetPlanner::snapEnd(const Vec2& p, int component) const {
    Vec2 q(std::clamp(p.x(), 0.0, world_.width()), std::clamp(p.y(), 0.0, world_.height()));
    const int c = grid_.cellOf(q);
    if (!grid_.blocked(c) && (component < 0 || grid_.component(c) == component) && world_.isFree(q, s_.targets.route.clearance))
        return q;
    const int f = grid_.nearestFree(q, component);
    return f >= 0 ? grid_.center(f) : q;
}

bool TargetPlanner::route(const Vec2& from, const Vec2& to, Route& out) {
    const int a = grid_.nearestFree(from), b = grid_.nearestFree(to);
    if (a < 0 || b < 0 || !search_.shortestPath(grid_, a, b, cells_)) {
        out = Route::polyline({from, to});
        return false;
    }
    std::vector<Vec2> pts{from};
    for (size_t k = 1; k + 1 < cells_.size(); ++k) pts.push_back(grid_.center(cells_[k]));
    pts.push_back(to);
    const double clearance = s_.targets.route.clearance;
    pts = stringPull(world_, pts, clearance);
    out = Route::smoothed(world_, pts, s_.targets.route.smoothing, 0.25 * clearance);
    return true;
}

TargetPlan TargetPlanner::plan(uint64_t episodeSeed) {
    Rng rng = Rng::derived(episodeSeed, kStreamTargets);
    const int h = s_.targets.count;
    TargetPlan p;
    for (int i = 0; i < h; ++i) p.starts.push_back(sampleStart(rng, p.starts));
    const int component = grid_.component(grid_.nearestFree(p.starts[0]));
    const Vec2 e(s_.goal.mean.x() + s_.goal.sigma * rng.normal(), s_.goal.mean.y() + s_.goal.sigma * rng.normal());
    p.ends.push_back(snapEnd(e, component));
    for (int i = 1; i < h; ++i) {
        const double ang = 2.0 * kPi * double(i - 1) / double(h - 1);
        const Vec2 off = s_.targets.formation.radius * Vec2(std::cos(ang), std::sin(ang));
        const int ci = grid_.component(grid_.nearestFree(p.starts[size_t(i)]));
        p.ends.push_back(snapEnd(e + off, ci));
    }
    p.routes.resize(size_t(h));
    for (int i = 0; i < h; ++i) route(p.starts[size_t(i)], p.ends[size_t(i)], p.routes[size_t(i)]);
    return p;
}

void TargetMotion::reset(const TargetPlan* plan, const MotionConfig& m) {
    plan_ = plan;
    m_ = m;
    s_.assign(plan->routes.size(), 0.0);
}

void TargetMotion::step() {
    if (s_.empty()) return;
    const double SL = plan_->routes[0].length();
    const double progress = std::min(m_.alpha * (SL - s_[0]), m_.maxSpeed);
    s_[0] += progress;
    const double share = SL > 0 ? s_[0] / SL : 1.0;
    for (size_t i = 1; i < s_.size(); ++i) {
        const double Si = plan_->routes[i].length();
        s_[i] += m_.beta * (Si * share - s_[i]);
    }
}

}  // namespace seeker
