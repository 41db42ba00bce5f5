// The search observation's belief maps and the belief's peak, against their definitions written
// the plain way (every belief cell's centre binned on its own, every cell scored): the fast
// paths in env/search_observation.cpp and belief/belief.cpp must give the same bits, or a
// trained generalist would fly differently from how it was trained and measured.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "belief/belief.h"
#include "test_util.h"
#include "env/environment.h"
#include "env/search_observation.h"
#include "gen/mission_generator.h"
#include "scenario_io/validate.h"

using namespace seeker;
using seeker::test::loadShipped;

namespace {

using F = ScaleFreeObservationLayout;

float logShareOf(double s) {
    static const double kNorm = std::log1p(1000.0);
    return float(std::min(1.0, std::log1p(1000.0 * std::max(0.0, s)) / kNorm));
}

// Version 3's belief channels (scale sc at channel 2 sc) and its coarse map, by definition.
struct Reference {
    std::vector<float> scales = std::vector<float>(size_t(F::kImageSize), 0.0f);
    std::vector<float> coarse = std::vector<float>(size_t(F::kCoarseSize), 0.0f);
    double inMap[F::kScales] = {};
};

Reference reference(const BeliefModel& m, const std::vector<float>& belief, double mass, const Vec2& u, double r, const Scenario& s) {
    Reference out;
    const int plane = F::kCells * F::kCells;
    const double half = 0.5 * F::kCells;
    for (size_t idx = 0; idx < belief.size(); ++idx) {
        if (belief[idx] <= 0) continue;
        const Vec2 c = m.center(int(idx)), p = c - u;
        const double share = belief[idx] / mass;
        for (int sc = 0; sc < F::kScales; ++sc) {
            const double cell = F::kFirstCell * r * std::pow(double(F::kScaleStep), sc);
            const int i = int(std::floor(p.x() / cell + half)), j = int(std::floor(p.y() / cell + half));
            if (i < 0 || j < 0 || i >= F::kCells || j >= F::kCells) continue;
            out.scales[size_t(2 * sc * plane + j * F::kCells + i)] += float(share);
            out.inMap[sc] += share;
        }
        const int i = std::clamp(int(c.x() / s.world.width * F::kCoarse), 0, F::kCoarse - 1);
        const int j = std::clamp(int(c.y() / s.world.height * F::kCoarse), 0, F::kCoarse - 1);
        out.coarse[size_t(j * F::kCoarse + i)] += float(belief[idx] / mass);
    }
    for (int sc = 0; sc < F::kScales; ++sc)
        for (int k = 0; k < plane; ++k) out.scales[size_t(2 * sc * plane + k)] = logShareOf(out.scales[size_t(2 * sc * plane + k)]);
    for (float& v : out.coarse) v = logShareOf(v);
    return out;
}

int referencePeak(const BeliefModel& m, const std::vector<float>& map, const Vec2& from, double discount) {
    int best = -1;
    double bestScore = -1;
    for (int c = 0; c < int(map.size()); ++c) {
        if (map[size_t(c)] <= 0) continue;
        const double score = double(map[size_t(c)]) / (1.0 + discount * (m.center(c) - from).norm());
        if (score > bestScore) bestScore = score, best = c;
    }
    return best;
}

std::vector<Scenario> missions() {
    std::vector<Scenario> out = {loadShipped("search3.json"), loadShipped("field3-noisy.json"), loadShipped("geo-tempelhof.json")};
    for (uint64_t seed : {1000003u, 1000004u}) {
        MissionConfig m;
        m.seed = seed;
        m.family = MissionFamily::Field;
        m.level = 1 + int(seed % 4);
        auto s = generateMission(m);
        EXPECT_TRUE(s);
        if (s) out.push_back(*s);
    }
    return out;
}

}  // namespace

// Flown over 40 steps of a classic map, two shipped fields and two random real-scale missions,
// from corners, edges and the middle: every value of the belief channels, the coarse map and the
// share in each map is the definition's, bit for bit.
TEST(SearchObservation, ItsBeliefMapsAreTheDefinitionsBitForBit) {
    const int plane = F::kCells * F::kCells;
    const SearchObservationShape& shape = searchObservationShape(3);
    const size_t coarseAt = size_t(shape.layout.offset("coarse_belief")), massAt = size_t(shape.layout.offset("mass_in_maps"));
    int compared = 0;
    for (const Scenario& sc : missions()) {
        Environment env(sc);
        env.reset(7);
        SearchObservation o(UavKnowledge(env), 3);
        const BeliefModel& m = *env.mission()->belief();
        for (int step = 0; step < 40 && !env.done(); ++step) {
            const auto& v = o.build();
            ASSERT_GT(o.beliefMass(), 0.0) << sc.name;
            const Reference ref = reference(m, o.belief(), o.beliefMass(), env.uav(), env.detector().radius(), sc);
            for (int s = 0; s < F::kScales; ++s) {
                for (int k = 0; k < plane; ++k)
                    ASSERT_EQ(v[size_t(2 * s * plane + k)], ref.scales[size_t(2 * s * plane + k)])
                        << sc.name << " step " << step << " scale " << s << " cell " << k;
                ASSERT_EQ(v[massAt + size_t(s)], float(std::clamp(ref.inMap[s], 0.0, 1.0))) << sc.name << " step " << step;
            }
            for (size_t k = 0; k < ref.coarse.size(); ++k)
                ASSERT_EQ(v[coarseAt + k], ref.coarse[k]) << sc.name << " step " << step << " coarse " << k;
            ++compared;
            env.step(Action{env.scenario().uav.maxStep, 0.7 * step});
        }
    }
    EXPECT_GT(compared, 150);
}

// The peak with its pruning (a cell with no more mass than the best score cannot beat it) is the
// cell every cell's score picks, for the discounts the planners use and none, from anywhere.
// So is it over the combined belief's support alone (Belief::combineInto, the same map to the bit
// while the buffer is reused from step to step), with the rows' maxima passing rows over, and the
// observation's peak block points at it.
TEST(SearchObservation, TheBeliefPeakIsTheBestScoredCell) {
    const size_t peakAt = size_t(searchObservationShape(4).layout.offset("belief_peak"));
    for (const Scenario& sc : missions()) {
        Environment env(sc);
        env.reset(3);
        const BeliefModel& m = *env.mission()->belief();
        SearchObservation o(UavKnowledge(env), 4);
        std::vector<float> into;
        Belief::Box support;
        for (int step = 0; step < 25 && !env.done(); ++step) {
            const Belief& belief = *UavKnowledge(env).belief();
            const std::vector<float> map = belief.combined();
            support = belief.combineInto(m, into, support);
            ASSERT_EQ(into, map) << sc.name << " step " << step;
            std::vector<float> rowMax(size_t(m.ny()), 0.0f);
            for (int j = support.j0; j <= support.j1; ++j)
                for (int i = support.i0; i <= support.i1; ++i) rowMax[size_t(j)] = std::max(rowMax[size_t(j)], map[size_t(j * m.nx() + i)]);
            for (size_t c = 0; c < map.size(); ++c) {
                const int i = int(c) % m.nx(), j = int(c) / m.nx();
                if (i < support.i0 || i > support.i1 || j < support.j0 || j > support.j1) ASSERT_EQ(map[c], 0.0f) << sc.name << " cell " << c;
            }
            for (double discount : {0.0, 0.02, 0.05, 1.0})
                for (const Vec2& from : {env.uav(), Vec2(0, 0), Vec2(sc.world.width, sc.world.height), Vec2(0.5 * sc.world.width, 0)}) {
                    const int expected = referencePeak(m, map, from, discount);
                    ASSERT_EQ(beliefPeak(m, map, from, discount), expected) << sc.name << " step " << step << " discount " << discount;
                    ASSERT_EQ(beliefPeak(m, map, from, discount, support), expected) << sc.name << " step " << step;
                    ASSERT_EQ(beliefPeak(m, map, from, discount, support, rowMax.data()), expected) << sc.name << " step " << step;
                }
            const auto& v = o.build();
            const Vec2 d = m.center(referencePeak(m, map, env.uav(), 0.05)) - env.uav();
            if (d.norm() > 1e-9) {
                EXPECT_EQ(v[peakAt], float(d.x() / d.norm())) << sc.name << " step " << step;
                EXPECT_EQ(v[peakAt + 1], float(d.y() / d.norm())) << sc.name << " step " << step;
            }
            env.step(Action{env.scenario().uav.maxStep, 1.3 * step});
        }
    }
    // A map of equal masses: the first cell wins, as the plain scan has it.
    const Environment env(loadShipped("search1.json"));
    std::vector<float> flat(env.mission()->belief()->size(), 0.25f);
    EXPECT_EQ(beliefPeak(*env.mission()->belief(), flat, Vec2(0, 0), 0.0), referencePeak(*env.mission()->belief(), flat, Vec2(0, 0), 0.0));
}

namespace {
using F4 = ForecastObservationLayout;

// The forecast channels by definition: a cloud of its own with the same seed and count, brought to
// the step, its positions predicted to each map's steps and binned by hand.
std::vector<float> referenceForecast(TargetParticles& cloud, const UavKnowledge& k) {
    std::vector<float> out(size_t(F::kScales * F::kCells * F::kCells), 0.0f);
    cloud.update(k);
    const double r = k.detector().radius(), L = k.scenario().uav.maxStep, half = 0.5 * F::kCells;
    for (int sc = 0; sc < F::kScales; ++sc) {
        const double cell = F::kFirstCell * r * std::pow(double(F::kScaleStep), sc);
        const int steps = std::clamp(int(std::ceil(0.5 * half * cell / L)), 0, F4::kMaxForecast);
        std::vector<Vec2> at;
        cloud.predictAt({steps}, at);
        for (size_t i = 0; i < cloud.size(); ++i) {
            const Vec2 p = at[i] - k.uav();
            const int ci = int(std::floor(p.x() / cell + half)), cj = int(std::floor(p.y() / cell + half));
            if (ci < 0 || cj < 0 || ci >= F::kCells || cj >= F::kCells) continue;
            out[size_t(sc * F::kCells * F::kCells + cj * F::kCells + ci)] += cloud.weights()[i];
        }
    }
    for (float& v : out) v = logShareOf(v);
    return out;
}
}  // namespace

// Version 4 is version 3 with a third channel per map: the belief and blocked channels, the
// coarse map and the vector are version 3's bit for bit (at the wider stride), and the third is the
// motion law's cloud predicted to each map's steps, by definition, over 30 steps of each mission
// and a second episode (the cloud starts again).
TEST(SearchObservation, VersionFourIsVersionThreeWithTheCloudsForecast) {
    const int plane = F::kCells * F::kCells;
    ASSERT_EQ(searchObservationShape(4).size, searchObservationShape(3).size + F::kScales * plane);
    ASSERT_EQ(searchObservationVersionOf(searchObservationShape(4).layout.signature()), 4);
    int compared = 0;
    for (const Scenario& sc : missions()) {
        Environment env(sc);
        SearchObservation o3(UavKnowledge(env), 3), o4(UavKnowledge(env), 4);
        for (uint64_t seed : {5u, 6u}) {
            env.reset(seed);
            TargetParticles cloud(UavKnowledge(env), TargetParticles::countFor(sc, F4::kParticles));
            cloud.reset(seed);
            for (int step = 0; step < 30 && !env.done(); ++step) {
                const std::vector<float> v3 = o3.build();
                const std::vector<float>& v4 = o4.build();
                ASSERT_EQ(v4.size(), size_t(F4::kSize));
                const std::vector<float> ref = referenceForecast(cloud, UavKnowledge(env));
                for (int s = 0; s < F::kScales; ++s)
                    for (int k = 0; k < plane; ++k) {
                        ASSERT_EQ(v4[size_t((3 * s) * plane + k)], v3[size_t((2 * s) * plane + k)]) << sc.name << " belief " << s;
                        ASSERT_EQ(v4[size_t((3 * s + 1) * plane + k)], v3[size_t((2 * s + 1) * plane + k)]) << sc.name << " blocked " << s;
                        ASSERT_EQ(v4[size_t((3 * s + 2) * plane + k)], ref[size_t(s * plane + k)])
                            << sc.name << " step " << step << " forecast " << s;
                    }
                for (size_t k = size_t(F::kImageSize); k < v3.size(); ++k) ASSERT_EQ(v4[k - F::kImageSize + F4::kImageSize], v3[k]) << sc.name;
                for (size_t k = 0; k < v4.size(); ++k) {
                    ASSERT_GE(v4[k], searchObservationShape(4).low[k]);
                    ASSERT_LE(v4[k], searchObservationShape(4).high[k]);
                }
                ++compared;
                env.step(Action{env.scenario().uav.maxStep, 0.9 * step});
            }
        }
    }
    EXPECT_GT(compared, 250);
}

// Version 5 is version 4 bit for bit and then the UAV's last move over L: zero after a reset, the
// displacement as flown after each step, shorter than the command where an obstacle or the
// world's edge stopped it.
TEST(SearchObservation, VersionFiveIsVersionFourWithTheLastMove) {
    using F5 = LastMoveObservationLayout;
    ASSERT_EQ(searchObservationShape(5).size, searchObservationShape(4).size + 2);
    ASSERT_EQ(searchObservationVersionOf(searchObservationShape(5).layout.signature()), 5);
    int compared = 0, stopped = 0;
    for (const Scenario& sc : missions()) {
        Environment env(sc);
        SearchObservation o4(UavKnowledge(env), 4), o5(UavKnowledge(env), 5);
        const double L = sc.uav.maxStep;
        for (uint64_t seed : {5u, 6u}) {
            env.reset(seed);
            Vec2 before = env.uav(), move(0, 0);
            for (int step = 0; step < 30 && !env.done(); ++step) {
                const std::vector<float> v4 = o4.build();
                const std::vector<float>& v5 = o5.build();
                ASSERT_EQ(v5.size(), size_t(F5::kSize));
                for (size_t k = 0; k < v4.size(); ++k) ASSERT_EQ(v5[k], v4[k]) << sc.name << " step " << step << " value " << k;
                EXPECT_FLOAT_EQ(v5[v4.size()], float(move.x() / L)) << sc.name << " step " << step;
                EXPECT_FLOAT_EQ(v5[v4.size() + 1], float(move.y() / L)) << sc.name << " step " << step;
                for (size_t k = v4.size(); k < v5.size(); ++k) {
                    ASSERT_GE(v5[k], searchObservationShape(5).low[k]);
                    ASSERT_LE(v5[k], searchObservationShape(5).high[k]);
                }
                ++compared;
                env.step(Action{L, 0.9 * step});
                move = env.uav() - before, before = env.uav();
                if (move.norm() < 0.99 * L) ++stopped;
            }
        }
    }
    EXPECT_GT(compared, 250);
    EXPECT_GT(stopped, 0) << "no move was stopped short: the case of a move that is not the command was not met";
}

// Where the targets are heading shows: a prior on the right of a long corridor, a goal on its left,
// targets at 5 units a step. The belief's mass in the 2 r map lies where they started; the
// forecast's (11 steps ahead, 55 units) to the left of it, toward the goal.
TEST(SearchObservation, TheForecastLeadsTheBeliefTowardTheGoal) {
    Scenario s = loadShipped("search1.json");
    s.world.width = 200, s.world.height = 60;
    s.obstacles.clear();
    s.targets.prior = Area::rect({150, 20}, {190, 40});
    s.goal.isArea = true, s.goal.area = Area::rect({0, 20}, {10, 40});
    s.targets.motion.mode = MotionMode::Goal;
    s.targets.motion.maxSpeed = 5.0;
    s.uav.start = {100, 30}, s.uav.startArea.reset();
    for (const Diagnostic& d : validateScenario(s)) ADD_FAILURE() << d.message;
    Environment env(s);
    env.reset(1);
    SearchObservation o(UavKnowledge(env), 4);
    const std::vector<float>& v = o.build();
    const int plane = F::kCells * F::kCells;
    const double cell = F::kFirstCell * env.detector().radius() * F::kScaleStep;  // the 2 r map
    const auto centroidX = [&](int channel) {
        double sum = 0, wx = 0;
        for (int j = 0; j < F::kCells; ++j)
            for (int i = 0; i < F::kCells; ++i) {
                const double share = std::expm1(double(v[size_t(channel * plane + j * F::kCells + i)]) * std::log1p(1000.0)) / 1000.0;
                sum += share, wx += share * (env.uav().x() + (i + 0.5 - 0.5 * F::kCells) * cell);
            }
        return sum > 0 ? wx / sum : std::numeric_limits<double>::quiet_NaN();
    };
    const double belief = centroidX(3), forecast = centroidX(5);
    EXPECT_NEAR(belief, 170.0, 8.0);
    EXPECT_LT(forecast, belief - 35.0);
    EXPECT_GT(forecast, 90.0);
}

// The known versions are one run from the oldest to the newest: each has its own shape and
// signature, found again from it; another version builds version 3's; the messages list them all.
TEST(SearchObservation, TheKnownVersionsAreOneRun) {
    std::set<std::string> signatures;
    for (int v = kOldestSearchObservation; v <= kNewestSearchObservation; ++v) {
        ASSERT_TRUE(knownSearchObservation(v));
        const SearchObservationShape& s = searchObservationShape(v);
        EXPECT_EQ(s.version, v);
        EXPECT_EQ(s.layout.version, v);
        EXPECT_EQ(s.layout.size(), s.size);
        EXPECT_EQ(s.low.size(), size_t(s.size));
        EXPECT_EQ(searchObservationVersionOf(s.layout.signature()), v);
        signatures.insert(s.layout.signature());
    }
    EXPECT_EQ(signatures.size(), size_t(kNewestSearchObservation - kOldestSearchObservation + 1));
    EXPECT_TRUE(knownSearchObservation(kLatestSearchObservation));
    for (int v : {kOldestSearchObservation - 1, kNewestSearchObservation + 1, -3}) {
        EXPECT_FALSE(knownSearchObservation(v));
        EXPECT_EQ(searchObservationShape(v).version, 3);
    }
    EXPECT_EQ(searchObservationVersions(), "2, 3, 4 or 5");
}
