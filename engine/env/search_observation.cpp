#include "env/search_observation.h"

#include "core/format.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

namespace seeker {

using L = SearchObservationLayout;
using F = ScaleFreeObservationLayout;
using F4 = ForecastObservationLayout;
using F5 = LastMoveObservationLayout;

namespace {

// A share of the belief's mass on a log scale: 0 for none, 1 for all of it, 0.1 for 0.1 %.
float logShare(double s) {
    static const double kNorm = std::log1p(1000.0);
    return float(std::min(1.0, std::log1p(1000.0 * std::max(0.0, s)) / kNorm));
}

// A distance in units of r on a log scale: 0 at 0, 1 at 200 r and beyond.
float logRadii(double d, double r) {
    static const double kNorm = std::log1p(200.0);
    return float(std::min(1.0, std::log1p(std::max(0.0, d) / r) / kNorm));
}

// The whole-map summary's cell (of cells a side) of belief column or row k: its centre's, as
// BeliefModel::center puts it, over the world's side.
int summaryCell(const BeliefModel& m, size_t k, double side, int cells) {
    return std::clamp(int((double(k) + 0.5) * m.cell() / side * cells), 0, cells - 1);
}

// Each version's image and size, in version order from kOldestSearchObservation.
struct LayoutSizes {
    int channels, cells, imageSize, size;
    ObservationLayout (*layout)();
};
constexpr LayoutSizes kSizes[] = {{L::kCropChannels, L::kCrop, L::kImageSize, L::kSize, &L::layout},
                                  {F::kChannels, F::kCells, F::kImageSize, F::kSize, &F::layout},
                                  {F4::kChannels, F4::kCells, F4::kImageSize, F4::kSize, &F4::layout},
                                  {F5::kChannels, F5::kCells, F5::kImageSize, F5::kSize, &F5::layout}};
static_assert(std::size(kSizes) == size_t(kNewestSearchObservation - kOldestSearchObservation + 1), "one row per known version");

// The bounds of a value pair both signed, at +-bound.
void signedPair(SearchObservationShape& s, int offset, float bound) {
    s.low[size_t(offset)] = s.low[size_t(offset + 1)] = -bound;
    s.high[size_t(offset)] = s.high[size_t(offset + 1)] = bound;
}

SearchObservationShape makeShape(int version) {
    const LayoutSizes& z = kSizes[version - kOldestSearchObservation];
    SearchObservationShape s;
    s.version = version;
    s.channels = z.channels, s.cells = z.cells, s.imageSize = z.imageSize, s.size = z.size;
    s.layout = z.layout();
    s.restSize = s.size - s.imageSize;
    s.low.assign(size_t(s.size), 0.0f);
    s.high.assign(size_t(s.size), 1.0f);
    // The signed values, by block: the peak's direction, the home direction (v3 on), the
    // sightings' offsets (capped at 4 radii) and the last move (v5).
    s.high[size_t(s.layout.offset("uav") + 3)] = 4.0f;  // the step length over the sensing radius, capped at 4
    signedPair(s, s.layout.offset("belief_peak"), 1.0f);
    if (const int e = s.layout.offset("endurance"); e >= 0) signedPair(s, e + 2, 1.0f);
    if (const int m = s.layout.offset("last_move"); m >= 0) signedPair(s, m, 1.0f);
    const int targets = s.layout.offset("targets"), per = version == 2 ? L::kPerTarget : F::kPerTarget;
    for (int slot = 0; slot < L::kTargetSlots; ++slot) signedPair(s, targets + slot * per + 2, 4.0f);
    return s;
}

}  // namespace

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

ObservationLayout ScaleFreeObservationLayout::layout() {
    ObservationLayout l;
    l.version = 3;
    l.perTarget = kPerTarget;
    l.blocks = {{"scales", kImageSize, "3 egocentric maps 11 x 11 of r/2, 2r, 8r: belief share (log), blocked share"},
                {"coarse_belief", kCoarseSize, "whole-map belief 8 x 8, share (log)"},
                {"uav", 5, "x / W, y / H, t / T, L / r, side / r (log)"},
                {"rays", kRays, "obstacle and wall distance over 2 L"},
                {"belief_peak", 3, "unit direction, distance / r (log) to the discounted peak"},
                {"mass_in_maps", kScales, "share of the belief inside each egocentric map"},
                {"visited", 1, "share of targets visited"},
                {"endurance", kEndurance, "limited, share left, unit direction home, way home / range left"},
                {"targets", kTargetSlots * kPerTarget, "8 slots: unvisited, in sight, last offset / r, age / T"}};
    return l;
}

ObservationLayout ForecastObservationLayout::layout() {
    ObservationLayout l = ScaleFreeObservationLayout::layout();
    l.version = 4;
    l.blocks[0] = {"scales", kImageSize, "3 egocentric maps 11 x 11 of r/2, 2r, 8r: belief share (log), blocked share, forecast share (log)"};
    return l;
}

ObservationLayout LastMoveObservationLayout::layout() {
    ObservationLayout l = ForecastObservationLayout::layout();
    l.version = 5;
    l.blocks.push_back({"last_move", kLastMove, "the UAV's displacement over its last step / L (x, y)"});
    return l;
}

const SearchObservationShape& searchObservationShape(int version) {
    static const std::vector<SearchObservationShape> shapes = [] {
        std::vector<SearchObservationShape> v;
        for (int k = kOldestSearchObservation; k <= kNewestSearchObservation; ++k) v.push_back(makeShape(k));
        return v;
    }();
    return shapes[size_t((knownSearchObservation(version) ? version : 3) - kOldestSearchObservation)];
}

int searchObservationVersionOf(const std::string& signature) {
    for (int v = kOldestSearchObservation; v <= kNewestSearchObservation; ++v)
        if (signature == searchObservationShape(v).layout.signature()) return v;
    return 0;
}

std::string searchObservationVersions() {
    std::vector<std::string> versions;
    for (int v = kOldestSearchObservation; v <= kNewestSearchObservation; ++v) versions.push_back(std::to_string(v));
    return wordList(versions);
}

SearchObservation::SearchObservation(UavKnowledge k, int version) : k_(k), version_(knownSearchObservation(version) ? version : 3) {}
SearchObservation::~SearchObservation() = default;
SearchObservation::SearchObservation(SearchObservation&&) noexcept = default;

const std::vector<float>& SearchObservation::build() {
    const SearchObservationShape& shape = searchObservationShape(version_);
    obs_.assign(size_t(shape.size), 0.0f);
    const Belief* b = k_.belief();
    const BeliefModel* m = k_.mission().belief();
    if (b && m) {
        support_ = b->combineInto(*m, belief_, support_);
    } else {
        belief_.clear();
        support_ = {};
    }
    float* o = obs_.data();
    if (version_ == 2) {
        mass_ = supportMass();
        crop(o);
        coarse(o + L::kImageSize);
        vector(o + L::kImageSize + L::kCoarseSize);
    } else {
        binBelief();
        scaleMaps(o);
        coarseSummary(o + shape.imageSize);
        scaleFreeVector(o + shape.imageSize + F::kCoarseSize);
    }
    return obs_;
}

// The combined belief's mass: the support's cells in the belief's order, as a plain sum over the
// whole grid adds them (the cells outside hold none), so the same to the bit.
double SearchObservation::supportMass() const {
    const BeliefModel* m = k_.mission().belief();
    if (!m) return 0;
    const size_t nx = size_t(m->nx());
    double mass = 0;
    for (int j = support_.j0; j <= support_.j1; ++j) {
        const float* row = &belief_[size_t(j) * nx];
        for (int i = support_.i0; i <= support_.i1; ++i) mass += row[i];
    }
    return mass;
}

double SearchObservation::scaleCell(int scale) const { return F::kFirstCell * k_.detector().radius() * std::pow(double(F::kScaleStep), scale); }

// The mass first (supportMass), then each row's shares, each divided once: every map
// cell and each map's share sum the same values in the same order as binning every belief cell on
// its own does, to the bit (tests/engine/test_search_observation.cpp).
void SearchObservation::binBelief() {
    constexpr int plane = F::kCells * F::kCells;
    binned_.assign(size_t(F::kScales * plane + F::kCoarseSize), 0.0f);
    for (double& v : inMap_) v = 0;
    mass_ = 0;
    const BeliefModel* m = k_.mission().belief();
    if (!m || support_.empty()) return;
    const size_t nx = size_t(m->nx()), ny = size_t(m->ny());
    const int i0 = support_.i0, i1 = support_.i1;
    const double mass = mass_ = supportMass();
    if (mass <= 0) return;
    mapIndices(*m);
    // The support's columns cut where any map's cell changes: within a segment each map's cell
    // is one (or none), so its sums run in registers.
    segments_.clear();
    for (int c = i0; c <= i1; ++c) {
        bool same = c > i0;
        for (int g = 0; g < kBinnedMaps && same; ++g) same = colOf_[size_t(g) * nx + size_t(c)] == colOf_[size_t(g) * nx + size_t(c) - 1];
        if (!same) segments_.push_back({c, c});
        segments_.back().last = c;
    }
    rowMax_.assign(ny, 0.0f);
    for (int j = support_.j0; j <= support_.j1; ++j) {
        const float* row = &belief_[size_t(j) * nx];
        float largest = 0;
        for (const Segment& seg : segments_) {
            // Each map's bin for this segment and row, or none.
            float* bin[kBinnedMaps];
            float acc[kBinnedMaps];
            for (int g = 0; g < kBinnedMaps; ++g) {
                const int ci = colOf_[size_t(g) * nx + size_t(seg.first)], cj = rowOf_[size_t(g) * ny + size_t(j)];
                const int cells = g < F::kScales ? F::kCells : F::kCoarse;
                bin[g] = ci >= 0 && cj >= 0 ? &binned_[size_t(g * plane + cj * cells + ci)] : nullptr;
                acc[g] = bin[g] ? *bin[g] : 0.0f;
            }
            double in[F::kScales];
            std::copy(std::begin(inMap_), std::end(inMap_), in);
            for (int i = seg.first; i <= seg.last; ++i) {
                const float b = row[i];
                if (b <= 0) continue;
                largest = std::max(largest, b);
                const double share = b / mass;
                for (int sc = 0; sc < F::kScales; ++sc)
                    if (bin[sc]) acc[sc] += float(share), in[sc] += share;
                if (bin[F::kScales]) acc[F::kScales] += float(share);
            }
            for (int g = 0; g < kBinnedMaps; ++g)
                if (bin[g]) *bin[g] = acc[g];
            for (int sc = 0; sc < F::kScales; ++sc) inMap_[sc] = in[sc];
        }
        rowMax_[size_t(j)] = largest;
    }
}

// The map cell of each belief column and row (-1 outside the map): for the egocentric maps the
// cell of a belief cell's centre relative to the UAV (BeliefModel::center's arithmetic), for the
// summary its share of the world's side, found once per column and row.
void SearchObservation::mapIndices(const BeliefModel& m) {
    const size_t nx = size_t(m.nx()), ny = size_t(m.ny());
    const Vec2 u = k_.uav();
    const Scenario& s = k_.scenario();
    colOf_.resize(kBinnedMaps * nx);
    rowOf_.resize(kBinnedMaps * ny);
    for (int sc = 0; sc < F::kScales; ++sc) {
        const double cell = scaleCell(sc), half = 0.5 * F::kCells;
        const auto index = [&](size_t k, double from) {
            const int i = int(std::floor(((double(k) + 0.5) * m.cell() - from) / cell + half));
            return i < 0 || i >= F::kCells ? -1 : i;
        };
        for (size_t c = 0; c < nx; ++c) colOf_[size_t(sc) * nx + c] = index(c, u.x());
        for (size_t r = 0; r < ny; ++r) rowOf_[size_t(sc) * ny + r] = index(r, u.y());
    }
    for (size_t c = 0; c < nx; ++c) colOf_[size_t(F::kScales) * nx + c] = summaryCell(m, c, s.world.width, F::kCoarse);
    for (size_t r = 0; r < ny; ++r) rowOf_[size_t(F::kScales) * ny + r] = summaryCell(m, r, s.world.height, F::kCoarse);
}

void SearchObservation::coarseSummary(float* out) const {
    if (mass_ <= 0) return;
    const float* bins = &binned_[size_t(F::kScales * F::kCells * F::kCells)];
    for (int k = 0; k < F::kCoarseSize; ++k) out[k] = logShare(bins[k]);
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

// Version 2's whole-map belief: the share in each coarse cell, times 8, capped at 1.
void SearchObservation::coarse(float* out) {
    const BeliefModel* m = k_.mission().belief();
    if (!m || mass_ <= 0) return;
    const Scenario& s = k_.scenario();
    // The coarse cell of each belief column and row, found once per column and row.
    constexpr int cells = L::kCoarse;
    colOf_.resize(size_t(m->nx()));
    rowOf_.resize(size_t(m->ny()));
    for (size_t c = 0; c < colOf_.size(); ++c) colOf_[c] = summaryCell(*m, c, s.world.width, cells);
    for (size_t r = 0; r < rowOf_.size(); ++r) rowOf_[r] = summaryCell(*m, r, s.world.height, cells);
    forEachBeliefCell(m->nx(),
                      [&](size_t idx, int col, int row) { out[rowOf_[size_t(row)] * cells + colOf_[size_t(col)]] += float(belief_[idx] / mass_); });
    for (int k = 0; k < cells * cells; ++k) out[k] = std::min(1.0f, 8.0f * out[k]);
}

float* SearchObservation::rays(float* o) {
    const Vec2 u = k_.uav();
    const double Lm = k_.scenario().uav.maxStep;
    for (int k = 0; k < L::kRays; ++k) {
        const double a = 2.0 * kPi * k / L::kRays;
        *o++ = float(k_.world().rayWithWalls(u, Vec2(std::cos(a), std::sin(a)), 2 * Lm) / (2 * Lm));
    }
    return o;
}

// The direction to the belief's distance-discounted peak and its distance: over the world's side
// (version 2) or over r on a log scale (version 3).
float* SearchObservation::peak(float* o, bool scaleFree) {
    const Scenario& s = k_.scenario();
    const Vec2 u = k_.uav();
    const BeliefModel* m = k_.mission().belief();
    const int at = m && mass_ > 0 ? beliefPeak(*m, belief_, u, 0.05, support_, version_ == 2 ? nullptr : rowMax_.data()) : -1;
    if (at < 0) return o + 3;
    const Vec2 d = m->center(at) - u;
    const double n = d.norm();
    *o++ = n > 1e-9 ? float(d.x() / n) : 0.0f;
    *o++ = n > 1e-9 ? float(d.y() / n) : 0.0f;
    *o++ = scaleFree ? logRadii(n, k_.detector().radius()) : float(std::min(1.0, n / std::max(s.world.width, s.world.height)));
    return o;
}

// Slots: unvisited targets first, those in sight before those not, then the rest.
float* SearchObservation::targetSlots(float* o) {
    const Vec2 u = k_.uav();
    const double r = k_.detector().radius(), T = k_.scenario().episode.maxSteps;
    const size_t H = k_.targetCount();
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
    return o + L::kPerTarget * std::max(0, L::kTargetSlots - int(order.size()));
}

void SearchObservation::vector(float* o) {
    const Scenario& s = k_.scenario();
    const Vec2 u = k_.uav();
    *o++ = float(u.x() / s.world.width);
    *o++ = float(u.y() / s.world.height);
    *o++ = float(k_.t() / double(s.episode.maxSteps));
    *o++ = float(std::min(4.0, s.uav.maxStep / k_.detector().radius()));
    o = rays(o);
    o = peak(o, false);
    const size_t H = k_.targetCount();
    int visited = 0;
    for (size_t i = 0; i < H; ++i) visited += k_.visited(i);
    *o++ = H ? float(visited) / float(H) : 0.0f;
    targetSlots(o);
}

// ---- seeker-obs/3 ----

// The blocked cells at about r/2 a side (at most 512 per side), as a summed-area table.
void SearchObservation::buildBlockedRaster() {
    const Scenario& s = k_.scenario();
    const World& w = k_.world();
    rasterCell_ = std::max(F::kFirstCell * k_.detector().radius(), std::max(s.world.width, s.world.height) / 512.0);
    nx_ = std::max(1, int(std::ceil(s.world.width / rasterCell_)));
    ny_ = std::max(1, int(std::ceil(s.world.height / rasterCell_)));
    sat_.assign(size_t(nx_ + 1) * size_t(ny_ + 1), 0);
    const auto at = [&](int i, int j) -> int& { return sat_[size_t(j) * size_t(nx_ + 1) + size_t(i)]; };
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
            const Vec2 p((i + 0.5) * rasterCell_, (j + 0.5) * rasterCell_);
            const int blocked = !w.inside(p) || !w.isFree(p, 0.0) ? 1 : 0;
            at(i + 1, j + 1) = blocked + at(i, j + 1) + at(i + 1, j) - at(i, j);
        }
}

// The share of the box [x0, x1] x [y0, y1] blocked: raster cells by their centre, outside the
// world blocked.
double SearchObservation::blockedShare(double x0, double y0, double x1, double y1) const {
    const int i0 = int(std::floor(x0 / rasterCell_ + 0.5)), i1 = int(std::floor(x1 / rasterCell_ + 0.5));
    const int j0 = int(std::floor(y0 / rasterCell_ + 0.5)), j1 = int(std::floor(y1 / rasterCell_ + 0.5));
    const double total = double(std::max(1, i1 - i0)) * double(std::max(1, j1 - j0));
    const int a0 = std::clamp(i0, 0, nx_), a1 = std::clamp(std::max(i1, i0 + 1), 0, nx_);
    const int b0 = std::clamp(j0, 0, ny_), b1 = std::clamp(std::max(j1, j0 + 1), 0, ny_);
    const auto at = [&](int i, int j) { return sat_[size_t(j) * size_t(nx_ + 1) + size_t(i)]; };
    const double inside = double(a1 - a0) * double(b1 - b0);
    const double blockedInside = double(at(a1, b1) - at(a0, b1) - at(a1, b0) + at(a0, b0));
    return std::clamp((total - inside + blockedInside) / total, 0.0, 1.0);
}

// Each scale's blocked channel: the finest by the cell's centre point, the others by the raster.
void SearchObservation::blockedChannel(float* out, double cell, int scale) {
    const World& w = k_.world();
    const Vec2 u = k_.uav();
    const double half = 0.5 * F::kCells;
    for (int j = 0; j < F::kCells; ++j)
        for (int i = 0; i < F::kCells; ++i) {
            const double x0 = u.x() + (i - half) * cell, y0 = u.y() + (j - half) * cell;
            if (scale == 0) {
                const Vec2 p(x0 + 0.5 * cell, y0 + 0.5 * cell);
                out[j * F::kCells + i] = !w.inside(p) || !w.isFree(p, 0.0) ? 1.0f : 0.0f;
            } else {
                out[j * F::kCells + i] = float(blockedShare(x0, y0, x0 + cell, y0 + cell));
            }
        }
}

void SearchObservation::scaleMaps(float* out) {
    if (sat_.empty()) buildBlockedRaster();
    const int plane = F::kCells * F::kCells;
    const int per = version_ >= 4 ? F4::kPerScale : 2;  // channels per scale: belief, blocked (, forecast)
    double cells[F::kScales];
    for (int sc = 0; sc < F::kScales; ++sc) {
        cells[sc] = scaleCell(sc);
        if (mass_ <= 0) continue;
        const float* bins = &binned_[size_t(sc * plane)];
        float* map = out + per * sc * plane;
        for (int k = 0; k < plane; ++k) map[k] = logShare(bins[k]);
    }
    for (int sc = 0; sc < F::kScales; ++sc) blockedChannel(out + (per * sc + 1) * plane, cells[sc], sc);
    if (version_ >= 4) forecastChannels(out, cells);
}

// Each map's third channel: the particles' weight share in its cells, predicted to the steps the
// UAV needs to fly half the map's reach.
void SearchObservation::forecastChannels(float* out, const double* cells) {
    const uint64_t seed = k_.episodeSeed();
    if (!particles_) particles_ = std::make_unique<TargetParticles>(k_, TargetParticles::countFor(k_.scenario(), F4::kParticles));
    if (particlesT_ < 0 || seed != particlesSeed_ || k_.t() < particlesT_) {
        particles_->reset(seed);
        particlesSeed_ = seed, particlesT_ = -1;
    }
    if (k_.t() != particlesT_) particles_->update(k_);
    particlesT_ = k_.t();
    const double L = std::max(1e-9, k_.scenario().uav.maxStep), half = 0.5 * F::kCells;
    std::vector<int> steps(F::kScales);
    for (int sc = 0; sc < F::kScales; ++sc) steps[size_t(sc)] = std::clamp(int(std::ceil(0.5 * half * cells[sc] / L)), 0, F4::kMaxForecast);
    particles_->predictAt(steps, forecast_);
    const size_t n = particles_->size();
    const std::vector<float>& w = particles_->weights();
    const Vec2 u = k_.uav();
    const int plane = F::kCells * F::kCells;
    for (int sc = 0; sc < F::kScales; ++sc) {
        float* ch = out + (F4::kPerScale * sc + 2) * plane;
        for (size_t i = 0; i < n; ++i) {
            const Vec2 p = forecast_[size_t(sc) * n + i] - u;
            const int ci = int(std::floor(p.x() / cells[sc] + half)), cj = int(std::floor(p.y() / cells[sc] + half));
            if (ci < 0 || cj < 0 || ci >= F::kCells || cj >= F::kCells) continue;
            ch[cj * F::kCells + ci] += w[i];
        }
        for (int k = 0; k < plane; ++k) ch[k] = logShare(ch[k]);
    }
}

// Limited or not, the share of the range left, the unit direction home and the straight way
// home over the range left (1 when it is beyond it). Unlimited: 0, 1, the direction, 0.
float* SearchObservation::endurance(float* o) {
    const Scenario& s = k_.scenario();
    const bool limited = std::isfinite(s.uav.endurance) || s.uav.mustReturn();
    const double stepsLeft = std::max(0.0, double(s.episode.maxSteps - k_.t()));
    const double byTime = s.uav.mustReturn() ? stepsLeft * s.uav.maxStep : std::numeric_limits<double>::infinity();
    const double left = std::min(std::max(0.0, k_.enduranceLeft()), byTime);
    const double full = std::isfinite(s.uav.endurance) ? s.uav.endurance : s.episode.maxSteps * s.uav.maxStep;
    const Vec2 home = k_.launch() - k_.uav();
    const double way = home.norm();
    *o++ = limited ? 1.0f : 0.0f;
    *o++ = limited ? float(std::clamp(left / std::max(1e-9, full), 0.0, 1.0)) : 1.0f;
    *o++ = way > 1e-9 ? float(home.x() / way) : 0.0f;
    *o++ = way > 1e-9 ? float(home.y() / way) : 0.0f;
    *o++ = limited ? float(left > 1e-9 ? std::min(1.0, way / left) : 1.0) : 0.0f;
    return o;
}

void SearchObservation::scaleFreeVector(float* o) {
    const Scenario& s = k_.scenario();
    const Vec2 u = k_.uav();
    const double r = k_.detector().radius();
    *o++ = float(u.x() / s.world.width);
    *o++ = float(u.y() / s.world.height);
    *o++ = float(k_.t() / double(s.episode.maxSteps));
    *o++ = float(std::min(4.0, s.uav.maxStep / r));
    *o++ = logRadii(std::max(s.world.width, s.world.height), r);
    o = rays(o);
    o = peak(o, true);
    for (int sc = 0; sc < F::kScales; ++sc) *o++ = float(std::clamp(inMap_[sc], 0.0, 1.0));
    const size_t H = k_.targetCount();
    int visited = 0;
    for (size_t i = 0; i < H; ++i) visited += k_.visited(i);
    *o++ = H ? float(visited) / float(H) : 0.0f;
    o = endurance(o);
    o = targetSlots(o);
    if (version_ == 5) {
        const double L = std::max(1e-9, s.uav.maxStep);
        const Vec2 m = k_.lastMove();
        *o++ = float(std::clamp(m.x() / L, -1.0, 1.0));
        *o++ = float(std::clamp(m.y() / L, -1.0, 1.0));
    }
}

}  // namespace seeker
