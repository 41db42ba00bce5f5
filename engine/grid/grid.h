#pragma once
// An occupancy grid over the world with obstacles inflated by a margin, and shortest
// paths on it (8-connected, no corner cutting). Target routes and the Dijkstra
// benchmark both stand on this.
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "world/world.h"

namespace seeker {

// The cell size for a grid over a width x height world: `base`, or coarser so the grid holds at
// most maxCells cells (the memory and time budget of every planner's grid).
double budgetedCell(double width, double height, double base, double maxCells);

class OccupancyGrid {
public:
    OccupancyGrid(const World& world, double cell, double inflate);

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    double cell() const { return cell_; }
    double inflate() const { return inflate_; }
    size_t size() const { return blocked_.size(); }

    int index(int i, int j) const { return j * nx_ + i; }
    int cellOf(const Vec2& p) const;  // clamped into the grid
    Vec2 center(int idx) const { return {(idx % nx_ + 0.5) * cell_, (idx / nx_ + 0.5) * cell_}; }
    bool blocked(int idx) const { return blocked_[size_t(idx)] != 0; }

    // Connected components of free cells (8-connected, as the search moves); -1 for blocked.
    int component(int idx) const { return component_[size_t(idx)]; }

    // The free cell nearest to p (by centre distance) in the given component (-1: any). -1 if none.
    int nearestFree(const Vec2& p, int inComponent = -1) const;

private:
    void label();
    int nx_, ny_;
    double cell_, inflate_;
    std::vector<uint8_t> blocked_;
    std::vector<int> component_;
};

// Reusable search buffers: one per thread.
class GridSearch {
public:
    // A* with the octile heuristic (weight 0 gives Dijkstra). Cells from start to goal, or empty.
    bool shortestPath(const OccupancyGrid& g, int start, int goal, std::vector<int>& cells);

    // Dijkstra distances (in world units) from source to every cell; infinity where unreachable.
    void distances(const OccupancyGrid& g, int source, std::vector<double>& dist);

private:
    std::vector<double> g_;
    std::vector<int> parent_;
    std::vector<uint32_t> stamp_;
    uint32_t epoch_ = 0;
    std::vector<std::pair<double, int>> heap_;
};

// Shortcuts a polyline wherever a straight segment keeps `inflate` clear of every obstacle.
std::vector<Vec2> stringPull(const World& world, const std::vector<Vec2>& pts, double inflate);

}  // namespace seeker
