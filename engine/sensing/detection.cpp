#include "sensing/detection.h"

#include <algorithm>
#include <cmath>

namespace seeker {

double SensingConfig::dMax() const { return Detector(*this).dMax(); }

double Detector::confidence(double d) const {
    if (d > c_.foRadius) return 0.0;
    const double e = std::max(d, c_.d0);
    const double e2 = e * e;
    return c_.k / (e2 * e2);
}

double Detector::visitDistance() const {
    const double d = std::pow(c_.k / c_.dMin, 0.25);
    if (d < c_.d0) return c_.k / std::pow(c_.d0, 4) >= c_.dMin ? std::min(c_.d0, c_.foRadius) : 0.0;
    return std::min(d, c_.foRadius);
}

double Detector::sense(const World& world, const Vec2& uav, const Vec2& target) const {
    const double d = (target - uav).norm();
    double D = confidence(d);
    if (D <= 0 || c_.occlusion == Occlusion::None) return D;
    const int crossed = world.obstaclesCrossed(uav, target);
    if (crossed == 0) return D;
    if (c_.occlusion == Occlusion::Block) return 0.0;
    return D * std::pow(c_.attenuation, crossed);
}

}  // namespace seeker
