#include "world/world.h"
#include "scenario/obstacle.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace seeker {

namespace {

// Shorter rays are not handed to Box2D (its float end points could coincide).
constexpr double kShortestBox2dRay = 1e-3;

b2Vec2 toB2(const Vec2& v) { return b2Vec2(float(v.x()), float(v.y())); }

class CollectCallback : public b2QueryCallback {
public:
    explicit CollectCallback(std::vector<int>& out) : out_(out) {}
    bool ReportFixture(b2Fixture* f) override {
        out_.push_back(int(f->GetUserData().pointer));
        return true;
    }

private:
    std::vector<int>& out_;
};

class ClosestRay : public b2RayCastCallback {
public:
    float fraction = 1.0f;
    float ReportFixture(b2Fixture*, const b2Vec2&, const b2Vec2&, float f) override {
        fraction = std::min(fraction, f);
        return f;  // clip the ray: only closer hits matter now
    }
};

class CountRay : public b2RayCastCallback {
public:
    std::vector<int> hits;
    float ReportFixture(b2Fixture* f, const b2Vec2&, const b2Vec2&, float) override {
        hits.push_back(int(f->GetUserData().pointer));
        return 1.0f;  // keep going: every obstacle crossed counts
    }
};

}  // namespace

std::string box2dVersion() {
    return std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." + std::to_string(b2_version.revision);
}

World::World(double width, double height, const std::vector<Obstacle>& obstacles)
    : width_(width), height_(height), b2_(std::make_unique<b2World>(b2Vec2(0.0f, 0.0f))) {
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* body = b2_->CreateBody(&def);
    shapes_.reserve(obstacles.size());
    obstacleCount_ = obstacles.size();
    for (size_t i = 0; i < obstacles.size(); ++i)
        for (auto& piece : makeShapes(obstacles[i])) {
            shapes_.push_back(std::move(piece));
            owner_.push_back(int(i));
        }
    for (size_t i = 0; i < shapes_.size(); ++i) {
        const Shape& s = shapes_[i];
        b2FixtureDef fd;
        fd.userData.pointer = uintptr_t(i);
        if (s.isCircle) {
            b2CircleShape c;
            c.m_p = toB2(s.center);
            c.m_radius = float(s.radius);
            fd.shape = &c;
            body->CreateFixture(&fd);
            continue;
        }
        // Box2D polygons hold at most b2_maxPolygonVertices: larger ones go in as a fan.
        const size_t n = s.verts.size();
        if (n <= size_t(b2_maxPolygonVertices)) {
            b2Vec2 pts[b2_maxPolygonVertices];
            for (size_t k = 0; k < n; ++k) pts[k] = toB2(s.verts[k]);
            b2PolygonShape p;
            p.Set(pts, int32(n));  // the validator guarantees strictly convex, edges >= 0.01
            fd.shape = &p;
            body->CreateFixture(&fd);
            continue;
        }
        for (size_t k = 1; k + 1 < n; ++k) {
            b2Vec2 tri[3] = {toB2(s.verts[0]), toB2(s.verts[k]), toB2(s.verts[k + 1])};
            b2PolygonShape p;
            p.Set(tri, 3);
            fd.shape = &p;
            body->CreateFixture(&fd);
        }
    }
}

World::~World() = default;

void World::candidates(const Aabb& box, std::vector<int>& out) const {
    out.clear();
    b2AABB q;
    // Box2D stores float boxes: widen by a hair so rounding never drops a candidate.
    const float pad = 1e-3f;
    q.lowerBound = b2Vec2(float(box.lo.x()) - pad, float(box.lo.y()) - pad);
    q.upperBound = b2Vec2(float(box.hi.x()) + pad, float(box.hi.y()) + pad);
    CollectCallback cb(out);
    b2_->QueryAABB(&cb, q);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
}

SweepResult World::sweep(const Vec2& from, const Vec2& to, double radius) const {
    SweepResult r;
    Vec2 delta = to - from;
    // Cut the move where it leaves the world (the centre stays inside the box).
    double tMax = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
        const double lim = axis == 0 ? width_ : height_;
        const double p = from[axis], d = delta[axis];
        if (d > 0 && p + d > lim) tMax = std::min(tMax, (lim - p) / d);
        if (d < 0 && p + d < 0) tMax = std::min(tMax, -p / d);
    }
    if (tMax < 1.0) {
        r.clamped = true;
        delta *= std::max(0.0, tMax);
    }
    Vec2 end = from + delta;
    end.x() = std::clamp(end.x(), 0.0, width_);
    end.y() = std::clamp(end.y(), 0.0, height_);
    delta = end - from;

    Aabb box{from.cwiseMin(end), from.cwiseMax(end)};
    candidates(box.inflated(radius), scratch_);
    double tHit = std::numeric_limits<double>::infinity();
    for (int idx : scratch_) {
        if (auto t = sweepDisk(shapes_[size_t(idx)], from, delta, radius)) {
            if (*t < tHit) {
                tHit = *t;
                r.obstacle = owner_[size_t(idx)];
            }
        }
    }
    if (r.obstacle >= 0) {
        r.hit = true;
        // Stop a hair before contact so the body never rests inside an obstacle.
        const double len = delta.norm();
        const double back = len > 0 ? 1e-6 / len : 0.0;
        const double t = std::max(0.0, tHit - back);
        r.end = from + t * delta;
        return r;
    }
    r.end = end;
    return r;
}

double World::rayObstacles(const Vec2& origin, const Vec2& unitDir, double maxLen) const {
    if (shapes_.empty() || maxLen <= 0) return std::max(0.0, maxLen);
    if (maxLen < kShortestBox2dRay) {
        // Box2D refuses rays whose float end points coincide: settle short ones exactly.
        double best = maxLen;
        candidates(Aabb{origin, origin}.inflated(maxLen), scratch_);
        for (int idx : scratch_)
            if (auto d = rayEnter(shapes_[size_t(idx)], origin, unitDir, maxLen)) best = std::min(best, *d);
        return best;
    }
    ClosestRay cb;
    b2_->RayCast(&cb, toB2(origin), toB2(origin + unitDir * maxLen));
    return double(cb.fraction) * maxLen;
}

double World::rayWithWalls(const Vec2& origin, const Vec2& unitDir, double maxLen) const {
    double len = maxLen;
    if (unitDir.x() > 0) len = std::min(len, (width_ - origin.x()) / unitDir.x());
    if (unitDir.x() < 0) len = std::min(len, -origin.x() / unitDir.x());
    if (unitDir.y() > 0) len = std::min(len, (height_ - origin.y()) / unitDir.y());
    if (unitDir.y() < 0) len = std::min(len, -origin.y() / unitDir.y());
    len = std::max(0.0, len);
    return rayObstacles(origin, unitDir, len);
}

int World::obstaclesCrossed(const Vec2& a, const Vec2& b) const {
    if (shapes_.empty()) return 0;
    CountRay cb;
    if ((b - a).norm() >= kShortestBox2dRay) b2_->RayCast(&cb, toB2(a), toB2(b));
    // Box2D does not report a ray that starts inside a fixture; exact shapes settle those.
    Aabb box{a.cwiseMin(b), a.cwiseMax(b)};
    candidates(box, scratch_);
    const bool shortRay = (b - a).norm() < kShortestBox2dRay;
    for (int idx : scratch_) {
        const Shape& s = shapes_[size_t(idx)];
        if (signedDistance(s, a) <= 0 || signedDistance(s, b) <= 0 || (shortRay && sweepDisk(s, a, b - a, 0.0))) cb.hits.push_back(idx);
    }
    for (int& h : cb.hits) h = owner_[size_t(h)];  // pieces of one obstacle count once
    std::sort(cb.hits.begin(), cb.hits.end());
    return int(std::unique(cb.hits.begin(), cb.hits.end()) - cb.hits.begin());
}

bool World::segmentClear(const Vec2& a, const Vec2& b, double inflate) const {
    Aabb box{a.cwiseMin(b), a.cwiseMax(b)};
    candidates(box.inflated(inflate), scratch_);
    const Vec2 d = b - a;
    for (int idx : scratch_) {
        const Shape& s = shapes_[size_t(idx)];
        if (signedDistance(s, a) <= inflate) return false;
        if (sweepDisk(s, a, d, inflate)) return false;
    }
    return true;
}

int World::obstacleNear(const Vec2& p, double clearance) const {
    Aabb box{p, p};
    candidates(box.inflated(clearance), scratch_);
    for (int idx : scratch_)
        if (signedDistance(shapes_[size_t(idx)], p) < clearance) return owner_[size_t(idx)];
    return -1;
}

std::optional<Vec2> World::sampleFree(Rng& rng, const Aabb& region, double clearance, int maxTries) const {
    for (int i = 0; i < maxTries; ++i) {
        Vec2 p(rng.uniform(region.lo.x(), region.hi.x()), rng.uniform(region.lo.y(), region.hi.y()));
        if (isFree(p, clearance)) return p;
    }
    return std::nullopt;
}

namespace {
double latticeStep(const Aabb& b) {
    const double extent = std::max(1e-9, (b.hi.x() - b.lo.x()) * (b.hi.y() - b.lo.y()));
    return std::clamp(std::sqrt(extent / 40000.0), 0.05, 1e9);
}
template <class F> void forLattice(const Aabb& b, double h, F&& f) {
    for (double y = b.lo.y() + 0.5 * h; y < b.hi.y(); y += h)
        for (double x = b.lo.x() + 0.5 * h; x < b.hi.x(); x += h) f(Vec2(x, y));
}
}  // namespace

double freeArea(const World& world, const Area& area, double clearance) {
    const Aabb b = area.bounds();
    const double h = latticeStep(b);
    size_t n = 0;
    forLattice(b, h, [&](const Vec2& p) {
        if (world.inside(p) && area.contains(p) && world.isFree(p, clearance)) ++n;
    });
    return double(n) * h * h;
}

std::optional<Vec2> sampleFreeIn(const World& world, const Area& area, double clearance, Rng& rng) {
    const Aabb b = area.bounds();
    for (int i = 0; i < 2000; ++i) {
        const Vec2 p(rng.uniform(b.lo.x(), b.hi.x()), rng.uniform(b.lo.y(), b.hi.y()));
        if (world.inside(p) && area.contains(p) && world.isFree(p, clearance)) return p;
    }
    std::vector<Vec2> free;
    forLattice(b, latticeStep(b), [&](const Vec2& p) {
        if (world.inside(p) && area.contains(p) && world.isFree(p, clearance)) free.push_back(p);
    });
    if (free.empty()) return std::nullopt;
    return free[size_t(rng.below(free.size()))];
}

}  // namespace seeker
