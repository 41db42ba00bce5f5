#include "render/axis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace seeker {

double niceStep(double range, int target) {
    const double raw = std::max(range, 1e-12) / std::max(1, target);
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw * (1 - 1e-9)) return m * p;
    return 10 * p;
}

AxisTicks niceAxis(double lo, double hi, int target) {
    AxisTicks t;
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
    if (lo > hi) std::swap(lo, hi);
    if (hi - lo < 1e-12 * std::max(1.0, std::fabs(lo))) hi = lo + 1;
    t.step = niceStep(hi - lo, target);
    t.min = std::floor(lo / t.step + 1e-9) * t.step;
    t.max = std::ceil(hi / t.step - 1e-9) * t.step;
    const int n = int(std::llround((t.max - t.min) / t.step));
    for (int k = 0; k <= n; ++k) t.values.push_back(t.min + k * t.step);
    return t;
}

std::string tickLabel(double value, double step) {
    if (std::fabs(value) < std::fabs(step) * 1e-3) return "0";
    double scale = 1;
    const char* suffix = "";
    const double big = std::max(std::fabs(value), std::fabs(step));
    if (big >= 1e6)
        scale = 1e6, suffix = "M";
    else if (big >= 1e4)
        scale = 1e3, suffix = "k";
    const double s = std::fabs(step) / scale;
    // As many decimals as the step needs (a step of 0.25 needs two, of 5 none), at most six.
    int decimals = 0;
    while (decimals < 6 && std::fabs(s * std::pow(10.0, decimals) - std::round(s * std::pow(10.0, decimals))) > 1e-6) ++decimals;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f%s", decimals, value / scale, suffix);
    return buf;
}

}  // namespace seeker
