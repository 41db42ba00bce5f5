#include "env/rollout.h"

#include <chrono>

namespace seeker {

EpisodeOutcome runEpisode(Environment& env, Policy& policy, uint64_t seed, EpisodeTrace* trace) {
    using clock = std::chrono::steady_clock;
    EpisodeOutcome out;
    out.seed = seed;
    env.reset(seed);
    policy.beginEpisode(seed);
    const size_t h = env.targetCount();
    out.targets = int(h);
    auto record = [&] {
        if (!trace) return;
        trace->uav.push_back(env.uav());
        std::vector<Vec2> ts(h);
        for (size_t i = 0; i < h; ++i) ts[i] = env.target(i);
        trace->targets.push_back(std::move(ts));
    };
    if (trace) *trace = EpisodeTrace{};
    record();
    auto sighting = [&] {
        if (out.firstSightingStep >= 0) return;
        for (size_t i = 0; i < h; ++i)
            if (env.seen(i)) out.firstSightingStep = env.t();
    };
    sighting();
    int lastVisit = 0;
    double pathAtLastVisit = 0.0;
    while (!env.done()) {
        const auto t0 = clock::now();
        const Action a = policy.act(env.observation());
        out.decisionSeconds += std::chrono::duration<double>(clock::now() - t0).count();
        const StepResult r = env.step(a);
        out.distance += r.info.distance;
        out.returnSum += r.reward;
        out.returnTerms += r.terms;
        if (r.info.obstacleHit) ++out.obstacleHits;
        if (r.info.nearBoundary) ++out.boundarySteps;
        if (!r.info.newlyVisited.empty()) {
            lastVisit = env.t();
            pathAtLastVisit = out.distance;
        }
        if (trace) {
            trace->rewards.push_back(r.reward);
            trace->actions.push_back(r.info.applied);
            if (r.info.obstacleHit) trace->hitSteps.push_back(env.t());
        }
        record();
        sighting();
        out.terminated = r.terminated;
        out.truncated = r.truncated;
    }
    out.steps = env.t();
    out.planningSeconds = policy.planningSeconds();
    out.visited = env.visitedCount();
    out.success = out.visited == out.targets;
    for (size_t i = 0; i < h; ++i) out.visitedStep.push_back(env.visitedStep(i));
    // Until the last visit when all were visited; otherwise the whole episode (T).
    out.stepsToLastVisit = out.success ? lastVisit : out.steps;
    out.pathToLastVisit = out.success ? pathAtLastVisit : out.distance;
    return out;
}

namespace {
// Plays the recorded moves and keeps the belief the environment holds before each of them.
class BeliefRecorder : public ScriptedPolicy {
public:
    BeliefRecorder(const Environment& env, std::vector<Action> script, BeliefFrames& out) : ScriptedPolicy(std::move(script)), env_(env), out_(out) {}
    Action act(const std::vector<float>& observation) override {
        if (env_.belief()) out_.frames.push_back(env_.belief()->combined());
        return ScriptedPolicy::act(observation);
    }

private:
    const Environment& env_;
    BeliefFrames& out_;
};
}  // namespace

ReplayedEpisode replayEpisode(const Scenario& s, uint64_t seed, const std::vector<Action>& actions) {
    // One flight: the trace and outcome from runEpisode, the belief before each move and after the last.
    ReplayedEpisode out;
    Environment env(s);
    BeliefRecorder script(env, actions, out.belief);
    out.outcome = runEpisode(env, script, seed, &out.trace);
    if (const BeliefModel* m = env.mission()->belief()) {
        out.belief.nx = m->nx(), out.belief.ny = m->ny(), out.belief.cell = m->cell();
        out.belief.frames.push_back(env.belief()->combined());
    }
    return out;
}

BeliefFrames beliefFrames(const Scenario& s, uint64_t seed, const std::vector<Action>& actions) { return replayEpisode(s, seed, actions).belief; }

}  // namespace seeker
