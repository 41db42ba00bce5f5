#pragma once
// Problems in the operator's words: "Obstacle 25 (circle at 12.0, 30.5): overlaps the UAV start"
// instead of "obstacles[24]: overlaps uav.start". Field paths stay in the files' FILE:LINE:COL
// messages (for scripts and editors); the desktop shows these.
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "scenario/scenario.h"

namespace seeker {

// What a field path names, in words: "obstacle 25 (circle at 12.0, 30.5, radius 2.0)", "the UAV
// start", "the targets' prior area", "the goal area", "the world"; the path itself, dots as
// spaces, for anything else.
std::string describeField(const Scenario& s, const std::string& path);

// The problem as one sentence: what, where, then the message with any field it names in words.
std::string operatorMessage(const Scenario& s, const Diagnostic& d);

// The parameters (fields() paths, "sensing.fo_radius") that are lengths in world units, which a
// geo-referenced map shows in metres; the rest are counts, gains, factors or degrees.
const std::vector<std::string>& lengthFieldPaths();
bool isLengthField(const std::string& path);

// What every command, panel or trainer that flies one UAV says of a team mission, in one form:
// "field-team2 is a team of 2 UAVs; a comparison flies one UAV (the Planners dock flies the team
// planners side by side)". `what` names the one-UAV thing, `instead` what flies a team.
std::string oneUavRefusal(const Scenario& s, const std::string& what, const std::string& instead);

}  // namespace seeker
