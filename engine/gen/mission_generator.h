#pragma once
// Whole random search missions from one seed (SEARCH.md, "Random missions"): a clutter map of
// level 1..4, a prior area (a rectangle with sides 10..35, or a star-shaped polygon), the goal
// area (the whole world: the formation roams), a 10 x 10 UAV start area away from the prior,
// H targets, occlusion, and T from a rule of thumb. Seeds below kFirstEvaluationMissionSeed are
// for training, seeds from it up for evaluation: no evaluation mission is ever trained on.
#include <cstdint>
#include <optional>
#include <string>

#include "scenario/scenario.h"

namespace seeker {

constexpr uint64_t kFirstEvaluationMissionSeed = 1'000'000;

enum class MissionSeedSet { Training, Evaluation };
inline MissionSeedSet missionSeedSet(uint64_t seed) {
    return seed < kFirstEvaluationMissionSeed ? MissionSeedSet::Training : MissionSeedSet::Evaluation;
}
inline const char* missionSeedSetName(MissionSeedSet s) { return s == MissionSeedSet::Training ? "training" : "evaluation"; }

struct MissionConfig {
    int level = 1;      // clutter level 1..4
    uint64_t seed = 1;  // the whole mission follows from it
    int targets = 3;
    double worldSize = 55.0;
};

// The episode length for a mission: time to reach the prior, to sweep it with the field of
// observation, and slack for the formation that leaves it (documented in docs/scenario-format.md).
int missionStepsRuleOfThumb(const Scenario& s);

// nullopt with a reason when no valid mission was found.
std::optional<Scenario> generateMission(const MissionConfig& cfg, std::string* error = nullptr);

}  // namespace seeker
