#pragma once
// belief-lookahead (SCALE.md, issue 24): a receding-horizon tour over macro-actions. The UAV
// may fly to any viewpoint of a coarse free-space graph (one per cell of about the sensor's
// reach, shortest paths between them on the graph); a tour is a sequence of `depth` viewpoints,
// scored by the belief mass it is expected to see, each viewpoint's gain discounted by
// discount^(steps to reach it). Within a tour a cell already looked at counts again only with
// the share a miss leaves (1 - p_detect: nothing under deterministic detection), so under
// probabilistic detection the plan revisits where misses are likely. Each step: pursue what is
// in sight (the shared pursuit), else search the tours (branching `branching` by discounted
// gain, depth `depth`) and fly toward the best tour's first viewpoint, keeping the current
// one unless another tour is `hysteresis` better. It sees only what the UAV may know.
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "env/knowledge.h"
#include "env/rollout.h"
#include "planners/flight.h"
#include "planners/pursuit.h"
#include "env/target_particles.h"
#include "env/team_board.h"

namespace seeker {

class BeliefLookaheadPlanner : public Policy {
public:
    struct Config {
        int depth = 3;
        int branching = 6;
        double discount = 0.93;    // per step (0.93 to 0.99 tried on geo-tempelhof: 0.93 best)
        double spacing = 0.0;      // between viewpoints; 0: from the sensor (0.85 min(W, r sqrt 2))
        double hysteresis = 0.15;  // a new first viewpoint must score this much better
        int maxViewpoints = 4000;
        // What a tour is scored on: the motion law's particles (TargetParticles, this many on a
        // prior of up to 3 600 unit^2, as many more as keep their density on a larger one, at most
        // 4 000), predicted to each viewpoint's arrival step; 0: the belief grid as it is now.
        int particles = 600;
        int horizon = 120;  // steps the particles are predicted ahead
        // With a prior (a policy guiding the search, as in generalist-lookahead): the root also
        // weighs the `priorCandidates` viewpoints nearest the prior's heading, and each root tour
        // scores (1 + priorWeight x max(0, cos of the angle between its first leg and that
        // heading)) times its gain.
        int priorCandidates = 2;
        double priorWeight = 0.25;
    };
    BeliefLookaheadPlanner(UavKnowledge k, Config c, std::unique_ptr<Policy> prior = nullptr);
    explicit BeliefLookaheadPlanner(UavKnowledge k) : BeliefLookaheadPlanner(k, Config{}) {}
    std::string name() const override { return prior_ ? prior_->name() + "-lookahead" : "belief-lookahead"; }
    void beginEpisode(uint64_t seed) override;
    Action act(const std::vector<float>& observation) override;
    double planningSeconds() const override { return setupSeconds_; }
    static constexpr int kSliceSteps = 4;  // particle values are kept per slice of this many steps

    size_t viewpoints() const { return nodes_.size(); }
    // Flies as one UAV of a team: what earlier UAVs' tours look at (the board) is taken as
    // looked at, and this UAV's best tour is claimed for the ones after it.
    void joinTeam(const std::shared_ptr<TeamBoard>& board) override { board_ = board; }
    double spacing() const { return spacing_; }

private:
    struct Node {
        Vec2 at{0, 0};
        std::vector<std::pair<int, float>> cells;  // belief cells in sight, with p_detect there
        std::vector<std::pair<int, float>> edges;  // neighbour, path length
        // Which belief cells of the box around it are in sight (the same rule as the belief's
        // update): [(j - j0) * span + (i - i0)].
        int i0 = 0, j0 = 0, span = 0;
        std::vector<uint8_t> sees;
    };
    bool sees(const Node& n, const Vec2& p) const;
    void build();
    void linkNeighbours(int n, int i, int j);
    const std::vector<float>& distancesFrom(int node);
    void distancesFromUav();
    // What the tour expects to see at viewpoint n, `steps` from now, given what it has seen
    // before; look() marks it seen (undo restores).
    double gain(int n, double steps) const;
    void look(int n, double steps, std::vector<std::pair<int, float>>& undo);
    void scoreViewpoints();  // value_ per time slice: what each viewpoint would see, alone
    int sliceOf(double steps) const;
    int stepOf(double steps) const;
    float pSeen(double d) const;
    // The best tour's score from `from` (a node, or -1 for the UAV) after `steps`, `depth` legs left.
    using Tour = std::vector<std::pair<int, double>>;  // viewpoints and the steps to reach them
    double search(int from, double steps, int depth, int* first, Tour* tour = nullptr);
    void applyTeamLooks();
    void claimTour(const Tour& tour);
    // The particles, their forecast and each viewpoint's value with nothing looked at, made once
    // a step: by this planner alone, or, in a team sharing every sighting, by the first of the
    // team to plan that step, for all (the team board keeps it; the others read it). The value
    // is shared only between UAVs whose viewpoint graphs are the same (body radius, spacing).
    struct Forecast {
        std::optional<TargetParticles> particles;
        std::vector<Vec2> future;               // [step * particles + i]
        std::vector<std::vector<float>> value;  // [slice][node], nothing looked at
        int step = -1, horizon = 0;
        double bodyRadius = 0.0, spacing = 0.0;  // whose graph the value is on
    };
    Forecast& forecast();
    void updateForecast(Forecast& f);
    void baseValue(const Forecast& f, std::vector<std::vector<float>>& out) const;
    // fn(node, distance) for each viewpoint within r of p that sees p.
    template <class F> void forEachNodeInReach(const Vec2& p, double r, F&& fn) const;
    std::vector<int> candidates(const std::vector<float>& dist, double steps);
    // The prior's heading this step (false without a prior or when it stays), and its root
    // candidates and bonus.
    bool priorHeading(const std::vector<float>& observation);
    void addPriorCandidates(std::vector<int>& cands) const;
    double priorBonus(int node) const;

    UavKnowledge k_;
    Config c_;
    FlightPlanner flight_;
    Pursuit pursuit_;
    double spacing_ = 0.0, setupSeconds_ = 0.0;
    bool built_ = false;
    std::vector<Node> nodes_;
    std::unordered_map<int, std::vector<float>> dist_;  // graph distances from a node, cached
    std::vector<float> fromUav_;
    std::vector<float> map_, rem_;
    std::vector<std::vector<float>> value_;  // [slice][node]
    std::vector<int> nodeAt_;                // node of each coarse cell, -1 for none
    int gx_ = 0, gy_ = 0;
    std::vector<float> pSeen_;  // detection probability by distance, in tenths of a unit
    Forecast own_;
    Forecast* fc_ = &own_;     // the forecast this step plans on (own_, or the team's)
    std::vector<float> prem_;  // the share of each particle's weight the tour has not looked at
    int horizon_ = 0;
    int target_ = -1;
    std::vector<std::pair<double, int>> scratch_;
    std::unique_ptr<Policy> prior_;
    std::shared_ptr<TeamBoard> board_;
    bool guided_ = false;  // the prior gave a heading this step
    Vec2 heading_{1, 0};
};

}  // namespace seeker
