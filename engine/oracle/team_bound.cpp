#include "oracle/team_bound.h"

#include <algorithm>
#include <cmath>

#include "oracle/oracle.h"

namespace seeker {

int combineTeamVisits(const std::vector<std::vector<int>>& earliest, int targets) {
    if (earliest.empty()) return -1;
    const uint32_t full = (uint32_t(1) << targets) - 1;
    constexpr int kNever = 1 << 30;
    auto at = [&](const std::vector<int>& e, uint32_t m) { return e[m] < 0 ? kNever : e[m]; };
    std::vector<int> best(size_t(full) + 1);
    for (uint32_t m = 0; m <= full; ++m) best[m] = at(earliest[0], m);
    for (size_t k = 1; k < earliest.size(); ++k) {
        std::vector<int> next(best);
        for (uint32_t m = 1; m <= full; ++m)
            for (uint32_t sub = m;; sub = (sub - 1) & m) {  // sub: what UAV k visits
                next[m] = std::min(next[m], std::max(best[m & ~sub], at(earliest[k], sub)));
                if (sub == 0) break;
            }
        best = std::move(next);
    }
    return best[full] >= kNever ? -1 : best[full];
}

namespace {

// Every target reached by its nearest UAV in a straight line at full speed: the latest of those.
int straightLineBound(const Environment& env, const TargetOracle& oracle) {
    const Scenario& s = env.scenario();
    const double reach = env.detector().visitDistance();
    int latest = 0;
    for (size_t i = 0; i < env.targetCount(); ++i) {
        if (env.visited(i)) continue;
        int soonest = -1;
        for (int t = 1; t <= oracle.horizon() && soonest < 0; ++t)
            for (int k = 0; k < env.teamSize() && soonest < 0; ++k)
                if ((oracle.position(i, t) - env.uav(k)).norm() <= double(t) * s.uavAt(k).maxStep + reach) soonest = t;
        if (soonest < 0) return -1;
        latest = std::max(latest, soonest);
    }
    return latest;
}

}  // namespace

TeamBound teamLowerBound(const Environment& env, OracleConfig cfg) {
    TeamBound out;
    const TargetOracle oracle(env);
    out.relaxed = straightLineBound(env, oracle);
    out.steps = out.relaxed;
    const int H = int(env.targetCount());
    if (H > cfg.exactTargets) return out;
    uint64_t visited = 0;
    for (int i = 0; i < H; ++i)
        if (env.visited(size_t(i))) visited |= uint64_t(1) << i;
    cfg.portfolio = false;
    std::vector<std::vector<int>> earliest;
    for (int k = 0; k < env.teamSize(); ++k) {
        TimeOptimalPlanner uav(env, cfg, k);
        uav.prepare();
        bool bound = false;
        earliest.push_back(uav.earliestVisits(env.uav(k), env.t(), visited, bound));
        if (!bound) return out;
    }
    const int exact = combineTeamVisits(earliest, H);
    if (exact < 0) return out;
    out.exact = true;
    out.steps = std::max(exact, out.relaxed);
    return out;
}

}  // namespace seeker
