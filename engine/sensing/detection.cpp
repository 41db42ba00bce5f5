#include "sensing/detection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/format.h"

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

double Detector::detectionProbability(double D) const {
    if (!(D > 0)) return 0.0;
    return probabilistic() ? 1.0 - std::exp(-D / c_.dRef) : 1.0;
}

double Detector::missProbability(double D) const {
    if (!probabilistic()) return D > 0 ? 0.0 : 1.0;
    return std::exp(-D / c_.dRef);
}

double Detector::rangeAtProbability(double p) const {
    if (!probabilistic()) return c_.foRadius;
    // 1 - exp(-D / d_ref) = p  <=>  D = -d_ref ln(1 - p)  <=>  d = (k / D)^(1/4)
    const double D = -c_.dRef * std::log(1.0 - p);
    return std::min(c_.foRadius, std::pow(c_.k / D, 0.25));
}

double Detector::sweepWidth(double stepLength) const {
    const double r = c_.foRadius;
    if (!(r > 0) || !(stepLength > 0)) return 0.0;
    // Looks every stepLength along the track at a phase in [0, 1) of a step; the curve at
    // lateral offset x is the mean over phases of 1 - prod(1 - p(d)) over the looks within r.
    constexpr int kOffsets = 400, kPhases = 64;
    const int maxLooks = int(std::ceil(2 * r / stepLength)) + 2;
    double integral = 0.0;
    for (int i = 0; i < kOffsets; ++i) {
        const double x = (i + 0.5) * r / kOffsets;
        double curve = 0.0;
        for (int ph = 0; ph < kPhases; ++ph) {
            const double y0 = -r + (ph + 0.5) / kPhases * stepLength;
            double miss = 1.0;
            for (int j = 0; j < maxLooks && miss > 0; ++j) {
                const double y = y0 + j * stepLength;
                if (y > r) break;
                miss *= 1.0 - detectionProbability(confidence(std::hypot(x, y)));
            }
            curve += 1.0 - miss;
        }
        integral += curve / kPhases;
    }
    return 2.0 * integral * r / kOffsets;
}

const char* Detector::occlusionName() const {
    switch (c_.occlusion) {
        case Occlusion::Block: return "block";
        case Occlusion::Attenuate: return "attenuate";
        default: return "none";
    }
}

std::string Detector::detectionText() const {
    return probabilistic() ? "probabilistic (d_ref " + fmtNumber(c_.dRef) + ")" : std::string("deterministic");
}

std::string Detector::occlusionText() const {
    if (c_.occlusion == Occlusion::Attenuate) return "attenuate (" + fmtNumber(c_.attenuation) + " per obstacle)";
    return occlusionName();
}

std::string Detector::confidenceText() const {
    char visit[32];
    std::snprintf(visit, sizeof visit, "%.4g", visitDistance());
    return "D = " + fmtNumber(c_.k) + " / max(d, " + fmtNumber(c_.d0) + ")^4 within r = " + fmtNumber(c_.foRadius) +
           "; visit at D >= " + fmtNumber(c_.dMin) + " (d <= " + visit + ")";
}

std::vector<float> Detector::probabilityByTenths() const {
    std::vector<float> out;
    for (int k10 = 0; k10 <= int(std::ceil(radius() * 10)) + 1; ++k10) out.push_back(float(detectionProbability(confidence(k10 / 10.0))));
    return out;
}

}  // namespace seeker
