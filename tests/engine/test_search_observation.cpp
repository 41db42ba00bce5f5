// The search observation's belief maps and the belief's peak, against their definitions written
// the plain way (every belief cell's centre binned on its own, every cell scored): the fast
// paths in env/search_observation.cpp and belief/belief.cpp must give the same bits, or a
// trained generalist would fly differently from how it was trained and measured.
#include <gtest/gtest.h>

#include <cmath>

#include "belief/belief.h"
#include "test_util.h"
#include "env/environment.h"
#include "env/search_observation.h"
#include "gen/mission_generator.h"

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
TEST(SearchObservation, TheBeliefPeakIsTheBestScoredCell) {
    for (const Scenario& sc : missions()) {
        Environment env(sc);
        env.reset(3);
        const BeliefModel& m = *env.mission()->belief();
        for (int step = 0; step < 25 && !env.done(); ++step) {
            const std::vector<float> map = UavKnowledge(env).belief()->combined();
            for (double discount : {0.0, 0.02, 0.05, 1.0})
                for (const Vec2& from : {env.uav(), Vec2(0, 0), Vec2(sc.world.width, sc.world.height), Vec2(0.5 * sc.world.width, 0)})
                    ASSERT_EQ(beliefPeak(m, map, from, discount), referencePeak(m, map, from, discount))
                        << sc.name << " step " << step << " discount " << discount;
            env.step(Action{env.scenario().uav.maxStep, 1.3 * step});
        }
    }
    // A map of equal masses: the first cell wins, as the plain scan has it.
    const Environment env(loadShipped("search1.json"));
    std::vector<float> flat(env.mission()->belief()->size(), 0.25f);
    EXPECT_EQ(beliefPeak(*env.mission()->belief(), flat, Vec2(0, 0), 0.0), referencePeak(*env.mission()->belief(), flat, Vec2(0, 0), 0.0));
}
