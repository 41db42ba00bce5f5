#pragma once
#include <vector>

#include "core/diagnostic.h"
#include "scenario/scenario.h"

namespace seeker {

// Every problem that makes a scenario unusable, each with its field path and no position.
// The file loader adds positions; the editor shows these live.
std::vector<Diagnostic> validateScenario(const Scenario& s);

// What a draft must satisfy (ScenarioChecks::Draft): every field in range, every obstacle a
// proper shape; not yet where things lie (an obstacle over the start, no route to the goal).
std::vector<Diagnostic> validateDraft(const Scenario& s);

// Only the per-field range checks (what fields() declares), for input whose other fields failed.
std::vector<Diagnostic> validateFieldRanges(const Scenario& s);
// Only each obstacle's own shape (sizes, convexity), not its place in a world.
std::vector<Diagnostic> validateObstacleShapes(const std::vector<Obstacle>& obstacles);

}  // namespace seeker
