// The planner a mission is flown with by default (eval/planner_choice.h): the best measured for
// its scale, said in figures; a damaged table named, not trusted.
#include <gtest/gtest.h>

#include "eval/planner_choice.h"
#include "test_util.h"

using namespace seeker;
using seeker::test::loadShipped;

namespace {

const char* kTable = R"({"format": "seeker-planner-choice", "version": 1, "source": "benchmark, 100 seeds",
  "scales": {
    "classic": [
      {"planner": "oracle", "episodes": 400, "found_all": 100, "median_steps": 9, "score": 0.9},
      {"planner": "belief-greedy", "episodes": 400, "found_all": 98.2, "median_steps": 12, "score": 0.7},
      {"planner": "belief-lookahead", "episodes": 400, "found_all": 99.2, "median_steps": 12, "score": 0.71},
      {"planner": "generalist-lookahead", "episodes": 400, "found_all": 99.2, "median_steps": 12, "score": 0.72}],
    "field": [
      {"planner": "belief-greedy", "episodes": 830, "found_all": 82.2, "median_steps": 60},
      {"planner": "belief-lookahead", "episodes": 830, "found_all": 91.9, "median_steps": 44}]}})";

}  // namespace

TEST(PlannerChoice, TheBestMeasuredForTheScaleSaysWhyAndSkipsWhatCannotFly) {
    PlannerMeasurements m;
    ASSERT_TRUE(parsePlannerMeasurements(kTable, m));
    const Scenario field = loadShipped("field1.json"), small = loadShipped("search1.json");
    EXPECT_EQ(missionScaleOf(field), MissionScale::Field);
    EXPECT_EQ(missionScaleOf(small), MissionScale::Classic);
    auto c = choosePlanner(m, field, nullptr);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->planner, "belief-lookahead");
    EXPECT_EQ(c->why(),
              "belief-lookahead, the best measured on real-scale fields (over 100 units a side): every target found on 91.9 % of 830 "
              "episodes, median 44.0 steps (next: belief-greedy, 82.2 %, 60.0 steps); benchmark, 100 seeds");
    // The oracle knows everything: never the choice. A tie on found-all and steps goes to the score.
    c = choosePlanner(m, small, nullptr);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->planner, "generalist-lookahead");
    // Without the learned planners (no generalist file), the next best.
    c = choosePlanner(m, small, [](const std::string& n) { return n.rfind("generalist", 0) != 0; });
    ASSERT_TRUE(c);
    EXPECT_EQ(c->planner, "belief-lookahead");
    EXPECT_FALSE(choosePlanner(m, small, [](const std::string&) { return false; }));
}

TEST(PlannerChoice, ADamagedTableIsNamedNotTrusted) {
    PlannerMeasurements m;
    for (const auto& [text, says] : std::vector<std::pair<std::string, std::string>>{
             {"[1, 2", "not JSON"},
             {R"({"format": "other", "version": 1})", "not a seeker-planner-choice file"},
             {R"({"format": "seeker-planner-choice", "version": 2, "scales": {}})", "version 1"},
             {R"({"format": "seeker-planner-choice", "version": 1})", "scales is missing"},
             {R"({"format": "seeker-planner-choice", "version": 1, "scales": {"field": {}}})", "scales.field is not a list"},
             {R"({"format": "seeker-planner-choice", "version": 1, "scales": {"field": [{"episodes": 3}]}})", "scales.field[0].planner"},
             {R"({"format": "seeker-planner-choice", "version": 1, "scales": {"field": [{"planner": "x", "episodes": 3, "found_all": 120,
                 "median_steps": 4}]}})",
              "scales.field[0].found_all must be a number from 0 to 100"},
             {R"({"format": "seeker-planner-choice", "version": 1, "scales": {"field": [{"planner": "x", "episodes": 2.5, "found_all": 10,
                 "median_steps": 4}]}})",
              "whole number"}}) {
        const Status s = parsePlannerMeasurements(text, m);
        EXPECT_FALSE(s) << text;
        EXPECT_NE(s.error.find(says), std::string::npos) << text << " -> " << s.error;
    }
}

// The shipped table reads, and names a planner for every scale.
TEST(PlannerChoice, TheShippedTableChoosesForEveryScale) {
    Status err;
    const PlannerMeasurements* m = shippedPlannerMeasurements(&err);
    ASSERT_TRUE(m) << err;
    EXPECT_FALSE(m->source.empty());
    for (const char* name : {"search1.json", "field1.json"}) {
        const auto c = choosePlanner(*m, loadShipped(name), nullptr);
        ASSERT_TRUE(c) << name;
        EXPECT_GE(c->figures.episodes, 100) << name;
    }
}
