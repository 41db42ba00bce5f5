// The native part of `import seeker` (docs/python.md): the engine's scenarios, environments,
// planners and store for Python. The package's Python files (python/seeker/) build the
// Gymnasium-style classes over it.
#include "common.h"
#include "seeker_version.h"

PYBIND11_MODULE(_seeker, m) {
    m.doc() = "Seeker's engine: scenarios, environments, planners, trained policies and the results store";
    m.attr("__version__") = SEEKER_VERSION;
    seeker::py::registerErrors(m);
    seeker::py::bindScenario(m);
    seeker::py::bindEnvironments(m);
    seeker::py::bindPlanners(m);
    seeker::py::bindStore(m);
}
