// The generalist: its observation, its file, and that a short training learns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <fstream>

#include "agent/generalist_file.h"
#include "agent/generalist_trainer.h"
#include "agent/session.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "core/install_paths.h"
#include "engine/test_util.h"
#include "eval/evaluate.h"
#include "gen/mission_generator.h"
#include "scenario_io/scenario_io.h"
#include "store/store.h"

using namespace seeker;
using seeker::test::loadShipped;

namespace {

std::string tmpPath(const std::string& name) { return (std::filesystem::temp_directory_path() / ("seeker-gen-" + name)).string(); }

GeneralistConfig tinyFamily(int64_t steps) {
    GeneralistConfig c;
    c.steps = steps;
    c.threads = 1;  // deterministic: collection and learning in turn
    c.warmup = 1000;
    c.batch = 64;
    c.buffer = 50000;
    c.updatesPerStep = 1.0;
    c.evalEvery = 1000000;
    c.evalMissions = 4;
    c.minTargets = c.maxTargets = 1;
    c.maxLevel = 1;
    c.worldSize = 45.0;
    c.family = GeneralistFamily::Classic;  // small worlds: seconds, not minutes
    c.sac.hidden = 64;
    return c;
}

// Found-all % over held-out missions of the tiny family (evaluation seeds).
double foundAllOnHeldOut(const std::function<std::unique_ptr<Policy>(const Environment&)>& make, int missions) {
    int found = 0;
    for (int k = 0; k < missions; ++k) {
        MissionConfig m;
        m.seed = kFirstEvaluationMissionSeed + uint64_t(k);
        m.targets = 1;
        m.level = 1;
        m.worldSize = 45.0;
        auto s = generateMission(m);
        EXPECT_TRUE(s);
        if (!s) continue;
        Environment env(*s);
        auto p = make(env);
        const EpisodeOutcome o = runEpisode(env, *p, uint64_t(k) + 1);
        EXPECT_TRUE(std::isfinite(o.distance));
        found += o.success ? 1 : 0;
    }
    return 100.0 * found / missions;
}

}  // namespace

TEST(SearchObservation, FixedSizeOnEveryMapAndBuiltFromWhatTheUavKnows) {
    for (const char* name : {"env1.json", "search3-targets-12.json", "search4.json"}) {
        Environment env(loadShipped(name));
        env.reset(3);
        SearchObservation o(UavKnowledge(env), 2);
        const auto& v = o.build();
        ASSERT_EQ(int(v.size()), SearchObservationLayout::kSize) << name;
        for (float x : v) ASSERT_TRUE(std::isfinite(x) && x >= -4.0f && x <= 4.0f) << name;
        // The crop's belief channel holds the belief near the UAV; occupancy is 0 or 1.
        for (int i = 0; i < 15 * 15; ++i) {
            const float occ = v[size_t(15 * 15 + i)];
            EXPECT_TRUE(occ == 0.0f || occ == 1.0f);
        }
    }
    EXPECT_EQ(SearchObservationLayout::layout().signature().rfind("seeker-obs/2 crop:450 coarse_belief:64", 0), 0u)
        << SearchObservationLayout::layout().signature();
    EXPECT_EQ(SearchObservationLayout::layout().size(), SearchObservationLayout::kSize);
}

// seeker-obs/3: the same size on a 55 x 55 map and on a real-scale field of up to 400 units,
// every value within the bounds its shape gives (what Gymnasium's observation space says), the
// blocked share of each egocentric cell a share, and the egocentric maps nested: the largest map
// holds at least the mass the smaller ones hold.
TEST(SearchObservation, ScaleFreeOnAnyWorldSizeWithinItsBounds) {
    using F = ScaleFreeObservationLayout;
    const SearchObservationShape& shape = searchObservationShape(3);
    ASSERT_EQ(shape.size, F::kSize);
    ASSERT_EQ(shape.layout.size(), F::kSize);
    EXPECT_EQ(shape.layout.signature().rfind("seeker-obs/3 scales:726 coarse_belief:64", 0), 0u) << shape.layout.signature();
    EXPECT_EQ(searchObservationVersionOf(shape.layout.signature()), 3);
    EXPECT_EQ(searchObservationVersionOf(SearchObservationLayout::layout().signature()), 2);
    EXPECT_EQ(searchObservationVersionOf("seeker-obs/9 x:1"), 0);
    std::vector<Scenario> missions = {loadShipped("search3.json"), loadShipped("field2-endurance.json")};
    for (uint64_t seed : {1000001u, 1000002u}) {
        MissionConfig m;
        m.seed = seed;
        m.family = MissionFamily::Field;
        m.level = 4;
        auto s = generateMission(m);
        ASSERT_TRUE(s);
        missions.push_back(*s);
    }
    for (const Scenario& sc : missions) {
        Environment env(sc);
        env.reset(5);
        SearchObservation o(UavKnowledge(env), 3);
        for (int step = 0; step < 30 && !env.done(); ++step) {
            const auto& v = o.build();
            ASSERT_EQ(int(v.size()), F::kSize) << sc.name;
            for (size_t i = 0; i < v.size(); ++i)
                ASSERT_TRUE(std::isfinite(v[i]) && v[i] >= shape.low[i] && v[i] <= shape.high[i])
                    << sc.name << " value " << i << " = " << v[i] << " outside [" << shape.low[i] << ", " << shape.high[i] << "]";
            const int plane = F::kCells * F::kCells, masses = shape.layout.offset("mass_in_maps");
            for (int k = 0; k < plane; ++k) EXPECT_TRUE(v[size_t(plane + k)] == 0.0f || v[size_t(plane + k)] == 1.0f);
            EXPECT_LE(v[size_t(masses)], v[size_t(masses + 1)] + 1e-6f);
            EXPECT_LE(v[size_t(masses + 1)], v[size_t(masses + 2)] + 1e-6f);
            env.step(Action{0.5 * env.scenario().uav.maxStep, 0.3 * step});
        }
        // The endurance block says whether the flight is limited.
        const auto& v = o.build();
        const bool limited = std::isfinite(sc.uav.endurance) || sc.uav.mustReturn();
        EXPECT_EQ(v[size_t(shape.layout.offset("endurance"))], limited ? 1.0f : 0.0f) << sc.name;
    }
}

// Outside the world every cell is blocked, whatever its size: on the largest map (8 r cells) of
// a 55 x 55 world most cells are outside it, and each counts as blocked.
TEST(SearchObservation, ScaleFreeMapsBlockWhatIsOutsideTheWorld) {
    using F = ScaleFreeObservationLayout;
    Scenario sc = loadShipped("search1.json");
    Environment env(sc);
    env.reset(1);
    SearchObservation o(UavKnowledge(env), 3);
    const auto& v = o.build();
    const int plane = F::kCells * F::kCells;
    double largest = 0;
    for (int k = 0; k < plane; ++k) largest += v[size_t(5 * plane + k)];
    // 8 r cells around the UAV (r = the sensing radius): the world covers at most (55 / 8 r)^2 of them.
    const double r = env.detector().radius(), inside = std::pow(std::min(11.0, 55.0 / (8 * r) + 1), 2);
    EXPECT_GE(largest, plane - inside - 1e-6) << "blocked cells of the 8 r map: " << largest;
}

// Seconds of imitation (the default method) on the tiny family fly held-out missions of it far
// better than random flight: the labels are the belief-greedy planner's, the states the actor's.
TEST(Generalist, AShortTrainingLearnsToFindTargetsOnHeldOutMissions) {
    const std::string out = tmpPath("learn.gen"), ckpt = tmpPath("learn.gckpt");
    std::filesystem::remove(out);
    std::filesystem::remove(ckpt);
    Status err;
    GeneralistConfig c = tinyFamily(6000);
    ASSERT_EQ(c.rlWeight, 0.0);  // the default is what ships
    const TrainOutcome o = trainGeneralist(c, out, ckpt, false, "test", {}, {});
    ASSERT_EQ(o.status, TrainStatus::Completed) << o.message;
    const int missions = 16;
    const double learned = foundAllOnHeldOut(
        [&](const Environment& env) {
            auto p = makeTrainedPolicy(out, env, err);
            EXPECT_TRUE(p) << err;
            return p;
        },
        missions);
    const double random = foundAllOnHeldOut(
        [](const Environment& env) -> std::unique_ptr<Policy> { return std::make_unique<RandomPolicy>(env.scenario().uav.maxStep); }, missions);
    std::printf("found all on %d held-out missions: learned %.1f %%, random %.1f %%\n", missions, learned, random);
    EXPECT_GE(learned, random + 30.0) << "learned " << learned << " %, random " << random << " %";
}

// The mechanics of a short training: the file, flying other maps, resuming, refusing damage.
TEST(Generalist, AShortTrainingWritesAPolicyThatFliesAnyMapAndResumes) {
    const std::string out = tmpPath("policy.gen"), ckpt = tmpPath("train.gckpt");
    std::filesystem::remove(out);
    std::filesystem::remove(ckpt);
    Status err;
    const TrainOutcome o = trainGeneralist(tinyFamily(3000), out, ckpt, false, "test", {}, {});
    ASSERT_EQ(o.status, TrainStatus::Completed) << o.message;
    ASSERT_TRUE(std::filesystem::exists(out));
    GeneralistFileHeader info;
    ASSERT_TRUE((err = readGeneralistInfo(out, info))) << err;
    EXPECT_EQ(info.kind, GeneralistFileKind::Policy);
    EXPECT_EQ(info.observation, searchObservationShape(4).layout.signature());  // the default
    EXPECT_EQ(info.config.observation, 4);
    EXPECT_EQ(info.steps, 3000);
    EXPECT_GT(info.updates, 1500);
    // The same file flies maps of other sizes and target counts, finitely.
    for (const char* name : {"env4.json", "search3-targets-12.json"}) {
        Environment env(loadShipped(name));
        auto p = makeTrainedPolicy(out, env, err);
        ASSERT_TRUE(p) << err;
        const EpisodeOutcome e = runEpisode(env, *p, 1);
        EXPECT_TRUE(std::isfinite(e.distance)) << name;
    }
    // Resume continues from the checkpoint; a different seed is refused.
    GeneralistConfig more = tinyFamily(3500);
    const TrainOutcome resumed = trainGeneralist(more, out, ckpt, true, "test", {}, {});
    EXPECT_EQ(resumed.status, TrainStatus::Completed) << resumed.message;
    EXPECT_EQ(resumed.steps, 3500);  // from 3 000 on, not from the start
    more.seed = 2;
    const TrainOutcome refused = trainGeneralist(more, out, ckpt, true, "test", {}, {});
    EXPECT_EQ(refused.status, TrainStatus::Failed);
    EXPECT_NE(refused.message.find("seed"), std::string::npos) << refused.message;
    // Other missions than it trained on are refused too (before: --targets 3,3 was taken silently).
    GeneralistConfig others = tinyFamily(3500);
    others.minTargets = others.maxTargets = 3;
    const TrainOutcome otherFamily = trainGeneralist(others, out, ckpt, true, "test", {}, {});
    EXPECT_EQ(otherFamily.status, TrainStatus::Failed);
    EXPECT_NE(otherFamily.message.find("give the same missions to resume"), std::string::npos) << otherFamily.message;
    // So is another validation count: its best found-all would not compare with the new one's.
    GeneralistConfig otherValidation = tinyFamily(3500);
    otherValidation.evalMissions += 4;
    const TrainOutcome otherCount = trainGeneralist(otherValidation, out, ckpt, true, "test", {}, {});
    EXPECT_EQ(otherCount.status, TrainStatus::Failed);
    EXPECT_NE(otherCount.message.find("give the same --validation to resume"), std::string::npos) << otherCount.message;
    // Expert iteration continues it: the look-ahead search guided by the policy itself teaches.
    GeneralistConfig guided = tinyFamily(4000);
    guided.teacher = GeneralistTeacher::GuidedLookahead;
    const TrainOutcome iterated = trainGeneralist(guided, out, ckpt, true, "test", {}, {});
    EXPECT_EQ(iterated.status, TrainStatus::Completed) << iterated.message;
    EXPECT_EQ(iterated.steps, 4000);
    ASSERT_TRUE((err = readGeneralistInfo(ckpt, info))) << err;
    EXPECT_EQ(info.config.teacher, GeneralistTeacher::GuidedLookahead);
    // A damaged file is refused with a sentence, not flown.
    {
        std::fstream f(out, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(-10, std::ios::end);
        f.put('\x7f');
    }
    Environment env(loadShipped("search1.json"));
    EXPECT_FALSE(makeTrainedPolicy(out, env, err));
    EXPECT_NE(err.error.find("not a sound Seeker generalist file"), std::string::npos) << err;
}

// RL fine-tuning's critic warm-up (--critic-warmup): while it lasts the temperature rests (and
// the actor only imitates, tests/agent/test_sac.cpp); without it SAC tunes the temperature.
TEST(Generalist, ACriticWarmUpHoldsTheTemperatureOfAnRlRun) {
    auto finalAlpha = [](int64_t warmup, const std::string& name) {
        GeneralistConfig c = tinyFamily(1500);
        c.rlWeight = 1.0;
        c.demoBatch = 32;
        c.criticWarmup = warmup;
        double alpha = -1;
        const TrainOutcome o = trainGeneralist(c, tmpPath(name + ".policy"), tmpPath(name + ".gckpt"), false, "test",
                                               [&](const GeneralistProgress& p) { alpha = p.alpha; }, {});
        EXPECT_EQ(o.status, TrainStatus::Completed) << o.message;
        return alpha;
    };
    const double initial = SacConfig{}.initialAlpha;
    EXPECT_NEAR(finalAlpha(1000000, "warm"), initial, 1e-6);
    EXPECT_GT(std::abs(finalAlpha(0, "cold") - initial), 1e-4);
}

// The live view's episodes: the collector's last finished one, with its mission, flown again
// to the same visits; imitation alone keeps no transition of the actor's own.
TEST(Generalist, ItsLiveEpisodesFlyAgainToTheSameVisits) {
    const std::string out = tmpPath("live.policy"), ckpt = tmpPath("live.gckpt");
    GeneralistHooks hooks;
    hooks.liveEpisodes = true;
    hooks.reportEvery = 100;
    int checked = 0, demonstrated = 0;
    hooks.progress = [&](const GeneralistProgress& p) {
        if (!p.live) return;
        ASSERT_TRUE(p.live->mission);
        const ReplayedEpisode r = replayEpisode(*p.live->mission, p.live->seed, p.live->actions);
        EXPECT_EQ(r.outcome.visited, p.live->visited);
        EXPECT_EQ(r.outcome.targets, p.live->targets);
        EXPECT_EQ(int(r.trace.actions.size()), int(p.live->actions.size()));
        EXPECT_FALSE(r.belief.frames.empty());
        EXPECT_GE(p.trainingFoundShare, 0.0);
        EXPECT_LE(p.trainingFoundShare, 100.0);
        demonstrated += p.live->demonstrated;
        ++checked;
    };
    Status err;
    const std::string db = tmpPath("live.db");
    std::filesystem::remove(db);
    auto store = Store::open(db, Store::Mode::ReadWrite, err);
    ASSERT_TRUE(store) << err;
    hooks.store = store.get();
    const TrainOutcome o = trainGeneralist(tinyFamily(1500), out, ckpt, false, "test", hooks);
    EXPECT_EQ(int(o.status), int(TrainStatus::Completed)) << o.message;
    EXPECT_GE(checked, 10);
    EXPECT_GT(demonstrated, 0);  // during the warm-up the teacher flies
    // The run is recorded: its kind, status, curves and files.
    ASSERT_GT(o.runId, 0);
    const auto run = store->run(o.runId);
    ASSERT_TRUE(run);
    EXPECT_EQ(run->kind, "train-generalist");
    EXPECT_EQ(run->status, "completed");
    EXPECT_GE(store->metricSeries(o.runId, Series::TrainingFoundShare).size(), 10u);
    EXPECT_EQ(store->metricSeries(o.runId, Series::EvalFoundAll).size(), 1u);  // the closing validation
    std::set<std::string> files;
    for (const auto& a : store->artifacts(o.runId)) files.insert(a.kind + " " + a.path);
    EXPECT_TRUE(files.count("policy " + out) && files.count("checkpoint " + ckpt));
    store.reset();
    std::filesystem::remove(db);
    std::remove(out.c_str());
    std::remove(ckpt.c_str());
}

// --collector flown: the actor's own episodes (past the warm-up's random moves) are flown as the
// generalist flies alone, at the whole step wherever the shield lets it; raw ones are not.
TEST(Generalist, AFlownCollectorFliesTheActorsEpisodesAtTheWholeStep) {
    auto wholeShare = [](CollectorFlight flight) {
        GeneralistConfig c = tinyFamily(1600);
        c.collectorFlight = flight;
        GeneralistHooks hooks;
        hooks.liveEpisodes = true;
        hooks.reportEvery = 50;
        std::set<const GeneralistEpisode*> seen;
        int moves = 0, whole = 0;
        hooks.progress = [&](const GeneralistProgress& p) {
            if (!p.live || p.live->demonstrated || p.steps < c.warmup + 100 || !seen.insert(p.live.get()).second) return;
            const double L = p.live->mission->uav.maxStep;
            for (const Action& a : p.live->actions) {
                ++moves;
                whole += std::abs(a.length - L) < 1e-6 ? 1 : 0;
            }
        };
        const std::string out = tmpPath("collector.policy"), ckpt = tmpPath("collector.gckpt");
        const TrainOutcome o = trainGeneralist(c, out, ckpt, false, "test", hooks);
        EXPECT_EQ(int(o.status), int(TrainStatus::Completed)) << o.message;
        std::remove(out.c_str());
        std::remove(ckpt.c_str());
        EXPECT_GT(moves, 20);
        return moves ? double(whole) / moves : 0.0;
    };
    const double flown = wholeShare(CollectorFlight::Flown), raw = wholeShare(CollectorFlight::Raw);
    EXPECT_GE(flown, 0.9);
    EXPECT_LT(raw, flown);
    EXPECT_EQ(generalistConfigJson(GeneralistConfig{})["collector_flight"], "raw");  // the default, and a legacy file's
}

// The shipped policy (resources/policies/generalist.policy): its checksum is the one beside it,
// it is a policy of this observation layout, and it finds the targets of the search scenarios
// (docs/results.md: found-all of at least 90 % on search1..search4, 200 seeds each, no hit).
TEST(Generalist, TheShippedPolicyLoadsChecksItsLayoutAndFindsTargets) {
    const std::string path = shippedGeneralistPolicy();
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    std::string bytes;
    Status err;
    ASSERT_TRUE((err = readFileLimited(path, size_t(32) << 20, bytes))) << err;
    std::ifstream sum(path + ".sha256");
    std::string expected;
    sum >> expected;
    EXPECT_EQ(sha256Hex(bytes), expected) << "the shipped policy differs from its recorded checksum";
    GeneralistFileHeader info;
    ASSERT_TRUE((err = readGeneralistInfo(path, info))) << err;
    EXPECT_EQ(info.kind, GeneralistFileKind::Policy);
    EXPECT_EQ(info.observation, ForecastObservationLayout::layout().signature());  // round 3's scale-free observation with the forecast
    EXPECT_NE(info.command.find("train-generalist"), std::string::npos);
    int found = 0, episodes = 0, hits = 0;
    for (const char* name : {"search1.json", "search2.json", "search3.json", "search4.json"}) {
        Environment env(loadShipped(name));
        auto p = makeTrainedPolicy(path, env, err);
        ASSERT_TRUE(p) << err;
        for (uint64_t seed = 1; seed <= 5; ++seed) {
            const EpisodeOutcome o = runEpisode(env, *p, seed);
            found += o.success ? 1 : 0;
            hits += o.obstacleHits;
            ++episodes;
        }
    }
    EXPECT_GE(found, episodes * 85 / 100) << found << " of " << episodes << " episodes found every target";
    EXPECT_EQ(hits, 0);
}

// How the actor's output is flown (ActorFlight): raw, as it is; by default at the whole step, the
// last move added at half weight before the heading is read.
TEST(Generalist, ItsOutputIsFlownAtTheWholeStepWithTheLastMoveAdded) {
    std::optional<Vec2> last;
    Action a = flyActorOutput(0.3, 0.4, 5.0, ActorFlight::raw(), last);
    EXPECT_NEAR(a.length, 2.5, 1e-12);
    EXPECT_NEAR(a.heading, std::atan2(0.4, 0.3), 1e-12);
    a = flyActorOutput(-0.3, 0.4, 5.0, ActorFlight::raw(), last);  // no momentum: the output alone
    EXPECT_NEAR(a.heading, std::atan2(0.4, -0.3), 1e-12);
    last.reset();
    a = flyActorOutput(0.3, 0.4, 5.0, ActorFlight{}, last);
    EXPECT_NEAR(a.length, 5.0, 1e-12);  // the whole step
    ASSERT_TRUE(last);
    EXPECT_NEAR(last->x(), 0.6, 1e-12);
    EXPECT_NEAR(last->y(), 0.8, 1e-12);
    a = flyActorOutput(-0.3, 0.4, 5.0, ActorFlight{}, last);  // (-0.3, 0.4) + 0.5 (0.6, 0.8) = (0, 0.8)
    EXPECT_NEAR(a.length, 5.0, 1e-12);
    EXPECT_NEAR(a.heading, kPi / 2, 1e-12);
    a = flyActorOutput(0.0, -0.5, 5.0, ActorFlight{}, last);  // cancels the last move: no move
    EXPECT_EQ(a.length, 0.0);
    a = flyActorOutput(0.0, -0.5, 5.0, ActorFlight{}, last);  // and then the output alone
    EXPECT_NEAR(a.heading, 1.5 * kPi, 1e-12);
    EXPECT_EQ(flyActorOutput(std::nan(""), 0.5, 5.0, ActorFlight{}, last).length, 0.0);
    EXPECT_EQ(flyActorOutput(0.0, 0.0, 5.0, ActorFlight{}, last).length, 0.0);
}

// The shipped file flies alone at the whole step wherever the shield lets it, and the guided
// search's prior (raw) flies its output as it is; each episode starts without a last move.
TEST(Generalist, TheShippedFileFliesAloneAtTheWholeStep) {
    Status err;
    auto file = GeneralistFile::read(shippedGeneralistPolicy(), err);
    ASSERT_TRUE(file) << err;
    Environment env(loadShipped("search4.json"));
    const double L = env.scenario().uav.maxStep;
    auto alone = makeGeneralistPolicy(*file, env, err);
    auto raw = makeGeneralistPolicy(*file, env, err, 0, ActorFlight::raw());
    ASSERT_TRUE(alone && raw) << err;
    int steps = 0, whole = 0, rawWhole = 0;
    for (uint64_t seed = 1; seed <= 3; ++seed) {
        env.reset(seed);
        alone->beginEpisode(seed);
        raw->beginEpisode(seed);
        for (int t = 0; t < 30 && !env.done(); ++t) {
            const Action r = raw->act(env.observation());
            const Action a = alone->act(env.observation());
            ++steps;
            whole += std::abs(a.length - L) < 1e-9 ? 1 : 0;
            rawWhole += std::abs(r.length - L) < 1e-9 ? 1 : 0;
            env.step(a);
        }
    }
    ASSERT_GT(steps, 20);
    EXPECT_GE(whole, steps * 9 / 10) << whole << " of " << steps << " moves at the whole step";
    EXPECT_LT(rawWhole, whole);
}

// The learned planners by name: the shipped generalist alone and guiding the look-ahead search,
// both finding the targets of a search mission; what cannot guide is refused with a sentence.
TEST(Generalist, TheLearnedPlannersFlyByNameAndRefuseWhatCannotGuide) {
    Environment env(loadShipped("search1.json"));
    for (const std::string name : {"generalist", "generalist-lookahead"}) {
        Status err;
        auto p = makeAnyPlanner(name, env, err);
        ASSERT_TRUE(p) << name << ": " << err;
        EXPECT_EQ(p->name(), name);
        int found = 0;
        for (uint64_t seed = 1; seed <= 5; ++seed) found += runEpisode(env, *p, seed).success ? 1 : 0;
        EXPECT_GE(found, 4) << name;
    }
    Status err;
    EXPECT_FALSE(makeAnyPlanner("generalist-lookahead", env, err, tmpPath("missing.policy")));
    EXPECT_NE(err.error.find("missing.policy"), std::string::npos) << err;
    EXPECT_FALSE(makeAnyPlanner("no-such-planner", env, err));
    EXPECT_NE(err.error.find("generalist-lookahead"), std::string::npos) << err;  // the list names the learned ones
    EXPECT_FALSE(makeLearnedPlanner("belief-greedy", env, "", err));
    // A generalist file is flown where some planner is a learned one, not otherwise.
    EXPECT_TRUE(fliesGeneralistFile({"lawnmower", "generalist-lookahead"}));
    EXPECT_TRUE(fliesGeneralistFile({"generalist"}));
    EXPECT_FALSE(fliesGeneralistFile({"belief-greedy", "belief-lookahead", "generalists"}));
    EXPECT_FALSE(fliesGeneralistFile({}));
}

// A validation reports found-all over each family's missions as well: a mixed family's is the
// mean of its two (as many missions of each), a classic family's has no real-scale figure.
TEST(Generalist, TheValidationGivesEachFamilysFoundAll) {
    for (GeneralistFamily family : {GeneralistFamily::Classic, GeneralistFamily::Mixed}) {
        const std::string out = tmpPath("family.gen"), ckpt = tmpPath("family.gckpt");
        std::filesystem::remove(out);
        std::filesystem::remove(ckpt);
        GeneralistConfig c = tinyFamily(1200);
        c.family = family;
        c.evalMissions = 8;  // mixed: 4 of each, by fours
        GeneralistProgress last;
        const TrainOutcome o = trainGeneralist(c, out, ckpt, false, "test",
                                               [&](const GeneralistProgress& p) {
                                                   if (p.evaluated) last = p;
                                               },
                                               {});
        ASSERT_EQ(o.status, TrainStatus::Completed) << o.message;
        ASSERT_TRUE(last.evaluated);
        EXPECT_GE(last.evalFoundAllClassic, 0.0);
        EXPECT_LE(last.evalFoundAllClassic, 100.0);
        if (family == GeneralistFamily::Classic) {
            EXPECT_EQ(last.evalFoundAllField, -1.0);
            EXPECT_DOUBLE_EQ(last.evalFoundAllClassic, last.evalFoundAll);
        } else {
            EXPECT_GE(last.evalFoundAllField, 0.0);
            EXPECT_LE(last.evalFoundAllField, 100.0);
            EXPECT_DOUBLE_EQ(0.5 * (last.evalFoundAllClassic + last.evalFoundAllField), last.evalFoundAll);
        }
    }
}

// Between validations the checkpoint is written on a timer: a run killed there resumes from a
// state minutes old, not from its last validation (20 000 steps back) or from nothing.
TEST(Generalist, TheCheckpointIsWrittenBetweenValidationsOnATimer) {
    const std::string out = tmpPath("timed.gen"), ckpt = tmpPath("timed.gckpt");
    std::filesystem::remove(out);
    std::filesystem::remove(ckpt);
    GeneralistConfig c = tinyFamily(1600);  // no validation before the end (evalEvery 10^6)
    std::vector<int64_t> seen;              // the checkpoint's steps at each progress report
    GeneralistHooks hooks;
    hooks.reportEvery = 200;
    hooks.checkpointSeconds = 0.3;
    hooks.progress = [&](const GeneralistProgress& p) {
        GeneralistFileHeader info;
        if (p.steps < 1600 && readGeneralistInfo(ckpt, info)) seen.push_back(info.steps);
    };
    const TrainOutcome o = trainGeneralist(c, out, ckpt, false, "test", hooks);
    ASSERT_EQ(o.status, TrainStatus::Completed) << o.message;
    ASSERT_GE(seen.size(), 2u);
    EXPECT_GT(seen.front(), 0);
    EXPECT_GT(seen.back(), seen.front());  // written again as the run went on
    // The timed checkpoint resumes as a validation's does.
    const TrainOutcome resumed = trainGeneralist(tinyFamily(1800), out, ckpt, true, "test", {}, {});
    EXPECT_EQ(resumed.status, TrainStatus::Completed) << resumed.message;
    EXPECT_EQ(resumed.steps, 1800);
    // With the default timer, a run this short writes it only at its end.
    std::filesystem::remove(ckpt);
    std::filesystem::remove(out);
    seen.clear();
    hooks.checkpointSeconds = GeneralistHooks{}.checkpointSeconds;
    ASSERT_EQ(trainGeneralist(c, out, ckpt, false, "test", hooks).status, TrainStatus::Completed);
    EXPECT_TRUE(seen.empty());
    EXPECT_TRUE(std::filesystem::exists(ckpt));
}

TEST(Generalist, ASecondTrainingOfTheSameFilesIsRefusedWhileTheFirstRuns) {
    const std::string out = tmpPath("locked.gen"), ckpt = tmpPath("locked.gckpt");
    std::filesystem::remove(out);
    std::filesystem::remove(ckpt);
    const GeneralistConfig c = tinyFamily(1000);
    for (const std::string& held : {out, ckpt}) {
        FileLock first;  // what the first training holds while it runs
        ASSERT_TRUE(lockOutputFile(held, "the file " + held, first));
        ASSERT_TRUE(first.held());
        const TrainOutcome o = trainGeneralist(c, out, ckpt, false, "test", {}, {});
        EXPECT_EQ(o.status, TrainStatus::Failed);
        EXPECT_NE(o.message.find(held + " is in use by another process"), std::string::npos) << o.message;
        EXPECT_NE(o.message.find("wait for that training to end"), std::string::npos) << o.message;
        EXPECT_FALSE(std::filesystem::exists(out));  // nothing written over the first's files
        EXPECT_FALSE(std::filesystem::exists(ckpt));
    }
    // Once it has ended, the same files train.
    const TrainOutcome o = trainGeneralist(c, out, ckpt, false, "test", {}, {});
    EXPECT_EQ(o.status, TrainStatus::Completed) << o.message;
    EXPECT_TRUE(std::filesystem::exists(out));
}
