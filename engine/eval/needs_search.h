#pragma once
// Does a mission need search? (SEARCH.md, "Shipped search scenarios".) The best fixed path flown
// blind, chosen on training seeds from a family of waypoint sequences with waits (sweeps of the
// prior and of the goal area at several spacings, delayed sweeps, sweeps of the prior grown by
// how far the targets may have gone, expanding squares, parking at a point), against planners
// that look (lawnmower, belief-greedy and belief-lookahead, with pursuit), on other seeds. Every policy here ignores
// T, so each seed is flown once up to a horizon and found-all within T is read off for every T.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planners/search_planners.h"

namespace seeker {

struct BlindPath {
    std::string label;
    std::vector<Waypoint> path;
};

struct BlindFamilyConfig {
    std::vector<double> spacings{4, 6, 8, 10, 12};
    std::vector<int> delays{0, 5, 10};
    std::vector<double> grow{0, 5, 10};  // the prior swept grown by this much
    double parkingStep = 5.0;            // lattice of parking points
    // On worlds larger than the classic 55 x 55 (real-scale fields): the parking lattice is
    // coarsened to about 24 points a side, and the prior is also swept grown by 15 % and 30 % of
    // the world's larger side (the targets have left it by the time the UAV arrives).
};

// The candidate blind paths for a scenario (the UAV's start area's centre as the nominal start).
std::vector<BlindPath> blindPathFamily(const Scenario& s, const BlindFamilyConfig& c = {});

// Step at which every target was visited on each seed (first + k), -1 when not within horizon.
using PolicyMaker = std::function<std::unique_ptr<Policy>(const Environment&)>;
std::vector<int> stepsToFindAll(const Scenario& s, const PolicyMaker& make, uint64_t first, int seeds, int horizon, bool belief);

struct NeedsSearchRow {
    int T = 0;
    std::string blindLabel;  // best blind path on the training seeds at this T
    double blindTrain = 0;   // its found-all share on the training seeds
    double blindTest = 0;    // and on the test seeds
    double lawnmower = 0;    // found-all share on the test seeds
    double beliefGreedy = 0;
    double beliefLookahead = 0;
    bool inWindow() const { return blindTest <= 0.60 && std::max({lawnmower, beliefGreedy, beliefLookahead}) >= 0.95; }
};

struct NeedsSearchConfig {
    uint64_t trainSeed = 1;  // training seeds first .. first + trainSeeds - 1
    int trainSeeds = 100;
    uint64_t testSeed = 10001;  // other seeds for the verdict
    int testSeeds = 200;
    int horizon = 120;
    int minT = 10;
    BlindFamilyConfig family;
};

struct NeedsSearchReport {
    std::vector<NeedsSearchRow> rows;  // one per T from minT to horizon
    int candidates = 0;
    int windowLo = -1, windowHi = -1;  // the T for which the rule holds (first and last), -1 if none
    double seconds = 0;
};

using NeedsSearchProgress = std::function<void(int done, int total)>;
NeedsSearchReport needsSearch(const Scenario& s, const NeedsSearchConfig& c, const NeedsSearchProgress& progress = {});

}  // namespace seeker
