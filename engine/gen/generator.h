#pragma once
// Seeded clutter maps (levels 1..4): non-overlapping circles and rectangles, more with
// each level, with S0, the goal area and the UAV start kept free and a target route guaranteed.
#include <cstdint>
#include <optional>
#include <string>

#include "core/error.h"
#include "scenario/scenario.h"

namespace seeker {

struct GeneratorConfig {
    int level = 1;
    uint64_t seed = 1;
    double gap = 1.0;             // least distance between two obstacles
    double edgeMargin = 0.5;      // obstacles keep this far from the world's edges
    double keepFreeMargin = 2.0;  // around S0, the goal area and the UAV start
    int maxAttempts = 50;         // whole maps tried before giving up
    bool keepPriorFree = true;    // keep the targets' prior area clear (version 1 maps); search missions do not
    // The level's obstacle count is for a 55 x 55 world; true scales it with the world's area
    // (real-scale fields keep the same density: level 4 on 165 x 165 is 9 x 24 obstacles).
    bool perArea = false;
};

int obstacleCountForLevel(int level);
// The count for a world of the given area (perArea), capped at the scenario limit.
int obstacleCountForLevel(int level, double area);

// Places obstacles into a copy of base (its world, zones and parameters are kept).
// nullopt, with the reason (bad-input), when no valid map was found within maxAttempts.
std::optional<Scenario> generateScenario(const GeneratorConfig& cfg, const Scenario& base, Status* error = nullptr);

}  // namespace seeker
