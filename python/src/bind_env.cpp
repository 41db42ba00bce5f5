// The environments' native cores: one episode (seeker.SearchEnv's) and N stepped across threads
// (seeker.VectorEnv's), their observations and actions as NumPy arrays, their pictures.
#include <chrono>
#include <cmath>

#include "common.h"
#include "env/agent_environment.h"
#include "env/vector_environment.h"
#include "eval/evaluate.h"
#include "render/raster.h"

namespace seeker::py {

namespace {

MissionSource sourceFrom(const pyb::handle& h, bool belief) {
    MissionSource src;
    src.options.belief = belief;
    if (pyb::isinstance<RandomMissionFamily>(h)) {
        src.random = h.cast<RandomMissionFamily>();
        return src;
    }
    src.fixed = Mission::build(scenarioFrom(h), src.options);
    return src;
}

ObservationKind observationFrom(const std::string& name) {
    if (auto k = observationKindFromName(name)) return *k;
    throw pyb::value_error("unknown observation '" + name +
                           "': seeker-obs/1 (the paper's), seeker-obs/2 (the search one), seeker-obs/3 (scale-free), seeker-obs/4 (scale-free with "
                           "the motion law's forecast) or seeker-obs/5 (seeker-obs/4 with the UAV's last move)");
}

ActionKind actionFrom(const std::string& name) {
    if (auto k = actionKindFromName(name)) return *k;
    throw pyb::value_error("unknown action form '" + name + "': unit ([-1, 1]^2) or paper (step length and heading)");
}

// The action as two doubles: shape (2,), finite.
std::array<double, 2> actionFrom(const pyb::handle& a) {
    if (pyb::isinstance<pyb::array>(a) && pyb::reinterpret_borrow<pyb::array>(a).dtype().kind() == 'c')
        throw pyb::value_error("an action must be real numbers, not complex ones");
    auto arr = pyb::array_t<double, pyb::array::forcecast>::ensure(a);
    if (!arr) throw pyb::value_error("an action must be an array of two numbers (length and heading, or a unit vector)");
    if (arr.ndim() != 1 || arr.shape(0) != 2) {
        std::string shape = "(";
        for (pyb::ssize_t k = 0; k < arr.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(arr.shape(k));
        throw pyb::value_error("an action must have shape (2,), not " + shape + (arr.ndim() == 1 ? ",)" : ")"));
    }
    const double a0 = arr.at(0), a1 = arr.at(1);
    const std::string why = AgentEnvironment::actionProblem(a0, a1);
    if (!why.empty()) throw pyb::value_error(why);
    return {a0, a1};
}

// The belief now as an ny x nx array (the caller checks that the mission has one).
pyb::array_t<float> beliefArray(const AgentEnvironment& agent) {
    const BeliefModel* m = agent.environment().mission()->belief();
    const std::vector<float> c = agent.combinedBelief();
    pyb::array_t<float> out({pyb::ssize_t(m->ny()), pyb::ssize_t(m->nx())});
    std::copy(c.begin(), c.end(), out.mutable_data());
    return out;
}

// An episode's metrics as the CLI names them (EpisodeMetrics), less the decision and planning
// times (not timed here), with found_all, the first sighting and each target's visit step.
pyb::dict metricsDict(const EpisodeOutcome& o) {
    const EpisodeMetrics m = EpisodeMetrics::from(o);
    pyb::dict d;
    for (int k = 0; k < kMetricCount; ++k)
        if (Metric(k) != Metric::DecisionMsPerStep && Metric(k) != Metric::PlanningMs) d[kMetricNames[k]] = m[Metric(k)];
    d["found_all"] = o.success;
    d["first_sighting_step"] = o.firstSightingStep;  // an int, where the metrics' JSON holds a double
    d["visited_step"] = pyb::cast(o.visitedStep);
    return d;
}

// The single environment's core: reset and step return what SearchEnv returns.
class EnvCore {
public:
    EnvCore(const pyb::handle& source, const std::string& observation, const std::string& action, bool belief, bool infoBelief, bool keepTrace)
        : env_(sourceFrom(source, belief), observationFrom(observation), actionFrom(action)), infoBelief_(infoBelief) {
        env_.setKeepTrace(keepTrace);
    }

    pyb::tuple reset(uint64_t seed) {
        if (Status st = env_.reset(seed); !st) throw EngineError{st};
        return pyb::make_tuple(observation(), info(nullptr));
    }

    pyb::tuple step(const pyb::handle& action) {
        if (env_.done())
            throw pyb::value_error(env_.episodes() == 0 ? "step() before reset(): call reset() first"
                                                        : "the episode has ended (terminated or truncated): call reset() first");
        const auto a = actionFrom(action);
        const StepResult& r = env_.step(a[0], a[1]);
        return pyb::make_tuple(observation(), r.reward, r.terminated, r.truncated, info(&r));
    }

    pyb::array_t<float> observation() const { return arrayOf(env_.observation()); }

    // Every step's info: its keys made once (a step's cost is what the bench measures).
    pyb::dict info(const StepResult* r) {
        struct Keys {
            pyb::str t{"t"}, seed{"seed"}, targets{"targets"}, visited{"visited"}, hits{"hits"}, uav{"uav"};
            pyb::str hit{"obstacle_hit"}, distance{"distance"}, newly{"newly_visited"}, applied{"applied_action"};
            pyb::str belief{"belief"}, metrics{"metrics"};
        };
        static Keys* const k = new Keys;  // kept to the end: no Python object is released at exit
        const Environment& e = env_.environment();
        pyb::dict d;
        d[k->t] = e.t();
        d[k->seed] = e.seed();
        d[k->targets] = e.targetCount();
        d[k->visited] = e.visitedCount();
        d[k->hits] = e.obstacleHits();
        d[k->uav] = pyb::make_tuple(e.uav().x(), e.uav().y());
        if (r) {
            d[k->hit] = r->info.obstacleHit;
            d[k->distance] = r->info.distance;
            d[k->newly] = pyb::cast(r->info.newlyVisited);
            d[k->applied] = pyb::make_tuple(r->info.applied.length, r->info.applied.heading);
        }
        if (infoBelief_ && e.belief() && e.mission()->belief()) d[k->belief] = beliefArray(env_);
        if (r && (r->terminated || r->truncated)) d[k->metrics] = metricsDict(env_.outcome());
        return d;
    }

    pyb::array_t<uint8_t> renderRgb(int maxSide) {
        const Environment& e = env_.environment();
        const Scenario& s = e.scenario();
        if (maxSide < 16 || maxSide > 4096) throw pyb::value_error("render_size must be 16..4096 pixels, not " + std::to_string(maxSide));
        int w = 0, h = 0;
        rasterSize(s, maxSide, w, h);
        RasterPainter p(w, h, s.world.width, s.world.height);
        std::vector<float> heat;
        SceneLayers layers;
        layers.fieldOfObservation = false;
        layers.uavMarker = false;
        if (const BeliefModel* m = e.mission()->belief(); m && e.belief()) {
            heat = e.belief()->combined();
            layers.heat = &heat;
            layers.heatNx = m->nx(), layers.heatNy = m->ny(), layers.heatCell = m->cell();
        }
        drawScene(s, p, layers);
        const EpisodeTrace& t = env_.trace();
        if (!t.uav.empty()) drawEpisode(p, t, e.visitedSteps(), int(t.uav.size()) - 1, e.detector().radius());
        pyb::array_t<uint8_t> img({pyb::ssize_t(h), pyb::ssize_t(w), pyb::ssize_t(3)});
        std::copy(p.pixels().begin(), p.pixels().end(), img.mutable_data());
        return img;
    }

    std::string renderAnsi(int columns) const {
        const Environment& e = env_.environment();
        const Scenario& s = e.scenario();
        columns = std::clamp(columns, 8, 400);
        const double dx = s.world.width / columns;
        const int rows = std::max(4, int(std::lround(s.world.height / (2 * dx))));
        const double dy = s.world.height / rows;
        std::vector<std::string> grid(size_t(rows), std::string(size_t(columns), ' '));
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c)
                if (!e.world().isFree(Vec2((c + 0.5) * dx, s.world.height - (r + 0.5) * dy), 0.0)) grid[size_t(r)][size_t(c)] = '#';
        auto mark = [&](const Vec2& p, char ch) {
            const int c = std::clamp(int(p.x() / dx), 0, columns - 1), r = std::clamp(int((s.world.height - p.y()) / dy), 0, rows - 1);
            grid[size_t(r)][size_t(c)] = ch;
        };
        for (size_t i = 0; i < e.targetCount(); ++i) mark(e.target(i), e.visited(i) ? 'v' : 'T');
        mark(e.uav(), 'U');
        std::string out = "t=" + std::to_string(e.t()) + "/" + std::to_string(s.episode.maxSteps) + " visited " + std::to_string(e.visitedCount()) +
                          "/" + std::to_string(e.targetCount()) + " hits " + std::to_string(e.obstacleHits()) + "\n";
        out += "+" + std::string(size_t(columns), '-') + "+\n";
        for (const std::string& row : grid) out += "|" + row + "|\n";
        out += "+" + std::string(size_t(columns), '-') + "+\n";
        return out;
    }

    AgentEnvironment& core() { return env_; }

    // The same steps as step() without Python, for bench/python_env.py's overhead figure: from
    // reset(seed), the actions in turn (rows of a k x 2 table), the next seed at each episode's
    // end, for at least seconds. Steps/s.
    double nativeStepsPerSecond(double seconds, uint64_t seed, const pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>& table) {
        if (table.ndim() != 2 || table.shape(1) != 2 || table.shape(0) < 1) throw pyb::value_error("actions must be a k x 2 table");
        const double* a = table.data();
        const long long rows = table.shape(0);
        pyb::gil_scoped_release release;
        if (Status st = env_.reset(seed); !st) throw EngineError{st};
        long long steps = 0;
        const auto t0 = std::chrono::steady_clock::now();
        double elapsed = 0;
        while (elapsed < seconds) {
            for (int k = 0; k < 1000; ++k) {
                const long long row = (steps + k) % rows;
                const StepResult& r = env_.step(a[2 * row], a[2 * row + 1]);
                if (r.terminated || r.truncated)
                    if (Status st = env_.reset(++seed); !st) throw EngineError{st};
            }
            steps += 1000;
            elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }
        return double(steps) / elapsed;
    }

private:
    AgentEnvironment env_;
    bool infoBelief_;
};

void bindSpacesOf(pyb::class_<EnvCore>& c) {
    c.def_property_readonly("observation_low", [](EnvCore& e) { return arrayOf(e.core().observationBounds().low); })
        .def_property_readonly("observation_high", [](EnvCore& e) { return arrayOf(e.core().observationBounds().high); })
        .def_property_readonly("action_low", [](EnvCore& e) { return e.core().actionLow(); })
        .def_property_readonly("action_high", [](EnvCore& e) { return e.core().actionHigh(); })
        .def_property_readonly("observation_size", [](EnvCore& e) { return e.core().observationSize(); })
        .def_property_readonly("observation_signature", [](EnvCore& e) { return e.core().observationSignature(); });
}

// The vector core: batched arrays, the step without the GIL.
class VectorCore {
public:
    VectorCore(const std::vector<pyb::object>& sources, const std::string& observation, const std::string& action, bool belief, int threads) {
        std::vector<MissionSource> src;
        for (const pyb::object& o : sources) src.push_back(sourceFrom(o, belief));
        vec_ = std::make_unique<VectorEnvironment>(src, observationFrom(observation), actionFrom(action), threads);
        actions_.assign(size_t(vec_->size()) * 2, 0.0);
    }

    int size() const { return vec_->size(); }

    pyb::tuple reset(const std::vector<uint64_t>& seeds, bool copy, pyb::object self) {
        Status st;
        {
            pyb::gil_scoped_release release;
            st = vec_->reset(seeds);
        }
        if (!st) throw EngineError{st};
        return pyb::make_tuple(observations(copy, self), info(false));
    }

    pyb::tuple step(const pyb::handle& actions, bool copy, pyb::object self) {
        auto arr = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(actions);
        const pyb::ssize_t n = vec_->size();
        if (!arr || arr.ndim() != 2 || arr.shape(0) != n || arr.shape(1) != 2)
            throw pyb::value_error("actions must have shape (" + std::to_string(n) + ", 2): one action of two numbers per sub-environment");
        const double* a = arr.data();
        for (pyb::ssize_t i = 0; i < n; ++i) {
            const std::string why = AgentEnvironment::actionProblem(a[2 * i], a[2 * i + 1]);
            if (!why.empty()) throw pyb::value_error("sub-environment " + std::to_string(i) + ": " + why);
        }
        std::copy(a, a + 2 * n, actions_.begin());
        Status st;
        {
            pyb::gil_scoped_release release;
            st = vec_->step(actions_.data());
        }
        if (!st) throw EngineError{st};
        pyb::array_t<bool> term(n), trunc(n);
        for (pyb::ssize_t i = 0; i < n; ++i) {
            term.mutable_data()[i] = vec_->terminations()[size_t(i)] != 0;
            trunc.mutable_data()[i] = vec_->truncations()[size_t(i)] != 0;
        }
        return pyb::make_tuple(observations(copy, self), arrayOf(vec_->rewards()), term, trunc, info(true));
    }

    // N x D: a copy, or a view of the buffer that the next step overwrites (its base keeps self alive).
    pyb::array_t<float> observations(bool copy, pyb::object self) {
        const pyb::ssize_t n = vec_->size(), d = vec_->observationSize();
        if (copy) {
            pyb::array_t<float> a({n, d});
            std::copy(vec_->observations().begin(), vec_->observations().end(), a.mutable_data());
            return a;
        }
        pyb::array_t<float> view({n, d}, {d * pyb::ssize_t(sizeof(float)), pyb::ssize_t(sizeof(float))}, vec_->observations().data(), self);
        view.attr("flags").attr("writeable") = false;
        return view;
    }

    // Gymnasium's vector info: a batched array per key with its `_key` mask; "metrics" for the
    // sub-environments whose episode ended at this step ("episode" is left to Gymnasium's
    // RecordEpisodeStatistics, which refuses an info that has it).
    pyb::dict info(bool stepped) {
        const size_t n = size_t(vec_->size());
        const pyb::ssize_t N = vec_->size();
        pyb::array_t<int64_t> t(N), visited(N), targets(N), hits(N);
        pyb::array_t<uint64_t> seed(N);
        pyb::array_t<bool> all(N), ended(N), reset(N);
        pyb::array_t<double> r(N), sr(N), path(N);
        pyb::array_t<int64_t> l(N), steps(N);
        pyb::array_t<bool> found(N);
        bool anyEnded = false;
        for (size_t i = 0; i < n; ++i) {
            AgentEnvironment& a = vec_->at(int(i));
            const Environment& e = a.environment();
            t.mutable_data()[i] = e.t(), visited.mutable_data()[i] = e.visitedCount();
            targets.mutable_data()[i] = int64_t(e.targetCount()), hits.mutable_data()[i] = e.obstacleHits();
            seed.mutable_data()[i] = e.seed(), all.mutable_data()[i] = true;
            reset.mutable_data()[i] = vec_->wasReset()[i] != 0;
            const bool end = stepped && (vec_->terminations()[i] || vec_->truncations()[i]);
            ended.mutable_data()[i] = end;
            anyEnded |= end;
            const EpisodeMetrics m = end ? EpisodeMetrics::from(a.outcome()) : EpisodeMetrics{};
            r.mutable_data()[i] = m.returnSum;
            l.mutable_data()[i] = int64_t(m.stepsTotal);
            found.mutable_data()[i] = m.episodeSuccess > 0;
            sr.mutable_data()[i] = m.successRate;
            steps.mutable_data()[i] = int64_t(m.steps);
            path.mutable_data()[i] = m.pathLength;
        }
        pyb::dict d;
        d["t"] = t, d["_t"] = all, d["visited"] = visited, d["_visited"] = all;
        d["targets"] = targets, d["_targets"] = all, d["hits"] = hits, d["_hits"] = all;
        d["seed"] = seed, d["_seed"] = all, d["reset"] = reset, d["_reset"] = all;
        if (anyEnded) {
            pyb::dict ep;
            ep["return"] = r, ep["_return"] = ended, ep["steps_total"] = l, ep["_steps_total"] = ended;
            ep["found_all"] = found, ep["_found_all"] = ended, ep["success_rate"] = sr, ep["_success_rate"] = ended;
            ep["steps"] = steps, ep["_steps"] = ended, ep["path_length"] = path, ep["_path_length"] = ended;
            d["metrics"] = ep;
            d["_metrics"] = ended;
        }
        return d;
    }

    pyb::object beliefOf(int i) {
        if (i < 0 || i >= vec_->size()) throw pyb::index_error("no sub-environment " + std::to_string(i));
        if (!vec_->at(i).environment().belief()) return pyb::none();
        return beliefArray(vec_->at(i));
    }

    VectorEnvironment& vec() { return *vec_; }

private:
    std::unique_ptr<VectorEnvironment> vec_;
    std::vector<double> actions_;
};

}  // namespace

AgentEnvironment& agentOf(const pyb::handle& core, int index) {
    if (pyb::isinstance<EnvCore>(core)) return core.cast<EnvCore&>().core();
    if (pyb::isinstance<VectorCore>(core)) {
        VectorCore& v = core.cast<VectorCore&>();
        if (index < 0 || index >= v.size())
            throw pyb::index_error("no sub-environment " + std::to_string(index) + " (there are " + std::to_string(v.size()) + ")");
        return v.vec().at(index);
    }
    throw pyb::type_error("a planner or policy flies a seeker.SearchEnv or a sub-environment of a seeker.VectorEnv");
}

namespace {

void bindRandomMissions(pyb::module_& m) {
    pyb::class_<RandomMissionFamily>(m, "RandomMissions",
                                     "A family of random search missions, a new one drawn for every episode from training mission seeds only.")
        .def(pyb::init([](std::pair<int, int> levels, std::pair<int, int> targets, std::pair<double, double> worldSize) {
                 RandomMissionFamily f;
                 f.levelMin = levels.first, f.levelMax = levels.second;
                 f.targetsMin = targets.first, f.targetsMax = targets.second;
                 f.worldMin = worldSize.first, f.worldMax = worldSize.second;
                 if (const std::string p = f.problem(); !p.empty()) throw pyb::value_error(p);
                 return f;
             }),
             pyb::kw_only(), pyb::arg("levels") = std::pair<int, int>{1, 4}, pyb::arg("targets") = std::pair<int, int>{1, 3},
             pyb::arg("world_size") = std::pair<double, double>{55.0, 55.0})
        .def_property_readonly("levels", [](const RandomMissionFamily& f) { return std::make_pair(f.levelMin, f.levelMax); })
        .def_property_readonly("targets", [](const RandomMissionFamily& f) { return std::make_pair(f.targetsMin, f.targetsMax); })
        .def_property_readonly("world_size", [](const RandomMissionFamily& f) { return std::make_pair(f.worldMin, f.worldMax); })
        .def(
            "mission",
            [](const RandomMissionFamily& f, uint64_t episodeSeed) {
                Status error;
                if (auto s = generateMission(f.configFor(episodeSeed), &error)) return std::move(*s);
                throw EngineError{error};
            },
            pyb::arg("episode_seed"), "The mission an episode of this seed flies (its first try).")
        .def("__repr__", [](const RandomMissionFamily& f) {
            return "<seeker.RandomMissions levels " + std::to_string(f.levelMin) + ".." + std::to_string(f.levelMax) + ", targets " +
                   std::to_string(f.targetsMin) + ".." + std::to_string(f.targetsMax) + ">";
        });
}

void bindEnvCore(pyb::module_& m) {
    pyb::class_<EnvCore> env(m, "_EnvCore");
    env.def(pyb::init<const pyb::handle&, const std::string&, const std::string&, bool, bool, bool>(), pyb::arg("source"), pyb::arg("observation"),
            pyb::arg("action"), pyb::arg("belief"), pyb::arg("info_belief"), pyb::arg("keep_trace"))
        .def("reset", &EnvCore::reset, pyb::arg("seed"))
        .def("step", &EnvCore::step, pyb::arg("action"))
        .def("observation", &EnvCore::observation)
        .def("belief",
             [](EnvCore& e) -> pyb::object {
                 if (!e.core().environment().belief()) return pyb::none();
                 return beliefArray(e.core());
             })
        .def("_native_steps_per_second", &EnvCore::nativeStepsPerSecond, pyb::arg("seconds"), pyb::arg("seed"), pyb::arg("actions"))
        .def("render_rgb", &EnvCore::renderRgb, pyb::arg("max_side") = 480)
        .def("render_ansi", &EnvCore::renderAnsi, pyb::arg("columns") = 60)
        .def_property_readonly("scenario", [](EnvCore& e) { return e.core().scenario(); })
        .def_property_readonly("done", [](EnvCore& e) { return e.core().done(); })
        .def_property_readonly("episodes", [](EnvCore& e) { return e.core().episodes(); })
        .def("outcome", [](EnvCore& e) { return metricsDict(e.core().outcome()); })
        .def("trajectory", [](EnvCore& e) {
            const EpisodeTrace& t = e.core().trace();
            pyb::array_t<double> uav({pyb::ssize_t(t.uav.size()), pyb::ssize_t(2)});
            for (size_t k = 0; k < t.uav.size(); ++k) uav.mutable_at(k, 0) = t.uav[k].x(), uav.mutable_at(k, 1) = t.uav[k].y();
            return uav;
        });
    bindSpacesOf(env);
}

void bindVectorCore(pyb::module_& m) {
    pyb::class_<VectorCore>(m, "_VectorCore")
        .def(pyb::init<const std::vector<pyb::object>&, const std::string&, const std::string&, bool, int>(), pyb::arg("sources"),
             pyb::arg("observation"), pyb::arg("action"), pyb::arg("belief"), pyb::arg("threads"))
        .def_property_readonly("num_envs", &VectorCore::size)
        .def_property_readonly("threads", [](VectorCore& v) { return v.vec().threads(); })
        .def_property_readonly("observation_size", [](VectorCore& v) { return v.vec().observationSize(); })
        .def_property_readonly("observation_low", [](VectorCore& v) { return arrayOf(v.vec().at(0).observationBounds().low); })
        .def_property_readonly("observation_high", [](VectorCore& v) { return arrayOf(v.vec().at(0).observationBounds().high); })
        .def_property_readonly("action_low", [](VectorCore& v) { return v.vec().at(0).actionLow(); })
        .def_property_readonly("action_high", [](VectorCore& v) { return v.vec().at(0).actionHigh(); })
        .def(
            "reset",
            [](pyb::object self, const std::vector<uint64_t>& seeds, bool copy) { return self.cast<VectorCore&>().reset(seeds, copy, self); },
            pyb::arg("seeds"), pyb::arg("copy"))
        .def(
            "step", [](pyb::object self, const pyb::handle& actions, bool copy) { return self.cast<VectorCore&>().step(actions, copy, self); },
            pyb::arg("actions"), pyb::arg("copy"))
        .def("belief", &VectorCore::beliefOf, pyb::arg("index"))
        .def(
            "scenario",
            [](VectorCore& v, int i) {
                if (i < 0 || i >= v.size()) throw pyb::index_error("no sub-environment " + std::to_string(i));
                return v.vec().at(i).scenario();
            },
            pyb::arg("index"));
}

}  // namespace

void bindEnvironments(pyb::module_& m) {
    bindRandomMissions(m);
    bindEnvCore(m);
    bindVectorCore(m);
}

}  // namespace seeker::py
