#pragma once
// Where the formation may be, as particles that move by the motion law (SEARCH.md, "What the UAV
// may know": the prior, the goal area, the law and its parameters, the sensor). Each particle is
// a leader: a start drawn from the prior's free space and an end point from the goal, moving
// toward it in a straight line at min(alpha x distance left, max_speed) per step, drawing a new
// end point on arrival when the formation roams. (Turning particles round obstacles, as routes
// bend, was tried: 92.4 % found-all against 94.0 % straight, over 100 seeds of five fields, and
// twice the decision time.) A step where the UAV looks and sees nothing (every UAV of a team,
// whose sightings are shared) scales the weight of each particle in sight by 1 - p_detect; resampled (with jitter) when the
// weights have collapsed onto few, redrawn from the grid belief when none is left, and re-seeded
// around a sighting. In a formation a member's visit re-seeds them as well (the rest fly beside
// it), and a cloud seen empty within 60 steps of a sighting is redrawn around that sighting, as
// far as the formation may have flown since, not from the grid (one target at a time there).
// The belief grid says where a target may be; the particles add where it is heading, which a
// planner that looks ahead needs on a large field.
#include <cstdint>
#include <vector>

#include "belief/belief.h"
#include "core/rng.h"
#include "env/knowledge.h"

namespace seeker {

class TargetParticles {
public:
    TargetParticles(const UavKnowledge& k, int count);
    // How many on this mission's prior: `base` on up to 3 600 unit^2 (a 60 x 60 box), as many
    // more as keep that density on a larger one, at most 4 000.
    static int countFor(const Scenario& s, int base);

    void reset(uint64_t seed);
    // Brings the particles to the UAV's present step and applies what it sensed.
    void update(const UavKnowledge& k);
    // Each particle's position 0..horizon steps from now ([t * size() + i]), its weight fixed.
    void predict(int horizon, std::vector<Vec2>& out) const;
    // Their positions only at the given steps from now: [k * size() + i] for steps[k], predict's
    // (to rounding) without its steps in between.
    void predictAt(const std::vector<int>& steps, std::vector<Vec2>& out) const;

    size_t size() const { return p_.size(); }
    const std::vector<float>& weights() const { return w_; }  // summing to 1

private:
    void draw(size_t i, const Vec2* near, double spread = 1.0);
    // Around the freshest sighting, as far as the formation may have gone since.
    void aroundSighting(const UavKnowledge& k);
    Vec2 drawGoal();
    void advance(Vec2& p, const Vec2& goal) const;  // one step of the motion law
    void move(size_t i);                            // advance, and a new end point on arrival (roam)
    void observe(const UavKnowledge& k);
    void resample();
    void fromBelief(const UavKnowledge& k);

    const Scenario& s_;
    const World& world_;
    Rng rng_;
    int t_ = 0;
    int lastSighting_ = -1;
    Vec2 sightingAt_{0, 0};
    // The targets fly as one formation (a finite start ring): a member seen or visited says
    // where the unvisited ones are, within about the formation's radius.
    bool formation_ = false;
    // Steps after a sighting while a wiped cloud is redrawn around it; later, from the grid belief.
    static constexpr int kFormationMemory = 60;
    std::vector<uint8_t> visitedKnown_;  // targets whose visit was taken as a sighting (once)
    int merges_ = 0;                     // comms merges seen: a merge brings teammates' misses, so the grid re-seeds them
    std::vector<Vec2> p_, goal_;
    std::vector<float> w_;
};

}  // namespace seeker
