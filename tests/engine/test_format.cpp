// engine/core/format.h: numbers, durations and word lists as messages print them.
#include "core/format.h"

#include <gtest/gtest.h>

#include <limits>

using namespace seeker;

TEST(Format, NumbersReadBackAsTheSameNumber) {
    EXPECT_EQ(fmtNumber(1), "1");
    EXPECT_EQ(fmtNumber(0.25), "0.25");
    EXPECT_EQ(fmtNumber(180.0001), "180.0001");
    EXPECT_EQ(fmtNumber(1e6), "1e+06");
    for (const double v : {0.1, 1.0 / 3.0, -2.5e-7, 123456.789}) EXPECT_EQ(std::strtod(fmtNumber(v).c_str(), nullptr), v) << fmtNumber(v);
}

TEST(Format, DurationsInSecondsMinutesAndHours) {
    EXPECT_EQ(durationText(42), "42s");
    EXPECT_EQ(durationText(187), "3m07s");
    EXPECT_EQ(durationText(3900), "1h05m");
    EXPECT_EQ(durationText(-1), "?");
    EXPECT_EQ(durationText(std::numeric_limits<double>::quiet_NaN()), "?");
    EXPECT_EQ(durationText(1e8), "?");
}

TEST(Format, WordListsJoinWithCommasAndTheLastWord) {
    EXPECT_EQ(wordList({}), "");
    EXPECT_EQ(wordList({"a"}), "a");
    EXPECT_EQ(wordList({"a", "b"}), "a or b");
    EXPECT_EQ(wordList({"2", "3", "4", "5"}), "2, 3, 4 or 5");
    EXPECT_EQ(wordList({"x", "y", "z"}, "and"), "x, y and z");
}

TEST(Format, NumbersJsonCannotHoldInTheStoresWords) {
    EXPECT_STREQ(nonFiniteWord(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_STREQ(nonFiniteWord(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_STREQ(nonFiniteWord(-std::numeric_limits<double>::infinity()), "-inf");
}
