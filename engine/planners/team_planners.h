#pragma once
// Team search (SCALE.md, "Teams"): the search planners for several UAVs on one mission, each
// UAV seeing the team's sightings (one shared belief) and its own state, a seen target chased
// by the UAV nearest it:
//  - lawnmower and expanding-square on a partition of the search area: the prior's lanes (then
//    the goal area's) cut into one contiguous band per UAV of equal lane length (equal free
//    area at the track spacing), each band given to the UAV that finishes it soonest over every
//    assignment of bands to UAVs (the makespan: the way to the band plus its lanes); the
//    expanding square is flown from each band's centre, clipped to the band;
//  - belief-greedy and belief-lookahead with sequential allocation (TeamBoard): each step UAV 1
//    chooses, then UAV 2 on what UAV 1's choice leaves, and so on;
//  - any other single-UAV planner (a trained policy) flown by every UAV on its own knowledge.
// A team of one flies the single-UAV planner itself, unchanged.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "env/knowledge.h"
#include "env/rollout.h"

namespace seeker {

// Bands of rows: parts[b] holds the rows (bottom to top) of band b, the bands contiguous and
// of as equal a total lane length as whole rows allow. Fewer rows than parts leave bands empty.
std::vector<std::vector<std::vector<Vec2>>> splitRows(const std::vector<std::vector<Vec2>>& rows, int parts);
// The assignment of bands to UAVs with the least makespan (every permutation up to 8):
// owner[b] is the UAV flying band b; cost[u][b] the time for UAV u to fly band b.
std::vector<int> assignBands(const std::vector<std::vector<double>>& cost);

// Each UAV's search pattern for the partitioned lawnmower (`expanding` false) or expanding
// square, from the team's starts.
std::vector<std::vector<Vec2>> partitionedPatterns(const Scenario& team, const std::vector<Vec2>& starts, bool expanding);

// The team's moves kept apart (a collision shield between UAVs): in order, each UAV's move is
// kept when it stays `margin` beyond its separation from every UAV before it (as they move) and
// every UAV after it (where they stand), or never closes on one already too near; else the
// clear move nearest it in heading (steps of pi/8 either side, the length, half and a quarter
// of it), else it holds still. Obstacles as shieldAction keeps them.
void separateTeamMoves(const Environment& env, std::vector<Action>& actions, double margin = 0.25);

// The team planner of that name for the environment's team; nullptr when there is none (the
// planner is unknown, or needs the belief the mission was built without). A single-UAV planner
// is flown per UAV by `member` (a trained policy, say) when given.
using MemberFactory = std::function<std::unique_ptr<Policy>(const Environment& env, int uav)>;
std::unique_ptr<TeamPolicy> makeTeamPlanner(const std::string& name, const Environment& env, const MemberFactory& member = nullptr);

}  // namespace seeker
