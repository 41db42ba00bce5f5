#include "belief/belief.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "grid/grid.h"

namespace seeker {

namespace {

// Keeps the grids small on large worlds and with many targets (at most ~2 million floats in all).
double beliefCell(const Scenario& s) {
    const double cells = s.world.width * s.world.height * double(std::max(1, s.targets.count));
    return std::max(1.0, std::sqrt(cells / 2.0e6));
}

void normalise(std::vector<float>& g) {
    double sum = 0;
    for (float v : g) sum += v;
    if (sum <= 0) return;
    const float inv = float(1.0 / sum);
    for (float& v : g) v *= inv;
}

// Uniform over the cells where support is non-zero.
std::vector<float> uniformOver(const std::vector<float>& support) {
    std::vector<float> g(support.size(), 0.0f);
    for (size_t k = 0; k < g.size(); ++k) g[k] = support[k] > 0 ? 1.0f : 0.0f;
    normalise(g);
    return g;
}

// 3x3 max filter (separable), out of bounds counts as 0.
void maxFilter(const std::vector<float>& in, std::vector<float>& tmp, std::vector<float>& out, int nx, int ny) {
    tmp.resize(in.size());
    out.resize(in.size());
    for (int j = 0; j < ny; ++j) {
        const float* r = &in[size_t(j) * size_t(nx)];
        float* t = &tmp[size_t(j) * size_t(nx)];
        for (int i = 0; i < nx; ++i) {
            float m = r[i];
            if (i > 0) m = std::max(m, r[i - 1]);
            if (i + 1 < nx) m = std::max(m, r[i + 1]);
            t[i] = m;
        }
    }
    for (int j = 0; j < ny; ++j) {
        const float* c = &tmp[size_t(j) * size_t(nx)];
        const float* up = j > 0 ? c - nx : nullptr;
        const float* dn = j + 1 < ny ? c + nx : nullptr;
        float* o = &out[size_t(j) * size_t(nx)];
        for (int i = 0; i < nx; ++i) {
            float m = c[i];
            if (up) m = std::max(m, up[i]);
            if (dn) m = std::max(m, dn[i]);
            o[i] = m;
        }
    }
}

}  // namespace

BeliefModel::BeliefModel(const Scenario& s, const World& world) : cell_(beliefCell(s)) {
    nx_ = std::max(1, int(std::ceil(s.world.width / cell_)));
    ny_ = std::max(1, int(std::ceil(s.world.height / cell_)));
    markFreeCells(world);
    // How far a target may move in one step: max_speed, or (no cap) what the gains allow.
    const double diag = std::hypot(s.world.width, s.world.height);
    const auto& m = s.targets.motion;
    const double v = std::isfinite(m.maxSpeed) ? m.maxSpeed : std::max(m.alpha, m.beta) * 2.0 * diag;
    passes_ = std::clamp(int(std::ceil(v / cell_ - 1e-9)), 1, 64);
    buildLineOfSight(s, world);
    if (!s.goal.isArea) buildDrift(s);
    buildPriors(s);
}

// The cells whose centre is free, as flags and as a 0/1 mask.
void BeliefModel::markFreeCells(const World& world) {
    const size_t n = size_t(nx_) * size_t(ny_);
    free_.assign(n, 0);
    mask_.assign(n, 0.0f);
    for (int idx = 0; idx < int(n); ++idx) {
        const Vec2 c = center(idx);
        if (world.inside(c) && world.isFree(c, 0.0)) {
            free_[size_t(idx)] = 1;
            mask_[size_t(idx)] = 1.0f;
            ++freeCount_;
        }
    }
}

// The occupancy grid that lines of sight are traced through, when obstacles block the view.
void BeliefModel::buildLineOfSight(const Scenario& s, const World& world) {
    occludes_ = Detector(s.sensing).blockedByObstacles();
    if (occludes_) {
        lcell_ = std::max(0.25, std::max(s.world.width, s.world.height) / 2048.0);
        OccupancyGrid los(world, lcell_, lcell_ * std::sqrt(0.5) + 1e-9);
        lnx_ = los.nx();
        lny_ = los.ny();
        losBlocked_.resize(los.size());
        for (size_t k = 0; k < los.size(); ++k) losBlocked_[k] = los.blocked(int(k)) ? 1 : 0;
    }
}

// Drift toward a known Gaussian goal: down the geodesic distance field from its mean.
void BeliefModel::buildDrift(const Scenario& s) {
    const size_t n = free_.size();
    drift_ = 0.5;
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    int src = cellOf(s.goal.mean);
    if (!free_[size_t(src)]) {
        double best = std::numeric_limits<double>::infinity();
        for (int idx = 0; idx < int(n); ++idx)
            if (free_[size_t(idx)] && (center(idx) - s.goal.mean).norm() < best) best = (center(idx) - s.goal.mean).norm(), src = idx;
    }
    dist[size_t(src)] = 0;
    pq.push({0.0, src});
    while (!pq.empty()) {
        auto [d, c] = pq.top();
        pq.pop();
        if (d > dist[size_t(c)]) continue;
        const int ci = c % nx_, cj = c / nx_;
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int i = ci + di, j = cj + dj;
                if ((!di && !dj) || i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
                const int nb = j * nx_ + i;
                if (!free_[size_t(nb)]) continue;
                const double nd = d + cell_ * ((di && dj) ? std::sqrt(2.0) : 1.0);
                if (nd < dist[size_t(nb)]) {
                    dist[size_t(nb)] = nd;
                    pq.push({nd, nb});
                }
            }
    }
    downhill_.resize(n);
    for (int c = 0; c < int(n); ++c) {
        int best = c;
        const int ci = c % nx_, cj = c / nx_;
        for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
                const int i = ci + di, j = cj + dj;
                if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
                const int nb = j * nx_ + i;
                if (free_[size_t(nb)] && dist[size_t(nb)] < dist[size_t(best)]) best = nb;
            }
        downhill_[size_t(c)] = best;
    }
}

// Priors: the leader anywhere in the prior area's free cells (a cell counts when its centre
// or a corner lies in the area); followers within the formation's start ring of it.
void BeliefModel::buildPriors(const Scenario& s) {
    const size_t n = free_.size();
    std::vector<float> support(n, 0.0f);
    const Area& prior = s.targets.prior;
    for (int idx = 0; idx < int(n); ++idx) {
        if (!free_[size_t(idx)]) continue;
        const Vec2 c = center(idx);
        const double h = 0.5 * cell_;
        if (prior.contains(c) || prior.contains(c + Vec2(h, h)) || prior.contains(c + Vec2(-h, h)) || prior.contains(c + Vec2(h, -h)) ||
            prior.contains(c + Vec2(-h, -h)))
            support[size_t(idx)] = 1.0f;
    }
    if (std::none_of(support.begin(), support.end(), [](float v) { return v > 0; })) support[size_t(cellOf(prior.centroid()))] = 1.0f;
    leaderPrior_ = uniformOver(support);
    const double ring = s.targets.formation.startRadius;
    if (std::isfinite(ring)) {
        std::vector<float> tmp, grown = support;
        const int grow = int(std::ceil(ring / cell_)) + 1;
        for (int k = 0; k < grow; ++k) {
            maxFilter(grown, tmp, support, nx_, ny_);
            for (size_t q = 0; q < n; ++q) grown[q] = support[q] * mask_[q];
        }
        followerPrior_ = uniformOver(grown);
    } else {
        followerPrior_ = leaderPrior_;
    }
}

int BeliefModel::cellOf(const Vec2& p) const {
    const int i = std::clamp(int(std::floor(p.x() / cell_)), 0, nx_ - 1);
    const int j = std::clamp(int(std::floor(p.y() / cell_)), 0, ny_ - 1);
    return j * nx_ + i;
}

bool BeliefModel::lineOfSight(const Vec2& a, const Vec2& b) const {
    if (!occludes_) return true;
    // Amanatides-Woo walk through every fine cell the segment touches.
    auto cellAt = [&](double v, int n) { return std::clamp(int(std::floor(v / lcell_)), 0, n - 1); };
    int i = cellAt(a.x(), lnx_), j = cellAt(a.y(), lny_);
    const int ie = cellAt(b.x(), lnx_), je = cellAt(b.y(), lny_);
    const Vec2 d = b - a;
    const int si = d.x() > 0 ? 1 : -1, sj = d.y() > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double tdx = d.x() != 0 ? lcell_ / std::fabs(d.x()) : inf;
    const double tdy = d.y() != 0 ? lcell_ / std::fabs(d.y()) : inf;
    double tx = d.x() != 0 ? ((si > 0 ? (i + 1) * lcell_ : i * lcell_) - a.x()) / d.x() : inf;
    double ty = d.y() != 0 ? ((sj > 0 ? (j + 1) * lcell_ : j * lcell_) - a.y()) / d.y() : inf;
    for (int guard = 0; guard < lnx_ + lny_ + 4; ++guard) {
        if (losBlocked_[size_t(j) * size_t(lnx_) + size_t(i)]) return false;
        if (i == ie && j == je) return true;
        if (tx < ty) {
            if (tx > 1.0) return true;
            i += si;
            tx += tdx;
        } else {
            if (ty > 1.0) return true;
            j += sj;
            ty += tdy;
        }
        if (i < 0 || j < 0 || i >= lnx_ || j >= lny_) return true;
    }
    return true;
}

void Belief::reset(const BeliefModel& m, size_t targets) {
    grids_.resize(targets);
    boxes_.resize(targets);
    active_.assign(targets, 1);
    for (size_t i = 0; i < targets; ++i) {
        grids_[i] = i == 0 ? m.leaderPrior() : m.followerPrior();
        refit(m, i);
    }
    resets_ = 0;
}

// The smallest box holding the target's mass.
void Belief::refit(const BeliefModel& m, size_t t) {
    const int nx = m.nx(), ny = m.ny();
    Box b{nx, -1, ny, -1};
    const std::vector<float>& g = grids_[t];
    for (int j = 0; j < ny; ++j) {
        const float* r = &g[size_t(j) * size_t(nx)];
        for (int i = 0; i < nx; ++i)
            if (r[i] > 0) {
                b.i0 = std::min(b.i0, i);
                b.i1 = std::max(b.i1, i);
                b.j0 = std::min(b.j0, j);
                b.j1 = std::max(b.j1, j);
            }
    }
    boxes_[t] = b;
}

// One step of motion for one target: drift (Gaussian goal), then per pass of speed a 3x3
// blur and a 3x3 max filter, averaged, masked to free cells and normalised; only over the
// target's box grown by one cell per pass (everything outside holds no mass).
void Belief::spread(const BeliefModel& m, size_t t) {
    std::vector<float>& g = grids_[t];
    Box& box = boxes_[t];
    if (box.i1 < box.i0) return;
    const int nx = m.nx(), ny = m.ny();
    const size_t n = g.size();
    if (m.drift() > 0) {
        const float q = float(m.drift());
        a_.assign(n, 0.0f);
        for (size_t c = 0; c < n; ++c) {
            if (g[c] == 0) continue;
            a_[c] += (1 - q) * g[c];
            a_[size_t(m.downhill(int(c)))] += q * g[c];
        }
        g.swap(a_);
        box = {std::max(0, box.i0 - 1), std::min(nx - 1, box.i1 + 1), std::max(0, box.j0 - 1), std::min(ny - 1, box.j1 + 1)};
    }
    const float* mask = m.freeMask().data();
    a_.resize(n);  // row sums
    b_.resize(n);  // row maxima
    for (int pass = 0; pass < m.spreadPasses(); ++pass) {
        const Box nb{std::max(0, box.i0 - 1), std::min(nx - 1, box.i1 + 1), std::max(0, box.j0 - 1), std::min(ny - 1, box.j1 + 1)};
        for (int j = nb.j0; j <= nb.j1; ++j) {
            const float* r = &g[size_t(j) * size_t(nx)];
            float* sum = &a_[size_t(j) * size_t(nx)];
            float* mx = &b_[size_t(j) * size_t(nx)];
            for (int i = nb.i0; i <= nb.i1; ++i) {
                const float l = i > 0 ? r[i - 1] : 0.0f, c = r[i], rr = i + 1 < nx ? r[i + 1] : 0.0f;
                sum[i] = l + c + rr;
                mx[i] = std::max(std::max(l, c), rr);
            }
        }
        double total = 0;
        for (int j = nb.j0; j <= nb.j1; ++j) {
            const size_t row = size_t(j) * size_t(nx);
            const bool up = j > nb.j0, dn = j < nb.j1;
            float* o = &g[row];
            for (int i = nb.i0; i <= nb.i1; ++i) {
                const size_t k = row + size_t(i);
                float s = a_[k], x = b_[k];
                if (up) s += a_[k - size_t(nx)], x = std::max(x, b_[k - size_t(nx)]);
                if (dn) s += a_[k + size_t(nx)], x = std::max(x, b_[k + size_t(nx)]);
                o[i] = (s * (0.5f / 9.0f) + 0.5f * x) * mask[k];
                total += o[i];
            }
        }
        box = nb;
        if (total <= 0) return;
        const float inv = float(1.0 / total);
        for (int j = box.j0; j <= box.j1; ++j) {
            float* o = &g[size_t(j) * size_t(nx)];
            for (int i = box.i0; i <= box.i1; ++i) o[i] *= inv;
        }
    }
}

void Belief::predict(const BeliefModel& m) {
    for (size_t i = 0; i < grids_.size(); ++i)
        if (active_[i]) spread(m, i);
}

void Belief::observe(const BeliefModel& m, const Detector& det, const Vec2& uav, const std::vector<Sighting>& seen,
                     const std::vector<int>& visitedStep) {
    sighted_.assign(grids_.size(), 0);
    std::vector<uint8_t>& sighted = sighted_;
    for (const auto& s : seen) {
        if (s.target >= grids_.size()) continue;
        sighted[s.target] = 1;
        std::fill(grids_[s.target].begin(), grids_[s.target].end(), 0.0f);
        const int c = m.cellOf(s.position);
        grids_[s.target][size_t(c)] = 1.0f;
        boxes_[s.target] = {c % m.nx(), c % m.nx(), c / m.nx(), c / m.nx()};
    }
    for (size_t i = 0; i < grids_.size(); ++i)
        if (i < visitedStep.size() && visitedStep[i] >= 0) active_[i] = 0;
    auto interest = [&](int idx) {
        for (size_t i = 0; i < grids_.size(); ++i)
            if (active_[i] && !sighted[i] && grids_[i][size_t(idx)] > 0) return true;
        return false;
    };
    m.visibleCells(uav, det.radius(), interest, visible_);
    const bool deterministic = !det.probabilistic();
    for (size_t i = 0; i < grids_.size(); ++i) {
        if (!active_[i] || sighted[i]) continue;
        std::vector<float>& g = grids_[i];
        for (const auto& [idx, d] : visible_) {
            const float keep = deterministic ? 0.0f : float(det.missProbability(det.confidence(d)));
            g[size_t(idx)] *= keep;
        }
        const Box& bx = boxes_[i];
        const int nx = m.nx();
        double sum = 0;
        for (int j = bx.j0; j <= bx.j1; ++j)
            for (int k = bx.i0; k <= bx.i1; ++k) sum += g[size_t(j) * size_t(nx) + size_t(k)];
        if (sum <= 0) {
            // Every cell it could be in was seen empty: the model was wrong; start over from
            // everywhere not in sight now.
            ++resets_;
            g = m.freeMask();
            for (const auto& vc : visible_) g[size_t(vc.first)] = 0.0f;
            boxes_[i] = {0, m.nx() - 1, 0, m.ny() - 1};
            normalise(g);
            continue;
        }
        const float inv = float(1.0 / sum);
        for (int j = bx.j0; j <= bx.j1; ++j)
            for (int k = bx.i0; k <= bx.i1; ++k) g[size_t(j) * size_t(nx) + size_t(k)] *= inv;
    }
}

void Belief::merge(const BeliefModel& m, const Belief& other, const std::vector<int>& lastSeen, const std::vector<int>& otherLastSeen) {
    for (size_t i = 0; i < grids_.size() && i < other.grids_.size(); ++i) {
        active_[i] = active_[i] && other.active_[i];
        if (!active_[i]) continue;
        const int mine = i < lastSeen.size() ? lastSeen[i] : -1, theirs = i < otherLastSeen.size() ? otherLastSeen[i] : -1;
        if (theirs > mine) {
            grids_[i] = other.grids_[i];
            boxes_[i] = other.boxes_[i];
            continue;
        }
        if (mine > theirs) continue;
        std::vector<float>& g = grids_[i];
        const std::vector<float>& o = other.grids_[i];
        double sum = 0;
        for (size_t c = 0; c < g.size(); ++c) sum += std::min(g[c], o[c]);
        if (sum > 0) {
            for (size_t c = 0; c < g.size(); ++c) g[c] = std::min(g[c], o[c]);
        } else {
            for (size_t c = 0; c < g.size(); ++c) g[c] = 0.5f * (g[c] + o[c]);
        }
        normalise(g);
        refit(m, i);
    }
}

int beliefPeak(const BeliefModel& m, const std::vector<float>& map, const Vec2& from, double discount) {
    return beliefPeak(m, map, from, discount, Belief::Box{0, m.nx() - 1, 0, m.ny() - 1});
}

int beliefPeak(const BeliefModel& m, const std::vector<float>& map, const Vec2& from, double discount, const Belief::Box& within,
               const float* rowMax) {
    const auto scoreOf = [&](int c) { return double(map[size_t(c)]) / (1.0 + discount * (m.center(c) - from).norm()); };
    const int nx = m.nx();
    const Belief::Box b{std::max(0, within.i0), std::min(nx - 1, within.i1), std::max(0, within.j0), std::min(m.ny() - 1, within.j1)};
    if (b.empty() || map.size() < size_t(nx) * size_t(m.ny())) return -1;
    const auto rowMaxOf = [&](int j) {
        if (rowMax) return rowMax[j];
        return *std::max_element(map.begin() + ptrdiff_t(j * nx + b.i0), map.begin() + ptrdiff_t(j * nx + b.i1 + 1));
    };
    // The first cell of the highest score. A score is at most its cell's mass (the discount only
    // divides it), so the heaviest cell's score bounds the search from the start: a cell with
    // less mass cannot beat it, and its distance is not needed.
    int best = -1;
    double bestScore = -1;
    if (discount >= 0) {
        float heaviest = 0;
        int row = -1;
        for (int j = b.j0; j <= b.j1; ++j)
            if (const float x = rowMaxOf(j); x > heaviest) heaviest = x, row = j;
        if (row < 0) return -1;
        for (int i = b.i0; i <= b.i1 && best < 0; ++i)
            if (map[size_t(row * nx + i)] == heaviest) best = row * nx + i;
        bestScore = scoreOf(best);
    }
    for (int j = b.j0; j <= b.j1; ++j) {
        // A row whose heaviest cell over 1 + discount x the row's offset (at most each cell's
        // larger coordinate offset) is clearly below the best holds no cell the test below keeps.
        if (discount >= 0 && rowMax) {
            const double dy = std::abs(m.center(j * nx).y() - from.y());
            if (double(rowMax[j]) < bestScore * (1.0 + discount * dy) * (1.0 - 1e-9)) continue;
        }
        for (int i = b.i0; i <= b.i1; ++i) {
            const int c = j * nx + i;
            const double mass = map[size_t(c)];
            if (mass <= 0 || mass < bestScore) continue;
            // Nor can a cell whose mass over 1 + discount x its larger coordinate offset (at most
            // its distance) is clearly below the best: the square root is needed only near it.
            if (discount >= 0) {
                const Vec2 d = m.center(c) - from;
                if (mass < bestScore * (1.0 + discount * std::max(std::abs(d.x()), std::abs(d.y()))) * (1.0 - 1e-9)) continue;
            }
            const double score = scoreOf(c);
            if (score > bestScore || (score == bestScore && c < best)) bestScore = score, best = c;
        }
    }
    return best;
}

Belief::Box Belief::combineInto(const BeliefModel& m, std::vector<float>& out, const Box& previous) const {
    const size_t n = grids_.empty() ? 0 : grids_[0].size();
    const size_t nx = size_t(m.nx());
    if (out.size() != n) {
        out.assign(n, 0.0f);
    } else if (!previous.empty()) {
        for (int j = previous.j0; j <= previous.j1; ++j)
            std::fill_n(out.begin() + ptrdiff_t(size_t(j) * nx + size_t(previous.i0)), previous.i1 - previous.i0 + 1, 0.0f);
    }
    Box all{m.nx(), -1, m.ny(), -1};
    for (size_t t = 0; t < grids_.size(); ++t) {
        const Box& b = boxes_[t];
        if (!active_[t] || b.empty()) continue;
        all = {std::min(all.i0, b.i0), std::max(all.i1, b.i1), std::min(all.j0, b.j0), std::max(all.j1, b.j1)};
        const std::vector<float>& g = grids_[t];
        for (int j = b.j0; j <= b.j1; ++j) {
            const size_t row = size_t(j) * nx;
            for (int i = b.i0; i <= b.i1; ++i) out[row + size_t(i)] += g[row + size_t(i)];
        }
    }
    return all;
}

std::vector<float> Belief::combined() const {
    std::vector<float> out(grids_.empty() ? 0 : grids_[0].size(), 0.0f);
    for (size_t i = 0; i < grids_.size(); ++i)
        if (active_[i])
            for (size_t k = 0; k < out.size(); ++k) out[k] += grids_[i][k];
    return out;
}

}  // namespace seeker
