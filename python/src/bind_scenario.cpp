// Scenarios from Python: load, parse, validate (the CLI's diagnostics), generate, save.
#include <cerrno>
#include <sys/stat.h>

#include "common.h"
#include "gen/mission_generator.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"

namespace seeker::py {

namespace {
PyObject* gSeekerError = nullptr;
PyObject* gScenarioError = nullptr;

void raiseScenarioFailure(const ScenarioFailure& f) {
    if (f.missing) {
        // FileNotFoundError(errno, the engine's sentence, the file), as open() raises it.
        pyb::object e = pyb::reinterpret_borrow<pyb::object>(PyExc_FileNotFoundError)(ENOENT, f.message, f.file);
        PyErr_SetObject(PyExc_FileNotFoundError, e.ptr());
        return;
    }
    pyb::object e = pyb::reinterpret_borrow<pyb::object>(gScenarioError)(f.message);
    e.attr("diagnostics") = pyb::cast(f.diagnostics);
    e.attr("kind") = errorKindName(f.kind);
    e.attr("file") = f.file.empty() ? pyb::none() : pyb::object(pyb::str(f.file));
    PyErr_SetObject(gScenarioError, e.ptr());
}
}  // namespace

void registerErrors(pyb::module_& m) {
    gSeekerError = PyErr_NewExceptionWithDoc("seeker.SeekerError", "An engine operation failed; the message is the engine's sentence.",
                                             PyExc_RuntimeError, nullptr);
    PyObject* bases = PyTuple_Pack(2, gSeekerError, PyExc_ValueError);
    gScenarioError = PyErr_NewExceptionWithDoc("seeker.ScenarioError",
                                               "A scenario is not valid; `diagnostics` lists the engine's FILE:LINE:COL lines.", bases, nullptr);
    Py_DECREF(bases);
    m.add_object("SeekerError", pyb::handle(gSeekerError));
    m.add_object("ScenarioError", pyb::handle(gScenarioError));
    pyb::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const ScenarioFailure& f) {
            raiseScenarioFailure(f);
        } catch (const EngineError& e) {
            pyb::object x = pyb::reinterpret_borrow<pyb::object>(gSeekerError)(e.message);
            x.attr("kind") = errorKindName(e.kind);
            PyErr_SetObject(gSeekerError, x.ptr());
        }
    });
}

namespace {
pyb::object number(double v) { return pyb::float_(v); }

template <class J> pyb::object convert(const J& j) {
    switch (j.type()) {
        case nlohmann::json::value_t::null: return pyb::none();
        case nlohmann::json::value_t::boolean: return pyb::bool_(j.template get<bool>());
        case nlohmann::json::value_t::number_integer: return pyb::int_(j.template get<int64_t>());
        case nlohmann::json::value_t::number_unsigned: return pyb::int_(j.template get<uint64_t>());
        case nlohmann::json::value_t::number_float: return number(j.template get<double>());
        case nlohmann::json::value_t::string: {
            // The store writes non-finite numbers as these strings (store/store.h).
            const std::string s = j.template get<std::string>();
            if (s == "nan") return number(std::numeric_limits<double>::quiet_NaN());
            if (s == "inf") return number(std::numeric_limits<double>::infinity());
            if (s == "-inf") return number(-std::numeric_limits<double>::infinity());
            return pyb::str(s);
        }
        case nlohmann::json::value_t::array: {
            pyb::list l;
            for (const auto& v : j) l.append(convert(v));
            return std::move(l);
        }
        case nlohmann::json::value_t::object: {
            pyb::dict d;
            for (auto it = j.begin(); it != j.end(); ++it) d[pyb::str(it.key())] = convert(it.value());
            return std::move(d);
        }
        default: return pyb::none();
    }
}
}  // namespace

pyb::object toPython(const nlohmann::ordered_json& j) { return convert(j); }
pyb::object toPython(const nlohmann::json& j) { return convert(j); }

Scenario loadScenarioOrThrow(const std::string& path) {
    Loaded<Scenario> r = loadScenarioFile(path);
    if (r.ok()) return std::move(*r.value);
    ScenarioFailure f;
    f.file = path;
    f.kind = r.kind;
    struct stat st {};
    f.missing = ::stat(path.c_str(), &st) != 0 && errno == ENOENT;
    for (const Diagnostic& d : r.errors) f.diagnostics.push_back(d.str());
    f.message = f.diagnostics.empty() ? path + ": not a valid scenario" : f.diagnostics.front();
    if (f.diagnostics.size() > 1) f.message += " (and " + std::to_string(f.diagnostics.size() - 1) + " more problems: see .diagnostics)";
    throw f;
}

Scenario scenarioFrom(const pyb::handle& h) {
    if (pyb::isinstance<Scenario>(h)) return h.cast<Scenario>();
    pyb::module_ os = pyb::module_::import("os");
    if (pyb::isinstance<pyb::str>(h) || pyb::hasattr(h, "__fspath__")) return loadScenarioOrThrow(os.attr("fspath")(h).cast<std::string>());
    throw pyb::type_error("a scenario must be a seeker.Scenario or a path to a scenario file, not " +
                          std::string(pyb::str(h.get_type().attr("__name__"))));
}

namespace {
std::vector<std::string> validateArgument(const pyb::handle& h) {
    std::vector<std::string> out;
    if (pyb::isinstance<Scenario>(h)) {
        for (const Diagnostic& d : validateScenario(h.cast<const Scenario&>())) out.push_back(d.str());
        return out;
    }
    try {
        scenarioFrom(h);
    } catch (const ScenarioFailure& f) {
        if (f.missing) throw;
        return f.diagnostics;
    }
    return out;
}

Scenario parseOrThrow(const std::string& text, const std::string& label) {
    Loaded<Scenario> r = parseScenario(text, label);
    if (r.ok()) return std::move(*r.value);
    ScenarioFailure f;
    for (const Diagnostic& d : r.errors) f.diagnostics.push_back(d.str());
    f.message = f.diagnostics.empty() ? label + ": not a valid scenario" : f.diagnostics.front();
    throw f;
}

Scenario generateOrThrow(int level, uint64_t seed, int targets, double worldSize) {
    if (level < 1 || level > 4) throw pyb::value_error("level must be 1..4, not " + std::to_string(level));
    if (targets < 1 || targets > 12) throw pyb::value_error("targets must be 1..12, not " + std::to_string(targets));
    if (!(worldSize >= 30.0 && worldSize <= 400.0)) throw pyb::value_error("world_size must lie in 30..400 units");
    MissionConfig c;
    c.level = level;
    c.seed = seed;
    c.targets = targets;
    c.worldSize = worldSize;
    Status error;
    std::optional<Scenario> s = generateMission(c, &error);
    if (!s) throw EngineError{error.at("no mission for seed " + std::to_string(seed))};
    return std::move(*s);
}
}  // namespace

void bindScenario(pyb::module_& m) {
    pyb::class_<Scenario>(m, "Scenario", "A valid mission: its map, UAV, targets, sensing and episode length.")
        .def_readonly("name", &Scenario::name)
        .def_readonly("description", &Scenario::description)
        .def_property_readonly("width", [](const Scenario& s) { return s.world.width; })
        .def_property_readonly("height", [](const Scenario& s) { return s.world.height; })
        .def_property_readonly(
            "max_steps", [](const Scenario& s) { return s.episode.maxSteps; }, "T, the episode's step limit")
        .def_property_readonly(
            "max_step_length", [](const Scenario& s) { return s.uav.maxStep; }, "L, the longest step")
        .def_property_readonly("targets", [](const Scenario& s) { return s.targets.count; })
        .def_property_readonly("obstacles", [](const Scenario& s) { return s.obstacles.size(); })
        .def_property_readonly("hash", &scenarioHash, "SHA-256 of the canonical JSON (the store's key)")
        .def("to_json", &scenarioToText, "The scenario as a version 2 file's text.")
        .def(
            "save",
            [](const Scenario& s, const pyb::object& path) {
                const std::string p = pyb::module_::import("os").attr("fspath")(path).cast<std::string>();
                if (Status st = saveScenarioFile(p, s); !st) throw EngineError{st};
            },
            pyb::arg("path"), "Writes the scenario file (atomically; the folder must exist).")
        .def("__repr__", [](const Scenario& s) {
            return "<seeker.Scenario '" + s.name + "' " + std::to_string(int(s.world.width)) + " x " + std::to_string(int(s.world.height)) + ", " +
                   std::to_string(s.targets.count) + " targets, T=" + std::to_string(s.episode.maxSteps) + ">";
        });
    m.def(
        "load", [](const pyb::object& path) { return scenarioFrom(path); }, pyb::arg("path"),
        "Reads a scenario file; raises ScenarioError (with .diagnostics) or FileNotFoundError.");
    m.def("loads", &parseOrThrow, pyb::arg("text"), pyb::arg("label") = "<string>", "Parses a scenario from its JSON text.");
    m.def("validate", &validateArgument, pyb::arg("scenario"),
          "The problems of a scenario file (or object) as the CLI prints them: FILE:LINE:COL: error: FIELD: MESSAGE. Empty when valid.");
    m.def("generate_mission", &generateOrThrow, pyb::arg("level") = 1, pyb::arg("seed") = 1, pyb::arg("targets") = 3, pyb::arg("world_size") = 55.0,
          "A random search mission (SEARCH.md): seeds below 1 000 000 are training missions, from it up evaluation ones.");
    m.attr("FIRST_EVALUATION_MISSION_SEED") = kFirstEvaluationMissionSeed;
}

}  // namespace seeker::py
