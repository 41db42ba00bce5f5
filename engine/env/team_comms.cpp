#include "env/team_comms.h"

#include <algorithm>

namespace seeker {

void TeamComms::reset(const Mission& m, const std::vector<Vec2>& uavs, const Sensed& s) {
    leader_.clear();
    views_.clear();
    merges_ = 0;
    const Scenario& sc = m.scenario();
    if (sc.teamSize() < 2 || !sc.comms) return;
    const size_t h = s.targets->size();
    leader_.assign(uavs.size(), 0);
    regroup(uavs, sc.comms->range);
    views_.assign(uavs.size(), Knowledge{});
    for (size_t k = 0; k < uavs.size(); ++k) {
        if (leader_[k] != int(k)) continue;
        Knowledge& v = views_[k];
        if (const BeliefModel* bm = m.belief()) v.belief.reset(*bm, h);
        v.conf.assign(h, 0.0);
        v.lastSeenStep.assign(h, -1);
        v.lastSeenPos.assign(h, Vec2(0, 0));
    }
    observe(m, uavs, s);
}

void TeamComms::step(const Mission& m, const std::vector<Vec2>& uavs, const Sensed& s) {
    if (!active()) return;
    if (const BeliefModel* bm = m.belief())
        for (size_t k = 0; k < leader_.size(); ++k)
            if (leader_[k] == int(k)) views_[k].belief.predict(*bm);
    const std::vector<int> old = leader_;
    regroup(uavs, m.scenario().comms->range);
    if (old != leader_) mergeGroups(m, old);
    observe(m, uavs, s);
}

void TeamComms::regroup(const std::vector<Vec2>& uavs, double range) {
    const size_t n = uavs.size();
    for (size_t k = 0; k < n; ++k) leader_[k] = int(k);
    // Union by the smaller index until nothing changes (n <= 8: a few passes at most).
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t a = 0; a < n; ++a)
            for (size_t b = a + 1; b < n; ++b) {
                if ((uavs[a] - uavs[b]).norm() > range) continue;
                const int la = leader_[a], lb = leader_[b];
                if (la == lb) continue;
                const int l = std::min(la, lb);
                for (int& x : leader_)
                    if (x == la || x == lb) x = l;
                changed = true;
            }
    }
}

void TeamComms::mergeGroups(const Mission& m, const std::vector<int>& old) {
    const size_t n = leader_.size();
    // The old groups each new group draws on (sorted), and how many new groups draw on each old
    // one: one may take it over, more must copy it.
    std::vector<std::vector<int>> sources(n);
    std::vector<int> users(n, 0);
    for (size_t k = 0; k < n; ++k) {
        auto& from = sources[size_t(leader_[k])];
        if (std::find(from.begin(), from.end(), old[k]) != from.end()) continue;
        from.push_back(old[k]);
        ++users[size_t(old[k])];
    }
    std::vector<Knowledge> next(n);
    for (size_t g = 0; g < n; ++g) {
        if (leader_[g] != int(g)) continue;
        std::vector<int>& from = sources[g];
        std::sort(from.begin(), from.end());
        Knowledge& v = next[g];
        v = users[size_t(from[0])] == 1 ? std::move(views_[size_t(from[0])]) : views_[size_t(from[0])];
        for (size_t f = 1; f < from.size(); ++f) {
            const Knowledge& o = views_[size_t(from[f])];
            if (const BeliefModel* bm = m.belief()) v.belief.merge(*bm, o.belief, v.lastSeenStep, o.lastSeenStep);
            for (size_t i = 0; i < v.lastSeenStep.size(); ++i)
                if (o.lastSeenStep[i] > v.lastSeenStep[i]) v.lastSeenStep[i] = o.lastSeenStep[i], v.lastSeenPos[i] = o.lastSeenPos[i];
            ++merges_;
        }
    }
    views_ = std::move(next);
}

void TeamComms::observe(const Mission& m, const std::vector<Vec2>& uavs, const Sensed& s) {
    const size_t n = leader_.size(), h = s.targets->size();
    const BeliefModel* bm = m.belief();
    for (size_t g = 0; g < n; ++g) {
        if (leader_[g] != int(g)) continue;
        Knowledge& v = views_[g];
        seen_.clear();
        for (size_t i = 0; i < h; ++i) {
            double D = 0.0;
            for (size_t k = 0; k < n; ++k)
                if (leader_[k] == int(g)) D = std::max(D, (*s.conf)[k * h + i]);
            v.conf[i] = D;
            if (D <= 0) continue;
            v.lastSeenStep[i] = s.t;
            v.lastSeenPos[i] = (*s.targets)[i];
            seen_.push_back({i, (*s.targets)[i]});
        }
        if (!bm) continue;
        for (size_t k = 0; k < n; ++k)
            if (leader_[k] == int(g)) v.belief.observe(*bm, m.detector(), uavs[k], seen_, *s.visitedStep);
    }
}

}  // namespace seeker
