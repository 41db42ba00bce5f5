#include "grid/grid.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>

namespace seeker {

double budgetedCell(double width, double height, double base, double maxCells) { return std::max(base, std::sqrt(width * height / maxCells)); }

OccupancyGrid::OccupancyGrid(const World& world, double cell, double inflate)
    : nx_(std::max(1, int(std::ceil(world.width() / cell)))),
      ny_(std::max(1, int(std::ceil(world.height() / cell)))),
      cell_(cell),
      inflate_(inflate),
      blocked_(size_t(nx_) * size_t(ny_), 0) {
    // Rasterise each obstacle over its own inflated box only.
    for (const Shape& s : world.shapes()) {
        const Aabb b = s.box.inflated(inflate);
        const int i0 = std::max(0, int(std::floor(b.lo.x() / cell - 0.5)));
        const int j0 = std::max(0, int(std::floor(b.lo.y() / cell - 0.5)));
        const int i1 = std::min(nx_ - 1, int(std::ceil(b.hi.x() / cell - 0.5)));
        const int j1 = std::min(ny_ - 1, int(std::ceil(b.hi.y() / cell - 0.5)));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
                uint8_t& bl = blocked_[size_t(index(i, j))];
                if (!bl && signedDistance(s, center(index(i, j))) < inflate) bl = 1;
            }
    }
    label();
}

int OccupancyGrid::cellOf(const Vec2& p) const {
    int i = std::clamp(int(std::floor(p.x() / cell_)), 0, nx_ - 1);
    int j = std::clamp(int(std::floor(p.y() / cell_)), 0, ny_ - 1);
    return index(i, j);
}

void OccupancyGrid::label() {
    component_.assign(blocked_.size(), -1);
    int next = 0;
    std::vector<int> stack;
    for (int start = 0; start < int(blocked_.size()); ++start) {
        if (blocked_[size_t(start)] || component_[size_t(start)] >= 0) continue;
        component_[size_t(start)] = next;
        stack.push_back(start);
        while (!stack.empty()) {
            int c = stack.back();
            stack.pop_back();
            int ci = c % nx_, cj = c / nx_;
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    if (!di && !dj) continue;
                    int i = ci + di, j = cj + dj;
                    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
                    int n = index(i, j);
                    if (blocked_[size_t(n)] || component_[size_t(n)] >= 0) continue;
                    if (di && dj && (blocked_[size_t(index(ci + di, cj))] || blocked_[size_t(index(ci, cj + dj))])) continue;
                    component_[size_t(n)] = next;
                    stack.push_back(n);
                }
        }
        ++next;
    }
}

int OccupancyGrid::nearestFree(const Vec2& p, int inComponent) const {
    const int c = cellOf(p);
    auto ok = [&](int idx) { return !blocked(idx) && (inComponent < 0 || component(idx) == inComponent); };
    if (ok(c)) return c;
    const int ci = c % nx_, cj = c / nx_;
    int best = -1;
    double bestD = std::numeric_limits<double>::infinity();
    // Grow square rings until a ring's nearest possible cell is farther than the best found.
    for (int ring = 1; ring < std::max(nx_, ny_); ++ring) {
        if (best >= 0 && (ring - 1) * cell_ > bestD) break;
        for (int j = cj - ring; j <= cj + ring; ++j)
            for (int i = ci - ring; i <= ci + ring; ++i) {
                if (std::abs(i - ci) != ring && std::abs(j - cj) != ring) continue;
                if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
                int idx = index(i, j);
                if (!ok(idx)) continue;
                double d = (center(idx) - p).norm();
                if (d < bestD) {
                    bestD = d;
                    best = idx;
                }
            }
    }
    return best;
}

namespace {
constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kSqrt2 = 1.4142135623730951;
struct HeapLess {
    bool operator()(const std::pair<double, int>& a, const std::pair<double, int>& b) const {
        return a.first > b.first || (a.first == b.first && a.second > b.second);
    }
};
}  // namespace

bool GridSearch::shortestPath(const OccupancyGrid& g, int start, int goal, std::vector<int>& cells) {
    cells.clear();
    if (g.blocked(start) || g.blocked(goal)) return false;
    if (g.component(start) != g.component(goal)) return false;
    const size_t n = g.size();
    if (g_.size() != n) {
        g_.assign(n, 0);
        parent_.assign(n, -1);
        stamp_.assign(n, 0);
        epoch_ = 0;
    }
    if (++epoch_ == 0) {
        std::fill(stamp_.begin(), stamp_.end(), 0);
        epoch_ = 1;
    }
    const int nx = g.nx(), ny = g.ny();
    const int gi = goal % nx, gj = goal / nx;
    const double cell = g.cell();
    auto h = [&](int idx) {
        const int di = std::abs(idx % nx - gi), dj = std::abs(idx / nx - gj);
        return cell * (std::max(di, dj) + (kSqrt2 - 1.0) * std::min(di, dj));
    };
    heap_.clear();
    stamp_[size_t(start)] = epoch_;
    g_[size_t(start)] = 0;
    parent_[size_t(start)] = -1;
    heap_.push_back({h(start), start});
    while (!heap_.empty()) {
        std::pop_heap(heap_.begin(), heap_.end(), HeapLess());
        auto [f, c] = heap_.back();
        heap_.pop_back();
        const double gc = g_[size_t(c)];
        if (f > gc + h(c) + 1e-9) continue;  // stale entry
        if (c == goal) break;
        const int ci = c % nx, cj = c / nx;
        for (int k = 0; k < 8; ++k) {
            const int i = ci + kDi[k], j = cj + kDj[k];
            if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
            const int nb = g.index(i, j);
            if (g.blocked(nb)) continue;
            if (k >= 4 && (g.blocked(g.index(i, cj)) || g.blocked(g.index(ci, j)))) continue;
            const double ng = gc + (k >= 4 ? kSqrt2 * cell : cell);
            if (stamp_[size_t(nb)] == epoch_ && g_[size_t(nb)] <= ng) continue;
            stamp_[size_t(nb)] = epoch_;
            g_[size_t(nb)] = ng;
            parent_[size_t(nb)] = c;
            heap_.push_back({ng + h(nb), nb});
            std::push_heap(heap_.begin(), heap_.end(), HeapLess());
        }
    }
    if (stamp_[size_t(goal)] != epoch_) return false;
    for (int c = goal; c >= 0; c = parent_[size_t(c)]) cells.push_back(c);
    std::reverse(cells.begin(), cells.end());
    return true;
}

void GridSearch::distances(const OccupancyGrid& g, int source, std::vector<double>& dist) {
    const double inf = std::numeric_limits<double>::infinity();
    dist.assign(g.size(), inf);
    if (g.blocked(source)) return;
    const int nx = g.nx(), ny = g.ny();
    const double cell = g.cell();
    heap_.clear();
    dist[size_t(source)] = 0;
    heap_.push_back({0.0, source});
    while (!heap_.empty()) {
        std::pop_heap(heap_.begin(), heap_.end(), HeapLess());
        auto [d, c] = heap_.back();
        heap_.pop_back();
        if (d > dist[size_t(c)]) continue;
        const int ci = c % nx, cj = c / nx;
        for (int k = 0; k < 8; ++k) {
            const int i = ci + kDi[k], j = cj + kDj[k];
            if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
            const int nb = g.index(i, j);
            if (g.blocked(nb)) continue;
            if (k >= 4 && (g.blocked(g.index(i, cj)) || g.blocked(g.index(ci, j)))) continue;
            const double nd = d + (k >= 4 ? kSqrt2 * cell : cell);
            if (nd < dist[size_t(nb)]) {
                dist[size_t(nb)] = nd;
                heap_.push_back({nd, nb});
                std::push_heap(heap_.begin(), heap_.end(), HeapLess());
            }
        }
    }
}

std::vector<Vec2> stringPull(const World& world, const std::vector<Vec2>& pts, double inflate) {
    if (pts.size() <= 2) return pts;
    std::vector<Vec2> out{pts.front()};
    size_t anchor = 0;
    size_t i = 1;
    while (i < pts.size()) {
        // Walk forward while the anchor still sees the next point; the last one seen is kept.
        size_t last = i;
        while (last + 1 < pts.size() && world.segmentClear(pts[anchor], pts[last + 1], inflate)) ++last;
        out.push_back(pts[last]);
        anchor = last;
        i = last + 1;
    }
    return out;
}

}  // namespace seeker
