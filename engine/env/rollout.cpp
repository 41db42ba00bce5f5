#include "env/rollout.h"

#include <algorithm>
#include <chrono>

namespace seeker {

void EpisodeRecorder::record(const Environment& env) {
    if (!trace_) return;
    trace_->uav.push_back(env.uav());
    if (env.teamSize() > 1) {
        std::vector<Vec2> team;
        for (int k = 0; k < env.teamSize(); ++k) team.push_back(env.uav(k));
        trace_->team.push_back(std::move(team));
    }
    std::vector<Vec2> ts(env.targetCount());
    for (size_t i = 0; i < ts.size(); ++i) ts[i] = env.target(i);
    trace_->targets.push_back(std::move(ts));
}

void EpisodeRecorder::sighting(const Environment& env) {
    if (out_.firstSightingStep >= 0) return;
    for (size_t i = 0; i < env.targetCount(); ++i)
        if (env.seen(i)) out_.firstSightingStep = env.t();
}

void EpisodeRecorder::begin(const Environment& env, uint64_t seed, EpisodeTrace* trace) {
    out_ = EpisodeOutcome{};
    out_.seed = seed;
    out_.targets = int(env.targetCount());
    out_.uavs = env.teamSize();
    out_.uavDistance.assign(size_t(env.teamSize()), 0.0);
    trace_ = trace;
    lastVisit_ = 0;
    pathAtLastVisit_ = 0.0;
    if (trace_) *trace_ = EpisodeTrace{};
    record(env);
    sighting(env);
}

void EpisodeRecorder::step(const Environment& env, const StepResult& r) {
    out_.distance += r.info.distance;
    out_.uavDistance[0] += r.info.distance;
    for (size_t k = 0; k < r.others.size(); ++k) {
        out_.distance += r.others[k].distance;
        out_.uavDistance[k + 1] += r.others[k].distance;
    }
    out_.returnSum += r.reward;
    out_.returnTerms += r.terms;
    bool hit = r.info.obstacleHit || r.info.separationHit;
    for (const StepInfo& o : r.others) hit = hit || o.obstacleHit || o.separationHit;
    out_.obstacleHits = env.obstacleHits();  // the team's: obstacles, and both UAVs of a collision
    if (r.info.nearBoundary) ++out_.boundarySteps;
    if (!r.info.newlyVisited.empty()) {
        lastVisit_ = env.t();
        pathAtLastVisit_ = out_.distance;
    }
    if (trace_) {
        trace_->rewards.push_back(r.reward);
        trace_->actions.push_back(r.info.applied);
        if (hit) trace_->hitSteps.push_back(env.t());
        if (env.teamSize() > 1) {
            std::vector<Action> moves{r.info.applied};
            for (const StepInfo& o : r.others) moves.push_back(o.applied);
            trace_->teamActions.push_back(std::move(moves));
            for (int k = 0; k < env.teamSize(); ++k) {
                const StepInfo& i = k == 0 ? r.info : r.others[size_t(k - 1)];
                if (i.obstacleHit || i.separationHit) trace_->teamHits.emplace_back(env.t(), k);
            }
        }
    }
    record(env);
    sighting(env);
    out_.terminated = r.terminated;
    out_.truncated = r.truncated;
}

const EpisodeOutcome& EpisodeRecorder::finish(const Environment& env, double planningSeconds) {
    out_.steps = env.t();
    out_.planningSeconds = planningSeconds;
    out_.visited = env.visitedCount();
    out_.success = out_.visited == out_.targets;
    out_.horizon = env.scenario().episode.maxSteps;
    out_.lost = env.lost();
    out_.enduranceMargin = env.enduranceLeft();
    for (int k = 1; k < env.teamSize(); ++k) out_.enduranceMargin = std::min(out_.enduranceMargin, env.enduranceLeft(k));
    out_.separationHits = env.separationHits();
    out_.visitedStep.clear();
    for (size_t i = 0; i < env.targetCount(); ++i) out_.visitedStep.push_back(env.visitedStep(i));
    // Until the last visit when all were visited; otherwise the whole episode (T).
    out_.stepsToLastVisit = out_.success ? lastVisit_ : out_.steps;
    out_.pathToLastVisit = out_.success ? pathAtLastVisit_ : out_.distance;
    return out_;
}

namespace {
// The loop of every episode: reset, begin, then decide (timed) and apply until done.
template <class Begin, class Decide, class Apply, class Planning>
EpisodeOutcome flyLoop(Environment& env, uint64_t seed, EpisodeTrace* trace, Begin&& begin, Decide&& decide, Apply&& apply, Planning&& planning) {
    using clock = std::chrono::steady_clock;
    env.reset(seed);
    begin();
    EpisodeRecorder rec;
    rec.begin(env, seed, trace);
    double decision = 0.0;
    while (!env.done()) {
        const auto t0 = clock::now();
        decide();
        decision += std::chrono::duration<double>(clock::now() - t0).count();
        rec.step(env, apply());
    }
    EpisodeOutcome out = rec.finish(env, planning());
    out.decisionSeconds = decision;
    return out;
}
}  // namespace

EpisodeOutcome runEpisode(Environment& env, Policy& policy, uint64_t seed, EpisodeTrace* trace) {
    Action a;
    return flyLoop(
        env, seed, trace, [&] { policy.beginEpisode(seed); }, [&] { a = policy.act(env.observation()); }, [&] { return env.step(a); },
        [&] { return policy.planningSeconds(); });
}

MemberTeam::MemberTeam(std::string name, std::vector<std::unique_ptr<Policy>> members) : name_(std::move(name)), members_(std::move(members)) {}

void MemberTeam::beginEpisode(uint64_t seed) {
    for (auto& m : members_) m->beginEpisode(seed);
}

void MemberTeam::act(const Environment& env, std::vector<Action>& actions) {
    for (size_t k = 0; k < members_.size() && k < actions.size(); ++k) actions[k] = members_[k]->act(env.observation());
}

double MemberTeam::planningSeconds() const {
    double s = 0.0;
    for (const auto& m : members_) s += m->planningSeconds();
    return s;
}

std::string MemberTeam::notice() const { return members_.empty() ? std::string() : members_[0]->notice(); }

EpisodeOutcome runTeamEpisode(Environment& env, TeamPolicy& team, uint64_t seed, EpisodeTrace* trace) {
    std::vector<Action> actions(size_t(env.teamSize()));
    return flyLoop(
        env, seed, trace, [&] { team.beginEpisode(seed); },
        [&] {
            std::fill(actions.begin(), actions.end(), Action{});
            team.act(env, actions);
        },
        [&] { return env.step(actions); }, [&] { return team.planningSeconds(); });
}

namespace {
// Plays a team's recorded moves, keeping the belief before each step.
class TeamScript : public TeamPolicy {
public:
    TeamScript(const std::vector<std::vector<Action>>& moves, BeliefFrames& out) : moves_(moves), out_(out) {}
    std::string name() const override { return "scripted"; }
    void act(const Environment& env, std::vector<Action>& actions) override {
        if (env.belief()) out_.frames.push_back(env.belief()->combined());
        if (next_ < moves_.size())
            for (size_t k = 0; k < actions.size() && k < moves_[next_].size(); ++k) actions[k] = moves_[next_][k];
        ++next_;
    }

private:
    const std::vector<std::vector<Action>>& moves_;
    BeliefFrames& out_;
    size_t next_ = 0;
};
}  // namespace

ReplayedEpisode replayTeamEpisode(const Scenario& s, uint64_t seed, const std::vector<std::vector<Action>>& actions) {
    ReplayedEpisode out;
    Environment env(s);
    TeamScript script(actions, out.belief);
    out.outcome = runTeamEpisode(env, script, seed, &out.trace);
    if (const BeliefModel* m = env.mission()->belief()) {
        out.belief.nx = m->nx(), out.belief.ny = m->ny(), out.belief.cell = m->cell();
        out.belief.frames.push_back(env.belief()->combined());
    }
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
