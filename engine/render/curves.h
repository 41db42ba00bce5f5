#pragma once
// The cumulative found-all curve as SVG: per planner, the share of episodes with every target
// found by each step (what search practitioners read: how likely, by when).
#include <string>
#include <utility>
#include <vector>

namespace seeker {

struct Curve {
    std::string label;
    std::vector<double> percent;  // index = step
    bool dashed = false;          // a second measure of the same planner (same colour as the one before)
};

// Solid curves take the next colour; a dashed one shares the colour of the curve before it.
std::string foundAllCurvesSvg(const std::vector<Curve>& curves, const std::string& title,
                              const std::string& yLabel = "episodes with all targets found (%)");

}  // namespace seeker
