#include "planners/search_planners.h"

#include "planners/belief_lookahead.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace seeker {

double trackSpacing(const Scenario& s) {
    // The sensor's reach: r, or (probabilistic detection) where a target is seen with p = 1/2.
    const Detector det(s.sensing);
    const double r = det.rangeAtProbability(0.5);
    return det.blockedByObstacles() ? r : 1.8 * r;
}

namespace {

// Where the horizontal line y crosses the area: sorted x pairs (inside spans).
std::vector<std::pair<double, double>> spans(const Area& a, double y) {
    std::vector<std::pair<double, double>> out;
    if (a.isRect()) {
        out.emplace_back(a.min.x(), a.max.x());
        return out;
    }
    std::vector<double> xs;
    const auto& p = a.points;
    for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        if ((p[i].y() > y) != (p[j].y() > y)) xs.push_back(p[i].x() + (y - p[i].y()) * (p[j].x() - p[i].x()) / (p[j].y() - p[i].y()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) out.emplace_back(xs[k], xs[k + 1]);
    return out;
}

}  // namespace

std::vector<std::vector<Vec2>> lawnmowerRows(const Area& area, double spacing, int maxLanes) {
    const Aabb b = area.bounds();
    const double h = b.hi.y() - b.lo.y();
    // In doubles first: h / spacing can exceed any int for a tiny sensor.
    const double wanted = spacing > 0 ? std::ceil(h / spacing) : double(maxLanes);
    const int lanes = int(std::clamp(wanted, 1.0, double(std::max(1, std::min(maxLanes, kMaxLawnmowerLanes)))));
    const double step = h / lanes;
    std::vector<std::vector<Vec2>> rows;
    for (int l = 0; l < lanes; ++l) {
        const double y = b.lo.y() + (l + 0.5) * step;
        std::vector<Vec2> row;
        for (const auto& [x0, x1] : spans(area, y)) {
            const double inset = std::min(0.5 * spacing, 0.5 * (x1 - x0));
            row.emplace_back(x0 + inset, y);
            row.emplace_back(x1 - inset, y);
        }
        if (!row.empty()) rows.push_back(row);
    }
    return rows;
}

std::vector<Vec2> boustrophedon(const std::vector<std::vector<Vec2>>& rows, const Vec2& from) {
    // Four ways to fly it (bottom or top first, left or right first): the one starting nearest.
    std::vector<Vec2> best;
    double bestDist = std::numeric_limits<double>::infinity();
    for (int variant = 0; variant < 4; ++variant) {
        std::vector<Vec2> pts;
        const bool topFirst = variant & 1, rightFirst = variant & 2;
        for (size_t r = 0; r < rows.size(); ++r) {
            std::vector<Vec2> row = rows[topFirst ? rows.size() - 1 - r : r];
            if ((r % 2 == 1) != rightFirst) std::reverse(row.begin(), row.end());
            pts.insert(pts.end(), row.begin(), row.end());
        }
        if (!pts.empty() && (pts.front() - from).norm() < bestDist) bestDist = (pts.front() - from).norm(), best = pts;
    }
    return best;
}

std::vector<Vec2> lawnmowerWaypoints(const Area& area, double spacing, const Vec2& from, int maxLanes) {
    return boustrophedon(lawnmowerRows(area, spacing, maxLanes), from);
}

std::vector<Vec2> expandingSquareWaypoints(const Vec2& centre, double spacing, const Aabb& bounds) {
    std::vector<Vec2> pts{centre};
    const Vec2 dirs[4] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}};
    Vec2 p = centre;
    for (int leg = 0; leg < 400; ++leg) {
        const double len = spacing * double(leg / 2 + 1);
        p += dirs[leg % 4] * len;
        pts.push_back(p);
        // Done once the square's last full turn encloses the bounds.
        const double half = spacing * double(leg / 2 + 1) * 0.5;
        if (leg % 4 == 3 && (centre - bounds.lo).cwiseAbs().maxCoeff() + spacing < half * 2 &&
            (centre - bounds.hi).cwiseAbs().maxCoeff() + spacing < half * 2)
            break;
    }
    for (auto& q : pts) q = q.cwiseMax(bounds.lo).cwiseMin(bounds.hi);
    return pts;
}

WaypointSearchPlanner::WaypointSearchPlanner(UavKnowledge k, std::string name, bool pursue, bool repeat)
    : k_(k), flight_(k.scenario(), k.world()), name_(std::move(name)), pursue_(pursue), repeat_(repeat), pursuit_(k.scenario()) {}

void WaypointSearchPlanner::beginEpisode(uint64_t) {
    pursuit_.beginEpisode();
    waypoints_.clear();
    for (Waypoint w : pattern()) {
        w.at = flight_.nearestFree(w.at);
        waypoints_.push_back(w);
    }
    next_ = 0;
    stuck_ = 0;
    waited_ = 0;
    finished_ = waypoints_.empty();
    lastDist_ = std::numeric_limits<double>::infinity();
}

// Moves on to the next waypoint; false when a one-shot pattern is over.
bool WaypointSearchPlanner::advance() {
    stuck_ = 0;
    waited_ = 0;
    lastDist_ = std::numeric_limits<double>::infinity();
    if (next_ + 1 < waypoints_.size()) {
        ++next_;
        return true;
    }
    if (!repeat_) {
        finished_ = true;
        return false;
    }
    next_ = 0;
    return true;
}

Action WaypointSearchPlanner::act(const std::vector<float>&) {
    if (pursue_)
        if (auto a = pursuit_.act(k_, flight_)) return *a;
    if (finished_) return {};
    const double reach = 0.5;
    // Past reached waypoints (after their wait), and past one that gets no closer.
    for (size_t guard = 0; guard <= waypoints_.size(); ++guard) {
        const Waypoint& w = waypoints_[next_];
        const double d = (w.at - k_.uav()).norm();
        stuck_ = d < lastDist_ - 1e-3 ? 0 : stuck_ + 1;
        lastDist_ = d;
        if (d > reach && stuck_ < 4) break;
        if (waited_ < w.wait) {
            ++waited_;
            return {};
        }
        if (!advance()) return {};
    }
    bool reachable = true;
    const Action a = flight_.toward(k_.uav(), waypoints_[next_].at, &reachable);
    if (!reachable) {
        if (!advance()) return {};
        return flight_.toward(k_.uav(), waypoints_[next_].at);
    }
    return a;
}

namespace {
std::vector<Waypoint> noWaits(const std::vector<Vec2>& pts) {
    std::vector<Waypoint> out;
    for (const Vec2& p : pts) out.push_back({p, 0});
    return out;
}
}  // namespace

std::vector<Waypoint> LawnmowerPlanner::pattern() { return noWaits(lawnmowerPattern(k_.scenario(), trackSpacing(k_.scenario()), k_.uav())); }

// Going from one lane to the next costs at least the spacing, so lanes past budget / spacing are
// never flown. More than that spread wider.
int reachableLanes(const Scenario& s, double spacing) {
    const double budget = std::min(double(s.episode.maxSteps) * s.uav.maxStep, s.uav.endurance);  // endurance: infinite when unlimited
    return int(std::min(double(kMaxLawnmowerLanes), std::floor(budget / std::max(spacing, 1e-12)) + 2.0));
}

Area goalSweepArea(const Scenario& s) {
    if (s.goal.isArea) return s.goal.area;
    const Vec2 reach = Vec2::Constant(3 * s.goal.sigma + s.targets.formation.radius + 1);
    return Area::rect((s.goal.mean - reach).cwiseMax(Vec2(0, 0)), (s.goal.mean + reach).cwiseMin(Vec2(s.world.width, s.world.height)));
}

std::vector<Vec2> lawnmowerPattern(const Scenario& s, double spacing, const Vec2& from) {
    std::vector<Vec2> pts = lawnmowerWaypoints(s.targets.prior, spacing, from, reachableLanes(s, spacing));
    const Area goal = goalSweepArea(s);
    const std::vector<Vec2> g = lawnmowerWaypoints(goal, spacing, pts.empty() ? from : pts.back(), reachableLanes(s, spacing));
    pts.insert(pts.end(), g.begin(), g.end());
    return pts;
}

std::vector<Waypoint> ExpandingSquarePlanner::pattern() {
    const Scenario& s = k_.scenario();
    return noWaits(expandingSquareWaypoints(s.targets.prior.centroid(), trackSpacing(s), Aabb{{0, 0}, {s.world.width, s.world.height}}));
}

// Expected share of a target in a cell that is seen: 1, or p = 1 - exp(-D / d_ref).
BeliefGreedyPlanner::BeliefGreedyPlanner(UavKnowledge k, Config c)
    : k_(k), c_(c), flight_(k.scenario(), k.world()), pursuit_(k.scenario()), pSeen_(k.detector().probabilityByTenths()) {}

void BeliefGreedyPlanner::beginEpisode(uint64_t) { pursuit_.beginEpisode(); }

// Belief mass in sight from any of the points (each cell counted once).
double BeliefGreedyPlanner::seenMass(const std::vector<Vec2>& points) {
    const BeliefModel& m = *k_.mission().belief();
    if (counted_.size() != map_.size()) counted_.assign(map_.size(), 0);
    if (++stamp_ == 0) {
        std::fill(counted_.begin(), counted_.end(), 0);
        stamp_ = 1;
    }
    const double r = k_.detector().radius();
    double mass = 0;
    for (const Vec2& p : points) {
        m.visibleCells(
            p, r, [&](int idx) { return map_[size_t(idx)] > 0 && counted_[size_t(idx)] != stamp_; }, cells_);
        for (const auto& [idx, d] : cells_) {
            counted_[size_t(idx)] = stamp_;
            mass += map_[size_t(idx)] * pSeen_[std::min(pSeen_.size() - 1, size_t(d * 10.0f))];
        }
    }
    return mass;
}

Action BeliefGreedyPlanner::act(const std::vector<float>&) {
    if (auto a = pursuit_.act(k_, flight_)) return *a;
    const Belief* b = k_.belief();
    const BeliefModel* m = k_.mission().belief();
    if (!b || !m) return {};
    if (board_)
        map_ = board_->map(k_.t(), *b, k_.group());
    else
        map_ = b->combined();
    const Scenario& s = k_.scenario();
    const double L = s.uav.maxStep;
    const World& w = k_.world();
    const double radius = s.uav.bodyRadius;
    // Candidates: a heading and a length, held for the horizon (where obstacles allow).
    double bestScore = -1;
    Action best{};
    std::vector<Vec2> pts, bestPts;
    for (int hd = 0; hd < c_.headings; ++hd) {
        const double th = 2 * kPi * hd / c_.headings;
        const Vec2 dir(std::cos(th), std::sin(th));
        for (double len : {L, 2.0 * L / 3.0, L / 3.0}) {
            pts.clear();
            Vec2 p = k_.uav();
            bool hit = false;
            for (int step = 0; step < c_.horizon; ++step) {
                const SweepResult mv = w.sweep(p, p + dir * len, radius + 0.05);
                hit = hit || (step == 0 && mv.hit);
                p = mv.end;
                pts.push_back(p);
            }
            if (hit) continue;
            const double score = seenMass(pts);
            if (score > bestScore + 1e-9) {
                bestScore = score, best = {len, th};
                if (board_) bestPts = pts;
            }
        }
    }
    if (bestScore > 1e-6) {
        if (board_) claim(bestPts);
        return best;
    }
    // Nothing in reach: head for the belief's peak (discounted by distance).
    const int peak = beliefPeak(*m, map_, k_.uav(), 0.05);
    if (peak < 0) return {};
    if (board_) claimPeak(peak);
    return flight_.toward(k_.uav(), flight_.nearestFree(m->center(peak)));
}

// Takes out of the team's map what this UAV's move will see (the share a miss leaves stays).
void BeliefGreedyPlanner::claim(const std::vector<Vec2>& points) {
    const BeliefModel& m = *k_.mission().belief();
    std::vector<float>& team = board_->mutableMap(k_.group());
    const double r = k_.detector().radius();
    for (const Vec2& p : points) {
        m.visibleCells(
            p, r, [&](int idx) { return team[size_t(idx)] > 0; }, cells_);
        for (const auto& [idx, d] : cells_) team[size_t(idx)] *= 1.0f - pSeen_[std::min(pSeen_.size() - 1, size_t(d * 10.0f))];
    }
}

// The peak this UAV heads for, and the mass about it within two sensor radii, are its own: the
// next UAV heads elsewhere.
void BeliefGreedyPlanner::claimPeak(int peak) {
    const BeliefModel& m = *k_.mission().belief();
    std::vector<float>& team = board_->mutableMap(k_.group());
    const Vec2 c = m.center(peak);
    const double r2 = 4.0 * k_.detector().radius() * k_.detector().radius();
    for (size_t idx = 0; idx < team.size(); ++idx)
        if (team[idx] > 0 && (m.center(int(idx)) - c).squaredNorm() <= r2) team[idx] = 0.0f;
}

std::unique_ptr<Policy> makeSearchPlanner(const std::string& name, const Environment& env, int uav) {
    const UavKnowledge k(env, uav);
    if (name == "lawnmower") return std::make_unique<LawnmowerPlanner>(k);
    if (name == "expanding-square") return std::make_unique<ExpandingSquarePlanner>(k);
    if (name == "belief-greedy" && env.belief()) return std::make_unique<BeliefGreedyPlanner>(k);
    if (name == "belief-lookahead" && env.belief()) return std::make_unique<BeliefLookaheadPlanner>(k);
    return nullptr;
}

}  // namespace seeker
