#include "planners/flight.h"

#include <cmath>
#include <limits>
#include <optional>

namespace seeker {

namespace {
// Grid cells keep the grid under about a million cells on any valid world.
double flightCell(const Scenario& s) { return budgetedCell(s.world.width, s.world.height, 0.5, 1.0e6); }
}  // namespace

Action stepToward(const Vec2& from, const Vec2& to, double maxStep) {
    const Vec2 d = to - from;
    const double n = d.norm();
    if (n < 1e-9) return {0.0, 0.0};
    double h = std::atan2(d.y(), d.x());
    if (h < 0) h += 2 * kPi;
    return {std::min(n, maxStep), h};
}

namespace {
// The clear move nearest the action (its own, then pi/16 steps either side at its length, half and
// a quarter of it) under `clear`; none when no such move is clear.
template <class Clear> std::optional<Action> nearestClear(const Action& a, Clear&& clear) {
    if (clear(a.length, a.heading)) return a;
    for (const double l : {a.length, a.length / 2, a.length / 4})
        for (int k = 1; k <= 16; ++k)
            for (const int side : {1, -1}) {
                double h = a.heading + side * k * kPi / 16;
                h = std::fmod(h + 4 * kPi, 2 * kPi);
                if (clear(l, h)) return Action{l, h};
            }
    return std::nullopt;
}
}  // namespace

Action shieldAction(const World& world, const Vec2& from, const Action& a, double radius, double margin) {
    if (a.length <= 1e-9) return a;
    auto to = [&](double l, double h) { return Vec2(from + l * Vec2(std::cos(h), std::sin(h))); };
    auto unhit = [&](double l, double h) { return !world.sweep(from, to(l, h), radius).hit; };
    // From a point already nearer an obstacle than radius + margin (a start beside one), every
    // segment fails the clearance test at its first point: keep the margin where there is one,
    // then the body's radius alone, then only the sweep's contact, so the UAV can leave.
    for (const double inflate : {radius + margin, radius})
        if (auto m = nearestClear(a, [&](double l, double h) { return unhit(l, h) && world.segmentClear(from, to(l, h), inflate); })) return *m;
    if (auto m = nearestClear(a, unhit)) return *m;
    return {0.0, a.heading};
}

FlightPlanner::FlightPlanner(const Scenario& s, const World& world)
    : world_(world),
      maxStep_(s.uav.maxStep),
      inflate_(s.uav.bodyRadius + 0.05),
      grid_(world, flightCell(s), s.uav.bodyRadius + std::max(0.4, 0.75 * flightCell(s))) {}

Vec2 FlightPlanner::nearestFree(const Vec2& p) const {
    const Vec2 q(std::clamp(p.x(), 0.0, world_.width()), std::clamp(p.y(), 0.0, world_.height()));
    if (!grid_.blocked(grid_.cellOf(q)) && world_.isFree(q, inflate_)) return q;
    const int c = grid_.nearestFree(q);
    return c >= 0 ? grid_.center(c) : q;
}

bool FlightPlanner::plan(const Vec2& from, const Vec2& goal) {
    path_.clear();
    if (world_.segmentClear(from, goal, inflate_)) {
        path_ = {from, goal};
        return true;
    }
    const int a = grid_.nearestFree(from), b = grid_.nearestFree(goal);
    if (a < 0 || b < 0 || grid_.component(a) != grid_.component(b) || !search_.shortestPath(grid_, a, b, cells_)) return false;
    std::vector<Vec2> pts{from};
    for (size_t k = 1; k + 1 < cells_.size(); ++k) pts.push_back(grid_.center(cells_[k]));
    pts.push_back(world_.segmentClear(grid_.center(cells_.back()), goal, inflate_) ? goal : grid_.center(cells_.back()));
    path_ = stringPull(world_, pts, inflate_);
    return true;
}

Action FlightPlanner::toward(const Vec2& from, const Vec2& goal, bool* reachable) {
    const bool ok = plan(from, goal);
    if (reachable) *reachable = ok;
    // No path on the grid (the goal, or the UAV in a gap the grid's clearance closes): the
    // straight step, turned aside where it would touch an obstacle.
    if (!ok || path_.size() < 2) return shieldAction(world_, from, stepToward(from, goal, maxStep_), inflate_, 0.0);
    // Follow the polyline for up to L, cutting to the farthest point still in clear sight.
    double left = maxStep_;
    Vec2 along = from, best = path_[1];
    for (size_t k = 1; k < path_.size() && left > 1e-9; ++k) {
        const Vec2 d = path_[k] - along;
        const double n = d.norm();
        const Vec2 q = n <= left ? path_[k] : Vec2(along + d * (left / n));
        if (k > 1 && !world_.segmentClear(from, q, inflate_)) break;
        best = q;
        if (n > left) break;
        along = path_[k];
        left -= n;
    }
    return stepToward(from, best, maxStep_);
}

void FlightPlanner::buildField(const Vec2& source) {
    fieldSource_ = source;
    const int c = grid_.nearestFree(source);
    if (c < 0) {
        field_.assign(grid_.size(), std::numeric_limits<double>::infinity());
        return;
    }
    search_.distances(grid_, c, field_);
    // From the source to its cell's centre.
    const double lead = (grid_.center(c) - source).norm();
    for (double& d : field_) d += lead;
}

double FlightPlanner::fieldDistance(const Vec2& p) const {
    if (field_.empty()) return std::numeric_limits<double>::infinity();
    if (world_.segmentClear(p, fieldSource_, inflate_)) return (p - fieldSource_).norm();
    const int c = grid_.nearestFree(p);
    if (c < 0) return std::numeric_limits<double>::infinity();
    return field_[size_t(c)] + (grid_.center(c) - p).norm();
}

double FlightPlanner::pathLength(const Vec2& from, const Vec2& goal) {
    if (!plan(from, goal)) return std::numeric_limits<double>::infinity();
    double len = 0;
    for (size_t k = 1; k < path_.size(); ++k) len += (path_[k] - path_[k - 1]).norm();
    return len;
}

}  // namespace seeker
