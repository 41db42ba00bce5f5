// Search at real scale (SCALE.md): endurance and return to launch in the model, the
// environment, every planner (EnduranceGuard) and the metrics; the time-discounted score;
// belief-lookahead; the real-scale mission family and clutter per area.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "eval/evaluate.h"
#include "gen/generator.h"
#include "gen/mission_generator.h"
#include "planners/belief_lookahead.h"
#include "planners/endurance_guard.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

Scenario withReturn(Scenario s, double endurance) {
    s.uav.endurance = endurance;
    s.uav.returnTo = ReturnMode::Launch;
    return s;
}

}  // namespace

TEST(Endurance, FilesWithoutItKeepTheirTextAndOnesWithItReadBack) {
    const Scenario s = loadShipped("search1.json");
    const std::string text = scenarioToText(s);
    EXPECT_EQ(text.find("endurance"), std::string::npos);
    EXPECT_EQ(text.find("return"), std::string::npos);
    const Scenario e = withReturn(s, 120.0);
    const std::string etext = scenarioToText(e);
    EXPECT_NE(etext.find("\"endurance\": 120.0"), std::string::npos) << etext;
    EXPECT_NE(etext.find("\"return\": \"launch\""), std::string::npos);
    auto back = parseScenario(etext, "e.json");
    ASSERT_TRUE(back.ok()) << back.errors.front().str();
    EXPECT_EQ(back.value->uav.endurance, 120.0);
    EXPECT_TRUE(back.value->uav.mustReturn());
    EXPECT_DOUBLE_EQ(back.value->uav.homeRadius(), 2.0 * s.uav.maxStep);  // null: 2 L
    EXPECT_NE(scenarioHash(e), scenarioHash(s));
}

TEST(Endurance, TheValidatorRefusesWhatCannotBeFlown) {
    const std::string base = scenarioToText(loadShipped("search1.json"));
    auto with = [&](const std::string& uavFields) {
        std::string t = base;
        const size_t at = t.find("\"body_radius\"");
        t.insert(at, uavFields);
        return parseScenario(t, "x.json");
    };
    auto bad = with("\"endurance\": -5, ");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.errors.front().str().find("uav.endurance"), std::string::npos) << bad.errors.front().str();
    auto word = with("\"return\": \"home\", ");
    ASSERT_FALSE(word.ok());
    EXPECT_NE(word.errors.front().str().find("\"launch\""), std::string::npos) << word.errors.front().str();
    EXPECT_TRUE(with("\"endurance\": null, \"return\": \"launch\", \"return_radius\": 3, ").ok());
}

TEST(Endurance, TheEnvironmentNeverFliesPastItAndCountsTheLost) {
    // search1's UAV takes off in the north-east corner; flying west at full speed, its battery
    // ends after 23 units, farther from home than the return radius (2 L = 10).
    Scenario open = withReturn(loadShipped("search1.json"), 23.0);
    open.obstacles.clear();
    Environment env(open);
    ScriptedPolicy west(std::vector<Action>(40, {5.0, kPi}));
    const EpisodeOutcome o = runEpisode(env, west, 4);
    EXPECT_NEAR(env.pathFlown(), 23.0, 1e-9);
    EXPECT_LT(o.steps, 40);  // ended by the endurance, not by T
    EXPECT_TRUE(o.lost);
    const EpisodeMetrics m = EpisodeMetrics::from(o);
    EXPECT_EQ(m.lost, 1.0);
    EXPECT_NEAR(m.enduranceMargin, 0.0, 1e-9);
    // Out and back: home in time, not lost.
    std::vector<Action> outAndBack(2, {5.0, kPi});
    outAndBack.insert(outAndBack.end(), 2, {5.0, 0.0});
    ScriptedPolicy back(outAndBack);
    const EpisodeOutcome h = runEpisode(env, back, 4);
    EXPECT_FALSE(h.lost);
    EXPECT_NEAR(h.distance, 20.0, 1e-9);
}

TEST(Endurance, EveryPlannerComesHomeInTime) {
    // An endurance that allows about a third of T at full speed: every planner must turn back.
    const Scenario s = withReturn(loadShipped("search3.json"), 70.0);
    Environment env(s);
    for (const std::string name : {"lawnmower", "expanding-square", "belief-greedy", "belief-lookahead", "random", "oracle"}) {
        auto p = makePlanner(name, env);
        ASSERT_TRUE(p) << name;
        EXPECT_NE(dynamic_cast<EnduranceGuard*>(p.get()), nullptr) << name;
        EvalConfig c;
        c.episodes = 8;
        c.seed = 1000;
        const EvalResult r = evaluate(env, *p, c);
        for (const auto& e : r.episodes) {
            EXPECT_EQ(e.metrics.lost, 0.0) << name << " seed " << e.outcome.seed;
            EXPECT_LE(e.outcome.distance, 70.0 + 1e-6) << name;
        }
    }
    // Without endurance or return the planners are not wrapped.
    Environment plain(loadShipped("search3.json"));
    EXPECT_EQ(dynamic_cast<EnduranceGuard*>(makePlanner("lawnmower", plain).get()), nullptr);
}

TEST(Metrics, TheDiscountedScoreIsTheMeanOfOneMinusTheFoundTimeOverT) {
    EXPECT_DOUBLE_EQ(discountedScore({10, 20, -1}, 40), (0.75 + 0.5 + 0.0) / 3.0);
    EXPECT_DOUBLE_EQ(discountedScore({0}, 40), 1.0);
    EXPECT_DOUBLE_EQ(discountedScore({}, 40), 0.0);
    EpisodeMetrics m;
    m.visitSteps = {3, -1};
    m.enduranceMargin = std::numeric_limits<double>::infinity();
    EpisodeMetrics back;
    std::string why;
    ASSERT_TRUE(EpisodeMetrics::fromJson(nlohmann::json::parse(m.json().dump()), back, why)) << why;
    EXPECT_EQ(back.visitSteps, m.visitSteps);
    EXPECT_TRUE(std::isinf(back.enduranceMargin));
}

TEST(BeliefLookahead, FindsTheTargetsOfASearchMissionAndCoversAField) {
    Environment env(loadShipped("search1.json"));
    auto p = makePlanner("belief-lookahead", env);
    ASSERT_TRUE(p);
    EvalConfig c;
    c.episodes = 20;
    c.seed = 1000000;
    const EvalSummary s = evaluate(env, *p, c).summary();
    EXPECT_GE(s.episodeSuccessRate.mean, 90.0);
    // Its viewpoints follow the sensor: about 0.85 r sqrt 2 apart for r = 10 (W = 19.8).
    BeliefLookaheadPlanner la{UavKnowledge(env)};
    env.reset(1);
    la.beginEpisode(1);
    la.act(env.observation());
    EXPECT_NEAR(la.spacing(), 0.85 * 10.0 * std::sqrt(2.0), 1e-9);
    EXPECT_GT(la.viewpoints(), 16u);
}

TEST(SensorOff, APlannerFliesItsSearchPlanToTheEndAsItFliesItUntilItsFirstSighting) {
    // Before its first sighting a planner that looks has seen "nothing yet", so with the sensor
    // off it flies the very path it flies with the sensor on, up to that sighting, and then on
    // to T without ever seeing or visiting a target; the belief still learns where it looked.
    for (const char* name : {"belief-lookahead", "belief-greedy"}) {
        Environment on(loadShipped("search3.json"));
        Environment off(loadShipped("search3.json"));
        off.setSensorOff(true);
        auto a = makePlanner(name, on);
        auto b = makePlanner(name, off);
        ASSERT_TRUE(a && b);
        for (uint64_t seed = 1000000; seed < 1000004; ++seed) {
            EpisodeTrace ta, tb;
            const EpisodeOutcome oa = runEpisode(on, *a, seed, &ta);
            const EpisodeOutcome ob = runEpisode(off, *b, seed, &tb);
            ASSERT_GE(oa.firstSightingStep, 1) << name << " " << seed;  // search3's targets start out of sight
            for (int t = 0; t <= oa.firstSightingStep; ++t) EXPECT_EQ(ta.uav[size_t(t)], tb.uav[size_t(t)]) << name << " " << seed << " step " << t;
            const long common = long(std::min(ta.targets.size(), tb.targets.size()));
            EXPECT_TRUE(std::equal(ta.targets.begin(), ta.targets.begin() + common, tb.targets.begin())) << "the targets move as they did";
            EXPECT_EQ(ob.firstSightingStep, -1);
            EXPECT_EQ(ob.visited, 0);
            EXPECT_EQ(int(tb.uav.size()) - 1, off.scenario().episode.maxSteps) << "flown to T";
        }
        // The belief has learned that nothing was where the UAV looked last, and holds the
        // targets' mass elsewhere.
        ASSERT_TRUE(off.belief() && off.mission()->belief());
        const std::vector<float> map = off.belief()->combined();
        double total = 0;
        for (float v : map) total += v;
        EXPECT_GT(total, 1.0) << name;
        EXPECT_LT(map[size_t(off.mission()->belief()->cellOf(off.uav()))], 1e-6) << name;
    }
}

namespace {
// A prior that always heads one way (a stand-in for the generalist's policy).
class FixedHeading : public Policy {
public:
    explicit FixedHeading(double heading) : heading_(heading) {}
    std::string name() const override { return "fixed"; }
    Action act(const std::vector<float>&) override { return {1.0, heading_}; }

private:
    double heading_;
};

std::vector<Action> flyGuided(const Scenario& s, std::unique_ptr<Policy> prior, BeliefLookaheadPlanner::Config c, int steps) {
    Environment env(s);
    BeliefLookaheadPlanner p(UavKnowledge(env), c, std::move(prior));
    env.reset(7);
    p.beginEpisode(7);
    std::vector<Action> out;
    for (int k = 0; k < steps && !env.done(); ++k) {
        out.push_back(p.act(env.observation()));
        env.step(out.back());
    }
    return out;
}
}  // namespace

// The policy-guided search (generalist-lookahead): a prior without weight and without candidates
// changes nothing; a heavy one turns the first legs toward its heading.
TEST(BeliefLookahead, APriorGuidesTheRootOnlyAsMuchAsItWeighs) {
    // Taking off amid the prior, so there is mass to find whichever way the prior heads.
    Scenario s = loadShipped("field1.json");
    s.uav.startArea.reset();
    s.uav.start = s.targets.prior.centroid();
    const double bearing = 0.5;
    BeliefLookaheadPlanner::Config none;
    none.priorWeight = 0;
    none.priorCandidates = 0;
    const auto plain = flyGuided(s, nullptr, BeliefLookaheadPlanner::Config{}, 40);
    const auto weightless = flyGuided(s, std::make_unique<FixedHeading>(bearing + 1.0), none, 40);
    ASSERT_EQ(plain.size(), weightless.size());
    for (size_t k = 0; k < plain.size(); ++k) {
        EXPECT_EQ(plain[k].length, weightless[k].length) << k;
        EXPECT_EQ(plain[k].heading, weightless[k].heading) << k;
    }
    BeliefLookaheadPlanner::Config heavy;
    heavy.priorWeight = 100;
    heavy.priorCandidates = 4;
    // The mean heading of the first 10 moves, as a unit vector, for a prior turned either way.
    auto meanHeading = [&](double prior) {
        Vec2 sum(0, 0);
        for (const Action& a : flyGuided(s, std::make_unique<FixedHeading>(prior), heavy, 10)) sum += Vec2(std::cos(a.heading), std::sin(a.heading));
        return Vec2(sum / sum.norm());
    };
    const Vec2 left = meanHeading(bearing + 1.5), right = meanHeading(bearing - 1.5);
    const Vec2 l(std::cos(bearing + 1.5), std::sin(bearing + 1.5)), r(std::cos(bearing - 1.5), std::sin(bearing - 1.5));
    EXPECT_GT(left.dot(l), left.dot(r));
    EXPECT_GT(right.dot(r), right.dot(l));
}

TEST(Generator, ClutterPerAreaKeepsTheDensityAndTheClassicFamilyIsUnchanged) {
    EXPECT_EQ(obstacleCountForLevel(4, 55.0 * 55.0), 24);
    EXPECT_EQ(obstacleCountForLevel(4, 165.0 * 165.0), 216);
    EXPECT_EQ(obstacleCountForLevel(1, 1e12), int(ScenarioLimits::maxObstacles));
    MissionConfig classic;
    classic.seed = 1000001;
    classic.level = 2;
    const auto a = generateMission(classic);
    ASSERT_TRUE(a);
    EXPECT_EQ(a->world.width, 55.0);
    MissionConfig field = classic;
    field.family = MissionFamily::Field;
    int noisy = 0, limited = 0;
    for (uint64_t seed = 1000000; seed < 1000012; ++seed) {
        field.seed = seed;
        Status why;
        const auto f = generateMission(field, &why);
        ASSERT_TRUE(f) << why;
        EXPECT_TRUE(validateScenario(*f).empty());
        EXPECT_GE(f->world.width, 150.0);
        EXPECT_LE(f->world.width, 400.0);
        const double share = f->targets.prior.area() / (f->world.width * f->world.height);
        EXPECT_GE(share, 0.049);
        EXPECT_LE(share, 0.251);
        noisy += f->sensing.detection == Detection::Probabilistic;
        limited += f->uav.mustReturn();
    }
    EXPECT_GT(noisy, 0);
    EXPECT_GT(limited, 0);
}

TEST(Fields, TheShippedRealScaleMissionsAreWhatSCALEmdAsks) {
    int noisy = 0, twelve = 0, endurance = 0, large = 0;
    std::set<int> levels;
    for (const char* name : kShippedField) {
        const Scenario s = loadShipped(name);
        EXPECT_TRUE(validateScenario(s).empty()) << name;
        EXPECT_GE(s.world.width, 150.0) << name;
        EXPECT_LE(s.world.width, 400.0) << name;
        const double share = s.targets.prior.area() / (s.world.width * s.world.height);
        EXPECT_GE(share, 0.05) << name;
        EXPECT_LE(share, 0.25) << name;
        EXPECT_EQ(s.sensing.occlusion, Occlusion::Block) << name;
        EXPECT_EQ(s.targets.motion.mode, MotionMode::Roam) << name;
        noisy += s.sensing.detection == Detection::Probabilistic;
        twelve += s.targets.count == 12;
        endurance += std::isfinite(s.uav.endurance) && s.uav.mustReturn();
        large += s.world.width >= 330.0;
        if (std::abs(s.world.width - 165.0) < 1e-9) levels.insert(int(std::lround(s.obstacles.size() / (165.0 * 165.0 / (55.0 * 55.0)))));
    }
    EXPECT_GE(noisy, 1);
    EXPECT_GE(twelve, 1);
    EXPECT_GE(endurance, 1);
    EXPECT_GE(large, 1);
    // One per clutter level at 165 x 165: 5, 10, 16 and 24 obstacles per 55 x 55.
    for (int perClassic : {5, 10, 16, 24}) EXPECT_TRUE(levels.count(perClassic)) << perClassic;
}
