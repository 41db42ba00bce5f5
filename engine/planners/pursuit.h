#pragma once
// Pursuit and visit, shared by every search planner (SEARCH.md): once a target is seen, fly to
// where it will be (its last sightings, the motion law's speed cap) and visit it; a target not
// seen for a while is given up, and the search resumes.
#include <optional>
#include <vector>

#include "planners/flight.h"
#include "env/knowledge.h"

namespace seeker {

class Pursuit {
public:
    struct Config {
        int memory = 12;     // steps after the last sighting before a target is given up
        int lookahead = 40;  // steps of the intercept search
    };
    Pursuit(const Scenario& s, Config c);
    Pursuit(const Scenario& s) : Pursuit(s, Config{}) {}

    void beginEpisode();
    // Call once per step with what the UAV knows; an action when a target is worth chasing.
    std::optional<Action> act(const UavKnowledge& k, FlightPlanner& flight);
    // Where target i is predicted to be at step t (from its sightings); meaningful when tracked.
    Vec2 predict(size_t i, int t) const;
    bool tracking(size_t i, int t) const;

private:
    struct Track {
        int step = -1, prevStep = -1;
        Vec2 pos{0, 0}, prev{0, 0};
    };
    void record(const UavKnowledge& k);
    Config c_;
    double maxStep_, speedCap_, visit_;
    std::vector<Track> tracks_;
};

}  // namespace seeker
