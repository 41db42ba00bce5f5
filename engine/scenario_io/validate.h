#pragma once
#include <vector>

#include "core/diagnostic.h"
#include "scenario/scenario.h"

namespace seeker {

// Every problem that makes a scenario unusable, each with its field path and no position.
// The file loader adds positions; the editor shows these live.
// rules: the file format version whose rules apply (version 1 files keep version 1's).
std::vector<Diagnostic> validateScenario(const Scenario& s, int rules = 2);

// What a draft must satisfy (ScenarioChecks::Draft): every field in range, every obstacle a
// proper shape; not yet where things lie (an obstacle over the start, no route to the goal).
std::vector<Diagnostic> validateDraft(const Scenario& s);

// What version 1 files must satisfy beyond the common rules: convex polygons and (placement)
// a start zone clear of every obstacle.
std::vector<Diagnostic> validateVersion1Rules(const Scenario& s, bool placement);

// An area's free space must be at least this large (unit^2).
constexpr double kMinFreeArea = 1.0;

// Only the per-field range checks (what fields() declares), for input whose other fields failed.
std::vector<Diagnostic> validateFieldRanges(const Scenario& s);
// Only each obstacle's own shape (sizes, convexity), not its place in a world.
std::vector<Diagnostic> validateObstacleShapes(const std::vector<Obstacle>& obstacles);

}  // namespace seeker
