#include "env/target_particles.h"

#include <algorithm>
#include <cmath>

#include "targets/targets.h"

namespace seeker {

namespace {
constexpr uint64_t kStreamParticles = 0x5EC0;  // the planner's own draws, independent of the targets'
}  // namespace

TargetParticles::TargetParticles(const UavKnowledge& k, int count)
    : s_(k.scenario()),
      world_(k.world()),
      formation_(std::isfinite(k.scenario().targets.formation.startRadius) && k.scenario().targets.count > 1),
      p_(size_t(std::max(1, count))),
      goal_(p_.size()),
      w_(p_.size(), 1.0f / float(p_.size())) {}

int TargetParticles::countFor(const Scenario& s, int base) {
    if (base <= 0) return 1;
    return int(std::clamp(std::round(base * s.targets.prior.area() / 3600.0), double(base), 4000.0));
}

Vec2 TargetParticles::drawGoal() {
    const GoalArea& g = s_.goal;
    if (g.isArea) {
        if (auto q = sampleFreeIn(world_, g.area, s_.targets.route.clearance, rng_)) return *q;
        return g.area.centroid();
    }
    return g.mean + g.sigma * Vec2(rng_.normal(), rng_.normal());
}

// A fresh particle: from the prior (or near a point), with an end point from the goal.
void TargetParticles::draw(size_t i, const Vec2* near, double spread) {
    if (near) {
        const Vec2 p = *near + spread * Vec2(rng_.normal(), rng_.normal());
        p_[i] = Vec2(std::clamp(p.x(), 0.0, s_.world.width), std::clamp(p.y(), 0.0, s_.world.height));
    } else if (auto q = sampleFreeIn(world_, s_.targets.prior, s_.targets.route.clearance, rng_)) {
        p_[i] = *q;
    } else {
        p_[i] = s_.targets.prior.centroid();
    }
    goal_[i] = drawGoal();
}

void TargetParticles::reset(uint64_t seed) {
    rng_ = Rng::derived(seed, kStreamParticles);
    t_ = 0;
    lastSighting_ = -1;
    visitedKnown_.clear();
    merges_ = 0;  // an episode's comms merges count from 0
    for (size_t i = 0; i < p_.size(); ++i) draw(i, nullptr);
    std::fill(w_.begin(), w_.end(), 1.0f / float(p_.size()));
}

void TargetParticles::advance(Vec2& p, const Vec2& goal) const {
    const MotionConfig& m = s_.targets.motion;
    const Vec2 d = goal - p;
    const double left = d.norm();
    const double cap = std::isfinite(m.maxSpeed) ? m.maxSpeed : left;
    const double step = std::min(m.alpha * left, cap);
    if (left <= 1e-9) return;
    p += d * (step / left);
}

void TargetParticles::move(size_t i) {
    advance(p_[i], goal_[i]);
    if (s_.targets.motion.mode == MotionMode::Roam && (goal_[i] - p_[i]).norm() < TargetMotion::kRoamArrival) goal_[i] = drawGoal();
}

void TargetParticles::observe(const UavKnowledge& k) {
    const Detector& det = k.detector();
    const BeliefModel* m = k.mission().belief();
    const double r = det.radius();
    double sum = 0;
    for (size_t i = 0; i < p_.size(); ++i) {
        // Every UAV of a team looked (the team's sightings are shared): each one's miss counts;
        // with comms, every UAV linked to this one.
        for (int j = 0; j < k.teamSize(); ++j) {
            if (!k.linked(j)) continue;
            const Vec2& at = k.teammate(j);
            const double d = (p_[i] - at).norm();
            if (d <= r && (!det.blockedByObstacles() || !m || m->lineOfSight(at, p_[i])))
                w_[i] *= float(1.0 - det.detectionProbability(det.confidence(d)));
        }
        sum += w_[i];
    }
    if (sum <= 1e-12) return formation_ && lastSighting_ >= 0 && k.t() - lastSighting_ <= kFormationMemory ? aroundSighting(k) : fromBelief(k);
    double sq = 0;
    for (float& w : w_) {
        w = float(w / sum);
        sq += double(w) * w;
    }
    if (1.0 / sq < 0.3 * double(p_.size())) resample();
}

// Systematic resampling, each copy jittered by a unit normal and one in ten given a new end point.
void TargetParticles::resample() {
    const size_t n = p_.size();
    std::vector<Vec2> p(n), g(n);
    const double stepW = 1.0 / double(n);
    double u = rng_.uniform() * stepW, c = w_[0];
    size_t j = 0;
    for (size_t i = 0; i < n; ++i) {
        while (u > c && j + 1 < n) c += w_[++j];
        p[i] = p_[j] + 0.5 * Vec2(rng_.normal(), rng_.normal());
        g[i] = rng_.uniform() < 0.1 ? drawGoal() : goal_[j];
        u += stepW;
    }
    p_ = std::move(p);
    goal_ = std::move(g);
    std::fill(w_.begin(), w_.end(), float(stepW));
}

// No particle is left where the targets may be (the straight-line law missed an obstacle's
// detour): redraw them from the grid belief, with fresh end points.
void TargetParticles::fromBelief(const UavKnowledge& k) {
    const Belief* b = k.belief();
    const BeliefModel* m = k.mission().belief();
    std::vector<float> map = b ? b->combined() : std::vector<float>{};
    double total = 0;
    for (float v : map) total += v;
    for (size_t i = 0; i < p_.size(); ++i) {
        if (!m || total <= 0) {
            draw(i, nullptr);
            continue;
        }
        double u = rng_.uniform() * total;
        size_t c = 0;
        while (c + 1 < map.size() && (u -= map[c]) > 0) ++c;
        p_[i] = m->center(int(c)) + (rng_.uniform() - 0.5) * m->cell() * Vec2(1, 0) + (rng_.uniform() - 0.5) * m->cell() * Vec2(0, 1);
        goal_[i] = drawGoal();
    }
    std::fill(w_.begin(), w_.end(), 1.0f / float(p_.size()));
}

// Every particle seen empty since the last sighting of a formation's member: the unvisited ones
// are within the formation's radius of it, plus what they may have flown since (a missed or
// hidden member, which the grid belief, one target at a time, does not know is near).
void TargetParticles::aroundSighting(const UavKnowledge& k) {
    const MotionConfig& m = s_.targets.motion;
    const double speed = std::isfinite(m.maxSpeed) ? m.maxSpeed : k.scenario().uav.maxStep;
    const double spread = 1.0 + s_.targets.formation.radius + speed * double(k.t() - lastSighting_);
    for (size_t i = 0; i < p_.size(); ++i) draw(i, &sightingAt_, spread);
    std::fill(w_.begin(), w_.end(), 1.0f / float(p_.size()));
}

void TargetParticles::update(const UavKnowledge& k) {
    for (; t_ < k.t(); ++t_)
        for (size_t i = 0; i < p_.size(); ++i) move(i);
    // A sighting re-seeds them around the freshest one: of a target still to visit, or in a
    // formation the visit of a member (once: where the rest fly with it).
    bool left = false;
    for (size_t i = 0; i < k.targetCount(); ++i) left = left || !k.visited(i);
    visitedKnown_.resize(k.targetCount(), 0);
    int latest = -1;
    Vec2 at(0, 0);
    for (size_t i = 0; i < k.targetCount(); ++i) {
        const bool visit = formation_ && left && k.visited(i) && !visitedKnown_[i];
        if (k.visited(i)) visitedKnown_[i] = 1;
        if ((!k.visited(i) || visit) && k.lastSeenStep(i) > latest) latest = k.lastSeenStep(i), at = k.lastSeenPosition(i);
    }
    if (latest > lastSighting_) {
        lastSighting_ = latest;
        sightingAt_ = at;
        for (size_t i = 0; i < p_.size(); ++i) draw(i, &at, formation_ ? 1.0 + s_.targets.formation.radius : 1.0);
        std::fill(w_.begin(), w_.end(), 1.0f / float(p_.size()));
        for (int t = latest; t < k.t(); ++t)
            for (size_t i = 0; i < p_.size(); ++i) move(i);
        if (k.t() == latest) return;  // seen now: nothing to scale
    }
    if (k.commsMerges() > merges_) {
        merges_ = k.commsMerges();
        return fromBelief(k);
    }
    observe(k);
}

void TargetParticles::predict(int horizon, std::vector<Vec2>& out) const {
    const size_t n = p_.size();
    out.resize(size_t(horizon + 1) * n);
    for (size_t i = 0; i < n; ++i) {
        Vec2 p = p_[i];
        out[i] = p;
        for (int t = 1; t <= horizon; ++t) {
            advance(p, goal_[i]);  // no draws: a particle stays at its end point
            out[size_t(t) * n + i] = p;
        }
    }
}

// The law in closed form: a particle stays on its line to the end point, closing max_speed a step
// while alpha x the distance left is at least that, then a share alpha of what is left.
void TargetParticles::predictAt(const std::vector<int>& steps, std::vector<Vec2>& out) const {
    const MotionConfig& m = s_.targets.motion;
    const bool capped = std::isfinite(m.maxSpeed);
    const size_t n = p_.size();
    out.resize(steps.size() * n);
    int most = 0;
    for (const int t : steps) most = std::max(most, t);
    std::vector<double> decay(size_t(most) + 1, 1.0);  // (1 - alpha)^j
    for (size_t j = 1; j < decay.size(); ++j) decay[j] = decay[j - 1] * (1.0 - m.alpha);
    for (size_t i = 0; i < n; ++i) {
        const Vec2 d = goal_[i] - p_[i];
        const double left = d.norm();
        // Steps at full speed: those that start at least max_speed / alpha from the end point.
        const double full = !capped || left < m.maxSpeed / m.alpha ? 0.0 : std::floor((left - m.maxSpeed / m.alpha) / m.maxSpeed) + 1.0;
        for (size_t k = 0; k < steps.size(); ++k) {
            if (left <= 1e-9) {
                out[k * n + i] = p_[i];
                continue;
            }
            const double t = double(std::max(0, steps[k]));
            const double rest = !capped     ? left * decay[size_t(t)]
                                : t <= full ? left - t * m.maxSpeed
                                            : (left - full * m.maxSpeed) * decay[size_t(t - full)];
            out[k * n + i] = goal_[i] - d * (std::max(0.0, rest) / left);
        }
    }
}

}  // namespace seeker
