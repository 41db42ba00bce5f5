#include "eval/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/rng.h"

namespace seeker {

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double interquartileMean(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    // Each value covers [i, i+1) of [0, n); keep what lies in [n/4, 3n/4).
    const double n = double(v.size()), lo = 0.25 * n, hi = 0.75 * n;
    double sum = 0, weight = 0;
    for (size_t i = 0; i < v.size(); ++i) {
        const double w = std::max(0.0, std::min(double(i + 1), hi) - std::max(double(i), lo));
        sum += w * v[i];
        weight += w;
    }
    return sum / weight;
}

namespace {

double mean(const std::vector<double>& v) { return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

// The 2.5 and 97.5 percentiles of sorted draws (linear interpolation).
Interval percentiles(std::vector<double> draws) {
    std::sort(draws.begin(), draws.end());
    auto at = [&](double q) {
        const double pos = q * double(draws.size() - 1);
        const size_t i = size_t(std::floor(pos));
        const double f = pos - double(i);
        return i + 1 < draws.size() ? draws[i] * (1 - f) + draws[i + 1] * f : draws[i];
    };
    return {at(0.025), at(0.975)};
}

std::vector<double> resample(const std::vector<double>& v, Rng& rng) {
    std::vector<double> out(v.size());
    for (auto& x : out) x = v[size_t(rng.below(uint64_t(v.size())))];
    return out;
}

double improvement(const std::vector<double>& x, const std::vector<double>& y, bool higherIsBetter) {
    double s = 0;
    for (double a : x)
        for (double b : y) s += a == b ? 0.5 : ((a > b) == higherIsBetter ? 1.0 : 0.0);
    return s / double(x.size() * y.size());
}

}  // namespace

SeedStatistics seedStatistics(const std::vector<double>& values, uint64_t seed, int resamples) {
    SeedStatistics s;
    s.n = int(values.size());
    if (values.empty()) return s;
    s.mean = mean(values);
    s.median = median(values);
    s.iqm = interquartileMean(values);
    Rng rng(seed);
    std::vector<double> means, iqms;
    means.reserve(size_t(resamples));
    iqms.reserve(size_t(resamples));
    for (int k = 0; k < resamples; ++k) {
        const auto r = resample(values, rng);
        means.push_back(mean(r));
        iqms.push_back(interquartileMean(r));
    }
    s.meanCi = percentiles(means);
    s.iqmCi = percentiles(iqms);
    return s;
}

Improvement probabilityOfImprovement(const std::vector<double>& x, const std::vector<double>& y, bool higherIsBetter, uint64_t seed, int resamples) {
    Improvement out;
    if (x.empty() || y.empty()) return out;
    out.probability = improvement(x, y, higherIsBetter);
    Rng rng(seed);
    std::vector<double> draws;
    draws.reserve(size_t(resamples));
    for (int k = 0; k < resamples; ++k) draws.push_back(improvement(resample(x, rng), resample(y, rng), higherIsBetter));
    out.ci = percentiles(draws);
    return out;
}

}  // namespace seeker
