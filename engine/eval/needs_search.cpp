#include "eval/needs_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace seeker {

namespace {

std::vector<Waypoint> toPath(const std::vector<Vec2>& pts, int delay, const Vec2& start) {
    std::vector<Waypoint> out;
    if (delay > 0) out.push_back({start, delay});
    for (const Vec2& p : pts) out.push_back({p, 0});
    return out;
}

Area grown(const Scenario& s, double by) {
    const Aabb b = s.targets.prior.bounds();
    return Area::rect((b.lo - Vec2(by, by)).cwiseMax(Vec2(0, 0)), (b.hi + Vec2(by, by)).cwiseMin(Vec2(s.world.width, s.world.height)));
}

double share(const std::vector<int>& steps, int T) {
    if (steps.empty()) return 0;
    return double(std::count_if(steps.begin(), steps.end(), [T](int k) { return k >= 0 && k <= T; })) / double(steps.size());
}

}  // namespace

std::vector<BlindPath> blindPathFamily(const Scenario& s, const BlindFamilyConfig& c) {
    std::vector<BlindPath> out;
    const Vec2 start = s.uav.startArea ? s.uav.startArea->centroid() : s.uav.start;
    const double side = std::max(s.world.width, s.world.height);
    std::vector<double> grow = c.grow;
    double parking = c.parkingStep;
    if (side > 55.0) {
        grow.push_back(std::round(0.15 * side));
        grow.push_back(std::round(0.30 * side));
        parking = std::max(parking, side / 24.0);
    }
    for (double sp : c.spacings)
        for (double g : grow)
            for (int d : c.delays) {
                // Sweep the (grown) prior, then the goal area.
                Scenario t = s;
                t.targets.prior = g > 0 ? grown(s, g) : s.targets.prior;
                out.push_back({"sweep prior+" + std::to_string(int(g)) + " spacing " + std::to_string(int(sp)) + " delay " + std::to_string(d),
                               toPath(lawnmowerPattern(t, sp, start), d, start)});
            }
    for (double sp : c.spacings)
        for (int d : c.delays)
            out.push_back(
                {"expanding square spacing " + std::to_string(int(sp)) + " delay " + std::to_string(d),
                 toPath(expandingSquareWaypoints(s.targets.prior.centroid(), sp, Aabb{{0, 0}, {s.world.width, s.world.height}}), d, start)});
    for (double y = 0.5 * parking; y < s.world.height; y += parking)
        for (double x = 0.5 * parking; x < s.world.width; x += parking)
            out.push_back({"park at (" + std::to_string(int(x)) + ", " + std::to_string(int(y)) + ")", {{Vec2(x, y), 1 << 20}}});
    return out;
}

std::vector<int> stepsToFindAll(const Scenario& s, const PolicyMaker& make, uint64_t first, int seeds, int horizon, bool belief) {
    Scenario long_ = s;
    long_.episode.maxSteps = horizon;
    Environment env(long_, MissionOptions{belief});
    auto policy = make(env);
    std::vector<int> out;
    for (int k = 0; k < seeds; ++k) {
        const EpisodeOutcome o = runEpisode(env, *policy, first + uint64_t(k));
        out.push_back(o.success ? o.stepsToLastVisit : -1);
    }
    return out;
}

NeedsSearchReport needsSearch(const Scenario& s, const NeedsSearchConfig& c, const NeedsSearchProgress& progress) {
    const auto t0 = std::chrono::steady_clock::now();
    NeedsSearchReport rep;
    const std::vector<BlindPath> family = blindPathFamily(s, c.family);
    rep.candidates = int(family.size());
    const int total = int(family.size()) + 3;
    std::vector<std::vector<int>> train;
    for (size_t f = 0; f < family.size(); ++f) {
        const BlindPath& bp = family[f];
        train.push_back(stepsToFindAll(
            s, [&](const Environment& e) { return std::make_unique<FixedPathPolicy>(UavKnowledge(e), bp.label, bp.path); }, c.trainSeed, c.trainSeeds,
            c.horizon, false));
        if (progress) progress(int(f) + 1, total);
    }
    const auto lawn = stepsToFindAll(
        s, [](const Environment& e) { return makeSearchPlanner("lawnmower", e); }, c.testSeed, c.testSeeds, c.horizon, false);
    if (progress) progress(total - 2, total);
    const auto greedy = stepsToFindAll(
        s, [](const Environment& e) { return makeSearchPlanner("belief-greedy", e); }, c.testSeed, c.testSeeds, c.horizon, true);
    if (progress) progress(total - 1, total);
    const auto lookahead = stepsToFindAll(
        s, [](const Environment& e) { return makeSearchPlanner("belief-lookahead", e); }, c.testSeed, c.testSeeds, c.horizon, true);
    if (progress) progress(total, total);
    std::vector<std::vector<int>> test(family.size());
    for (int T = c.minT; T <= c.horizon; ++T) {
        size_t best = 0;
        for (size_t f = 1; f < family.size(); ++f)
            if (share(train[f], T) > share(train[best], T)) best = f;
        if (test[best].empty()) {
            const BlindPath& bp = family[best];
            test[best] = stepsToFindAll(
                s, [&](const Environment& e) { return std::make_unique<FixedPathPolicy>(UavKnowledge(e), bp.label, bp.path); }, c.testSeed,
                c.testSeeds, c.horizon, false);
        }
        NeedsSearchRow row;
        row.T = T;
        row.blindLabel = family[best].label;
        row.blindTrain = share(train[best], T);
        row.blindTest = share(test[best], T);
        row.lawnmower = share(lawn, T);
        row.beliefGreedy = share(greedy, T);
        row.beliefLookahead = share(lookahead, T);
        if (row.inWindow()) {
            if (rep.windowLo < 0) rep.windowLo = T;
            rep.windowHi = T;
        }
        rep.rows.push_back(row);
    }
    rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rep;
}

}  // namespace seeker
