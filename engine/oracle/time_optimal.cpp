#include "oracle/time_optimal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "core/format.h"
#include "oracle/dijkstra_planner.h"
#include "planners/endurance_guard.h"
#include "planners/flight.h"
#include "planners/search_planners.h"

namespace seeker {

namespace {

using Mask = uint64_t;
using clock_type = std::chrono::steady_clock;

int bits(uint64_t v) { return __builtin_popcountll(v); }

// One bit per grid cell, each row a run of 64-bit words.
class CellBits {
public:
    CellBits() = default;
    CellBits(int nx, int ny) : wpr_((nx + 63) / 64), ny_(ny), w_(size_t(wpr_) * size_t(ny), 0) {}
    int wordsPerRow() const { return wpr_; }
    int rows() const { return ny_; }
    size_t bytes() const { return w_.size() * sizeof(uint64_t); }
    bool test(int i, int j) const { return (w_[at(j) + size_t(i >> 6)] >> (i & 63)) & 1u; }
    void set(int i, int j) { w_[at(j) + size_t(i >> 6)] |= uint64_t(1) << (i & 63); }
    void clear(int i, int j) { w_[at(j) + size_t(i >> 6)] &= ~(uint64_t(1) << (i & 63)); }
    uint64_t* row(int j) { return &w_[at(j)]; }
    const uint64_t* row(int j) const { return &w_[at(j)]; }
    void zero() { std::fill(w_.begin(), w_.end(), 0); }
    void orWith(const CellBits& o) {
        for (size_t k = 0; k < w_.size(); ++k) w_[k] |= o.w_[k];
    }
    void andWith(const CellBits& o) {
        for (size_t k = 0; k < w_.size(); ++k) w_[k] &= o.w_[k];
    }
    long count() const {
        long n = 0;
        for (uint64_t v : w_) n += bits(v);
        return n;
    }
    // First and last rows holding a bit (lo > hi when empty).
    std::pair<int, int> rowSpan() const {
        int lo = ny_, hi = -1;
        for (int j = 0; j < ny_; ++j) {
            const uint64_t* r = row(j);
            if (std::any_of(r, r + wpr_, [](uint64_t v) { return v != 0; })) {
                lo = std::min(lo, j);
                hi = j;
            }
        }
        return {lo, hi};
    }

private:
    size_t at(int j) const { return size_t(j) * size_t(wpr_); }
    int wpr_ = 0, ny_ = 0;
    std::vector<uint64_t> w_;
};

// Every cell whose centre lies within `radius` (in cells) of a set cell, intersected with free.
class DiskDilation {
public:
    explicit DiskDilation(double radiusCells) {
        const int R = int(std::floor(radiusCells + 1e-9));
        for (int dy = 0; dy <= R; ++dy) half_.push_back(int(std::floor(std::sqrt(std::max(0.0, radiusCells * radiusCells - dy * dy)) + 1e-9)));
    }
    int reach() const { return int(half_.size()) - 1; }
    int halfWidth(int dy) const { return half_[size_t(std::abs(dy))]; }

    void apply(const CellBits& in, const CellBits& free, CellBits& out) {
        out.zero();
        const auto [lo, hi] = in.rowSpan();
        if (lo > hi) return;
        const int wpr = in.wordsPerRow(), R = reach(), maxW = half_[0];
        const size_t rowsIn = size_t(hi - lo + 1);
        hd_.resize(size_t(maxW + 1) * rowsIn * size_t(wpr));
        for (int j = lo; j <= hi; ++j) std::copy(in.row(j), in.row(j) + wpr, line(0, j - lo, rowsIn, wpr));
        for (int w = 1; w <= maxW; ++w)
            for (size_t r = 0; r < rowsIn; ++r) widen(line(w - 1, int(r), rowsIn, wpr), line(w, int(r), rowsIn, wpr), wpr);
        for (int y = std::max(0, lo - R); y <= std::min(in.rows() - 1, hi + R); ++y) {
            uint64_t* o = out.row(y);
            for (int dy = -R; dy <= R; ++dy) {
                const int src = y + dy;
                if (src < lo || src > hi) continue;
                const uint64_t* h = line(halfWidth(dy), src - lo, rowsIn, wpr);
                for (int k = 0; k < wpr; ++k) o[k] |= h[k];
            }
            const uint64_t* f = free.row(y);
            for (int k = 0; k < wpr; ++k) o[k] &= f[k];
        }
    }

private:
    uint64_t* line(int w, int r, size_t rows, int wpr) { return &hd_[(size_t(w) * rows + size_t(r)) * size_t(wpr)]; }
    // out = in grown by one cell left and right.
    static void widen(const uint64_t* in, uint64_t* out, int wpr) {
        for (int k = 0; k < wpr; ++k) {
            uint64_t v = in[k] | (in[k] << 1) | (in[k] >> 1);
            if (k > 0) v |= in[k - 1] >> 63;
            if (k + 1 < wpr) v |= in[k + 1] << 63;
            out[k] = v;
        }
    }
    std::vector<int> half_;
    std::vector<uint64_t> hd_;
};

struct VisitSet {
    Mask mask = 0;
    CellBits cells;
};
using Layer = std::vector<VisitSet>;

}  // namespace

struct TimeOptimalPlanner::Impl {
    const Environment& env;
    const OracleConfig cfg;
    const double L, body, visitRange;
    const int H, T;
    std::unique_ptr<TargetOracle> oracle;
    std::vector<double> draws;

    // The grid of this episode.
    Vec2 origin{0, 0};
    double cell = 0;
    int nx = 0, ny = 0;
    CellBits free;
    std::unique_ptr<DiskDilation> disk, sub;
    int substeps = 1;
    std::vector<Mask> coverScratch;
    std::vector<int> touched;
    int start = 0;              // the step the plan starts from
    std::vector<Layer> layers;  // layers[k]: step start + 1 + k
    size_t bytes = 0;
    clock_type::time_point deadline = clock_type::time_point::max();
    bool late() const { return clock_type::now() > deadline; }

    explicit Impl(const Environment& e, OracleConfig c, int uav)
        : env(e),
          cfg(c),
          L(e.memberScenario(uav).uav.maxStep),
          body(e.memberScenario(uav).uav.bodyRadius),
          visitRange(e.detector().visitDistance()),
          H(e.scenario().targets.count),
          T(e.scenario().episode.maxSteps) {}

    Vec2 centre(int i, int j) const { return origin + cell * Vec2(i + 0.5, j + 0.5); }
    double draw(int t, int i) const { return draws.empty() ? 0.0 : draws[size_t(t) * size_t(H) + size_t(i)]; }
    bool visits(const Vec2& p, int t, int i) const {
        const Vec2& x = oracle->position(size_t(i), t);
        if ((x - p).norm() > visitRange) return false;
        return env.detector().visits(Environment::sensedConfidence(*env.mission(), p, x, draw(t, i)));
    }
    Mask coverAt(const Vec2& p, int t) const {
        Mask m = 0;
        for (int k = 0; k < H; ++k)
            if (visits(p, t, k)) m |= Mask(1) << k;
        return m;
    }
    Mask coverOf(int i, int j, int t) const { return coverAt(centre(i, j), t); }

    bool buildGrid(const Vec2& from, int t0);
    void rasterise();
    Layer firstStep(const Vec2& from, Mask visited, int t);
    Layer propagate(const Layer& prev, int t);
    void applyCovers(Layer& layer, int t);
    void keepBest(Layer& layer) const;
    OraclePlan search(const Vec2& from, int t0, Mask visited);
    std::vector<int> earliest(const Vec2& from, int t0, Mask visited, bool& bound);
    void dashEarlier(const Vec2& from, int t0, std::vector<int>& first);
    struct Candidate {
        double d;
        int i, j;
        Mask m;
    };
    struct Node;
    static constexpr long kMaxClearChecks = 200000;
    std::map<std::pair<int, Mask>, CellBits> dead;
    bool readBack(const Vec2& from, int tEnd, Mask end, OraclePlan& plan);
    bool dash(const Vec2& from, int t, Mask visited, OraclePlan& plan) const;
    bool dashTo(const Vec2& from, const Vec2& q, int t, Mask visited, OraclePlan& plan) const;
    void writePlan(const std::vector<Node>& stack, OraclePlan& plan) const;
    const VisitSet* find(int t, Mask m) const;
    CellBits& deadSet(int t, Mask m);
    std::vector<Candidate> before(int t, int ci, int cj, Mask m) const;
};

// The whole world when it fits the cell budget, else the box around the start and every target
// position (plus the reach of one visit and one move), coarsened to fit.
bool TimeOptimalPlanner::Impl::buildGrid(const Vec2& from, int t0) {
    const World& w = env.world();
    Aabb box{Vec2(0, 0), Vec2(w.width(), w.height())};
    double c = std::min(cfg.cell, L / 4.0);
    if (w.width() * w.height() / (c * c) > double(cfg.maxCells)) {
        Aabb b{from, from};
        for (int t = t0; t <= T; ++t)
            for (int i = 0; i < H; ++i) {
                b.lo = b.lo.cwiseMin(oracle->position(size_t(i), t));
                b.hi = b.hi.cwiseMax(oracle->position(size_t(i), t));
            }
        b = b.inflated(visitRange + L);
        box = {b.lo.cwiseMax(box.lo), b.hi.cwiseMin(box.hi)};
        const double area = (box.hi - box.lo).prod();
        c = std::max(c, std::sqrt(area / double(cfg.maxCells)));
    }
    if (L / c < 2.0) return false;  // a move would not span two cells: no plan at this resolution
    const int wantNx = std::max(1, int(std::ceil((box.hi.x() - box.lo.x()) / c)));
    const int wantNy = std::max(1, int(std::ceil((box.hi.y() - box.lo.y()) / c)));
    if (box.lo == origin && c == cell && wantNx == nx && wantNy == ny) return true;  // same grid as before
    origin = box.lo;
    cell = c;
    nx = wantNx;
    ny = wantNy;
    rasterise();
    disk = std::make_unique<DiskDilation>(L / cell);
    substeps = std::max(1, int(std::ceil(L / (6.0 * cell))));
    sub = std::make_unique<DiskDilation>(L / (substeps * cell) + 1.0);
    coverScratch.assign(size_t(nx) * size_t(ny), 0);
    return true;
}

// Free cells: the centre inside the world and at least the body radius from every obstacle.
void TimeOptimalPlanner::Impl::rasterise() {
    const World& w = env.world();
    free = CellBits(nx, ny);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            if (w.inside(centre(i, j))) free.set(i, j);
    const double inflate = body + 1e-6;
    for (const Shape& s : w.shapes()) {
        const Aabb b = s.box.inflated(inflate);
        const int i0 = std::max(0, int(std::floor((b.lo.x() - origin.x()) / cell - 0.5)));
        const int j0 = std::max(0, int(std::floor((b.lo.y() - origin.y()) / cell - 0.5)));
        const int i1 = std::min(nx - 1, int(std::ceil((b.hi.x() - origin.x()) / cell - 0.5)));
        const int j1 = std::min(ny - 1, int(std::ceil((b.hi.y() - origin.y()) / cell - 0.5)));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                if (free.test(i, j) && signedDistance(s, centre(i, j)) < inflate) free.clear(i, j);
    }
}

// From the exact start: every free cell centre within L along a clear straight move.
Layer TimeOptimalPlanner::Impl::firstStep(const Vec2& from, Mask visited, int t) {
    VisitSet v{visited, CellBits(nx, ny)};
    const World& w = env.world();
    const bool open = w.obstacleNear(from, L + body + 1e-6) < 0;
    // A UAV stopped against an obstacle may move away from it.
    const double inflate = w.shapes().empty() ? body : std::min(body + 1e-6, signedDistance(w.shapes(), from) - 1e-7);
    const int R = int(std::ceil(L / cell)) + 1;
    const int fi = int(std::floor((from.x() - origin.x()) / cell)), fj = int(std::floor((from.y() - origin.y()) / cell));
    for (int j = std::max(0, fj - R); j <= std::min(ny - 1, fj + R); ++j)
        for (int i = std::max(0, fi - R); i <= std::min(nx - 1, fi + R); ++i) {
            if (!free.test(i, j)) continue;
            const Vec2 c = centre(i, j);
            if ((c - from).norm() > L) continue;
            if (open || w.segmentClear(from, c, inflate)) v.cells.set(i, j);
        }
    Layer layer;
    layer.push_back(std::move(v));
    applyCovers(layer, t);
    return layer;
}

// One step: each visit set dilated by the disk of radius L and by the geodesic reach.
Layer TimeOptimalPlanner::Impl::propagate(const Layer& prev, int t) {
    Layer next;
    CellBits geo(nx, ny), tmp(nx, ny);
    for (const VisitSet& v : prev) {
        VisitSet d{v.mask, CellBits(nx, ny)};
        disk->apply(v.cells, free, d.cells);
        geo = v.cells;
        for (int s = 0; s < substeps; ++s) {
            sub->apply(geo, free, tmp);
            std::swap(geo, tmp);
        }
        d.cells.andWith(geo);
        next.push_back(std::move(d));
    }
    applyCovers(next, t);
    return next;
}

// Cells that visit more targets at step t move to the larger visit set; sets are then merged.
void TimeOptimalPlanner::Impl::applyCovers(Layer& layer, int t) {
    CellBits any(nx, ny);
    for (const VisitSet& v : layer) any.orWith(v.cells);
    touched.clear();
    const int R = int(std::ceil(visitRange / cell)) + 1;
    for (int k = 0; k < H; ++k) {
        const Vec2& x = oracle->position(size_t(k), t);
        const int xi = int(std::floor((x.x() - origin.x()) / cell)), xj = int(std::floor((x.y() - origin.y()) / cell));
        for (int j = std::max(0, xj - R); j <= std::min(ny - 1, xj + R); ++j)
            for (int i = std::max(0, xi - R); i <= std::min(nx - 1, xi + R); ++i) {
                if (!any.test(i, j) || !visits(centre(i, j), t, k)) continue;
                Mask& m = coverScratch[size_t(j) * size_t(nx) + size_t(i)];
                if (!m) touched.push_back(j * nx + i);
                m |= Mask(1) << k;
            }
    }
    Layer merged;
    auto into = [&](Mask m) -> CellBits& {
        for (VisitSet& v : merged)
            if (v.mask == m) return v.cells;
        merged.push_back({m, CellBits(nx, ny)});
        return merged.back().cells;
    };
    for (VisitSet& v : layer) {
        for (int c : touched) {
            const int i = c % nx, j = c / nx;
            const Mask grown = v.mask | coverScratch[size_t(c)];
            if (grown == v.mask || !v.cells.test(i, j)) continue;
            v.cells.clear(i, j);
            into(grown).set(i, j);
        }
        into(v.mask).orWith(v.cells);
    }
    for (int c : touched) coverScratch[size_t(c)] = 0;
    merged.erase(std::remove_if(merged.begin(), merged.end(), [](const VisitSet& v) { return v.cells.count() == 0; }), merged.end());
    layer = std::move(merged);
    keepBest(layer);
}

// Above exactTargets targets, a beam: the sets with the most targets visited (then the most cells).
void TimeOptimalPlanner::Impl::keepBest(Layer& layer) const {
    if (H <= cfg.exactTargets || int(layer.size()) <= cfg.beamSets) return;
    std::vector<std::pair<int, long>> key(layer.size());
    for (size_t k = 0; k < layer.size(); ++k) key[k] = {bits(layer[k].mask), layer[k].cells.count()};
    std::vector<size_t> order(layer.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] > key[b]; });
    Layer kept;
    for (int k = 0; k < cfg.beamSets; ++k) kept.push_back(std::move(layer[order[size_t(k)]]));
    layer = std::move(kept);
}

OraclePlan TimeOptimalPlanner::Impl::search(const Vec2& from, int t0, Mask visited) {
    OraclePlan plan;
    plan.startStep = t0;
    plan.visited = visited;
    plan.exact = H <= cfg.exactTargets;
    const Mask full = H >= 64 ? ~Mask(0) : (Mask(1) << H) - 1;
    layers.clear();
    bytes = 0;
    if (visited == full || t0 >= T) return plan;
    if (!buildGrid(from, t0)) {
        plan.withinBudget = false;
        return plan;
    }
    plan.coarse = cell > std::min(cfg.cell, L / 4.0) * 1.0001;
    int bestT = -1;
    Mask best = visited;
    for (int t = t0 + 1; t <= T; ++t) {
        layers.push_back(t == t0 + 1 ? firstStep(from, visited, t) : propagate(layers.back(), t));
        for (const VisitSet& v : layers.back()) {
            bytes += v.cells.bytes();
            if (bits(v.mask) > bits(best)) {
                best = v.mask;
                bestT = t;
            }
        }
        if (best == full || layers.back().empty()) break;
        if (bytes > cfg.memoryBudget || late()) {
            plan.withinBudget = false;
            plan.timedOut = late();
            break;
        }
    }
    OraclePlan straight = plan;
    for (int t = t0 + 1; t <= (bestT >= 0 && best == full ? bestT - 1 : T); ++t)
        if (dash(from, t, visited, straight)) {
            straight.steps = straight.bound = t;
            return straight;
        }
    if (bestT < 0) return plan;
    plan.bound = best == full && plan.withinBudget ? bestT : -1;
    // The first step whose set can be flown back to the start with straight moves.
    for (int tEnd = bestT; tEnd <= T && plan.withinBudget && !late(); ++tEnd) {
        if (size_t(tEnd - t0) > layers.size()) {
            layers.push_back(propagate(layers.back(), tEnd));
            for (const VisitSet& v : layers.back()) bytes += v.cells.bytes();
            if (bytes > cfg.memoryBudget) plan.withinBudget = false;
        }
        if (readBack(from, tEnd, best, plan)) {
            if (best == full) plan.steps = tEnd;
            return plan;
        }
    }
    return plan;
}

// The first step of every visit set, as search() finds the full set's: the reachable sets step by
// step (only the last kept), a set reached also reaching its subsets, then straight dashes tried
// just before each set's step (the slivers the grid's cells miss).
std::vector<int> TimeOptimalPlanner::Impl::earliest(const Vec2& from, int t0, Mask visited, bool& bound) {
    bound = H <= cfg.exactTargets && H < 31;
    if (!bound) return {};
    const Mask full = (Mask(1) << H) - 1;
    std::vector<int> first(size_t(full) + 1, -1);
    first[size_t(visited)] = t0;
    start = t0;
    if (visited != full && t0 < T) {
        if (!buildGrid(from, t0)) {
            bound = false;
            return first;
        }
        if (cell > std::min(cfg.cell, L / 4.0) * 1.0001) bound = false;  // coarse: not a bound
        Layer layer;
        for (int t = t0 + 1; t <= T; ++t) {
            layer = t == t0 + 1 ? firstStep(from, visited, t) : propagate(layer, t);
            for (const VisitSet& v : layer)
                if (first[size_t(v.mask)] < 0) first[size_t(v.mask)] = t;
            if (first[size_t(full)] >= 0 || layer.empty()) break;
            if (late()) {
                bound = false;
                break;
            }
        }
    }
    auto close = [&] {
        for (Mask m = full;; --m) {
            for (int k = 0; k < H; ++k) {
                const int sup = first[size_t(m | (Mask(1) << k))];
                if (sup >= 0 && (first[size_t(m)] < 0 || sup < first[size_t(m)])) first[size_t(m)] = sup;
            }
            if (m == 0) break;
        }
    };
    close();
    dashEarlier(from, t0, first);
    close();
    return first;
}

void TimeOptimalPlanner::Impl::dashEarlier(const Vec2& from, int t0, std::vector<int>& first) {
    const Mask full = (Mask(1) << H) - 1;
    OraclePlan scratch;
    for (Mask m = 1; m <= full; ++m) {
        const int known = first[size_t(m)] < 0 ? T + 1 : first[size_t(m)];
        for (int t = std::max(t0 + 1, known - 3); t < known; ++t)
            if (dash(from, t, full & ~m, scratch)) {
                first[size_t(m)] = t;
                break;
            }
    }
}

// The point nearest p of the intersection of disks (Dykstra's alternating projections); the
// disks are shrunk by a hair so the answer lies inside each.
static Vec2 nearestInDisks(const Vec2& p, const std::vector<Vec2>& centres, double r) {
    const double rr = r * (1.0 - 1e-9) - 1e-9;
    Vec2 x = p;
    std::vector<Vec2> inc(centres.size(), Vec2(0, 0));
    for (int it = 0; it < 400; ++it) {
        double moved = 0;
        for (size_t k = 0; k < centres.size(); ++k) {
            const Vec2 y = x + inc[k];
            const Vec2 d = y - centres[k];
            const double n = d.norm();
            const Vec2 q = n > rr ? Vec2(centres[k] + d * (rr / n)) : y;
            inc[k] = y - q;
            moved = std::max(moved, (q - x).norm());
            x = q;
        }
        if (moved < 1e-12) break;
    }
    return x;
}

// A straight dash from the exact start that visits every remaining target together at step t,
// flown at an even pace: the grid's cells can miss the thin slivers where a dash at full speed
// just reaches every target, and a planner flying blind in a straight line finds them. First the
// point of the visit disks' intersection nearest the start, then the outer band of the reach.
bool TimeOptimalPlanner::Impl::dash(const Vec2& from, int t, Mask visited, OraclePlan& plan) const {
    const double n = double(t - start);
    std::vector<Vec2> centres;
    for (int k = 0; k < H; ++k)
        if (!(visited >> k & 1)) {
            centres.push_back(oracle->position(size_t(k), t));
            if ((centres.back() - from).norm() > n * L + visitRange) return false;  // out of reach
        }
    const double r = visitRange * (1.0 - 1e-9) - 1e-9;
    const Vec2 q0 = nearestInDisks(from, centres, visitRange);
    if ((q0 - from).norm() > n * L * (1.0 - 1e-12)) return false;
    for (const Vec2& c : centres)
        if ((q0 - c).norm() > visitRange) return false;
    if (dashTo(from, q0, t, visited, plan)) return true;
    // Sight or obstacles rule the nearest point out: the outer band of the reach (the last 0.3
    // units, where the grid's cells cannot follow a full-speed dash), sampled every 0.02 units.
    const double reach = n * L * (1.0 - 1e-12), d0 = (q0 - from).norm();
    if (d0 < 1e-9) return false;
    const double th0 = std::atan2(q0.y() - from.y(), q0.x() - from.x());
    const double half = std::asin(std::min(1.0, 2.0 * visitRange / d0));
    for (double rad = reach; rad >= std::max(d0, reach - 0.3); rad -= 0.02) {
        const double step = 0.02 / rad;
        for (int k = 0; k * step <= half; ++k)
            for (int sign : {1, -1}) {
                if (k == 0 && sign < 0) continue;
                const double th = th0 + sign * k * step;
                const Vec2 q = from + rad * Vec2(std::cos(th), std::sin(th));
                bool inQ = true;
                for (const Vec2& c : centres) inQ = inQ && (q - c).norm() <= r;
                if (inQ && dashTo(from, q, t, visited, plan)) return true;
            }
    }
    return false;
}

// The dash to q in t - start even moves, if it is clear and visits everything by step t.
bool TimeOptimalPlanner::Impl::dashTo(const Vec2& from, const Vec2& q, int t, Mask visited, OraclePlan& plan) const {
    if (!env.world().inside(q) || !env.world().segmentClear(from, q, body + 1e-6)) return false;
    const double n = double(t - start);
    std::vector<Vec2> way;
    std::vector<Mask> masks;
    Mask m = visited;
    for (int k = 1; k <= t - start; ++k) {
        way.push_back(from + (q - from) * (double(k) / n));
        m |= coverAt(way.back(), start + k);
        masks.push_back(m);
    }
    const Mask full = H >= 64 ? ~Mask(0) : (Mask(1) << H) - 1;
    if (m != full) return false;
    plan.waypoints = std::move(way);
    plan.masks = std::move(masks);
    plan.visited = m;
    return true;
}

// A cell of the plan being read back, with the cells of the step before that may lead to it.
struct TimeOptimalPlanner::Impl::Node {
    int t, i, j;
    Mask m;
    std::vector<Candidate> before;  // nearest first
    size_t next = 0;
};

// The plan read back from its last step, depth first: each step a straight, obstacle-free move
// from a cell of an earlier visit set that leads to this one, the shortest first. Cells from which
// no such chain leads back to the start are marked and never tried again.
bool TimeOptimalPlanner::Impl::readBack(const Vec2& from, int tEnd, Mask end, OraclePlan& plan) {
    const VisitSet* last = find(tEnd, end);
    if (!last) return false;
    std::vector<Candidate> roots;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            if (last->cells.test(i, j)) roots.push_back({(centre(i, j) - from).norm(), i, j, end});
    std::sort(roots.begin(), roots.end(), [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
    dead.clear();
    long clearChecks = 0;
    std::vector<Node> stack;
    for (const Candidate& r : roots) {
        stack.clear();
        stack.push_back({tEnd, r.i, r.j, r.m, before(tEnd, r.i, r.j, r.m)});
        while (!stack.empty()) {
            Node& top = stack.back();
            if (top.t == start + 1) {
                writePlan(stack, plan);
                return true;
            }
            if (top.next >= top.before.size() || clearChecks > kMaxClearChecks || ((clearChecks & 1023) == 0 && late())) {
                deadSet(top.t, top.m).set(top.i, top.j);
                stack.pop_back();
                continue;
            }
            const Candidate c = top.before[top.next++];
            if (deadSet(top.t - 1, c.m).test(c.i, c.j)) continue;
            ++clearChecks;
            if (!env.world().segmentClear(centre(c.i, c.j), centre(top.i, top.j), body + 1e-6)) continue;
            const int t = top.t - 1;
            stack.push_back({t, c.i, c.j, c.m, before(t, c.i, c.j, c.m)});
        }
        if (clearChecks > kMaxClearChecks || late()) break;
    }
    return false;
}

void TimeOptimalPlanner::Impl::writePlan(const std::vector<Node>& stack, OraclePlan& plan) const {
    const size_t n = stack.size();
    plan.waypoints.assign(n, Vec2(0, 0));
    plan.masks.assign(n, 0);
    for (const Node& k : stack) {
        plan.waypoints[size_t(k.t - start - 1)] = centre(k.i, k.j);
        plan.masks[size_t(k.t - start - 1)] = k.m;
    }
    plan.visited = stack.front().m;
}

const VisitSet* TimeOptimalPlanner::Impl::find(int t, Mask m) const {
    if (t <= start || size_t(t - start - 1) >= layers.size()) return nullptr;
    for (const VisitSet& v : layers[size_t(t - start - 1)])
        if (v.mask == m) return &v;
    return nullptr;
}

CellBits& TimeOptimalPlanner::Impl::deadSet(int t, Mask m) {
    auto it = dead.find({t, m});
    if (it == dead.end()) it = dead.emplace(std::make_pair(t, m), CellBits(nx, ny)).first;
    return it->second;
}

// Cells of step t - 1 within one move of cell (ci, cj) whose visit set, with what (ci, cj)
// visits at step t, is m; nearest first.
std::vector<TimeOptimalPlanner::Impl::Candidate> TimeOptimalPlanner::Impl::before(int t, int ci, int cj, Mask m) const {
    std::vector<Candidate> out;
    if (t <= start + 1) return out;
    const Mask cover = coverOf(ci, cj, t);
    const Vec2 c = centre(ci, cj);
    const int R = disk->reach();
    for (const VisitSet& v : layers[size_t(t - start - 2)]) {
        if ((v.mask & ~m) != 0 || (v.mask | cover) != m) continue;
        for (int dj = -R; dj <= R; ++dj) {
            const int j = cj + dj, w = disk->halfWidth(dj);
            if (j < 0 || j >= ny) continue;
            for (int i = std::max(0, ci - w); i <= std::min(nx - 1, ci + w); ++i)
                if (v.cells.test(i, j)) out.push_back({(centre(i, j) - c).norm(), i, j, v.mask});
        }
    }
    std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
    return out;
}

TimeOptimalPlanner::TimeOptimalPlanner(const Environment& env, OracleConfig cfg, int uav)
    : env_(env), cfg_(cfg), impl_(std::make_unique<Impl>(env, cfg, uav)) {}

void TimeOptimalPlanner::prepare() {
    impl_->oracle = std::make_unique<TargetOracle>(env_);
    impl_->draws = env_.detectionDrawsForOracle();
}

std::vector<int> TimeOptimalPlanner::earliestVisits(const Vec2& from, int t0, uint64_t visited, bool& bound) {
    impl_->deadline = clock_type::now() + std::chrono::duration_cast<clock_type::duration>(std::chrono::duration<double>(cfg_.planSeconds));
    auto out = impl_->earliest(from, t0, visited, bound);
    impl_->deadline = clock_type::time_point::max();
    return out;
}

TimeOptimalPlanner::~TimeOptimalPlanner() = default;

void TimeOptimalPlanner::beginEpisode(uint64_t seed) {
    const auto t0 = clock_type::now();
    backup_ = std::make_unique<DijkstraPlanner>(env_);
    backup_->beginEpisode(seed);
    script_.clear();
    flying_ = "plan";
    impl_->oracle = std::make_unique<TargetOracle>(env_);
    impl_->draws = env_.detectionDrawsForOracle();
    planningSeconds_ = 0;
    replans_ = 0;
    exhausted_ = false;
    planningSeconds_ += std::chrono::duration<double>(clock_type::now() - t0).count();
    replan();
    first_ = plan_;
    if (cfg_.portfolio && (!first_.isLowerBound() || first_.steps < 0)) choosePortfolio(seed);
}

namespace {
// A flight's worth: every target visited, then fewer steps to the last visit; else more visited.
struct Flight {
    bool all = false;
    int steps = std::numeric_limits<int>::max();
    int visited = 0;
    bool betterThan(const Flight& o) const { return all != o.all ? all : all ? steps < o.steps : visited > o.visited; }
};
}  // namespace

// The portfolio: every other planner flown on a copy of the episode (the oracle knows its whole
// future); the best flight is kept as a script when it beats the plan.
void TimeOptimalPlanner::choosePortfolio(uint64_t seed) {
    const auto t0 = clock_type::now();
    Flight best;
    if (first_.withinBudget && first_.steps >= 0) best = {true, first_.steps, int(env_.targetCount())};
    for (const char* name : {"dijkstra", "lawnmower", "expanding-square", "belief-greedy", "belief-lookahead"}) {
        Environment sim(env_);
        std::unique_ptr<Policy> p =
            std::string(name) == "dijkstra" ? std::unique_ptr<Policy>(std::make_unique<DijkstraPlanner>(sim)) : makeSearchPlanner(name, sim);
        p = withEndurance(std::move(p), sim);
        if (!p) continue;
        p->beginEpisode(seed);
        std::vector<Action> actions;
        while (!sim.done()) actions.push_back(sim.step(p->act(sim.observation())).info.applied);
        Flight f;
        f.visited = sim.visitedCount();
        f.all = f.visited == int(sim.targetCount()) && !sim.lost();
        if (f.all) f.steps = *std::max_element(sim.visitedSteps().begin(), sim.visitedSteps().end());
        if (f.betterThan(best)) {
            best = f;
            script_ = std::move(actions);
            flying_ = name;
        }
    }
    planningSeconds_ += std::chrono::duration<double>(clock_type::now() - t0).count();
}

OraclePlan TimeOptimalPlanner::plan(const Vec2& from, int t0, uint64_t visited) {
    impl_->start = t0;
    impl_->deadline = clock_type::now() + std::chrono::duration_cast<clock_type::duration>(std::chrono::duration<double>(cfg_.planSeconds));
    OraclePlan p = impl_->search(from, t0, visited);
    if (impl_->late()) p.timedOut = true, p.withinBudget = false, p.bound = -1;
    impl_->layers.clear();
    impl_->layers.shrink_to_fit();
    return p;
}

void TimeOptimalPlanner::replan() {
    const auto t0 = clock_type::now();
    uint64_t visited = 0;
    for (size_t i = 0; i < env_.targetCount(); ++i)
        if (env_.visited(i)) visited |= uint64_t(1) << i;
    plan_ = plan(env_.uav(), env_.t(), visited);
    exhausted_ = plan_.waypoints.empty();
    ++replans_;
    planningSeconds_ += std::chrono::duration<double>(clock_type::now() - t0).count();
}

// The flight is on the plan when the UAV stands where the plan put it with the targets it
// said would be visited by now.
bool TimeOptimalPlanner::onPlan() const {
    const int k = env_.t() - plan_.startStep;  // steps flown since the plan was made
    if (k < 0 || size_t(k) >= plan_.waypoints.size()) return false;
    if (k == 0) return true;
    uint64_t visited = 0;
    for (size_t i = 0; i < env_.targetCount(); ++i)
        if (env_.visited(i)) visited |= uint64_t(1) << i;
    return (env_.uav() - plan_.waypoints[size_t(k - 1)]).norm() < 1e-6 && visited == plan_.masks[size_t(k - 1)];
}

std::string TimeOptimalPlanner::notice() const {
    if (!first_.withinBudget)
        return "oracle: this mission is beyond its plan's budget (a move spans under two cells, the reachable sets exceed " +
               std::to_string(cfg_.memoryBudget >> 20) + " MB, or the plan took over " + fmtNumber(cfg_.planSeconds) +
               " s); it flies the best of its portfolio's flights (dijkstra and the search planners) instead, so it is no lower bound here";
    if (impl_->cell > cfg_.cell * 1.0001) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "oracle: plans on %.2f-unit cells on this world (its budget is %ld cells), so its plan is no lower bound; it flies the "
                      "best of that plan and of its portfolio's flights",
                      impl_->cell, cfg_.maxCells);
        return buf;
    }
    return {};
}

// Beyond the grid's budget, or with no plan left: the Dijkstra benchmark's intercepts from where
// the UAV is (perfect knowledge, any scale), never a standstill.
Action TimeOptimalPlanner::fallback() {
    flying_ = flying_ == "plan" ? "plan, then dijkstra" : flying_;
    return backup_->act(env_.observation());
}

Action TimeOptimalPlanner::act(const std::vector<float>&) {
    if (!script_.empty()) {
        const size_t k = size_t(env_.t());
        return k < script_.size() ? script_[k] : Action{0.0, 0.0};
    }
    if (!first_.withinBudget || exhausted_) return fallback();
    if (!onPlan()) {
        replan();
        if (exhausted_) return fallback();
    }
    const size_t k = size_t(env_.t() - plan_.startStep);
    return stepToward(env_.uav(), plan_.waypoints[k], env_.scenario().uav.maxStep);
}

}  // namespace seeker
