#pragma once
// Statistics over training seeds (Agarwal et al. 2021, "Deep RL at the edge of the statistical
// precipice"): the mean, the median, the interquartile mean (IQM: the mean of the middle 50 %
// of the values, a quarter trimmed from each end, fractional values weighted), a 95 % percentile
// bootstrap confidence interval of the mean and of the IQM, and the probability of improvement
// of one planner over another. The bootstrap is seeded: the same values give the same interval.
#include <cstdint>
#include <vector>

namespace seeker {

constexpr int kBootstrapResamples = 10000;
constexpr uint64_t kBootstrapSeed = 20211206;  // fixed: intervals are reproducible

struct Interval {
    double lo = 0, hi = 0;
};

struct SeedStatistics {
    int n = 0;
    double mean = 0, median = 0, iqm = 0;
    Interval meanCi, iqmCi;  // 95 %, percentile bootstrap over the values
};

double median(std::vector<double> v);
// The interquartile mean of v (empty: 0). n < 4: the mean of what remains after trimming
// n / 4 from each end with fractional weights, which for n = 1..3 is the median-weighted mean.
double interquartileMean(std::vector<double> v);
SeedStatistics seedStatistics(const std::vector<double>& values, uint64_t seed = kBootstrapSeed, int resamples = kBootstrapResamples);

// P(X > Y) over every pair (x_i, y_j), ties counting one half: the chance that a run of X beats
// one of Y (higherIsBetter false flips the comparison, for steps and path). With its 95 %
// bootstrap interval (X and Y resampled independently).
struct Improvement {
    double probability = 0.5;
    Interval ci;
};
Improvement probabilityOfImprovement(const std::vector<double>& x, const std::vector<double>& y, bool higherIsBetter, uint64_t seed = kBootstrapSeed,
                                     int resamples = kBootstrapResamples);

}  // namespace seeker
