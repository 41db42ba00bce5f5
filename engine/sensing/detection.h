#pragma once
// The confidence model: D = k / max(d, d0)^4 inside the field of observation, else 0,
// with optional occlusion by obstacles (MODEL.md, "Detection").
#include "core/vec.h"
#include "scenario/scenario.h"
#include "world/world.h"

namespace seeker {

class Detector {
public:
    explicit Detector(const SensingConfig& c) : c_(c) {}

    // D for a target at distance d, ignoring obstacles.
    double confidence(double d) const;
    double dMax() const { return confidence(0.0); }
    // The distance at which D falls to d_min: how close a visit needs to be.
    double visitDistance() const;
    // D as the UAV at uav senses a target at target, with the configured occlusion.
    double sense(const World& world, const Vec2& uav, const Vec2& target) const;
    bool visits(double D) const { return D >= c_.dMin; }
    const SensingConfig& config() const { return c_; }

private:
    SensingConfig c_;
};

}  // namespace seeker
