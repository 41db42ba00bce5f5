#include "oracle/dijkstra_planner.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>

namespace seeker {

std::string DijkstraPlanner::name() const {
    if (!cfg_.exactOrder) return "dijkstra";
    return env_.scenario().targets.count <= cfg_.maxExactTargets
               ? "dijkstra-exact"
               : "dijkstra-exact (greedy above " + std::to_string(cfg_.maxExactTargets) + " targets)";
}

namespace {
using clock_type = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

namespace {
// The configured cell, coarsened to the grid budget on large worlds, with a margin that keeps
// straight pieces between neighbouring centres clear (more than half a cell's diagonal).
DijkstraConfig budgeted(const Scenario& s, DijkstraConfig c) {
    c.gridCell = budgetedCell(s.world.width, s.world.height, c.gridCell, DijkstraConfig::kMaxCells);
    c.safetyMargin = std::max(c.safetyMargin, 0.75 * c.gridCell);
    return c;
}
}  // namespace

DijkstraPlanner::DijkstraPlanner(const Environment& env, DijkstraConfig cfg)
    : env_(env),
      cfg_(budgeted(env.scenario(), cfg)),
      grid_(env.world(), cfg_.gridCell, env.scenario().uav.bodyRadius + cfg_.safetyMargin),
      range_(std::max(0.0, env.detector().visitDistance() - cfg.rangeSlack)) {
    const double cells = double(grid_.nx()) * double(grid_.ny());
    while (cfg_.exactOrder && cfg_.maxExactTargets > 1 &&
           double(cfg_.maxExactTargets) * std::ldexp(1.0, cfg_.maxExactTargets) * cells > DijkstraConfig::kMaxExactWork)
        --cfg_.maxExactTargets;
}

std::string DijkstraPlanner::notice() const {
    if (cfg_.gridCell <= DijkstraConfig{}.gridCell) return {};
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s plans on %.2f-unit cells on this %.0f x %.0f world (its budget is %.0f million cells)", name().c_str(),
                  cfg_.gridCell, env_.world().width(), env_.world().height(), DijkstraConfig::kMaxCells / 1e6);
    return buf;
}

int DijkstraPlanner::sourceCell(const Vec2& p) const {
    const int c = grid_.cellOf(p);
    return grid_.blocked(c) ? grid_.nearestFree(p) : c;
}

Intercept DijkstraPlanner::earliestIntercept(const TargetOracle& o, size_t i, int fromStep, const Vec2& from,
                                             const std::vector<double>& field) const {
    Intercept best;
    const int c0 = sourceCell(from);
    if (c0 < 0) return best;
    const double offset = (from - grid_.center(c0)).norm();
    const double L = env_.scenario().uav.maxStep;
    const double cell = grid_.cell();
    const int reach = int(std::ceil(range_ / cell)) + 1;
    const int nx = grid_.nx(), ny = grid_.ny();
    for (int t = fromStep + 1; t <= o.horizon(); ++t) {
        const double budget = L * double(t - fromStep);
        const Vec2& h = o.position(i, t);
        if ((h - from).norm() - range_ > budget) continue;  // not even in a straight line
        const int hi = int(std::floor(h.x() / cell)), hj = int(std::floor(h.y() / cell));
        double bestD = kInf;
        int bestCell = -1;
        for (int j = std::max(0, hj - reach); j <= std::min(ny - 1, hj + reach); ++j)
            for (int k = std::max(0, hi - reach); k <= std::min(nx - 1, hi + reach); ++k) {
                const int c = grid_.index(k, j);
                const double d = field[size_t(c)];
                if (d >= bestD || grid_.blocked(c)) continue;
                if ((grid_.center(c) - h).norm() > range_) continue;
                bestD = d;
                bestCell = c;
            }
        if (bestCell >= 0 && bestD + offset <= budget) {
            best.step = t;
            best.cell = bestCell;
            best.pathLength = bestD + offset;
            return best;
        }
    }
    return best;
}

void DijkstraPlanner::beginEpisode(uint64_t) {
    const auto t0 = clock_type::now();
    oracle_ = std::make_unique<TargetOracle>(env_);
    order_.clear();
    leg_.clear();
    legTarget_ = -1;
    std::vector<size_t> todo;
    for (size_t i = 0; i < env_.targetCount(); ++i)
        if (!env_.visited(i)) todo.push_back(i);
    if (cfg_.exactOrder && int(todo.size()) <= cfg_.maxExactTargets && todo.size() > 1) order_ = bestOrder(*oracle_, todo);
    planningSeconds_ = std::chrono::duration<double>(clock_type::now() - t0).count();
    plan();
}

std::vector<size_t> DijkstraPlanner::bestOrder(const TargetOracle& o, const std::vector<size_t>& todo) {
    // Dynamic programming over (visited set, last target): each state keeps its earliest
    // intercept (then the shortest path), from which the remaining targets are reached.
    const size_t n = todo.size();
    const size_t states = size_t(1) << n;
    struct State {
        int step = INT_MAX;
        double path = kInf;
        int cell = -1;
        int parent = -1;  // previous last target (index into todo), -1 for the first leg
    };
    std::vector<State> dp(states * n);
    auto better = [](int s1, double p1, const State& s) { return s1 < s.step || (s1 == s.step && p1 < s.path); };
    const Vec2 start = env_.uav();
    search_.distances(grid_, sourceCell(start), field_);
    for (size_t i = 0; i < n; ++i) {
        const Intercept ic = earliestIntercept(o, todo[i], env_.t(), start, field_);
        if (ic.step < 0) continue;
        State& s = dp[(size_t(1) << i) * n + i];
        s.step = ic.step;
        s.path = ic.pathLength;
        s.cell = ic.cell;
    }
    std::vector<double> field;
    for (size_t mask = 1; mask < states; ++mask) {
        for (size_t j = 0; j < n; ++j) {
            const State& cur = dp[mask * n + j];
            if (!(mask & (size_t(1) << j)) || cur.cell < 0 || mask == states - 1) continue;
            search_.distances(grid_, cur.cell, field);
            const Vec2 from = grid_.center(cur.cell);
            for (size_t k = 0; k < n; ++k) {
                if (mask & (size_t(1) << k)) continue;
                const Intercept ic = earliestIntercept(o, todo[k], cur.step, from, field);
                if (ic.step < 0) continue;
                State& nxt = dp[(mask | (size_t(1) << k)) * n + k];
                if (better(ic.step, cur.path + ic.pathLength, nxt)) {
                    nxt.step = ic.step;
                    nxt.path = cur.path + ic.pathLength;
                    nxt.cell = ic.cell;
                    nxt.parent = int(j);
                }
            }
        }
    }
    int last = -1;
    for (size_t j = 0; j < n; ++j) {
        const State& s = dp[(states - 1) * n + j];
        if (s.cell >= 0 && (last < 0 || better(s.step, s.path, dp[(states - 1) * n + size_t(last)]))) last = int(j);
    }
    if (last < 0) return {};  // not every target can be reached: greedy takes what it can
    std::vector<size_t> order;
    size_t mask = states - 1;
    for (int j = last; j >= 0;) {
        order.push_back(todo[size_t(j)]);
        const int p = dp[mask * n + size_t(j)].parent;
        mask &= ~(size_t(1) << j);
        j = p;
    }
    std::reverse(order.begin(), order.end());
    return order;
}

void DijkstraPlanner::buildLeg(const Vec2& from, int cell) {
    const int c0 = sourceCell(from);
    leg_.clear();
    legIndex_ = 1;
    if (c0 < 0 || !search_.shortestPath(grid_, c0, cell, cells_)) return;
    std::vector<Vec2> pts{from};
    for (size_t k = 1; k < cells_.size(); ++k) pts.push_back(grid_.center(cells_[k]));
    if (cells_.size() == 1) pts.push_back(grid_.center(cell));
    const double r = env_.scenario().uav.bodyRadius;
    leg_ = stringPull(env_.world(), pts, r + 0.5 * cfg_.safetyMargin);
}

void DijkstraPlanner::plan() {
    const auto t0 = clock_type::now();
    visitedAtPlan_ = env_.visitedCount();
    leg_.clear();
    legTarget_ = -1;
    legDeadline_ = INT_MAX;  // no feasible target: hover, and do not search again
    const Vec2 p = env_.uav();
    const int c0 = sourceCell(p);
    if (c0 >= 0 && visitedAtPlan_ < int(env_.targetCount())) {
        search_.distances(grid_, c0, field_);
        Intercept chosen;
        int target = -1;
        while (!order_.empty() && env_.visited(order_.front())) order_.erase(order_.begin());
        if (!order_.empty()) {
            chosen = earliestIntercept(*oracle_, order_.front(), env_.t(), p, field_);
            if (chosen.step >= 0) target = int(order_.front());
        }
        if (target < 0) {
            for (size_t i = 0; i < env_.targetCount(); ++i) {
                if (env_.visited(i)) continue;
                const Intercept ic = earliestIntercept(*oracle_, i, env_.t(), p, field_);
                if (ic.step >= 0 && (target < 0 || ic.step < chosen.step || (ic.step == chosen.step && ic.pathLength < chosen.pathLength))) {
                    chosen = ic;
                    target = int(i);
                }
            }
        }
        if (target >= 0) {
            buildLeg(p, chosen.cell);
            legTarget_ = target;
            legDeadline_ = chosen.step;
        }
    }
    planningSeconds_ += std::chrono::duration<double>(clock_type::now() - t0).count();
}

Action DijkstraPlanner::act(const std::vector<float>&) {
    const bool legDone = leg_.empty() || legIndex_ >= leg_.size();
    if (env_.visitedCount() != visitedAtPlan_ || (legDone && env_.t() >= legDeadline_)) plan();
    if (leg_.empty() || legIndex_ >= leg_.size()) return Action{0.0, 0.0};  // in place: wait for the target
    // Advance along the polyline by up to L. Crossing a vertex cuts its corner, so the chord
    // from the current position must itself keep clear of obstacles.
    const Vec2 pos = env_.uav();
    const double r = env_.scenario().uav.bodyRadius;
    double budget = env_.scenario().uav.maxStep;
    Vec2 cur = pos;
    bool first = true;
    while (legIndex_ < leg_.size() && budget > 1e-12) {
        const Vec2 seg = leg_[legIndex_] - cur;
        const double d = seg.norm();
        const bool reachesVertex = d <= budget;
        const Vec2 next = reachesVertex ? leg_[legIndex_] : Vec2(cur + seg * (budget / d));
        if (!first && !env_.world().segmentClear(pos, next, r + 0.02)) break;
        cur = next;
        first = false;
        if (!reachesVertex) break;
        budget -= d;
        ++legIndex_;
    }
    const Vec2 move = cur - pos;
    Action a;
    a.length = move.norm();
    a.heading = std::atan2(move.y(), move.x());
    return a;
}

}  // namespace seeker
