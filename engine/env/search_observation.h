#pragma once
// The observation for unknown maps and unknown targets ("seeker-obs/2", docs/agent.md): of fixed
// size whatever the map, its size or the number of targets, built only from what the UAV may
// know (UavKnowledge: the map, its own state, the belief, what it has sensed). Version 1
// (Environment::observation) stays for the paper's tables.
//  - an egocentric crop, 15 x 15 cells of a third of the field-of-observation radius around the
//    UAV, two channels: the belief's mass in each cell (a share of the whole mass, x 30, capped
//    at 1) and occupancy (an obstacle or outside the world);
//  - the whole map's belief coarsened to 8 x 8 (shares of the mass, x 8, capped at 1);
//  - a vector: the UAV's position in the world (x / W, y / H), t / T, the step length over the
//    sensing radius, 16 obstacle rays (walls included, over 2 L, as fractions), the direction and
//    distance to the belief's distance-discounted peak, the share of targets visited, and 8 target
//    slots (present and unvisited, in sight now, offset of the last sighting over the sensing
//    radius (capped at 4), steps since over T); targets beyond 8 are left out of the slots, and
//    a mission with more is still flown (their belief is in the maps).
#include <string>
#include <vector>

#include "env/environment.h"
#include "env/knowledge.h"

namespace seeker {

struct SearchObservationLayout {
    static constexpr int kCrop = 15;   // egocentric cells per side
    static constexpr int kCoarse = 8;  // whole-map belief cells per side
    static constexpr int kRays = 16;
    static constexpr int kTargetSlots = 8;
    static constexpr int kPerTarget = 5;
    static constexpr int kCropChannels = 2;
    static constexpr int kImageSize = kCropChannels * kCrop * kCrop;  // first in the vector, channel-major
    static constexpr int kCoarseSize = kCoarse * kCoarse;
    static constexpr int kVectorSize = 2 + 1 + 1 + kRays + 3 + 1 + kTargetSlots * kPerTarget;
    static constexpr int kSize = kImageSize + kCoarseSize + kVectorSize;
    static ObservationLayout layout();  // its blocks and signature ("seeker-obs/2 ...")
};

// Builds the observation for the UAV's current state. Reuses its buffers between calls.
class SearchObservation {
public:
    explicit SearchObservation(UavKnowledge k) : k_(k) {}
    const std::vector<float>& build();
    // The combined belief and its mass as the last build() read them (the episode's current
    // belief until the next step): for callers that need it too, without combining it again.
    const std::vector<float>& belief() const { return belief_; }
    double beliefMass() const { return mass_; }

private:
    void crop(float* out);
    void coarse(float* out);
    void vector(float* out);
    UavKnowledge k_;
    std::vector<float> obs_, belief_;
    double mass_ = 0;
};

}  // namespace seeker
