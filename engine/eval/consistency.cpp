#include "eval/consistency.h"

#include <cmath>

namespace seeker {

BeliefConsistency& BeliefConsistency::operator+=(const BeliefConsistency& o) {
    samples += o.samples;
    inSupport += o.inSupport;
    inCell += o.inCell;
    logLikelihood += o.logLikelihood;
    logUniform += o.logUniform;
    resets += o.resets;
    return *this;
}

namespace {

// Mean mass over the 3 x 3 cells around c (and whether any has mass), of a grid or (grid null)
// of the uniform map over free cells.
double neighbourhoodMass(const BeliefModel& m, const std::vector<float>* grid, int c, bool& any) {
    const int ci = c % m.nx(), cj = c / m.nx();
    double sum = 0;
    any = false;
    const double uniform = 1.0 / double(std::max<size_t>(1, m.freeCount()));
    for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
            const int i = ci + di, j = cj + dj;
            if (i < 0 || j < 0 || i >= m.nx() || j >= m.ny()) continue;
            const int k = j * m.nx() + i;
            const double v = grid ? double((*grid)[size_t(k)]) : (m.free(k) ? uniform : 0.0);
            sum += v;
            any = any || v > 0;
        }
    return sum / 9.0;
}

void score(const Environment& env, BeliefConsistency& out) {
    const Belief* b = env.belief();
    const BeliefModel* m = env.mission()->belief();
    for (size_t i = 0; i < env.targetCount(); ++i) {
        if (env.visited(i) || !b->active(i)) continue;
        const int c = m->cellOf(env.target(i));
        bool any = false, anyUniform = false;
        const double p = neighbourhoodMass(*m, &b->grid(i), c, any);
        const double u = neighbourhoodMass(*m, nullptr, c, anyUniform);
        ++out.samples;
        if (any) ++out.inSupport;
        if (b->at(i, c) > 0) ++out.inCell;
        // A truth the belief rules out entirely scores as a tiny mass, not minus infinity.
        out.logLikelihood += std::log(std::max(p, 1e-12));
        out.logUniform += std::log(std::max(u, 1e-12));
    }
}

}  // namespace

BeliefConsistency measureBeliefConsistency(Environment& env, Policy& policy, uint64_t seed, int episodes) {
    BeliefConsistency total;
    if (!env.belief()) return total;
    for (int k = 0; k < episodes; ++k) {
        const uint64_t s = seed + uint64_t(k);
        env.reset(s);
        policy.beginEpisode(s);
        score(env, total);
        while (!env.done()) {
            env.step(policy.act(env.observation()));
            score(env, total);
        }
        total.resets += env.belief()->resets();
    }
    return total;
}

Action BeliefPeakPolicy::act(const std::vector<float>&) {
    const Belief* b = env_.belief();
    const BeliefModel* m = env_.mission()->belief();
    if (!b || !m) return {};
    // Chase a target in sight first; otherwise the belief's peak (nearest among equals).
    for (size_t i = 0; i < env_.targetCount(); ++i)
        if (!env_.visited(i) && env_.seen(i)) {
            const Vec2 d = env_.lastSeenPosition(i) - env_.uav();
            return {std::min(d.norm(), env_.scenario().uav.maxStep), std::atan2(d.y(), d.x())};
        }
    const int best = beliefPeak(*m, b->combined(), env_.uav(), 0.02);
    if (best < 0) return {};
    const Vec2 d = m->center(best) - env_.uav();
    return {std::min(d.norm(), env_.scenario().uav.maxStep), std::atan2(d.y(), d.x())};
}

}  // namespace seeker
