#pragma once
// Which planner to fly a mission with, by measurement (issue 25): the found-all share and the
// median steps of every planner, pooled over the shipped missions of each scale, as measured on
// the same seeds (resources/policies/planner-choice.json, written by tools/planner_choice.py from
// `seeker-cli benchmark --json`); the choice is the highest found-all, then the fewest steps, then
// the highest time-discounted score, and it says why in those figures. The CLI and the desktop default to it.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "scenario/scenario.h"

namespace seeker {

// The scale a mission is measured at: the classic 55 x 55 maps (a world's larger side up to
// 100 units) or a real-scale field (larger).
enum class MissionScale { Classic, Field, Count };
constexpr std::array<const char*, size_t(MissionScale::Count)> kMissionScaleNames{"classic", "field"};
constexpr double kFieldScaleSide = 100.0;
MissionScale missionScaleOf(const Scenario& s);
// "maps up to 100 units a side", "real-scale fields (over 100 units a side)".
std::string missionScaleWords(MissionScale s);

struct MeasuredPlanner {
    std::string planner;
    int episodes = 0;
    double foundAll = 0;  // %
    double medianSteps = 0;
    double score = 0;  // the mean time-discounted score (the last tie-break)
};

struct PlannerMeasurements {
    std::string source;  // what was measured, how and at which commit
    std::array<std::vector<MeasuredPlanner>, size_t(MissionScale::Count)> byScale;
};

// Reads the table (format "seeker-planner-choice", version 1); a failure names what is wrong.
Status parsePlannerMeasurements(std::string_view text, PlannerMeasurements& out);
// The shipped table, read once; null with the reason when it is missing or damaged.
const PlannerMeasurements* shippedPlannerMeasurements(Status* error = nullptr);

struct PlannerChoice {
    std::string planner;
    MissionScale scale = MissionScale::Classic;
    MeasuredPlanner figures;
    std::optional<MeasuredPlanner> runnerUp;  // the next best, for the comparison in words
    std::string source;
    // "belief-lookahead, the best measured on real-scale fields (over 100 units a side): every
    // target found on 91.9 % of 830 episodes, median 44 steps (next: belief-greedy, 82.2 %,
    // 60 steps); SOURCE"
    std::string why() const;
};

// The best measured planner for the mission's scale among those `available` accepts; nullopt
// when none measured is available.
std::optional<PlannerChoice> choosePlanner(const PlannerMeasurements& m, const Scenario& s, const std::function<bool(const std::string&)>& available);

}  // namespace seeker
