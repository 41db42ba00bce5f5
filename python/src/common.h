#pragma once
// What the binding files share: the module's exception types, JSON to Python, and the
// scenario argument (a Scenario object or a path).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "core/error.h"
#include "scenario/scenario.h"

namespace seeker {
class AgentEnvironment;
}

namespace seeker::py {

namespace pyb = pybind11;

// seeker.SeekerError (a RuntimeError) and seeker.ScenarioError (a SeekerError and a ValueError,
// its `diagnostics` the engine's FILE:LINE:COL lines), made once by registerErrors. Both carry
// `kind`, the engine's ErrorKind name ("not-found", "damaged", "busy", ...: core/error.h).
void registerErrors(pyb::module_& m);

// Raised as seeker.SeekerError with the engine's sentence and kind.
struct EngineError {
    std::string message;
    ErrorKind kind = ErrorKind::Internal;
    EngineError(std::string m, ErrorKind k) : message(std::move(m)), kind(k) {}
    explicit EngineError(const Status& s) : message(s.error), kind(s.kind) {}
};
// Raised as seeker.ScenarioError (or FileNotFoundError when the file does not exist).
struct ScenarioFailure {
    std::string message;
    std::vector<std::string> diagnostics;
    std::string file;
    ErrorKind kind = ErrorKind::BadInput;
    bool missing = false;
};

pyb::object toPython(const nlohmann::ordered_json& j);
pyb::object toPython(const nlohmann::json& j);

// A scenario from a Python argument: a seeker.Scenario or a path (str or os.PathLike).
Scenario scenarioFrom(const pyb::handle& h);
// The file's scenario, or ScenarioFailure with every diagnostic.
Scenario loadScenarioOrThrow(const std::string& path);

// A 1-D float array copied from a vector.
template <class T> pyb::array_t<T> arrayOf(const std::vector<T>& v) {
    pyb::array_t<T> a(pyb::ssize_t(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

// The engine's agent environment behind a seeker._EnvCore, or sub-environment index of a
// seeker._VectorCore (TypeError for anything else, IndexError for an index out of range).
AgentEnvironment& agentOf(const pyb::handle& core, int index = -1);

void bindScenario(pyb::module_& m);
void bindEnvironments(pyb::module_& m);
void bindPlanners(pyb::module_& m);
void bindStore(pyb::module_& m);

}  // namespace seeker::py
