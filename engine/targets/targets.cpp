#include "targets/targets.h"

#include <algorithm>
#include <cmath>

namespace seeker {

namespace {
// Random streams of one episode seed, each for one purpose.
constexpr uint64_t kStreamTargets = 1;
constexpr uint64_t kStreamRoam = 4;
}  // namespace

TargetPlanner::TargetPlanner(const Scenario& s, const World& world)
    : TargetPlanner(s, world, std::make_shared<OccupancyGrid>(world, s.targets.route.gridCell, s.targets.route.clearance)) {}

TargetPlanner::TargetPlanner(const Scenario& s, const World& world, std::shared_ptr<const OccupancyGrid> grid)
    : s_(s), world_(world), grid_(std::move(grid)) {}

// Version 1's draw (start_radius null): every target on its own, uniform in the prior's box.
Vec2 TargetPlanner::sampleStart(Rng& rng, const std::vector<Vec2>& taken) {
    const Aabb b = s_.targets.prior.bounds();
    Aabb zone{b.lo.cwiseMax(Vec2(0, 0)), b.hi.cwiseMin(Vec2(world_.width(), world_.height()))};
    const double clearance = s_.targets.route.clearance;
    const bool rect = s_.targets.prior.isRect();
    double sep = s_.targets.formation.startSeparation;
    // Crowded zones relax the separation rather than fail.
    for (int round = 0; round < 8; ++round, sep *= 0.5) {
        for (int attempt = 0; attempt < 200; ++attempt) {
            Vec2 p(rng.uniform(zone.lo.x(), zone.hi.x()), rng.uniform(zone.lo.y(), zone.hi.y()));
            if (!rect && !s_.targets.prior.contains(p)) continue;
            if (!world_.isFree(p, clearance)) continue;
            if (grid_->blocked(grid_->cellOf(p))) continue;
            bool apart = true;
            for (const auto& q : taken) apart = apart && (p - q).norm() >= sep;
            if (apart) return p;
        }
    }
    int c = grid_->nearestFree(0.5 * (zone.lo + zone.hi));
    return c >= 0 ? grid_->center(c) : 0.5 * (zone.lo + zone.hi);
}

Vec2 TargetPlanner::snapFree(const Vec2& p, int component) const {
    Vec2 q(std::clamp(p.x(), 0.0, world_.width()), std::clamp(p.y(), 0.0, world_.height()));
    const int c = grid_->cellOf(q);
    if (!grid_->blocked(c) && (component < 0 || grid_->component(c) == component) && world_.isFree(q, s_.targets.route.clearance)) return q;
    const int f = grid_->nearestFree(q, component);
    return f >= 0 ? grid_->center(f) : q;
}

// SEARCH.md: the leader uniform in the prior's free space, followers evenly on a ring of
// start_radius around it, a slot in an obstacle moved to the nearest free point.
std::vector<Vec2> TargetPlanner::sampleFormationStarts(Rng& rng) {
    std::vector<Vec2> starts;
    const double clearance = s_.targets.route.clearance;
    Vec2 leader = s_.targets.prior.centroid();
    for (int attempt = 0; attempt < 50; ++attempt) {
        auto p = sampleFreeIn(world_, s_.targets.prior, clearance, rng);
        if (!p) break;
        leader = *p;
        if (!grid_->blocked(grid_->cellOf(leader))) break;
    }
    leader = snapFree(leader, -1);
    starts.push_back(leader);
    const int comp = grid_->component(grid_->nearestFree(leader));
    const int h = s_.targets.count;
    for (int i = 1; i < h; ++i) {
        const double ang = 2.0 * kPi * double(i - 1) / double(h - 1);
        const Vec2 slot = leader + s_.targets.formation.startRadius * Vec2(std::cos(ang), std::sin(ang));
        starts.push_back(snapFree(slot, comp));
    }
    return starts;
}

Vec2 TargetPlanner::snapEnd(const Vec2& p, int component) const { return snapFree(p, component); }

bool TargetPlanner::route(const Vec2& from, const Vec2& to, Route& out) {
    const int a = grid_->nearestFree(from), b = grid_->nearestFree(to);
    if (a < 0 || b < 0 || !search_.shortestPath(*grid_, a, b, cells_)) {
        out = Route::polyline({from, to});
        return false;
    }
    std::vector<Vec2> pts{from};
    for (size_t k = 1; k + 1 < cells_.size(); ++k) pts.push_back(grid_->center(cells_[k]));
    pts.push_back(to);
    const double clearance = s_.targets.route.clearance;
    pts = stringPull(world_, pts, clearance);
    out = Route::smoothed(world_, pts, s_.targets.route.smoothing, 0.25 * clearance);
    return true;
}

std::vector<Vec2> TargetPlanner::drawEnds(Rng& rng, const std::vector<Vec2>& from) {
    const int component = grid_->component(grid_->nearestFree(from[0]));
    Vec2 e;
    if (s_.goal.isArea) {
        auto p = sampleFreeIn(world_, s_.goal.area, s_.targets.route.clearance, rng);
        e = p ? *p : s_.goal.area.centroid();
    } else {
        e = Vec2(s_.goal.mean.x() + s_.goal.sigma * rng.normal(), s_.goal.mean.y() + s_.goal.sigma * rng.normal());
    }
    std::vector<Vec2> ends{snapEnd(e, component)};
    const size_t h = from.size();
    for (size_t i = 1; i < h; ++i) {
        const double ang = 2.0 * kPi * double(i - 1) / double(h - 1);
        const Vec2 off = s_.targets.formation.radius * Vec2(std::cos(ang), std::sin(ang));
        const int ci = grid_->component(grid_->nearestFree(from[i]));
        ends.push_back(snapEnd(e + off, ci));
    }
    return ends;
}

TargetPlan TargetPlanner::plan(uint64_t episodeSeed) {
    Rng rng = Rng::derived(episodeSeed, kStreamTargets);
    const int h = s_.targets.count;
    TargetPlan p;
    if (std::isfinite(s_.targets.formation.startRadius)) {
        p.starts = sampleFormationStarts(rng);
    } else {
        for (int i = 0; i < h; ++i) p.starts.push_back(sampleStart(rng, p.starts));
    }
    p.ends = drawEnds(rng, p.starts);
    p.routes.resize(size_t(h));
    for (int i = 0; i < h; ++i) route(p.starts[size_t(i)], p.ends[size_t(i)], p.routes[size_t(i)]);
    p.roam = Rng::derived(episodeSeed, kStreamRoam);
    return p;
}

void TargetMotion::reset(const TargetPlan& plan, const MotionConfig& m) {
    routes_ = plan.routes;
    m_ = m;
    s_.assign(routes_.size(), 0.0);
    rng_ = plan.roam;
    legs_ = 1;
}

void TargetMotion::step(TargetPlanner* planner) {
    if (s_.empty()) return;
    const double SL = routes_[0].length();
    const double progress = std::min(m_.alpha * (SL - s_[0]), m_.maxSpeed);
    s_[0] += progress;
    const double share = SL > 0 ? s_[0] / SL : 1.0;
    for (size_t i = 1; i < s_.size(); ++i) {
        const double Si = routes_[i].length();
        // max_speed caps every target's step, followers too.
        s_[i] += std::clamp(m_.beta * (Si * share - s_[i]), -m_.maxSpeed, m_.maxSpeed);
    }
    if (m_.mode == MotionMode::Roam && planner && (routes_[0].at(SL) - position(0)).norm() < kRoamArrival) roam(*planner);
}

void TargetMotion::roam(TargetPlanner& planner) {
    std::vector<Vec2> from;
    for (size_t i = 0; i < s_.size(); ++i) from.push_back(position(i));
    const std::vector<Vec2> ends = planner.drawEnds(rng_, from);
    for (size_t i = 0; i < s_.size(); ++i) {
        planner.route(from[i], ends[i], routes_[i]);
        s_[i] = 0.0;
    }
    ++legs_;
}

}  // namespace seeker
