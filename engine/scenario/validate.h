#pragma once
#include <vector>

#include "core/diagnostic.h"
#include "scenario/scenario.h"

namespace seeker {

// Every problem that makes a scenario unusable, each with its field path and no position.
// The file loader adds positions; the editor shows these live.
std::vector<Diagnostic> validateScenario(const Scenario& s);

}  // namespace seeker
