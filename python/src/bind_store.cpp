// The results store from Python, read-only: runs, their parameters, series and episodes as rows
// (dicts and NumPy arrays; pandas takes them as they are, and is never required).
#include "common.h"
#include "scenario_io/scenario_io.h"
#include "store/store.h"

namespace seeker::py {

namespace {

pyb::dict runDict(const RunRecord& r) {
    pyb::dict d;
    d["id"] = r.id, d["kind"] = r.kind, d["status"] = r.status;
    d["scenario"] = r.scenarioName, d["scenario_id"] = r.scenarioId, d["seed"] = r.seed;
    d["started_at"] = r.startedAt, d["finished_at"] = r.finishedAt.empty() ? pyb::object(pyb::none()) : pyb::object(pyb::str(r.finishedAt));
    d["program_version"] = r.programVersion, d["message"] = r.message, d["label"] = r.label;
    d["config"] = r.config.empty() ? pyb::object(pyb::dict()) : toPython(nlohmann::json::parse(r.config, nullptr, false));
    return d;
}

class StoreHandle {
public:
    explicit StoreHandle(const std::optional<std::string>& path) {
        const std::string p = path ? *path : Store::defaultPath();
        Status error;
        store_ = Store::open(p, Store::Mode::ReadOnly, error);
        if (!store_) throw EngineError{error};
    }

    Store& s() {
        if (!store_) throw EngineError{"the store is closed", ErrorKind::BadInput};
        return *store_;
    }

    pyb::list runs() {
        Status error;
        const auto rs = s().runs(&error);
        if (!error) throw EngineError{error};
        pyb::list out;
        for (const RunRecord& r : rs) out.append(runDict(r));
        return out;
    }

    RunRecord runOrThrow(int64_t id) {
        Status error;
        auto r = s().run(id, &error);
        if (!error) throw EngineError{error};
        if (!r) throw pyb::key_error("there is no run " + std::to_string(id) + " in " + s().path());
        return *r;
    }

    pyb::list episodes(int64_t runId) {
        runOrThrow(runId);
        pyb::list out;
        for (const EpisodeRecord& e : s().episodes(runId)) {
            pyb::dict d;
            d["id"] = e.id, d["run_id"] = e.runId, d["planner"] = e.planner, d["index"] = e.index, d["seed"] = e.seed;
            const nlohmann::json m = nlohmann::json::parse(e.metrics, nullptr, false);
            if (m.is_object())
                for (auto it = m.begin(); it != m.end(); ++it) d[pyb::str(it.key())] = toPython(it.value());
            out.append(d);
        }
        return out;
    }

    pyb::dict series(int64_t runId, const std::string& key) {
        runOrThrow(runId);
        const auto pts = s().metricSeries(runId, key);
        std::vector<int64_t> steps;
        std::vector<double> values;
        for (const MetricPoint& p : pts) steps.push_back(p.step), values.push_back(p.value);
        pyb::dict d;
        d["step"] = arrayOf(steps);
        d["value"] = arrayOf(values);
        return d;
    }

    Scenario scenario(int64_t runId) {
        const RunRecord r = runOrThrow(runId);
        auto text = s().scenarioContent(r.scenarioId);
        if (!text) throw EngineError{"run " + std::to_string(runId) + " has no stored scenario", ErrorKind::NotFound};
        Loaded<Scenario> l = parseScenario(*text, "run " + std::to_string(runId));
        if (!l.ok()) throw EngineError{l.errors.empty() ? "the stored scenario is not valid" : l.errors.front().str(), ErrorKind::Damaged};
        return *l.value;
    }

    void close() { store_.reset(); }

private:
    std::unique_ptr<Store> store_;
};

}  // namespace

void bindStore(pyb::module_& m) {
    pyb::class_<StoreHandle>(m, "Store", "The results database, read-only (the desktop's and the CLI's, or the file given).")
        .def(pyb::init([](const std::optional<pyb::object>& path) {
                 std::optional<std::string> p;
                 if (path && !path->is_none()) p = pyb::module_::import("os").attr("fspath")(*path).cast<std::string>();
                 return std::make_unique<StoreHandle>(p);
             }),
             pyb::arg("path") = pyb::none())
        .def_property_readonly("path", [](StoreHandle& h) { return h.s().path(); })
        .def_property_readonly("schema_version", [](StoreHandle& h) { return h.s().schemaVersion(); })
        .def("runs", &StoreHandle::runs, "Every run, newest last, as dicts.")
        .def(
            "run", [](StoreHandle& h, int64_t id) { return runDict(h.runOrThrow(id)); }, pyb::arg("run_id"))
        .def(
            "params",
            [](StoreHandle& h, int64_t id) {
                h.runOrThrow(id);
                return h.s().params(id);
            },
            pyb::arg("run_id"))
        .def(
            "series_keys",
            [](StoreHandle& h, int64_t id) {
                h.runOrThrow(id);
                return h.s().metricKeys(id);
            },
            pyb::arg("run_id"))
        .def("series", &StoreHandle::series, pyb::arg("run_id"), pyb::arg("key"), "A run's series: {'step': int64 array, 'value': float64 array}.")
        .def("episodes", &StoreHandle::episodes, pyb::arg("run_id"), "A run's episodes: one dict each, its metrics as keys.")
        .def("scenario", &StoreHandle::scenario, pyb::arg("run_id"), "The scenario a run flew.")
        .def("close", &StoreHandle::close)
        .def("__enter__", [](pyb::object self) { return self; })
        .def("__exit__", [](StoreHandle& h, pyb::args) { h.close(); });
}

}  // namespace seeker::py
