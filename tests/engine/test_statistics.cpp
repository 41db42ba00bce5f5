#include <gtest/gtest.h>

#include "eval/statistics.h"

using namespace seeker;

TEST(Statistics, InterquartileMeanTrimsAQuarterFromEachEnd) {
    EXPECT_DOUBLE_EQ(interquartileMean({8, 1, 7, 2, 6, 3, 5, 4}), 4.5);  // the mean of 3, 4, 5, 6
    // Ten values: 3 and 8 count half (the quartiles fall inside them).
    EXPECT_DOUBLE_EQ(interquartileMean({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}), 5.5);
    EXPECT_DOUBLE_EQ(interquartileMean({1, 2, 3, 4, 5, 6, 7, 8, 9, 1000}), 5.5);  // an outlier does not move it
    EXPECT_DOUBLE_EQ(interquartileMean({7}), 7.0);
    EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
    EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
}

TEST(Statistics, BootstrapIntervalIsSeededAndNarrowsWithSeeds) {
    std::vector<double> few{60, 80, 70, 90, 75}, many;
    for (int k = 0; k < 40; ++k) many.push_back(few[size_t(k) % few.size()]);
    const SeedStatistics a = seedStatistics(few), b = seedStatistics(few), c = seedStatistics(many);
    EXPECT_DOUBLE_EQ(a.mean, 75.0);
    EXPECT_DOUBLE_EQ(a.meanCi.lo, b.meanCi.lo);  // the same values give the same interval
    EXPECT_DOUBLE_EQ(a.meanCi.hi, b.meanCi.hi);
    EXPECT_LT(a.meanCi.lo, a.mean);
    EXPECT_GT(a.meanCi.hi, a.mean);
    EXPECT_GE(a.meanCi.lo, 60.0);
    EXPECT_LE(a.meanCi.hi, 90.0);
    EXPECT_LT(c.meanCi.hi - c.meanCi.lo, 0.5 * (a.meanCi.hi - a.meanCi.lo));  // 8x the seeds: about 1/sqrt(8) as wide
    const SeedStatistics one = seedStatistics({42});
    EXPECT_DOUBLE_EQ(one.meanCi.lo, 42.0);
    EXPECT_DOUBLE_EQ(one.meanCi.hi, 42.0);
}

TEST(Statistics, ProbabilityOfImprovement) {
    EXPECT_DOUBLE_EQ(probabilityOfImprovement({3, 4}, {1, 2}, true).probability, 1.0);
    EXPECT_DOUBLE_EQ(probabilityOfImprovement({3, 4}, {1, 2}, false).probability, 0.0);  // fewer is better
    EXPECT_DOUBLE_EQ(probabilityOfImprovement({1, 2}, {1, 2}, true).probability, 0.5);
    EXPECT_DOUBLE_EQ(probabilityOfImprovement({2, 2}, {1, 2}, true).probability, 0.75);
    const Improvement i = probabilityOfImprovement({5, 6, 7, 8}, {4, 5, 6, 7}, true);
    EXPECT_LE(i.ci.lo, i.probability);
    EXPECT_GE(i.ci.hi, i.probability);
}
