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
    os << "seeker-obs/" << version;
    for (const auto& b : blocks) {
        os << ' ' << b.name << ':';
        if (b.name == "targets")
            os << b.size / perTarget << 'x' << perTarget;
        else
            os << b.size;
    }
    return os.str();
}

namespace {
// Random streams of one episode seed (targets use 1 and 4, see targets.cpp).
constexpr uint64_t kStreamUavStart = 2;
constexpr uint64_t kStreamDetection = 3;
constexpr uint64_t kStreamTeamStart = 40;  // + k for UAV k + 1 of a team
constexpr int kTeamStartDraws = 64;
}  // namespace

Environment::Environment(std::shared_ptr<const Mission> mission)
    : mission_(std::move(mission)), planner_(mission_->scenario(), mission_->world(), mission_->routeGrid()), dMax_(mission_->detector().dMax()) {
    buildLayout();
}

Environment::Environment(Scenario scenario, MissionOptions options) : Environment(Mission::build(std::move(scenario), options)) {}

Environment::Environment(const Environment& o)
    : mission_(o.mission_),
      planner_(mission_->scenario(), mission_->world(), mission_->routeGrid()),
      layout_(o.layout_),
      dMax_(o.dMax_),
      seed_(o.seed_),
      plan_(o.plan_),
      motion_(o.motion_),
      detectionRng_(o.detectionRng_),
      belief_(o.belief_),
      uavs_(o.uavs_),
      starts_(o.starts_),
      paths_(o.paths_),
      lastMoves_(o.lastMoves_),
      uavHits_(o.uavHits_),
      t_(o.t_),
      done_(o.done_),
      sensorOff_(o.sensorOff_),
      hits_(o.hits_),
      separationHits_(o.separationHits_),
      conf_(o.conf_),
      visitedStep_(o.visitedStep_),
      lastSeenStep_(o.lastSeenStep_),
      lastSeenPos_(o.lastSeenPos_),
      prevSeenDist_(o.prevSeenDist_),
      comms_(o.comms_),
      uavConf_(o.uavConf_),
      targetPos_(o.targetPos_),
      obs_(o.obs_) {}

void Environment::buildLayout() {
    const Scenario& s = scenario();
    // Before the first reset every UAV of the team stands at (0, 0), as a UAV alone always did.
    starts_.assign(size_t(s.teamSize()), Vec2(0, 0));
    uavs_ = starts_;
    paths_.assign(starts_.size(), 0.0);
    lastMoves_.assign(starts_.size(), Vec2(0, 0));
    uavHits_.assign(starts_.size(), 0);
    const int h = s.targets.count;
    layout_.blocks = {
        {"uav_position", 2, "UAV position divided by the world size (x/X, y/Y)"},
        {"time", 1, "step t divided by the episode length T"},
        {"targets", h * ObservationLayout::kPerTarget,
         "per target: seen now, D/D_max, dx/r, dy/r (seen now, else 0), visited, ever seen, "
         "last-seen dx, dy divided by the world's larger side, steps since seen / T"},
        {"rays", Detector(s.sensing).rays(), "distance to the nearest obstacle or edge along evenly spaced rays, divided by r"},
    };
    obs_.assign(size_t(layout_.size()), 0.0f);
}

int Environment::visitedCount() const {
    return int(std::count_if(visitedStep_.begin(), visitedStep_.end(), [](int v) { return v >= 0; }));
}

Vec2 uavStartFor(const Scenario& s, const World& world, uint64_t seed) {
    if (!s.uav.startArea) return s.uav.start;
    Rng rng = Rng::derived(seed, kStreamUavStart);
    if (auto p = sampleFreeIn(world, *s.uav.startArea, s.uav.bodyRadius, rng)) return *p;
    return s.uav.start;
}

std::vector<Vec2> teamStartsFor(const Scenario& s, const World& world, uint64_t seed) {
    std::vector<Vec2> starts{uavStartFor(s, world, seed)};
    for (int k = 1; k < s.teamSize(); ++k) {
        const UavConfig& u = s.uavAt(k);
        Vec2 at = u.start;
        if (u.startArea) {
            Rng rng = Rng::derived(seed, kStreamTeamStart + uint64_t(k));
            for (int draw = 0; draw < kTeamStartDraws; ++draw) {
                const auto p = sampleFreeIn(world, *u.startArea, u.bodyRadius, rng);
                if (!p) break;
                at = *p;
                bool clear = true;
                for (int j = 0; j < k && clear; ++j) clear = (at - starts[size_t(j)]).norm() >= teamSeparation(u, s.uavAt(j));
                if (clear) break;
            }
        }
        starts.push_back(at);
    }
    return starts;
}

double closestApproach(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
    const Vec2 d0 = b0 - a0, dv = (b1 - b0) - (a1 - a0);
    const double vv = dv.squaredNorm();
    const double tau = vv > 0 ? std::clamp(-d0.dot(dv) / vv, 0.0, 1.0) : 0.0;
    return (d0 + tau * dv).norm();
}

bool Environment::lost() const {
    for (int k = 0; k < teamSize(); ++k)
        if (lost(k)) return true;
    return false;
}

void Environment::reset(uint64_t seed) {
    const Scenario& s = scenario();
    seed_ = seed;
    plan_ = planner_.plan(seed);
    motion_.reset(plan_, s.targets.motion);
    detectionRng_ = Rng::derived(seed, kStreamDetection);
    starts_ = teamStartsFor(s, world(), seed);
    uavs_ = starts_;
    paths_.assign(starts_.size(), 0.0);
    lastMoves_.assign(starts_.size(), Vec2(0, 0));
    uavHits_.assign(starts_.size(), 0);
    t_ = 0;
    hits_ = 0;
    separationHits_ = 0;
    done_ = false;
    const size_t h = plan_.routes.size();
    conf_.assign(h, 0.0);
    visitedStep_.assign(h, -1);
    lastSeenStep_.assign(h, -1);
    lastSeenPos_.assign(h, Vec2(0, 0));
    prevSeenDist_.assign(h, -1.0);
    sense();
    for (size_t i = 0; i < h; ++i)
        if (detector().visits(conf_[i])) visitedStep_[i] = 0;
    done_ = finished();
    for (size_t i = 0; i < h; ++i)
        if (visitedStep_[i] < 0 && conf_[i] > 0) prevSeenDist_[i] = (motion_.position(i) - uavs_[0]).norm();
    if (const BeliefModel* bm = mission_->belief()) belief_.reset(*bm, h);
    updateBelief(false);
    comms_.reset(*mission_, uavs_, sensed());
    buildObservation();
}

// Deterministic detection sees every target in the field of observation and in line of sight;
// probabilistic detection sees each with p = 1 - exp(-D / d_ref), one uniform draw per target
// and step from the episode seed whether or not it is in sight (so planners share the draws).
double Environment::sensedConfidence(const Mission& m, const Vec2& uav, const Vec2& p, double draw) {
    const Detector& det = m.detector();
    const double D = det.sense(m.world(), uav, p);
    return det.detects(D, draw) ? D : 0.0;
}

std::vector<double> Environment::detectionDrawsForOracle() const {
    std::vector<double> draws;
    if (!detector().probabilistic()) return draws;
    Rng rng = Rng::derived(seed_, kStreamDetection);
    draws.resize(size_t(scenario().episode.maxSteps + 1) * conf_.size());
    for (double& u : draws) u = rng.uniform();
    return draws;
}

void Environment::sense() {
    const bool probabilistic = detector().probabilistic();
    const bool perUav = teamSize() > 1 && scenario().comms;
    const size_t h = conf_.size();
    sightings_.clear();
    if (perUav) uavConf_.assign(uavs_.size() * h, 0.0), targetPos_.resize(h);
    for (size_t i = 0; i < h; ++i) {
        const Vec2 p = motion_.position(i);
        const double u = probabilistic ? detectionRng_.uniform() : 0.0;
        // A team senses with every UAV; the target's one draw is shared, so it is detected when
        // the best-placed UAV detects it.
        double D = 0.0;
        for (size_t k = 0; k < uavs_.size(); ++k) {
            const double Dk = sensorOff_ ? 0.0 : sensedConfidence(*mission_, uavs_[k], p, u);
            D = std::max(D, Dk);
            if (perUav) uavConf_[k * h + i] = Dk;
        }
        if (perUav) targetPos_[i] = p;
        conf_[i] = D;
        if (D > 0) {
            lastSeenStep_[i] = t_;
            lastSeenPos_[i] = p;
            sightings_.push_back({i, p});
        }
    }
}

StepInfo Environment::moveUav(int k, const Action& a) {
    const UavConfig& u = scenario().uavAt(k);
    Vec2& at = uavs_[size_t(k)];
    double& path = paths_[size_t(k)];
    StepInfo info;
    // A move never takes the path past the endurance (the battery ends there).
    const double l = std::clamp(std::isfinite(a.length) ? a.length : 0.0, 0.0, std::min(u.maxStep, std::max(0.0, u.endurance - path)));
    const double th = std::isfinite(a.heading) ? a.heading : 0.0;
    info.applied = Action{l, th};
    const Vec2 wanted = at + l * Vec2(std::cos(th), std::sin(th));
    const SweepResult mv = world().sweep(at, wanted, u.bodyRadius);
    lastMoves_[size_t(k)] = mv.end - at;
    info.distance = lastMoves_[size_t(k)].norm();
    info.obstacleHit = mv.hit;
    info.obstacle = mv.obstacle;
    info.clampedAtEdge = mv.clamped;
    at = mv.end;
    path += info.distance;
    if (mv.hit) ++hits_, ++uavHits_[size_t(k)];
    const double m = u.boundaryMargin;
    const Scenario& s = scenario();
    info.nearBoundary = at.x() < m || at.y() < m || at.x() > s.world.width - m || at.y() > s.world.height - m;
    return info;
}

// Two UAVs closer than their separation at any moment of the step collide: a hit for both.
void Environment::checkSeparation(const std::vector<Vec2>& before, StepResult& r) {
    const Scenario& s = scenario();
    auto infoOf = [&](int k) -> StepInfo& { return k == 0 ? r.info : r.others[size_t(k - 1)]; };
    for (int a = 0; a < teamSize(); ++a)
        for (int b = a + 1; b < teamSize(); ++b) {
            const double d = closestApproach(before[size_t(a)], uavs_[size_t(a)], before[size_t(b)], uavs_[size_t(b)]);
            if (d >= teamSeparation(s.uavAt(a), s.uavAt(b))) continue;
            ++separationHits_;
            for (int k : {a, b}) {
                infoOf(k).separationHit = true;
                ++hits_;
                ++uavHits_[size_t(k)];
            }
        }
}

void Environment::moveTargets() { motion_.step(&planner_); }

void Environment::recordVisits(StepInfo& info) {
    for (size_t i = 0; i < conf_.size(); ++i) {
        if (visitedStep_[i] < 0 && detector().visits(conf_[i])) {
            visitedStep_[i] = t_;
            info.newlyVisited.push_back(int(i));
        }
    }
}

void Environment::updateBelief(bool predict) {
    const BeliefModel* bm = mission_->belief();
    if (!bm) return;
    if (predict) belief_.predict(*bm);
    for (const Vec2& at : uavs_) belief_.observe(*bm, detector(), at, sightings_, visitedStep_);
}

RewardTerms Environment::reward(const StepInfo& info) {
    const RewardConfig& rc = scenario().reward;
    const bool shaped = rc.variant == RewardVariant::Shaped;
    RewardTerms terms;
    // Progress toward the nearest unvisited target in sight, measured only from what is seen.
    if (shaped) {
        int nearest = -1;
        double nearestDist = 0;
        for (size_t i = 0; i < conf_.size(); ++i) {
            if (visitedStep_[i] >= 0 || conf_[i] <= 0) continue;
            const double d = (motion_.position(i) - uavs_[0]).norm();
            if (nearest < 0 || d < nearestDist) {
                nearest = int(i);
                nearestDist = d;
            }
        }
        if (nearest >= 0 && prevSeenDist_[size_t(nearest)] >= 0) terms.progress = rc.progressWeight * (prevSeenDist_[size_t(nearest)] - nearestDist);
    }
    for (size_t i = 0; i < conf_.size(); ++i)
        prevSeenDist_[i] = (visitedStep_[i] < 0 && conf_[i] > 0) ? (motion_.position(i) - uavs_[0]).norm() : -1.0;
    for (size_t i = 0; i < conf_.size(); ++i)
        if (visitedStep_[i] < 0) terms.target -= dMax_ - conf_[i];
    if (info.obstacleHit || info.separationHit) terms.obstacle = -rc.chi;
    if (info.nearBoundary) terms.boundary = -rc.boundaryFactor * rc.chi;
    if (shaped) terms.visit = rc.visitBonus * double(info.newlyVisited.size());
    return terms;
}

bool Environment::finished() const {
    if (visitedCount() != int(conf_.size())) return false;
    for (int k = 0; k < teamSize(); ++k)
        if (scenario().uavAt(k).mustReturn() && !home(k)) return false;
    return true;
}

StepResult Environment::step(const Action& a) { return step(std::vector<Action>{a}); }

StepResult Environment::step(const std::vector<Action>& actions) {
    StepResult r;
    if (done_) {
        r.terminated = finished();
        r.truncated = !r.terminated;
        return r;
    }
    const std::vector<Vec2> before = uavs_;
    r.info = moveUav(0, actions.empty() ? Action{} : actions[0]);
    for (int k = 1; k < teamSize(); ++k) r.others.push_back(moveUav(k, size_t(k) < actions.size() ? actions[size_t(k)] : Action{}));
    ++t_;
    if (teamSize() > 1) checkSeparation(before, r);
    moveTargets();
    sense();
    recordVisits(r.info);
    updateBelief(true);
    comms_.step(*mission_, uavs_, sensed());
    r.terms = reward(r.info);
    r.reward = r.terms.total();
    r.terminated = finished();
    bool flying = false;  // any UAV with endurance left
    for (int k = 0; k < teamSize(); ++k) flying = flying || enduranceLeft(k) > 1e-9;
    r.truncated = !r.terminated && (t_ >= scenario().episode.maxSteps || !flying);
    done_ = r.terminated || r.truncated;
    buildObservation();
    return r;
}

void Environment::buildObservation() {
    const Scenario& s = scenario();
    float* o = obs_.data();
    const double X = s.world.width, Y = s.world.height;
    const double r = detector().radius();
    const double T = s.episode.maxSteps;
    const double side = std::max(X, Y);
    const Vec2& uav = uavs_[0];
    *o++ = float(uav.x() / X);
    *o++ = float(uav.y() / Y);
    *o++ = float(t_ / T);
    for (size_t i = 0; i < conf_.size(); ++i) {
        const bool seen = conf_[i] > 0;
        const Vec2 rel = seen ? Vec2((motion_.position(i) - uav) / r) : Vec2(0, 0);
        const bool known = lastSeenStep_[i] >= 0;
        const Vec2 last = known ? Vec2((lastSeenPos_[i] - uav) / side) : Vec2(0, 0);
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
    for (const Vec2& d : mission_->rayDirections()) *o++ = float(world().rayWithWalls(uav, d, r) / r);
}

}  // namespace seeker
