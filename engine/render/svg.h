#pragma once
// Pictures of a scenario (and of flown paths) as SVG, written by the engine alone.
#include <string>
#include <vector>

#include "core/vec.h"
#include "scenario/scenario.h"

namespace seeker {

struct SvgPath {
    std::vector<Vec2> points;
    std::string color = "#d62728";
    std::string label;
    double width = 0.25;  // world units
    bool markEnds = true;
};

struct SvgOptions {
    double pixelsPerUnit = 12.0;
    bool showRoutes = true;  // the targets' routes for routeSeed
    uint64_t routeSeed = 0;
    bool showFieldOfObservation = true;
    bool showLegend = true;
    std::vector<SvgPath> paths;  // flown trajectories, target trails, ...
    std::vector<Vec2> marks;     // e.g. obstacle hits
    std::string caption;         // one line under the legend
    // A heat map under everything else (e.g. the belief): values per cell, row-major from (0, 0).
    std::vector<float> heat;
    int heatNx = 0, heatNy = 0;
    double heatCell = 1.0;
    std::vector<Vec2> uavStarts;  // where this episode's UAV started, when drawn from an area
};

std::string renderScenarioSvg(const Scenario& s, const SvgOptions& opt = {});

}  // namespace seeker
