#include "planners/team_planners.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "planners/endurance_guard.h"
#include "planners/search_planners.h"

namespace seeker {

namespace {

double rowLength(const std::vector<Vec2>& row) {
    double len = 0.0;
    for (size_t i = 0; i + 1 < row.size(); i += 2) len += (row[i + 1] - row[i]).norm();
    return len;
}

double bandLength(const std::vector<std::vector<Vec2>>& band) {
    double len = 0.0;
    for (const auto& row : band) len += rowLength(row);
    return len;
}

// The nearest point at which a band's sweep may begin (an end of its first or last row).
double distanceToBand(const Vec2& from, const std::vector<std::vector<Vec2>>& band) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto* row : {&band.front(), &band.back()})
        for (const Vec2* p : {&row->front(), &row->back()}) best = std::min(best, (*p - from).norm());
    return best;
}

}  // namespace

std::vector<std::vector<std::vector<Vec2>>> splitRows(const std::vector<std::vector<Vec2>>& rows, int parts) {
    parts = std::max(1, parts);
    std::vector<std::vector<std::vector<Vec2>>> bands(static_cast<size_t>(parts));
    const int n = int(rows.size());
    std::vector<double> cum(size_t(n) + 1, 0.0);  // cum[i]: the first i rows' length
    for (int i = 0; i < n; ++i) cum[size_t(i) + 1] = cum[size_t(i)] + rowLength(rows[size_t(i)]);
    int from = 0;
    for (int b = 0; b < parts; ++b) {
        int to = n;  // the last band takes what is left
        if (b + 1 < parts) {
            const double want = cum[size_t(n)] * double(b + 1) / double(parts);
            // At least one row per band while rows last, and room for one per band after.
            const int lo = std::min(n, from + 1), hi = std::max(lo, n - (parts - 1 - b));
            to = lo;
            for (int i = lo; i <= hi && i <= n; ++i)
                if (std::fabs(cum[size_t(i)] - want) < std::fabs(cum[size_t(to)] - want)) to = i;
        }
        for (int i = from; i < to; ++i) bands[size_t(b)].push_back(rows[size_t(i)]);
        from = to;
    }
    return bands;
}

std::vector<int> assignBands(const std::vector<std::vector<double>>& cost) {
    const int n = int(cost.size());
    std::vector<int> perm(static_cast<size_t>(n));
    std::vector<int> best;
    std::iota(perm.begin(), perm.end(), 0);
    best = perm;
    double bestSpan = std::numeric_limits<double>::infinity(), bestSum = bestSpan;
    do {  // perm[b]: the UAV flying band b
        double span = 0.0, sum = 0.0;
        for (int b = 0; b < n; ++b) {
            const double c = cost[size_t(perm[size_t(b)])][size_t(b)];
            span = std::max(span, c);
            sum += c;
        }
        if (span < bestSpan - 1e-9 || (span < bestSpan + 1e-9 && sum < bestSum - 1e-9)) bestSpan = span, bestSum = sum, best = perm;
    } while (std::next_permutation(perm.begin(), perm.end()));
    return best;
}

namespace {

// Each band given to a UAV (the least makespan), and the UAVs' patterns over their bands.
std::vector<std::vector<std::vector<Vec2>>> bandsByUav(const Scenario& team, const std::vector<std::vector<std::vector<Vec2>>>& bands,
                                                       const std::vector<Vec2>& from) {
    const int n = team.teamSize();
    std::vector<std::vector<double>> cost(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(n), 0.0));
    for (int u = 0; u < n; ++u)
        for (int b = 0; b < n; ++b)
            cost[size_t(u)][size_t(b)] =
                bands[size_t(b)].empty() ? 0.0
                                         : (distanceToBand(from[size_t(u)], bands[size_t(b)]) + bandLength(bands[size_t(b)])) / team.uavAt(u).maxStep;
    const std::vector<int> owner = assignBands(cost);
    std::vector<std::vector<std::vector<Vec2>>> mine(static_cast<size_t>(n));
    for (int b = 0; b < n; ++b) mine[size_t(owner[size_t(b)])] = bands[size_t(b)];
    return mine;
}

// The expanding square of a band: from the middle of its rows, clipped to the box they span
// (half a lane beyond the outer ones).
std::vector<Vec2> bandSquare(const std::vector<std::vector<Vec2>>& band, double spacing) {
    Aabb box{Vec2::Constant(std::numeric_limits<double>::infinity()), Vec2::Constant(-std::numeric_limits<double>::infinity())};
    for (const auto& row : band)
        for (const Vec2& p : row) box.lo = box.lo.cwiseMin(p), box.hi = box.hi.cwiseMax(p);
    const double lane = band.size() > 1 ? (band.back().front().y() - band.front().front().y()) / double(band.size() - 1) : spacing;
    box.lo -= Vec2(0.5 * spacing, 0.5 * lane);
    box.hi += Vec2(0.5 * spacing, 0.5 * lane);
    return expandingSquareWaypoints(0.5 * (box.lo + box.hi), spacing, box);
}

}  // namespace

std::vector<std::vector<Vec2>> partitionedPatterns(const Scenario& team, const std::vector<Vec2>& starts, bool expanding) {
    const int n = team.teamSize();
    const double spacing = trackSpacing(team);
    int lanes = 0;  // what the whole team can reach
    for (int k = 0; k < n; ++k) lanes = std::min(kMaxLawnmowerLanes, lanes + reachableLanes(team.memberView(k), spacing));
    const auto prior = bandsByUav(team, splitRows(lawnmowerRows(team.targets.prior, spacing, lanes), n), starts);
    std::vector<std::vector<Vec2>> patterns(static_cast<size_t>(n));
    std::vector<Vec2> ends = starts;
    for (int k = 0; k < n; ++k) {
        const auto& band = prior[size_t(k)];
        if (band.empty()) continue;
        patterns[size_t(k)] = expanding ? bandSquare(band, spacing) : boustrophedon(band, starts[size_t(k)]);
        ends[size_t(k)] = patterns[size_t(k)].back();
    }
    const auto goal = bandsByUav(team, splitRows(lawnmowerRows(goalSweepArea(team), spacing, lanes), n), ends);
    for (int k = 0; k < n; ++k) {
        const auto& band = goal[size_t(k)];
        if (band.empty()) continue;
        const std::vector<Vec2> more = expanding ? bandSquare(band, spacing) : boustrophedon(band, ends[size_t(k)]);
        patterns[size_t(k)].insert(patterns[size_t(k)].end(), more.begin(), more.end());
    }
    // A UAV left without a band (fewer lanes than UAVs) sweeps the whole area as it would alone.
    for (int k = 0; k < n; ++k)
        if (patterns[size_t(k)].empty()) patterns[size_t(k)] = lawnmowerPattern(team.memberView(k), spacing, starts[size_t(k)]);
    return patterns;
}

void separateTeamMoves(const Environment& env, std::vector<Action>& actions, double margin) {
    const int n = env.teamSize();
    const World& w = env.world();
    const Scenario& s = env.scenario();
    std::vector<Vec2> ends;
    for (int k = 0; k < n; ++k) ends.push_back(env.uav(k));
    auto endOf = [&](int k, const Action& a) {
        const Vec2 from = env.uav(k);
        return w.sweep(from, from + a.length * Vec2(std::cos(a.heading), std::sin(a.heading)), s.uavAt(k).bodyRadius).end;
    };
    auto apart = [&](int k, const Vec2& to) {
        for (int j = 0; j < n; ++j) {
            if (j == k) continue;
            const double d = closestApproach(env.uav(j), ends[size_t(j)], env.uav(k), to);  // later UAVs still where they stand
            const double now = (env.uav(j) - env.uav(k)).norm();
            if (d < teamSeparation(s.uavAt(j), s.uavAt(k)) + margin && d < now - 1e-9) return false;
        }
        return true;
    };
    for (int k = 0; k < n; ++k) {
        Action& a = actions[size_t(k)];
        const Vec2 from = env.uav(k);
        const double r = s.uavAt(k).bodyRadius;
        Vec2 to = endOf(k, a);
        if (!apart(k, to)) {
            Action chosen{0.0, a.heading};
            bool found = false;
            for (const double l : {a.length, a.length / 2, a.length / 4}) {
                for (int step = 1; step <= 8 && !found && l > 1e-9; ++step)
                    for (const int side : {1, -1}) {
                        const double h = std::fmod(a.heading + side * step * kPi / 8 + 4 * kPi, 2 * kPi);
                        const Vec2 q = from + l * Vec2(std::cos(h), std::sin(h));
                        if (w.sweep(from, q, r).hit || !w.segmentClear(from, q, r + 0.05) || !apart(k, q)) continue;
                        chosen = {l, h};
                        found = true;
                        break;
                    }
                if (found) break;
            }
            a = chosen;
            to = endOf(k, a);
        }
        ends[size_t(k)] = to;
    }
}

namespace {

// A team planner's moves through separateTeamMoves.
class SeparatedTeam : public TeamPolicy {
public:
    explicit SeparatedTeam(std::unique_ptr<TeamPolicy> inner) : inner_(std::move(inner)) {}
    std::string name() const override { return inner_->name(); }
    void beginEpisode(uint64_t seed) override { inner_->beginEpisode(seed); }
    void act(const Environment& env, std::vector<Action>& actions) override {
        inner_->act(env, actions);
        separateTeamMoves(env, actions);
    }
    double planningSeconds() const override { return inner_->planningSeconds(); }
    std::string notice() const override { return inner_->notice(); }

private:
    std::unique_ptr<TeamPolicy> inner_;
};

// One UAV's share of a partitioned pattern, set by its team at the start of each episode.
class AssignedPattern : public WaypointSearchPlanner {
public:
    AssignedPattern(UavKnowledge k, std::string name, const std::vector<Vec2>& pattern)
        : WaypointSearchPlanner(k, std::move(name)), pattern_(pattern) {}

protected:
    std::vector<Waypoint> pattern() override {
        std::vector<Waypoint> out;
        for (const Vec2& p : pattern_) out.push_back({p, 0});
        return out;
    }

private:
    const std::vector<Vec2>& pattern_;
};

class PartitionedTeam : public TeamPolicy {
public:
    PartitionedTeam(const Environment& env, std::string name, bool expanding) : env_(env), name_(std::move(name)), expanding_(expanding) {
        patterns_.resize(size_t(env.teamSize()));
        for (int k = 0; k < env.teamSize(); ++k)
            members_.push_back(withEndurance(std::make_unique<AssignedPattern>(UavKnowledge(env, k), name_, patterns_[size_t(k)]), env, k));
    }
    std::string name() const override { return name_; }
    void beginEpisode(uint64_t seed) override {
        std::vector<Vec2> starts;
        for (int k = 0; k < env_.teamSize(); ++k) starts.push_back(env_.uavStart(k));
        const auto patterns = partitionedPatterns(env_.scenario(), starts, expanding_);
        for (size_t k = 0; k < patterns_.size(); ++k) patterns_[k] = patterns[k];  // in place: the members hold references
        for (auto& m : members_) m->beginEpisode(seed);
    }
    void act(const Environment& env, std::vector<Action>& actions) override {
        for (size_t k = 0; k < members_.size() && k < actions.size(); ++k) actions[k] = members_[k]->act(env.observation());
    }

private:
    const Environment& env_;
    std::string name_;
    bool expanding_;
    std::vector<std::vector<Vec2>> patterns_;
    std::vector<std::unique_ptr<Policy>> members_;
};

}  // namespace

namespace {
std::unique_ptr<TeamPolicy> makeUnseparated(const std::string& name, const Environment& env, const MemberFactory& member) {
    const int n = env.teamSize();
    const bool pattern = name == "lawnmower" || name == "expanding-square";
    if (pattern && n > 1) return std::make_unique<PartitionedTeam>(env, name, name == "expanding-square");
    std::vector<std::unique_ptr<Policy>> members;
    const auto board = n > 1 ? std::make_shared<TeamBoard>() : nullptr;
    for (int k = 0; k < n; ++k) {
        std::unique_ptr<Policy> p;
        if (name == "random")
            p = std::make_unique<RandomPolicy>(env.memberScenario(k).uav.maxStep, uint64_t(k));
        else
            p = makeSearchPlanner(name, env, k);
        if (p) p = withEndurance(std::move(p), env, k);
        if (!p && member) p = member(env, k);
        if (!p) return nullptr;
        if (board) p->joinTeam(board);
        members.push_back(std::move(p));
    }
    return std::make_unique<MemberTeam>(members.front()->name(), std::move(members));
}
}  // namespace

std::unique_ptr<TeamPolicy> makeTeamPlanner(const std::string& name, const Environment& env, const MemberFactory& member) {
    auto team = makeUnseparated(name, env, member);
    if (!team || env.teamSize() == 1) return team;
    return std::make_unique<SeparatedTeam>(std::move(team));
}

}  // namespace seeker
