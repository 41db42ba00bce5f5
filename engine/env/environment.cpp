#include "env/environment.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace seeker {

Action actionFromUnit(double ux, double uy, double maxStep) {
    const double n = std::sqrt(ux * ux + uy * uy);
    Action a;
    a.length = maxStep * std::min(1.0, n);
    a.heading = n > 0 ? std::atan2(uy, ux) : 0.0;
    if (a.heading < 0) a.heading += 2 * kPi;
    return a;
}

int ObservationLayout::size() const {
    int n = 0;
    for (const auto& b : blocks) n += b.size;
    return n;
}

int ObservationLayout::offset(const std::string& name) const {
    int n = 0;
    for (const auto& b : blocks) {
        if (b.name == name) return n;
        n += b.size;
    }
    return -1;
}

std::string ObservationLayout::signature() const {
    std::ostringstream os;
    os << "seeker-obs/1";
    for (const auto& b : blocks) {
        os << ' ' << b.name << ':';
        if (b.name == "targets")
            os << b.size / kPerTarget << 'x' << kPerTarget;
        else
            os << b.size;
    }
    return os.str();
}

Environment::Environment(Scenario scenario)
    : s_(std::move(scenario)),
      world_(std::make_unique<World>(s_)),
      planner_(std::make_unique<TargetPlanner>(s_, *world_)),
      detector_(s_.sensing),
      dMax_(detector_.dMax()) {
    const int h = s_.targets.count;
    layout_.blocks = {
        {"uav_position", 2, "UAV position divided by the world size (x/X, y/Y)"},
        {"time", 1, "step t divided by the episode length T"},
        {"targets", h * ObservationLayout::kPerTarget,
         "per target: seen now, D/D_max, dx/r, dy/r (seen now, else 0), visited, ever seen, "
         "last-seen dx, dy divided by the world's larger side, steps since seen / T"},
        {"rays", s_.sensing.rays, "distance to the nearest obstacle or edge along evenly spaced rays, divided by r"},
    };
    for (int k = 0; k < s_.sensing.rays; ++k) {
        const double ang = 2.0 * kPi * double(k) / double(s_.sensing.rays);
        rayDirs_.emplace_back(std::cos(ang), std::sin(ang));
    }
    obs_.assign(size_t(layout_.size()), 0.0f);
}

int Environment::visitedCount() const {
    return int(std::count_if(visitedStep_.begin(), visitedStep_.end(), [](int v) { return v >= 0; }));
}

void Environment::reset(uint64_t seed) {
    seed_ = seed;
    plan_ = planner_->plan(seed);
    motion_.reset(&plan_, s_.targets.motion);
    uav_ = s_.uav.start;
    t_ = 0;
    hits_ = 0;
    done_ = false;
    const size_t h = plan_.routes.size();
    conf_.assign(h, 0.0);
    visitedStep_.assign(h, -1);
    lastSeenStep_.assign(h, -1);
    lastSeenPos_.assign(h, Vec2(0, 0));
    prevSeenDist_.assign(h, -1.0);
    sense();
    for (size_t i = 0; i < h; ++i)
        if (detector_.visits(conf_[i])) visitedStep_[i] = 0;
    done_ = visitedCount() == int(h);
    for (size_t i = 0; i < h; ++i)
        if (visitedStep_[i] < 0 && conf_[i] > 0) prevSeenDist_[i] = (motion_.position(i) - uav_).norm();
    buildObservation();
}

void Environment::sense() {
    for (size_t i = 0; i < conf_.size(); ++i) {
        const Vec2 p = motion_.position(i);
        conf_[i] = detector_.sense(*world_, uav_, p);
        if (conf_[i] > 0) {
            lastSeenStep_[i] = t_;
            lastSeenPos_[i] = p;
        }
    }
}

StepResult Environment::step(const Action& a) {
    StepResult r;
    if (done_) {
        r.terminated = visitedCount() == int(conf_.size());
        r.truncated = !r.terminated;
        return r;
    }
    const double l = std::clamp(std::isfinite(a.length) ? a.length : 0.0, 0.0, s_.uav.maxStep);
    const double th = std::isfinite(a.heading) ? a.heading : 0.0;
    r.info.applied = Action{l, th};
    const Vec2 wanted = uav_ + l * Vec2(std::cos(th), std::sin(th));
    const SweepResult mv = world_->sweep(uav_, wanted, s_.uav.bodyRadius);
    r.info.distance = (mv.end - uav_).norm();
    r.info.obstacleHit = mv.hit;
    r.info.obstacle = mv.obstacle;
    r.info.clampedAtEdge = mv.clamped;
    uav_ = mv.end;
    ++t_;
    if (mv.hit) ++hits_;

    motion_.step();
    sense();

    const RewardConfig& rc = s_.reward;
    const bool shaped = rc.variant == RewardVariant::Shaped;
    for (size_t i = 0; i < conf_.size(); ++i) {
        if (visitedStep_[i] < 0 && detector_.visits(conf_[i])) {
            visitedStep_[i] = t_;
            r.info.newlyVisited.push_back(int(i));
        }
    }
    // Progress toward the nearest unvisited target in sight, measured only from what is seen.
    if (shaped) {
        int nearest = -1;
        double nearestDist = 0;
        for (size_t i = 0; i < conf_.size(); ++i) {
            if (visitedStep_[i] >= 0 || conf_[i] <= 0) continue;
            const double d = (motion_.position(i) - uav_).norm();
            if (nearest < 0 || d < nearestDist) {
                nearest = int(i);
                nearestDist = d;
            }
        }
        if (nearest >= 0 && prevSeenDist_[size_t(nearest)] >= 0)
            r.terms.progress = rc.progressWeight * (prevSeenDist_[size_t(nearest)] - nearestDist);
    }
    for (size_t i = 0; i < conf_.size(); ++i)
        prevSeenDist_[i] = (visitedStep_[i] < 0 && conf_[i] > 0) ? (motion_.position(i) - uav_).norm() : -1.0;

    for (size_t i = 0; i < conf_.size(); ++i)
        if (visitedStep_[i] < 0) r.terms.target -= dMax_ - conf_[i];
    if (mv.hit) r.terms.obstacle = -rc.chi;
    const double m = s_.uav.boundaryMargin;
    r.info.nearBoundary = uav_.x() < m || uav_.y() < m || uav_.x() > s_.world.width - m || uav_.y() > s_.world.height - m;
    if (r.info.nearBoundary) r.terms.boundary = -rc.boundaryFactor * rc.chi;
    if (shaped) r.terms.visit = rc.visitBonus * double(r.info.newlyVisited.size());
    r.reward = r.terms.total();

    r.terminated = visitedCount() == int(conf_.size());
    r.truncated = !r.terminated && t_ >= s_.episode.maxSteps;
    done_ = r.terminated || r.truncated;
    buildObservation();
    return r;
}

void Environment::buildObservation() {
    float* o = obs_.data();
    const double X = s_.world.width, Y = s_.world.height;
    const double r = s_.sensing.foRadius;
    const double T = s_.episode.maxSteps;
    const double side = std::max(X, Y);
    *o++ = float(uav_.x() / X);
    *o++ = float(uav_.y() / Y);
    *o++ = float(t_ / T);
    for (size_t i = 0; i < conf_.size(); ++i) {
        const bool seen = conf_[i] > 0;
        const Vec2 rel = seen ? Vec2((motion_.position(i) - uav_) / r) : Vec2(0, 0);
        const bool known = lastSeenStep_[i] >= 0;
        const Vec2 last = known ? Vec2((lastSeenPos_[i] - uav_) / side) : Vec2(0, 0);
        *o++ = seen ? 1.0f : 0.0f;
        *o++ = float(conf_[i] / dMax_);
        *o++ = float(rel.x());
        *o++ = float(rel.y());
        *o++ = visitedStep_[i] >= 0 ? 1.0f : 0.0f;
        *o++ = known ? 1.0f : 0.0f;
        *o++ = float(last.x());
        *o++ = float(last.y());
        *o++ = known ? float(std::min(1.0, (t_ - lastSeenStep_[i]) / T)) : 1.0f;
    }
    for (const Vec2& d : rayDirs_) *o++ = float(world_->rayWithWalls(uav_, d, r) / r);
}

}  // namespace seeker
