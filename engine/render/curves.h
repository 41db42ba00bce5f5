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
};

std::string foundAllCurvesSvg(const std::vector<Curve>& curves, const std::string& title);

}  // namespace seeker
