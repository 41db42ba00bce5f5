#pragma once
// The sensing model, one for every caller (MODEL.md, "Detection"; SCALE.md, "Search-theory
// measures"): the confidence D = k / max(d, d0)^4 inside the field of observation (radius r),
// else 0, with optional occlusion by obstacles; whether a target in view is seen (always, or
// with p = 1 - exp(-D / d_ref) per look); when it counts as visited (D >= d_min); the sweep
// width of a straight pass. Nothing outside scenario/ and sensing/ reads SensingConfig.
#include <string>

#include "core/vec.h"
#include <vector>

#include "scenario/scenario.h"
#include "world/world.h"

namespace seeker {

class Detector {
public:
    explicit Detector(const SensingConfig& c) : c_(c) {}

    // The field of observation's radius r.
    double radius() const { return c_.foRadius; }
    // D for a target at distance d, ignoring obstacles.
    double confidence(double d) const;
    double dMax() const { return confidence(0.0); }
    // The distance at which D falls to d_min: how close a visit needs to be.
    double visitDistance() const;
    // D as the UAV at uav senses a target at target, with the configured occlusion.
    double sense(const World& world, const Vec2& uav, const Vec2& target) const;
    bool visits(double D) const { return D >= c_.dMin; }

    // Detection: deterministic sees every target with D > 0; probabilistic each with
    // p = 1 - exp(-D / d_ref) per look.
    bool probabilistic() const { return c_.detection == Detection::Probabilistic; }
    double detectionProbability(double D) const;
    // The probability that one look misses a target of confidence D in view (the belief's
    // factor for a cell in sight): exp(-D / d_ref), or 0 for deterministic detection.
    double missProbability(double D) const;
    // Whether one look with the uniform draw u in [0, 1) sees a target of confidence D.
    bool detects(double D, double u) const { return D > 0 && (!probabilistic() || u < detectionProbability(D)); }
    // The farthest distance (within r) at which one look sees a target with probability p
    // (0 < p < 1); r for deterministic detection.
    double rangeAtProbability(double p) const;
    // The sweep width W: the integral of the lateral-range curve (the probability that a
    // straight pass at lateral offset x, looking every `stepLength`, sees a target, averaged over
    // where the looks fall along the track), occlusion ignored. 2r for deterministic detection
    // with steps no longer than the field's chord; less when looks miss.
    double sweepWidth(double stepLength) const;
    // The detection probability of one look at a target in view at each distance 0, 0.1, 0.2, ...
    // up to just past r (the planners' look-up table; [min(size - 1, d * 10)]).
    std::vector<float> probabilityByTenths() const;

    bool blockedByObstacles() const { return c_.occlusion == Occlusion::Block; }
    // Obstacle-distance rays in the observation (the range finder beside the detector).
    int rays() const { return c_.rays; }
    // "deterministic" or "probabilistic (d_ref 2)"; "none", "block" or "attenuate (0.5 per obstacle)".
    std::string detectionText() const;
    std::string occlusionText() const;
    const char* detectionName() const { return probabilistic() ? "probabilistic" : "deterministic"; }
    const char* occlusionName() const;
    // "D = 512 / max(d, 1.5)^4 within r = 10; visit at D >= 2 (d <= 4)"
    std::string confidenceText() const;

private:
    SensingConfig c_;
};

}  // namespace seeker
