#pragma once
// A target's route: the shortest obstacle-free path on inflated obstacles, string-pulled,
// with each corner rounded by a quadratic Bezier curve whose control point is the corner.
// A corner whose curve would come too close to an obstacle is rounded tighter, and at
// last left sharp (the polyline), so the route is collision-free by construction and by check.
#include <vector>

#include "core/vec.h"
#include "world/world.h"

namespace seeker {

class Route {
public:
    Route() = default;
    // A route through the given waypoints; corners rounded over up to `smoothing` length,
    // each curve kept at least `margin` away from obstacles. fallbacks counts the corners
    // that had to be rounded tighter than asked.
    static Route smoothed(const World& world, const std::vector<Vec2>& waypoints, double smoothing, double margin, int* fallbacks = nullptr);
    static Route polyline(std::vector<Vec2> points);

    double length() const { return cum_.empty() ? 0.0 : cum_.back(); }
    Vec2 at(double s) const;                                  // by arc length, clamped to [0, length]
    const std::vector<Vec2>& points() const { return pts_; }  // the dense polyline actually followed
    const std::vector<Vec2>& waypoints() const { return waypoints_; }

private:
    void finish();
    std::vector<Vec2> pts_;
    std::vector<double> cum_;
    std::vector<Vec2> waypoints_;
};

}  // namespace seeker
