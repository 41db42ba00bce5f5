#include "planners/pursuit.h"

#include <cmath>
#include <limits>

namespace seeker {

Pursuit::Pursuit(const Scenario& s, Config c)
    : c_(c),
      maxStep_(s.uav.maxStep),
      speedCap_(std::isfinite(s.targets.motion.maxSpeed) ? s.targets.motion.maxSpeed : s.uav.maxStep),
      visit_(Detector(s.sensing).visitDistance()) {
    // A sensor that misses targets in sight loses them more often: keep them longer.
    if (Detector(s.sensing).probabilistic()) c_.memory = std::max(c_.memory, 40);
}

void Pursuit::beginEpisode() { tracks_.clear(); }

void Pursuit::record(const UavKnowledge& k) {
    tracks_.resize(k.targetCount());
    for (size_t i = 0; i < tracks_.size(); ++i) {
        if (!k.seenNow(i)) continue;
        Track& tr = tracks_[i];
        if (tr.step == k.t()) continue;
        tr.prevStep = tr.step;
        tr.prev = tr.pos;
        tr.step = k.t();
        tr.pos = k.lastSeenPosition(i);
    }
}

bool Pursuit::tracking(size_t i, int t) const { return i < tracks_.size() && tracks_[i].step >= 0 && t - tracks_[i].step <= c_.memory; }

Vec2 Pursuit::predict(size_t i, int t) const {
    const Track& tr = tracks_[i];
    Vec2 v(0, 0);
    if (tr.prevStep >= 0 && tr.step - tr.prevStep <= 5) {
        v = (tr.pos - tr.prev) / double(tr.step - tr.prevStep);
        if (v.norm() > speedCap_) v *= speedCap_ / v.norm();
    }
    return tr.pos + v * double(t - tr.step);
}

namespace {
// In a team, a seen target is chased by the UAV nearest it (the lower index on a tie): the rest
// keep searching.
bool nearerTeammate(const UavKnowledge& k, const Vec2& target) {
    const double mine = (k.uav() - target).norm();
    for (int j = 0; j < k.teamSize(); ++j) {
        if (j == k.index() || !k.linked(j)) continue;  // one out of range does not know of the target
        const double theirs = (k.teammate(j) - target).norm();
        if (theirs < mine || (theirs == mine && j < k.index())) return true;
    }
    return false;
}
}  // namespace

std::optional<Action> Pursuit::act(const UavKnowledge& k, FlightPlanner& flight) {
    record(k);
    const int t = k.t();
    int best = -1;
    int bestSteps = std::numeric_limits<int>::max();
    Vec2 aim(0, 0);
    for (size_t i = 0; i < tracks_.size(); ++i) {
        if (k.visited(i) || !tracking(i, t)) continue;
        if (k.teamSize() > 1 && nearerTeammate(k, tracks_[i].pos)) continue;
        // The first step at which the predicted position is within reach (straight-line bound).
        for (int s = 1; s <= c_.lookahead; ++s) {
            const Vec2 q = predict(i, t + s);
            if ((q - k.uav()).norm() <= s * maxStep_ + 0.5 * visit_) {
                if (s < bestSteps) bestSteps = s, best = int(i), aim = q;
                break;
            }
        }
    }
    if (best < 0) return std::nullopt;
    aim = flight.nearestFree(aim);
    // Aim at where the target will be when the UAV can get there; never overshoot it.
    Action a = flight.toward(k.uav(), aim);
    return a;
}

}  // namespace seeker
