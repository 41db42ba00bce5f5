#include "targets/route.h"

#include <algorithm>
#include <cmath>

namespace seeker {

namespace {
constexpr int kArcSamples = 12;

void appendArc(std::vector<Vec2>& out, const Vec2& a, const Vec2& c, const Vec2& b) {
    for (int k = 1; k <= kArcSamples; ++k) {
        const double t = double(k) / kArcSamples;
        const double u = 1.0 - t;
        out.push_back(u * u * a + 2 * u * t * c + t * t * b);
    }
}
}  // namespace

Route Route::polyline(std::vector<Vec2> points) {
    Route r;
    r.waypoints_ = points;
    r.pts_ = std::move(points);
    r.finish();
    return r;
}

Route Route::smoothed(const World& world, const std::vector<Vec2>& w, double smoothing, double margin, int* fallbacks) {
    Route r;
    r.waypoints_ = w;
    if (fallbacks) *fallbacks = 0;
    if (w.size() < 3 || smoothing <= 0) {
        r.pts_ = w;
        r.finish();
        return r;
    }
    r.pts_.push_back(w[0]);
    std::vector<Vec2> arc;
    for (size_t i = 1; i + 1 < w.size(); ++i) {
        const Vec2 in = w[i - 1] - w[i], out = w[i + 1] - w[i];
        const double lin = in.norm(), lout = out.norm();
        double a = std::min({smoothing, 0.5 * lin, 0.5 * lout});
        bool placed = false;
        for (int attempt = 0; attempt < 4 && a > 1e-9 && lin > 0 && lout > 0; ++attempt, a *= 0.5) {
            const Vec2 A = w[i] + a * in / lin, B = w[i] + a * out / lout;
            arc.clear();
            arc.push_back(A);
            appendArc(arc, A, w[i], B);
            bool clear = true;
            for (size_t k = 0; k + 1 < arc.size() && clear; ++k) clear = world.segmentClear(arc[k], arc[k + 1], margin);
            if (clear) {
                r.pts_.insert(r.pts_.end(), arc.begin(), arc.end());
                placed = true;
                break;
            }
            if (fallbacks && attempt == 0) ++*fallbacks;
        }
        if (!placed) r.pts_.push_back(w[i]);  // a sharp corner: the polyline itself
    }
    r.pts_.push_back(w.back());
    r.finish();
    return r;
}

void Route::finish() {
    // Drop repeated points so every piece has a length.
    std::vector<Vec2> clean;
    for (const auto& p : pts_)
        if (clean.empty() || (p - clean.back()).squaredNorm() > 1e-24) clean.push_back(p);
    if (clean.empty() && !pts_.empty()) clean.push_back(pts_.front());
    pts_ = std::move(clean);
    cum_.assign(pts_.size(), 0.0);
    for (size_t i = 1; i < pts_.size(); ++i) cum_[i] = cum_[i - 1] + (pts_[i] - pts_[i - 1]).norm();
}

Vec2 Route::at(double s) const {
    if (pts_.empty()) return {0, 0};
    if (s <= 0 || pts_.size() == 1) return pts_.front();
    if (s >= cum_.back()) return pts_.back();
    const size_t k = size_t(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin());  // cum_[k-1] <= s < cum_[k]
    const double seg = cum_[k] - cum_[k - 1];
    const double t = seg > 0 ? (s - cum_[k - 1]) / seg : 0.0;
    return pts_[k - 1] + t * (pts_[k] - pts_[k - 1]);
}

}  // namespace seeker
