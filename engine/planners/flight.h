#pragma once
// Flying to a point: shortest obstacle-free paths on a grid over obstacles inflated by the body
// radius plus a margin, string-pulled, flown at up to L per step. Shared by the search planners.
#include <vector>

#include "env/environment.h"
#include "grid/grid.h"

namespace seeker {

class FlightPlanner {
public:
    explicit FlightPlanner(const Scenario& s, const World& world);

    // The next action toward `goal` from `from` (a straight move when the line is clear, else
    // the first leg of the grid path); a zero move when already there. reachable is false when
    // no path exists (the action then heads straight for it and the move stops at the obstacle).
    Action toward(const Vec2& from, const Vec2& goal, bool* reachable = nullptr);
    // Length of the obstacle-free path (straight when clear); infinity when none.
    double pathLength(const Vec2& from, const Vec2& goal);
    // The free point nearest p (for waypoints that fall in obstacles).
    Vec2 nearestFree(const Vec2& p) const;
    // A distance field from `source` over the grid (one Dijkstra), then the length of the grid's
    // shortest path from any point to it: never shorter than the path toward() flies (the
    // string-pulled path is no longer than the grid's), infinity when not connected.
    void buildField(const Vec2& source);
    double fieldDistance(const Vec2& p) const;

    const OccupancyGrid& grid() const { return grid_; }
    double clearance() const { return inflate_; }  // kept from obstacles by straight moves: body radius + 0.05

private:
    bool plan(const Vec2& from, const Vec2& goal);
    const World& world_;
    double maxStep_;
    double inflate_;
    OccupancyGrid grid_;
    GridSearch search_;
    std::vector<int> cells_;
    std::vector<Vec2> path_;
    std::vector<double> field_;
    Vec2 fieldSource_{0, 0};
};

// Action moving from `from` toward `to` by at most maxStep.
Action stepToward(const Vec2& from, const Vec2& to, double maxStep);

// A collision shield for a policy's action: the action itself when the UAV's disk (radius plus
// margin) sweeps clear of every obstacle; else the clear move of the same length nearest in
// heading (steps of pi/16 either side), then of half and a quarter the length; where none is (the
// UAV already nearer an obstacle than radius plus margin, as a start beside one may be), the same
// with the radius alone, then with no more than the sweep's contact; else no move. Only the map is
// read, as a UAV with the map on board would.
Action shieldAction(const World& world, const Vec2& from, const Action& a, double radius, double margin = 0.05);

}  // namespace seeker
