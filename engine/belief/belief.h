#pragma once
// The belief over where the unvisited targets are (SEARCH.md, "The belief"): one probability
// grid per target over the free cells of a coarse grid.
//  - BeliefModel is the mission's part (immutable): the cells, which are free, a conservative
//    line-of-sight grid, the drift field toward a Gaussian goal, the priors.
//  - Belief is the episode's part (copyable): the grids, predicted and updated every step.
// Predict: each target moves at most max_speed per step, so the support dilates by one cell
// per cell of speed; the mass is half spread evenly (a 3x3 blur) and half carried to the
// support's edge (a 3x3 max filter, so mass reaches where a target moving straight would be),
// after a drift along the geodesic field when the goal is a known Gaussian. Update: cells in
// the field of observation and in line of sight where a target was not seen are scaled by
// 1 - p_detect (0 for deterministic detection); a sighting collapses the grid onto its cell.
#include <cstdint>
#include <vector>

#include "core/vec.h"
#include "scenario/scenario.h"
#include "sensing/detection.h"
#include "world/world.h"

namespace seeker {

class BeliefModel {
public:
    BeliefModel(const Scenario& s, const World& world);

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    double cell() const { return cell_; }
    size_t size() const { return free_.size(); }
    int cellOf(const Vec2& p) const;
    Vec2 center(int idx) const { return {(idx % nx_ + 0.5) * cell_, (idx / nx_ + 0.5) * cell_}; }
    bool free(int idx) const { return free_[size_t(idx)] != 0; }
    size_t freeCount() const { return freeCount_; }
    int spreadPasses() const { return passes_; }
    double drift() const { return drift_; }
    int downhill(int idx) const { return downhill_.empty() ? idx : downhill_[size_t(idx)]; }
    const std::vector<float>& leaderPrior() const { return leaderPrior_; }
    const std::vector<float>& followerPrior() const { return followerPrior_; }
    const std::vector<float>& freeMask() const { return mask_; }

    // Cells whose centre lies within radius of p and in line of sight of p (always, without
    // occlusion), with their centre distance; only cells where interest(idx) is true are tested.
    template <class Interest> void visibleCells(const Vec2& p, double radius, Interest&& interest, std::vector<std::pair<int, float>>& out) const;
    // Line of sight from a to b on the conservative grid: true only when truly clear.
    bool lineOfSight(const Vec2& a, const Vec2& b) const;

private:
    // The constructor's parts, in order.
    void markFreeCells(const World& world);
    void buildLineOfSight(const Scenario& s, const World& world);
    void buildDrift(const Scenario& s);  // down the geodesic field from a Gaussian goal's mean
    void buildPriors(const Scenario& s);

    int nx_, ny_;
    double cell_;
    std::vector<uint8_t> free_;
    std::vector<float> mask_;
    size_t freeCount_ = 0;
    int passes_ = 1;
    double drift_ = 0.0;
    std::vector<int> downhill_;
    std::vector<float> leaderPrior_, followerPrior_;
    bool occludes_ = false;
    // line-of-sight grid: a fine cell is blocked when any point of it may be inside an obstacle
    int lnx_ = 0, lny_ = 0;
    double lcell_ = 0.25;
    std::vector<uint8_t> losBlocked_;
};

// One target's sighting at this step, as the UAV sensed it.
struct Sighting {
    size_t target;
    Vec2 position;
};

// The cell with the most mass discounted by distance from `from` (mass / (1 + discount x d)),
// or -1 when the map is empty: where a searcher with nothing in sight heads next.
int beliefPeak(const BeliefModel& m, const std::vector<float>& map, const Vec2& from, double discount);

class Belief {
public:
    void reset(const BeliefModel& m, size_t targets);
    void predict(const BeliefModel& m);
    // The UAV at uav sensed this step: who was seen where, and which targets are done.
    void observe(const BeliefModel& m, const Detector& det, const Vec2& uav, const std::vector<Sighting>& seen, const std::vector<int>& visitedStep);

    // What another UAV group's belief knows, merged into this one when the groups meet (comms;
    // SCALE.md, "Teams"). Per target: the one that sighted it later (lastSeen: the step of each
    // one's last sighting, -1 for never) knows where it is and wins; otherwise the cellwise
    // minimum, renormalised, so each keeps the other's misses and their common prior counts once
    // (exact under deterministic detection, conservative under probabilistic); where the two
    // rule each other out everywhere, their average. A target either marks done is done.
    void merge(const BeliefModel& m, const Belief& other, const std::vector<int>& lastSeen, const std::vector<int>& otherLastSeen);

    size_t targets() const { return grids_.size(); }
    bool active(size_t i) const { return active_[i] != 0; }
    const std::vector<float>& grid(size_t i) const { return grids_[i]; }
    float at(size_t i, int cell) const { return grids_[i][size_t(cell)]; }
    // Sum over active targets (the map a planner or the GUI shows); zeros when none is active.
    std::vector<float> combined() const;
    // Expected number of active targets in the cells of the list (for greedy planners).
    int resets() const { return resets_; }  // times a grid lost all mass and was re-spread

    // Cells outside a target's box hold no mass (inclusive cell ranges).
    struct Box {
        int i0 = 0, i1 = -1, j0 = 0, j1 = -1;
        bool empty() const { return i1 < i0 || j1 < j0; }
    };
    // combined() written into out, the same values to the bit, touching only the active
    // targets' boxes and `previous` (the box out held mass in, from the last call; any box when
    // out is not the grid's size, which it then is, all zeros first). Returns the union of the
    // active targets' boxes: out holds no mass outside it.
    Box combineInto(const BeliefModel& m, std::vector<float>& out, const Box& previous) const;

private:
    void spread(const BeliefModel& m, size_t target);
    void refit(const BeliefModel& m, size_t target);
    std::vector<std::vector<float>> grids_;
    std::vector<Box> boxes_;
    std::vector<uint8_t> active_;
    std::vector<float> a_, b_;
    std::vector<uint8_t> sighted_;
    std::vector<std::pair<int, float>> visible_;
    int resets_ = 0;
};

// beliefPeak over the cells of `within` alone: the same cell when the map holds no mass outside
// it. rowMax, when given, holds each row's largest value over within's columns (indexed by row,
// the map's height long): rows that cannot hold the peak are then passed over, the same cell found.
int beliefPeak(const BeliefModel& m, const std::vector<float>& map, const Vec2& from, double discount, const Belief::Box& within,
               const float* rowMax = nullptr);

template <class Interest>
void BeliefModel::visibleCells(const Vec2& p, double radius, Interest&& interest, std::vector<std::pair<int, float>>& out) const {
    out.clear();
    const int i0 = std::max(0, int(std::floor((p.x() - radius) / cell_))), i1 = std::min(nx_ - 1, int(std::floor((p.x() + radius) / cell_)));
    const int j0 = std::max(0, int(std::floor((p.y() - radius) / cell_))), j1 = std::min(ny_ - 1, int(std::floor((p.y() + radius) / cell_)));
    const double r2 = radius * radius;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const int idx = j * nx_ + i;
            if (!free_[size_t(idx)] || !interest(idx)) continue;
            const Vec2 c((i + 0.5) * cell_, (j + 0.5) * cell_);
            const double d2 = (c - p).squaredNorm();
            if (d2 > r2) continue;
            if (occludes_ && !lineOfSight(p, c)) continue;
            out.emplace_back(idx, float(std::sqrt(d2)));
        }
}

}  // namespace seeker
