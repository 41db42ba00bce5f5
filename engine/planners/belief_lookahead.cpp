#include "planners/belief_lookahead.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

namespace seeker {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kTiny = 1e-7;
}  // namespace

BeliefLookaheadPlanner::BeliefLookaheadPlanner(UavKnowledge k, Config c, std::unique_ptr<Policy> prior)
    : k_(k), c_(c), flight_(k.scenario(), k.world()), pursuit_(k.scenario()), pSeen_(k.detector().probabilityByTenths()), prior_(std::move(prior)) {
    own_.particles.emplace(k, TargetParticles::countFor(k.scenario(), c.particles));
}

void BeliefLookaheadPlanner::beginEpisode(uint64_t seed) {
    pursuit_.beginEpisode();
    target_ = -1;
    if (c_.particles > 0) {
        // A shared forecast is reset by every member with the same seed: the same particles.
        fc_ = &forecast();
        fc_->particles->reset(seed);
        fc_->step = -1;
    }
    if (prior_) prior_->beginEpisode(seed);
}

bool BeliefLookaheadPlanner::priorHeading(const std::vector<float>& observation) {
    guided_ = false;
    if (!prior_) return false;
    const Action a = prior_->act(observation);
    if (!(a.length > 1e-9) || !std::isfinite(a.heading)) return false;
    heading_ = Vec2(std::cos(a.heading), std::sin(a.heading));
    return guided_ = true;
}

double BeliefLookaheadPlanner::priorBonus(int node) const {
    if (!guided_) return 1.0;
    const Vec2 d = nodes_[size_t(node)].at - k_.uav();
    const double n = d.norm();
    if (n <= 1e-9) return 1.0;
    return 1.0 + c_.priorWeight * std::max(0.0, d.dot(heading_) / n);
}

// The reachable viewpoints with mass whose bearing is nearest the prior's heading (within 45
// degrees), the nearest first among equals.
void BeliefLookaheadPlanner::addPriorCandidates(std::vector<int>& cands) const {
    if (!guided_ || c_.priorCandidates <= 0) return;
    std::vector<std::pair<double, int>> near;
    for (size_t n = 0; n < nodes_.size(); ++n) {
        if (!std::isfinite(fromUav_[n])) continue;
        bool any = false;
        for (const auto& v : value_) any = any || v[n] > kTiny;
        if (!any) continue;
        const Vec2 d = nodes_[n].at - k_.uav();
        const double len = d.norm();
        if (len <= 1e-9) continue;
        const double c = d.dot(heading_) / len;
        if (c < std::cos(kPi / 4)) continue;
        near.emplace_back(-c + 1e-6 * len, int(n));
    }
    const size_t keep = std::min(near.size(), size_t(c_.priorCandidates));
    std::partial_sort(near.begin(), near.begin() + long(keep), near.end());
    for (size_t k = 0; k < keep; ++k)
        if (std::find(cands.begin(), cands.end(), near[k].second) == cands.end()) cands.push_back(near[k].second);
}

float BeliefLookaheadPlanner::pSeen(double d) const { return pSeen_[std::min(pSeen_.size() - 1, size_t(std::max(0.0, d) * 10.0))]; }

int BeliefLookaheadPlanner::stepOf(double steps) const { return std::clamp(int(std::lround(steps)), 0, horizon_); }

int BeliefLookaheadPlanner::sliceOf(double steps) const {
    if (c_.particles <= 0) return 0;
    return std::min(int(value_.size()) - 1, stepOf(steps) / kSliceSteps);
}

// The viewpoints (one per coarse cell with a free point in it), what each sees, and the graph.
void BeliefLookaheadPlanner::build() {
    const auto t0 = std::chrono::steady_clock::now();
    built_ = true;
    const Scenario& s = k_.scenario();
    const BeliefModel* m = k_.mission().belief();
    if (!m) return;
    const Detector& det = k_.detector();
    const double r = det.radius();
    const double w = det.sweepWidth(s.uav.maxStep);
    spacing_ = c_.spacing > 0 ? c_.spacing : 0.85 * std::min(w > 0 ? w : 2 * r, r * std::sqrt(2.0));
    spacing_ = std::max({spacing_, 0.5, std::sqrt(s.world.width * s.world.height / double(std::max(1, c_.maxViewpoints)))});
    const int gx = gx_ = std::max(1, int(std::ceil(s.world.width / spacing_))), gy = gy_ = std::max(1, int(std::ceil(s.world.height / spacing_)));
    std::vector<int>& nodeAt = nodeAt_;
    nodeAt.assign(size_t(gx) * size_t(gy), -1);
    std::vector<std::pair<int, float>> cells;
    for (int j = 0; j < gy; ++j)
        for (int i = 0; i < gx; ++i) {
            const Vec2 c(std::min((i + 0.5) * spacing_, s.world.width), std::min((j + 0.5) * spacing_, s.world.height));
            const Vec2 p = flight_.nearestFree(c);
            if ((p - c).cwiseAbs().maxCoeff() > 0.5 * spacing_ + 1e-9 || flight_.grid().blocked(flight_.grid().cellOf(p))) continue;
            Node n;
            n.at = p;
            m->visibleCells(
                p, r, [](int) { return true; }, cells);
            n.i0 = int(std::floor((p.x() - r) / m->cell())), n.j0 = int(std::floor((p.y() - r) / m->cell()));
            n.span = int(std::ceil(2.0 * r / m->cell())) + 2;
            n.sees.assign(size_t(n.span) * size_t(n.span), 0);
            for (const auto& [idx, d] : cells) {
                const float pd = float(det.detectionProbability(det.confidence(d)));
                if (pd > 0) n.cells.emplace_back(idx, pd);
                const int di = idx % m->nx() - n.i0, dj = idx / m->nx() - n.j0;
                if (di >= 0 && dj >= 0 && di < n.span && dj < n.span) n.sees[size_t(dj) * size_t(n.span) + size_t(di)] = 1;
            }
            nodeAt[size_t(j) * size_t(gx) + size_t(i)] = int(nodes_.size());
            nodes_.push_back(std::move(n));
        }
    for (int j = 0; j < gy; ++j)
        for (int i = 0; i < gx; ++i)
            if (const int n = nodeAt[size_t(j) * size_t(gx) + size_t(i)]; n >= 0) linkNeighbours(n, i, j);
    rem_.assign(m->size(), 1.0f);
    setupSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Edges to the 16 neighbours (the 8 around and the knight's moves): straight where the line is
// clear, else the flight grid's path when it is short (around a corner), else none.
void BeliefLookaheadPlanner::linkNeighbours(int n, int i, int j) {
    const std::vector<int>& nodeAt = nodeAt_;
    const int gx = gx_, gy = gy_;
    static const int kSteps[16][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},  {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                                      {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
    const double clearance = flight_.clearance();
    for (const auto& d : kSteps) {
        const int ni = i + d[0], nj = j + d[1];
        if (ni < 0 || nj < 0 || ni >= gx || nj >= gy) continue;
        const int o = nodeAt[size_t(nj) * size_t(gx) + size_t(ni)];
        if (o < 0) continue;
        const Vec2 &a = nodes_[size_t(n)].at, &b = nodes_[size_t(o)].at;
        double len = (b - a).norm();
        if (!k_.world().segmentClear(a, b, clearance)) {
            if (std::abs(d[0]) + std::abs(d[1]) > 2) continue;
            len = flight_.pathLength(a, b);
            if (!(len <= 3.0 * spacing_)) continue;
        }
        nodes_[size_t(n)].edges.emplace_back(o, float(len));
    }
}

namespace {
// Dijkstra over the viewpoint graph from the given sources (node, distance).
template <class Nodes> void graphDistances(const Nodes& nodes, std::vector<std::pair<int, float>> sources, std::vector<float>& dist) {
    dist.assign(nodes.size(), kInf);
    using Item = std::pair<float, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
    for (const auto& [n, d] : sources)
        if (d < dist[size_t(n)]) dist[size_t(n)] = d, q.emplace(d, n);
    while (!q.empty()) {
        const auto [d, n] = q.top();
        q.pop();
        if (d > dist[size_t(n)]) continue;
        for (const auto& [o, len] : nodes[size_t(n)].edges)
            if (d + len < dist[size_t(o)]) dist[size_t(o)] = d + len, q.emplace(d + len, o);
    }
}
}  // namespace

const std::vector<float>& BeliefLookaheadPlanner::distancesFrom(int node) {
    auto it = dist_.find(node);
    if (it != dist_.end()) return it->second;
    std::vector<float>& d = dist_[node];  // references stay valid as the map grows
    graphDistances(nodes_, {{node, 0.0f}}, d);
    return d;
}

// From the UAV: straight to the viewpoints in clear sight within two spacings, else by the
// flight grid's path to the nearest one; then along the graph.
void BeliefLookaheadPlanner::distancesFromUav() {
    const Vec2& u = k_.uav();
    const double clearance = flight_.clearance();
    std::vector<std::pair<int, float>> sources;
    int nearest = -1;
    double nearestD = std::numeric_limits<double>::infinity();
    for (size_t n = 0; n < nodes_.size(); ++n) {
        const double d = (nodes_[n].at - u).norm();
        if (d < nearestD) nearestD = d, nearest = int(n);
        if (d <= 2.0 * spacing_ && k_.world().segmentClear(u, nodes_[n].at, clearance)) sources.emplace_back(int(n), float(d));
    }
    if (sources.empty() && nearest >= 0) {
        const double len = flight_.pathLength(u, nodes_[size_t(nearest)].at);
        if (std::isfinite(len)) sources.emplace_back(nearest, float(len));
    }
    graphDistances(nodes_, sources, fromUav_);
}

bool BeliefLookaheadPlanner::sees(const Node& n, const Vec2& p) const {
    const double cell = k_.mission().belief()->cell();
    const int di = int(std::floor(p.x() / cell)) - n.i0, dj = int(std::floor(p.y() / cell)) - n.j0;
    return di >= 0 && dj >= 0 && di < n.span && dj < n.span && n.sees[size_t(dj) * size_t(n.span) + size_t(di)];
}

double BeliefLookaheadPlanner::gain(int node, double steps) const {
    const Node& n = nodes_[size_t(node)];
    double g = 0;
    if (c_.particles <= 0) {
        for (const auto& [idx, p] : n.cells) g += double(map_[size_t(idx)]) * double(rem_[size_t(idx)]) * double(p);
        return g;
    }
    const double r2 = k_.detector().radius() * k_.detector().radius();
    const size_t np = fc_->particles->size();
    const Vec2* at = &fc_->future[size_t(stepOf(steps)) * np];
    const std::vector<float>& w = fc_->particles->weights();
    for (size_t i = 0; i < np; ++i) {
        const double d2 = (at[i] - n.at).squaredNorm();
        if (d2 <= r2 && prem_[i] > 0 && sees(n, at[i])) g += double(w[i]) * double(prem_[i]) * double(pSeen(std::sqrt(d2)));
    }
    return g * double(k_.targetCount());  // in targets, as the grid's mass
}

void BeliefLookaheadPlanner::look(int node, double steps, std::vector<std::pair<int, float>>& undo) {
    const Node& n = nodes_[size_t(node)];
    if (c_.particles <= 0) {
        for (const auto& [idx, p] : n.cells) {
            float& r = rem_[size_t(idx)];
            if (r <= 0 || map_[size_t(idx)] <= 0) continue;
            undo.emplace_back(idx, r);
            r *= 1.0f - p;
        }
        return;
    }
    const double r2 = k_.detector().radius() * k_.detector().radius();
    const size_t np = fc_->particles->size();
    const Vec2* at = &fc_->future[size_t(stepOf(steps)) * np];
    for (size_t i = 0; i < np; ++i) {
        const double d2 = (at[i] - n.at).squaredNorm();
        if (d2 > r2 || prem_[i] <= 0 || !sees(n, at[i])) continue;
        undo.emplace_back(int(i), prem_[i]);
        prem_[i] *= 1.0f - pSeen(std::sqrt(d2));
    }
}

template <class F> void BeliefLookaheadPlanner::forEachNodeInReach(const Vec2& p, double r, F&& fn) const {
    const int i0 = std::max(0, int(std::floor((p.x() - r) / spacing_))), i1 = std::min(gx_ - 1, int(std::floor((p.x() + r) / spacing_)));
    const int j0 = std::max(0, int(std::floor((p.y() - r) / spacing_))), j1 = std::min(gy_ - 1, int(std::floor((p.y() + r) / spacing_)));
    for (int j = j0; j <= j1; ++j)
        for (int ci = i0; ci <= i1; ++ci) {
            const int n = nodeAt_[size_t(j) * size_t(gx_) + size_t(ci)];
            if (n < 0) continue;
            const double d = (nodes_[size_t(n)].at - p).norm();
            if (d <= r && sees(nodes_[size_t(n)], p)) fn(n, d);
        }
}

// Each viewpoint's value alone: the grid's mass in its sight now, or (particles) the weight in
// its reach at each slice of the horizon: the forecast's value with nothing looked at, less what
// earlier UAVs of the team look at (prem_ below 1).
void BeliefLookaheadPlanner::scoreViewpoints() {
    if (c_.particles <= 0) {
        value_.assign(1, std::vector<float>(nodes_.size(), 0.0f));
        for (size_t n = 0; n < nodes_.size(); ++n) value_[0][n] = float(gain(int(n), 0.0));
        return;
    }
    if (fc_->bodyRadius == k_.scenario().uav.bodyRadius && fc_->spacing == spacing_ && !fc_->value.empty())
        value_ = fc_->value;
    else
        baseValue(*fc_, value_);  // a graph of its own: the value on it
    const double r = k_.detector().radius();
    const size_t np = fc_->particles->size();
    const std::vector<float>& w = fc_->particles->weights();
    for (size_t sl = 0; sl < value_.size(); ++sl) {
        const Vec2* at = &fc_->future[std::min(size_t(horizon_), sl * size_t(kSliceSteps)) * np];
        for (size_t i = 0; i < np; ++i) {
            if (prem_[i] >= 1.0f) continue;
            const float lost = w[i] * (1.0f - prem_[i]) * float(k_.targetCount());
            forEachNodeInReach(at[i], r, [&](int n, double d) {
                float& v = value_[sl][size_t(n)];
                v = std::max(0.0f, v - lost * pSeen(d));
            });
        }
    }
}

void BeliefLookaheadPlanner::baseValue(const Forecast& f, std::vector<std::vector<float>>& out) const {
    const double r = k_.detector().radius();
    const size_t np = f.particles->size();
    const std::vector<float>& w = f.particles->weights();
    out.assign(size_t(f.horizon / kSliceSteps + 1), std::vector<float>(nodes_.size(), 0.0f));
    for (size_t sl = 0; sl < out.size(); ++sl) {
        const Vec2* at = &f.future[std::min(size_t(f.horizon), sl * size_t(kSliceSteps)) * np];
        std::vector<float>& v = out[sl];
        for (size_t i = 0; i < np; ++i)
            forEachNodeInReach(at[i], r, [&](int n, double d) { v[size_t(n)] += w[i] * pSeen(d) * float(k_.targetCount()); });
    }
}

// The `branching` viewpoints with the most mass discounted by the time to reach them.
std::vector<int> BeliefLookaheadPlanner::candidates(const std::vector<float>& dist, double steps) {
    const double L = k_.scenario().uav.maxStep;
    scratch_.clear();
    for (size_t n = 0; n < nodes_.size(); ++n) {
        if (!std::isfinite(dist[n])) continue;
        const double t = steps + std::max(1.0, dist[n] / L);
        const float v = value_[size_t(sliceOf(t))][n];
        if (v <= kTiny) continue;
        scratch_.emplace_back(-v * std::pow(c_.discount, t), int(n));
    }
    const size_t keep = std::min(scratch_.size(), size_t(std::max(1, c_.branching)));
    std::partial_sort(scratch_.begin(), scratch_.begin() + long(keep), scratch_.end());
    std::vector<int> out;
    for (size_t k = 0; k < keep; ++k) out.push_back(scratch_[k].second);
    return out;
}

double BeliefLookaheadPlanner::search(int from, double steps, int depth, int* first, Tour* tour) {
    if (depth <= 0) return 0.0;
    const double L = k_.scenario().uav.maxStep;
    const std::vector<float>& dist = from < 0 ? fromUav_ : distancesFrom(from);
    std::vector<int> cands = candidates(dist, steps);
    if (first && target_ >= 0 && std::find(cands.begin(), cands.end(), target_) == cands.end() && std::isfinite(dist[size_t(target_)]))
        cands.push_back(target_);
    if (first) addPriorCandidates(cands);
    double best = 0.0, kept = -1.0;
    int bestFirst = -1;
    std::vector<std::pair<int, float>> undo;
    Tour rest;
    for (const int n : cands) {
        const double t = steps + std::max(1.0, double(dist[size_t(n)]) / L);
        const double g = gain(n, t) * std::pow(c_.discount, t);
        undo.clear();
        look(n, t, undo);
        rest.clear();
        const double total = (g + search(n, t, depth - 1, nullptr, tour ? &rest : nullptr)) * (first ? priorBonus(n) : 1.0);
        std::vector<float>& rem = c_.particles > 0 ? prem_ : rem_;
        for (auto it = undo.rbegin(); it != undo.rend(); ++it) rem[size_t(it->first)] = it->second;
        if (total > best) {
            best = total, bestFirst = n;
            if (tour) {
                tour->assign(1, {n, t});
                tour->insert(tour->end(), rest.begin(), rest.end());
            }
        }
        if (n == target_) kept = total;
    }
    // Keep flying to the current viewpoint unless another tour is clearly better.
    if (first) *first = (kept > kTiny && best <= kept * (1.0 + c_.hysteresis)) ? target_ : bestFirst;
    return best;
}

Action BeliefLookaheadPlanner::act(const std::vector<float>& observation) {
    priorHeading(observation);  // every step, as the prior flies itself
    if (auto a = pursuit_.act(k_, flight_)) return *a;
    if (!built_) build();
    const Belief* b = k_.belief();
    const BeliefModel* m = k_.mission().belief();
    if (!b || !m || nodes_.empty()) return {};
    if (dist_.size() > 4096) dist_.clear();       // a bound on the cache, between decisions (distances are cheap to redo)
    if (c_.particles <= 0) map_ = b->combined();  // the grid scores tours; particles need no map
    if (c_.particles > 0) {
        fc_ = &forecast();
        if (fc_->step != k_.t()) updateForecast(*fc_);
        horizon_ = fc_->horizon;
        prem_.assign(fc_->particles->size(), 1.0f);
    }
    if (board_) applyTeamLooks();
    scoreViewpoints();
    if (target_ >= 0) {
        bool any = false;
        for (const auto& v : value_) any = any || v[size_t(target_)] > kTiny;
        if (!any) target_ = -1;
    }
    distancesFromUav();
    int first = -1;
    Tour tour;
    const double best = search(-1, 0.0, c_.depth, &first, board_ ? &tour : nullptr);
    if (first < 0 || best <= kTiny) {
        // Nothing the graph reaches holds mass: head for the belief's peak.
        target_ = -1;
        map_ = b->combined();
        const int peak = beliefPeak(*m, map_, k_.uav(), 0.05);
        if (peak < 0) return {};
        return flight_.toward(k_.uav(), flight_.nearestFree(m->center(peak)));
    }
    target_ = first;
    if (board_) claimTour(tour);
    return flight_.toward(k_.uav(), nodes_[size_t(first)].at);
}

// What the earlier UAVs of the team will look at is looked at: the particles (or grid cells) in
// their tours' sight at the steps they get there keep only the share a miss leaves.
void BeliefLookaheadPlanner::applyTeamLooks() {
    const std::vector<TeamBoard::Look>& looks = board_->looks(k_.t(), k_.group());
    if (looks.empty()) return;
    const BeliefModel& m = *k_.mission().belief();
    const double r = k_.detector().radius();
    if (c_.particles <= 0) {
        std::vector<std::pair<int, float>> cells;
        for (const TeamBoard::Look& l : looks) {
            m.visibleCells(
                l.at, r, [&](int idx) { return map_[size_t(idx)] > 0; }, cells);
            for (const auto& [idx, d] : cells) map_[size_t(idx)] *= 1.0f - pSeen(d);
        }
        return;
    }
    const size_t np = fc_->particles->size();
    for (const TeamBoard::Look& l : looks) {
        const Vec2* at = &fc_->future[size_t(stepOf(l.steps)) * np];
        for (size_t i = 0; i < np; ++i) {
            const double d = (at[i] - l.at).norm();
            if (d <= r && prem_[i] > 0 && m.lineOfSight(l.at, at[i])) prem_[i] *= 1.0f - pSeen(d);
        }
    }
}

BeliefLookaheadPlanner::Forecast& BeliefLookaheadPlanner::forecast() {
    // Shared only when every UAV knows what every other senses (no comms limit): the same inputs.
    if (!board_ || k_.scenario().comms) return own_;
    Forecast& f = board_->shared<Forecast>();
    if (!f.particles) f.particles.emplace(k_, TargetParticles::countFor(k_.scenario(), c_.particles));
    return f;
}

void BeliefLookaheadPlanner::updateForecast(Forecast& f) {
    f.particles->update(k_);
    f.horizon = std::clamp(std::min(c_.horizon, k_.scenario().episode.maxSteps - k_.t()), 1, std::max(1, c_.horizon));
    horizon_ = f.horizon;  // baseValue reads it (stepOf)
    f.particles->predict(f.horizon, f.future);
    f.step = k_.t();
    f.bodyRadius = k_.scenario().uav.bodyRadius;
    f.spacing = spacing_;
    baseValue(f, f.value);
}

void BeliefLookaheadPlanner::claimTour(const Tour& tour) {
    for (const auto& [n, steps] : tour) board_->claim({nodes_[size_t(n)].at, steps}, k_.group());
}

}  // namespace seeker
