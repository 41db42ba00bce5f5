#include "env/search_observation.h"

#include <algorithm>
#include <cmath>

namespace seeker {

using L = SearchObservationLayout;

ObservationLayout SearchObservationLayout::layout() {
    ObservationLayout l;
    l.version = 2;
    l.perTarget = kPerTarget;
    l.blocks = {{"crop", kImageSize, "egocentric 15 x 15: belief share x 30, occupancy"},
                {"coarse_belief", kCoarseSize, "whole-map belief 8 x 8, share x 8"},
                {"uav", 4, "x / W, y / H, t / T, L / r"},
                {"rays", kRays, "obstacle and wall distance over 2 L"},
                {"belief_peak", 3, "unit direction and distance to the discounted peak"},
                {"visited", 1, "share of targets visited"},
                {"targets", kTargetSlots * kPerTarget, "8 slots: unvisited, in sight, last offset / r, age / T"}};
    return l;
}

const std::vector<float>& SearchObservation::build() {
    obs_.assign(size_t(L::kSize), 0.0f);
    const Belief* b = k_.belief();
    belief_ = b ? b->combined() : std::vector<float>();
    mass_ = 0;
    for (float v : belief_) mass_ += v;
    crop(obs_.data());
    coarse(obs_.data() + L::kImageSize);
    vector(obs_.data() + L::kImageSize + L::kCoarseSize);
    return obs_;
}

void SearchObservation::crop(float* out) {
    const World& w = k_.world();
    const BeliefModel* m = k_.mission().belief();
    const double c = k_.detector().radius() / 3.0, half = 0.5 * L::kCrop;
    const Vec2 u = k_.uav();
    // Belief cells are binned by their centre into crop cells.
    if (m && mass_ > 0) {
        for (size_t idx = 0; idx < belief_.size(); ++idx) {
            if (belief_[idx] <= 0) continue;
            const Vec2 p = m->center(int(idx)) - u;
            const int i = int(std::floor(p.x() / c + half)), j = int(std::floor(p.y() / c + half));
            if (i < 0 || j < 0 || i >= L::kCrop || j >= L::kCrop) continue;
            out[j * L::kCrop + i] += float(belief_[idx] / mass_);
        }
        for (int k = 0; k < L::kCrop * L::kCrop; ++k) out[k] = std::min(1.0f, 30.0f * out[k]);
    }
    float* occ = out + L::kCrop * L::kCrop;
    for (int j = 0; j < L::kCrop; ++j)
        for (int i = 0; i < L::kCrop; ++i) {
            const Vec2 p = u + Vec2((i + 0.5 - half) * c, (j + 0.5 - half) * c);
            occ[j * L::kCrop + i] = !w.inside(p) || !w.isFree(p, 0.0) ? 1.0f : 0.0f;
        }
}

void SearchObservation::coarse(float* out) {
    const BeliefModel* m = k_.mission().belief();
    if (!m || mass_ <= 0) return;
    const Scenario& s = k_.scenario();
    for (size_t idx = 0; idx < belief_.size(); ++idx) {
        if (belief_[idx] <= 0) continue;
        const Vec2 p = m->center(int(idx));
        const int i = std::clamp(int(p.x() / s.world.width * L::kCoarse), 0, L::kCoarse - 1);
        const int j = std::clamp(int(p.y() / s.world.height * L::kCoarse), 0, L::kCoarse - 1);
        out[j * L::kCoarse + i] += float(belief_[idx] / mass_);
    }
    for (int k = 0; k < L::kCoarseSize; ++k) out[k] = std::min(1.0f, 8.0f * out[k]);
}

void SearchObservation::vector(float* o) {
    const Scenario& s = k_.scenario();
    const Vec2 u = k_.uav();
    const double r = k_.detector().radius(), Lm = s.uav.maxStep, T = s.episode.maxSteps;
    *o++ = float(u.x() / s.world.width);
    *o++ = float(u.y() / s.world.height);
    *o++ = float(k_.t() / T);
    *o++ = float(std::min(4.0, Lm / r));
    for (int k = 0; k < L::kRays; ++k) {
        const double a = 2.0 * kPi * k / L::kRays;
        *o++ = float(k_.world().rayWithWalls(u, Vec2(std::cos(a), std::sin(a)), 2 * Lm) / (2 * Lm));
    }
    const BeliefModel* m = k_.mission().belief();
    const int peak = m && mass_ > 0 ? beliefPeak(*m, belief_, u, 0.05) : -1;
    if (peak >= 0) {
        const Vec2 d = m->center(peak) - u;
        const double n = d.norm();
        *o++ = n > 1e-9 ? float(d.x() / n) : 0.0f;
        *o++ = n > 1e-9 ? float(d.y() / n) : 0.0f;
        *o++ = float(std::min(1.0, n / std::max(s.world.width, s.world.height)));
    } else {
        o += 3;
    }
    const size_t H = k_.targetCount();
    int visited = 0;
    for (size_t i = 0; i < H; ++i) visited += k_.visited(i);
    *o++ = H ? float(visited) / float(H) : 0.0f;
    // Slots: unvisited targets first, those in sight before those not, then the rest.
    std::vector<size_t> order;
    for (size_t i = 0; i < H; ++i)
        if (!k_.visited(i)) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return k_.seenNow(a) > k_.seenNow(b); });
    for (size_t slot = 0; slot < size_t(L::kTargetSlots) && slot < order.size(); ++slot) {
        const size_t i = order[slot];
        const bool known = k_.lastSeenStep(i) >= 0;
        const Vec2 d = known ? Vec2((k_.lastSeenPosition(i) - u) / r) : Vec2(0, 0);
        *o++ = 1.0f;
        *o++ = k_.seenNow(i) ? 1.0f : 0.0f;
        *o++ = known ? float(std::clamp(d.x(), -4.0, 4.0)) : 0.0f;
        *o++ = known ? float(std::clamp(d.y(), -4.0, 4.0)) : 0.0f;
        *o++ = known ? float(std::min(1.0, (k_.t() - k_.lastSeenStep(i)) / T)) : 1.0f;
    }
}

}  // namespace seeker
