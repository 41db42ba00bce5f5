#pragma once
// Whole random search missions from one seed (SEARCH.md, "Random missions"): a clutter map of
// level 1..4, a prior area (a rectangle with sides 10..35, or a star-shaped polygon), the goal
// area (the whole world: the formation roams), a 10 x 10 UAV start area away from the prior,
// H targets, occlusion, and T from a rule of thumb. Seeds below kFirstEvaluationMissionSeed are
// for training, seeds from it up for evaluation: no evaluation mission is ever trained on.
#include <cstdint>
#include <optional>
#include <string>

#include "core/error.h"
#include "scenario/scenario.h"

namespace seeker {

constexpr uint64_t kFirstEvaluationMissionSeed = 1'000'000;

enum class MissionSeedSet { Training, Evaluation };
inline MissionSeedSet missionSeedSet(uint64_t seed) {
    return seed < kFirstEvaluationMissionSeed ? MissionSeedSet::Training : MissionSeedSet::Evaluation;
}
inline const char* missionSeedSetName(MissionSeedSet s) { return s == MissionSeedSet::Training ? "training" : "evaluation"; }

// Which family a mission is drawn from. Classic: SEARCH.md's 55 x 55 missions, seed for seed as
// they always were. Field: SCALE.md's real-scale missions: a world side drawn from 150 to 400,
// clutter at the classic density (obstacles scale with the area), a prior covering 5 to 25 % of
// the world, probabilistic detection on a third of them, endurance with a return to launch on
// a third, and T from the same rule of thumb.
enum class MissionFamily { Classic, Field };
inline const char* missionFamilyName(MissionFamily f) { return f == MissionFamily::Classic ? "classic" : "field"; }
// The family of that name ("classic", "field"); nullopt for another.
inline std::optional<MissionFamily> missionFamilyNamed(const std::string& name) {
    for (MissionFamily f : {MissionFamily::Classic, MissionFamily::Field})
        if (name == missionFamilyName(f)) return f;
    return std::nullopt;
}

struct MissionConfig {
    int level = 1;      // clutter level 1..4
    uint64_t seed = 1;  // the whole mission follows from it
    int targets = 3;
    double worldSize = 55.0;  // classic family
    MissionFamily family = MissionFamily::Classic;
};

// The episode length for a mission: time to reach the prior, to sweep it with the field of
// observation, and slack for the formation that leaves it (documented in docs/scenario-format.md).
// At most `most` steps (400 for the classic family, 2000 for real-scale fields).
int missionStepsRuleOfThumb(const Scenario& s, int most = 400);

// nullopt with the reason (bad-input) when no valid mission was found.
std::optional<Scenario> generateMission(const MissionConfig& cfg, Status* error = nullptr);

}  // namespace seeker
