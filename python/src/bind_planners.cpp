// Planners and trained policies from Python: objects with act() bound to an environment, and
// whole evaluations and benchmarks flown in the engine, returned as dicts and arrays.
#include <cstring>
#include <functional>
#include <map>
#include <set>

#include "agent/session.h"
#include "common.h"
#include "env/agent_environment.h"
#include "eval/benchmark.h"
#include "eval/evaluate.h"

namespace seeker::py {

namespace {

std::unique_ptr<Policy> plannerOrThrow(const std::string& name, const Environment& env, const std::string& generalist = "");
std::unique_ptr<Policy> policyOrThrow(const std::string& path, const Environment& env);

// A policy flying one environment: it starts each episode when the environment has a new one,
// is made again for each new mission (random missions: every episode), and answers in the
// environment's action form.
class BoundPolicy {
public:
    using Factory = std::function<std::unique_ptr<Policy>(const Environment&)>;
    BoundPolicy(pyb::object core, AgentEnvironment& agent, Factory make)
        : core_(std::move(core)), agent_(agent), make_(std::move(make)), policy_(make_(agent_.environment())), mission_(agent_.missions()) {}

    pyb::array act(const pyb::object&) {
        if (agent_.episodes() == 0 || agent_.done()) throw pyb::value_error("act() needs a running episode: call the environment's reset() first");
        if (agent_.missions() != mission_) {
            policy_ = make_(agent_.environment());
            mission_ = agent_.missions();
            episode_ = 0;
        }
        if (agent_.episodes() != episode_) {
            episode_ = agent_.episodes();
            policy_->beginEpisode(agent_.seed());
        }
        const Action a = policy_->act(agent_.environment().observation());
        const auto v = agent_.toActionForm(a);
        if (agent_.actionKind() == ActionKind::Unit) {
            pyb::array_t<float> out(2);
            out.mutable_data()[0] = float(v[0]), out.mutable_data()[1] = float(v[1]);
            return std::move(out);
        }
        pyb::array_t<double> out(2);
        out.mutable_data()[0] = v[0], out.mutable_data()[1] = v[1];
        return std::move(out);
    }

    std::string name() const { return policy_->name(); }
    std::string notice() const { return policy_->notice(); }

private:
    pyb::object core_;  // keeps the environment alive as long as the policy
    AgentEnvironment& agent_;
    Factory make_;
    std::unique_ptr<Policy> policy_;
    int mission_ = 0;
    int episode_ = 0;
};

// Every planner by name: the engine's (plannerNames()), then the learned ones.
std::vector<std::string> allPlannerNames() {
    std::vector<std::string> names = plannerNames();
    names.insert(names.end(), learnedPlannerNames().begin(), learnedPlannerNames().end());
    return names;
}

// A classical planner, or a learned one flying `generalist` (empty: the shipped file).
std::unique_ptr<Policy> plannerOrThrow(const std::string& name, const Environment& env, const std::string& generalist) {
    if (isLearnedPlanner(name)) {
        Status error;
        auto p = makeLearnedPlanner(name, env, generalist, error);
        if (!p) throw EngineError{error};
        return p;
    }
    if (!generalist.empty())
        throw pyb::value_error("generalist= is flown by the learned planners (generalist, generalist-lookahead); '" + name + "' flies none");
    auto p = makePlanner(name, env);
    if (!p) throw pyb::value_error("unknown planner '" + name + "': one of " + plannerNameList() + ", generalist, generalist-lookahead");
    return p;
}

std::unique_ptr<Policy> policyOrThrow(const std::string& path, const Environment& env) {
    Status error;
    auto p = makeTrainedPolicy(path, env, error);
    if (!p) throw EngineError{error};
    return p;
}

// A planner name or a trained policy's path (anything with a '/' or ending in .policy / .ckpt).
bool looksLikePath(const std::string& s) {
    auto ends = [&](const char* e) { return s.size() > std::strlen(e) && s.compare(s.size() - std::strlen(e), std::string::npos, e) == 0; };
    return s.find('/') != std::string::npos || ends(".policy") || ends(".ckpt");
}

std::string nameOf(const pyb::handle& h) { return pyb::module_::import("os").attr("fspath")(h).cast<std::string>(); }

std::unique_ptr<Policy> anyPolicy(const pyb::handle& h, const Environment& env, const std::string& generalist) {
    const std::string s = nameOf(h);
    return looksLikePath(s) ? policyOrThrow(s, env) : plannerOrThrow(s, env, isLearnedPlanner(s) ? generalist : std::string());
}

// generalist= names the file the learned planners fly: refused where none of them is flown.
std::string generalistPath(const pyb::object& generalist, const std::vector<std::string>& names) {
    if (generalist.is_none()) return {};
    const std::string g = nameOf(generalist);
    if (g.empty()) throw pyb::value_error("generalist= needs a file");
    if (fliesGeneralistFile(names)) return g;
    throw pyb::value_error("generalist= is flown by the learned planners: add generalist or generalist-lookahead to the planners");
}

// A team mission is flown by team planners, as seeker-cli evaluate and benchmark fly it (one UAV's
// planner on it is not the team's flight): by name, the learned ones flying `generalist` on each
// UAV's own observation.
std::unique_ptr<TeamPolicy> teamOrThrow(const pyb::handle& h, const Environment& env, const std::string& generalist) {
    const std::string s = nameOf(h);
    if (looksLikePath(s))
        throw pyb::value_error(env.scenario().name +
                               " is a team mission: give a team planner by name (a team flies a generalist file as "
                               "'generalist' with generalist=PATH), not a policy file");
    Status error;
    auto t = makeAnyTeamPlanner(s, env, error, isLearnedPlanner(s) ? generalist : std::string());
    if (!t) throw EngineError{error};
    return t;
}

pyb::dict statDict(const Stat& s) {
    pyb::dict d;
    d["mean"] = s.mean, d["std"] = s.stddev, d["min"] = s.min, d["max"] = s.max, d["n"] = s.n;
    return d;
}

pyb::dict evalDict(const EvalResult& r) {
    pyb::dict d;
    d["planner"] = r.planner;
    d["seed"] = r.seed;
    d["episodes"] = r.episodes.size();
    d["wall_seconds"] = r.wallSeconds;
    pyb::dict summary;
    r.summary().forEach([&](const char* k, const Stat& s) { summary[k] = statDict(s); });
    d["summary"] = summary;
    // Each episode's metrics as arrays, in episode order (episode k flew seed + k).
    std::vector<uint64_t> seeds;
    std::vector<uint8_t> found;
    std::map<std::string, std::vector<double>> cols;
    for (const EvaluatedEpisode& e : r.episodes) {
        seeds.push_back(e.outcome.seed);
        found.push_back(e.outcome.success);
        for (int k = 0; k < kMetricCount; ++k) cols[kMetricNames[k]].push_back(e.metrics[Metric(k)]);
    }
    pyb::dict per;
    per["seed"] = arrayOf(seeds);
    pyb::array_t<bool> f(pyb::ssize_t(found.size()));
    for (size_t k = 0; k < found.size(); ++k) f.mutable_data()[k] = found[k] != 0;
    per["found_all"] = f;
    for (const auto& [k, v] : cols) per[pyb::str(k)] = arrayOf(v);
    d["per_episode"] = per;
    return d;
}

// Episodes seed, seed + 1, ..., as the CLI numbers them.
EvalConfig evalConfig(int episodes, uint64_t seed) {
    if (episodes < 1 || episodes > 1000000) throw pyb::value_error("episodes must be 1..1000000");
    EvalConfig cfg;
    cfg.episodes = episodes;
    cfg.seed = seed;
    return cfg;
}

pyb::dict evaluatePy(const pyb::handle& scenario, const pyb::object& planner, int episodes, uint64_t seed, bool belief,
                     const pyb::object& generalist) {
    const EvalConfig cfg = evalConfig(episodes, seed);
    const std::string g = generalistPath(generalist, {nameOf(planner)});
    Environment env(scenarioFrom(scenario), MissionOptions{belief});
    EvalResult r;
    if (env.teamSize() > 1) {
        auto team = teamOrThrow(planner, env, g);
        pyb::gil_scoped_release release;
        r = evaluate(env, *team, cfg);
    } else {
        auto p = anyPolicy(planner, env, g);
        pyb::gil_scoped_release release;
        r = evaluate(env, *p, cfg);
    }
    return evalDict(r);
}

// A row as `benchmark --json` names it, with the per-seed steps and the found-all curve as arrays.
pyb::dict summaryDict(const PlannerSummary& s, bool best, int maxSteps, bool team) {
    pyb::dict d = toPython(plannerSummaryJson(s, best, team)).cast<pyb::dict>();
    d["steps_to_all"] = arrayOf(s.stepsToAll);
    d["found_all_curve"] = arrayOf(foundAllCurve(s, maxSteps));
    return d;
}

pyb::dict benchmarkPy(const pyb::handle& scenario, const std::vector<pyb::object>& planners, int episodes, uint64_t seed, bool belief,
                      const pyb::object& generalist) {
    if (planners.empty()) throw pyb::value_error("a benchmark needs at least one planner");
    const EvalConfig cfg = evalConfig(episodes, seed);
    std::vector<std::string> listed;
    for (const pyb::object& o : planners) listed.push_back(nameOf(o));
    const std::string g = generalistPath(generalist, listed);
    const Scenario s = scenarioFrom(scenario);
    Environment env(s, MissionOptions{belief});
    std::set<std::string> names;
    for (const std::string& n : listed)
        if (!names.insert(n).second) throw pyb::value_error("'" + n + "' is listed twice: each planner flies once");
    BenchmarkTable t;
    if (env.teamSize() > 1) {  // the team planners, and the team lower bound on every seed
        std::vector<std::unique_ptr<TeamPolicy>> owned;
        std::vector<TeamPolicy*> ts;
        for (const pyb::object& o : planners) owned.push_back(teamOrThrow(o, env, g)), ts.push_back(owned.back().get());
        pyb::gil_scoped_release release;
        t = runTeamBenchmark(s, env, ts, cfg);
        addTeamBounds(t, s);
    } else {
        std::vector<std::unique_ptr<Policy>> owned;
        std::vector<Policy*> ps;
        for (const pyb::object& o : planners) owned.push_back(anyPolicy(o, env, g)), ps.push_back(owned.back().get());
        pyb::gil_scoped_release release;
        t = runBenchmark(s, env, ps, cfg);
    }
    pyb::dict d;
    d["scenario"] = t.scenario;
    d["seed"] = t.seed;
    d["episodes"] = t.episodes;
    d["max_steps"] = t.maxSteps;
    d["wall_seconds"] = t.wallSeconds;
    if (t.uavs > 1) {  // as benchmark --json has them
        d["uavs"] = t.uavs;
        d["team_bound"] = arrayOf(t.teamBound);
        d["exact_bounds"] = t.exactBounds;
    }
    pyb::list rows;
    for (size_t k = 0; k < t.rows.size(); ++k) rows.append(summaryDict(t.rows[k], int(k) == t.best, t.maxSteps, t.uavs > 1));
    d["rows"] = rows;
    d["best"] = t.best >= 0 ? pyb::object(pyb::str(t.rows[size_t(t.best)].planner)) : pyb::none();
    return d;
}

pyb::dict measuredDict(const MeasuredPlanner& m) {
    pyb::dict d;
    d["planner"] = m.planner, d["episodes"] = m.episodes, d["found_all_percent"] = m.foundAll, d["median_steps"] = m.medianSteps;
    d["discounted_score"] = m.score;
    return d;
}

// The best measured planner for the mission's scale, as the CLI's export and the desktop's Flight
// panel choose it, with the figures behind the choice.
pyb::dict recommendedPy(const pyb::handle& scenario) {
    Status error;
    const auto c = recommendedPlanner(scenarioFrom(scenario), error);
    if (!c) throw EngineError{error};
    pyb::dict d;
    d["planner"] = c->planner;
    d["scale"] = kMissionScaleNames[size_t(c->scale)];
    d["why"] = c->why();
    d["figures"] = measuredDict(c->figures);
    d["runner_up"] = c->runnerUp ? pyb::object(measuredDict(*c->runnerUp)) : pyb::none();
    d["source"] = c->source;
    return d;
}

}  // namespace

void bindPlanners(pyb::module_& m) {
    pyb::class_<BoundPolicy>(m, "_BoundPolicy")
        .def("act", &BoundPolicy::act, pyb::arg("observation") = pyb::none())
        .def_property_readonly("name", &BoundPolicy::name)
        .def_property_readonly("notice", &BoundPolicy::notice);
    // core: a SearchEnv's, or a VectorEnv's with the sub-environment's index.
    m.def(
        "_planner",
        [](pyb::object core, const std::string& name, int index, const pyb::object& generalist) {
            const std::string g = generalistPath(generalist, {name});
            AgentEnvironment& a = agentOf(core, index);
            return BoundPolicy(core, a, [name, g](const Environment& env) { return plannerOrThrow(name, env, g); });
        },
        pyb::arg("core"), pyb::arg("name"), pyb::arg("index") = -1, pyb::arg("generalist") = pyb::none());
    m.def(
        "_policy",
        [](pyb::object core, const pyb::object& path, int index) {
            const std::string p = nameOf(path);
            AgentEnvironment& a = agentOf(core, index);
            return BoundPolicy(core, a, [p](const Environment& env) { return policyOrThrow(p, env); });
        },
        pyb::arg("core"), pyb::arg("path"), pyb::arg("index") = -1);
    m.def("recommended_planner", &recommendedPy, pyb::arg("scenario"),
          "The best measured planner for the mission's scale (found-all, then median steps), with its figures and why, as seeker-cli "
          "export and the desktop choose it.");
    m.def("planner_names", &allPlannerNames, "Every planner the engine knows by name, the learned ones (generalist, generalist-lookahead) last.");
    m.def("evaluate", &evaluatePy, pyb::arg("scenario"), pyb::arg("planner"), pyb::kw_only(), pyb::arg("episodes") = 20, pyb::arg("seed") = 1,
          pyb::arg("belief") = true, pyb::arg("generalist") = pyb::none(),
          "Flies a planner (by name) or a trained policy (by path) on episodes seeds seed, seed + 1, ... as `seeker-cli evaluate` does; "
          "generalist= the file the learned planners fly (default the shipped one).");
    m.def("benchmark", &benchmarkPy, pyb::arg("scenario"), pyb::arg("planners"), pyb::kw_only(), pyb::arg("episodes") = 20, pyb::arg("seed") = 1,
          pyb::arg("belief") = true, pyb::arg("generalist") = pyb::none(),
          "Every planner on the same seeds, one row each, the best that does not know everything named (as `seeker-cli benchmark`); "
          "generalist= the file the learned planners fly (default the shipped one).");
}

}  // namespace seeker::py
