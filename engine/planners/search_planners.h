#pragma once
// The search planners practitioners fly (SEARCH.md, "Planners"), each seeing only what the UAV
// may know (UavKnowledge), each with the same pursuit and visit:
//  - lawnmower: boustrophedon sweeps of the prior's free space, then of the goal area, repeating;
//  - expanding-square: the IAMSAR expanding square from the prior's centre;
//  - belief-greedy: receding horizon over the belief: the move (headings x lengths) that sees the
//    most belief mass over the next `horizon` steps.
// Track spacing: 2 r x 0.9 without occlusion, r with it (obstacles hide what lies behind them).
#include <memory>
#include <string>
#include <vector>

#include "env/rollout.h"
#include "planners/flight.h"
#include "env/knowledge.h"
#include "planners/pursuit.h"
#include "env/team_board.h"

namespace seeker {

double trackSpacing(const Scenario& s);

// A point to fly to, and how many steps to wait there.
struct Waypoint {
    Vec2 at{0, 0};
    int wait = 0;
};

// Boustrophedon lanes over an area (horizontal, `spacing` apart, inset by half of it), the
// order starting at the corner nearest `from`. At most maxLanes lanes: a sensor too small for
// the area spreads them wider (memory and time stay bounded for any sensor the validator takes).
constexpr int kMaxLawnmowerLanes = 100000;
std::vector<Vec2> lawnmowerWaypoints(const Area& area, double spacing, const Vec2& from, int maxLanes = kMaxLawnmowerLanes);
// The lanes themselves, bottom to top: each row the ends of its spans inside the area.
std::vector<std::vector<Vec2>> lawnmowerRows(const Area& area, double spacing, int maxLanes = kMaxLawnmowerLanes);
// Rows flown in turn, alternating direction, in whichever of the four ways starts nearest `from`.
std::vector<Vec2> boustrophedon(const std::vector<std::vector<Vec2>>& rows, const Vec2& from);
// The area lawnmowerPattern sweeps after the prior: the goal area, or a Gaussian goal's box.
Area goalSweepArea(const Scenario& s);
// How many lanes the UAV can reach within its episode (lawnmowerPattern's budget).
int reachableLanes(const Scenario& s, double spacing);
// The expanding square from `centre` (legs s, s, 2s, 2s, ...) until it encloses `bounds`.
std::vector<Vec2> expandingSquareWaypoints(const Vec2& centre, double spacing, const Aabb& bounds);

// Flies a list of waypoints in order (skipping the unreachable, waiting where asked), pursuing
// what it sees (pursue) and starting over at the end (repeat).
class WaypointSearchPlanner : public Policy {
public:
    WaypointSearchPlanner(UavKnowledge k, std::string name, bool pursue = true, bool repeat = true);
    std::string name() const override { return name_; }
    void beginEpisode(uint64_t seed) override;
    Action act(const std::vector<float>& observation) override;
    size_t waypointIndex() const { return next_; }

protected:
    // The pattern for this episode (called at its start, from what the UAV knows).
    virtual std::vector<Waypoint> pattern() = 0;
    UavKnowledge k_;
    FlightPlanner flight_;

private:
    bool advance();
    std::string name_;
    bool pursue_, repeat_;
    Pursuit pursuit_;
    std::vector<Waypoint> waypoints_;
    size_t next_ = 0;
    int stuck_ = 0;
    int waited_ = 0;
    bool finished_ = false;
    double lastDist_ = 0;
};

// A fixed path flown blind: waypoints and waits, no pursuit, no repeat, staying at the last
// point. It reads only its own position and the map, never what it senses.
class FixedPathPolicy : public WaypointSearchPlanner {
public:
    FixedPathPolicy(UavKnowledge k, std::string label, std::vector<Waypoint> path)
        : WaypointSearchPlanner(k, std::move(label), false, false), path_(std::move(path)) {}

protected:
    std::vector<Waypoint> pattern() override { return path_; }

private:
    std::vector<Waypoint> path_;
};

class LawnmowerPlanner : public WaypointSearchPlanner {
public:
    explicit LawnmowerPlanner(UavKnowledge k) : WaypointSearchPlanner(k, "lawnmower") {}

protected:
    std::vector<Waypoint> pattern() override;
};

class ExpandingSquarePlanner : public WaypointSearchPlanner {
public:
    explicit ExpandingSquarePlanner(UavKnowledge k) : WaypointSearchPlanner(k, "expanding-square") {}

protected:
    std::vector<Waypoint> pattern() override;
};

// The lawnmower's pattern: the prior's lanes, then the goal area's (for a Gaussian goal, the
// box of its 3-sigma disc and the formation ring). No more lanes than the UAV can reach within
// its episode (T steps of its longest move, or its endurance, over the spacing): a sensor too
// small for the area gets fewer, wider lanes instead of millions it could never fly.
std::vector<Vec2> lawnmowerPattern(const Scenario& s, double spacing, const Vec2& from);

class BeliefGreedyPlanner : public Policy {
public:
    struct Config {
        int horizon = 3;
        int headings = 16;
    };
    BeliefGreedyPlanner(UavKnowledge k, Config c);
    explicit BeliefGreedyPlanner(UavKnowledge k) : BeliefGreedyPlanner(k, Config{}) {}
    std::string name() const override { return "belief-greedy"; }
    void beginEpisode(uint64_t seed) override;
    Action act(const std::vector<float>& observation) override;
    // Flies as one UAV of a team (sequential allocation): it chooses on the team's belief less
    // what earlier UAVs' moves will see, and takes out what its own move will see.
    void joinTeam(const std::shared_ptr<TeamBoard>& board) override { board_ = board; }

private:
    void claim(const std::vector<Vec2>& points);
    void claimPeak(int peak);
    std::shared_ptr<TeamBoard> board_;
    double seenMass(const std::vector<Vec2>& points);
    UavKnowledge k_;
    Config c_;
    FlightPlanner flight_;
    Pursuit pursuit_;
    std::vector<float> map_;
    std::vector<uint32_t> counted_;
    uint32_t stamp_ = 0;
    std::vector<std::pair<int, float>> cells_;
    std::vector<float> pSeen_;  // detection probability by distance, in tenths of a unit
};

// "lawnmower", "expanding-square", "belief-greedy", "belief-lookahead" flying UAV `uav` (of a
// team; alone, each flies as if no other UAV were there); nullptr for another name.
std::unique_ptr<Policy> makeSearchPlanner(const std::string& name, const Environment& env, int uav = 0);

}  // namespace seeker
