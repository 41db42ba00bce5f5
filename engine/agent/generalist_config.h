#pragma once
// The generalist's training settings and progress, without LibTorch (the CLI and the GUI see
// these and agent/session.h only). docs/agent.md, "The generalist".
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/diagnostic.h"
#include "env/environment.h"
#include "env/search_observation.h"
#include "scenario/scenario.h"

namespace seeker {

struct SacConfig {
    int hidden = 256;
    double actorLr = 3e-4, criticLr = 3e-4, alphaLr = 3e-4;
    double gamma = 0.97;
    double tau = 0.005;
    double initialAlpha = 0.2;
    double targetEntropy = -2.0;  // - action dimensions
    template <class V> void fields(V& v) {
        v.integer("hidden", hidden, 1, 4096, "units per hidden layer of the actor and the critics");
        v.num("actor_lr", actorLr, Range::positive(1.0), "actor learning rate (Adam)");
        v.num("critic_lr", criticLr, Range::positive(1.0), "critics' learning rate (Adam)");
        v.num("alpha_lr", alphaLr, Range::positive(1.0), "temperature learning rate (Adam)");
        v.num("gamma", gamma, Range::closed(0.0, 1.0), "discount factor");
        v.num("tau", tau, Range{0.0, 1.0, true}, "soft target update rate");
        v.num("initial_alpha", initialAlpha, Range::positive(100), "initial temperature");
        v.num("target_entropy", targetEntropy, Range::closed(-100, 100), "entropy the temperature aims at");
    }
};

// The generalist's own reward (the scenarios' rewards are the paper's, for one map): per step
// -timePenalty, +visitBonus per target visited, +gainWeight x the share of the belief's mass the
// field of observation covers from where the step ended (what a look there could find),
// +approachWeight x the distance closed toward the belief's peak over L (potential-based shaping,
// which keeps the optimal policy), and -hitPenalty per obstacle hit.
struct GeneralistReward {
    double approachWeight = 0.3;
    double timePenalty = 0.05;
    double visitBonus = 1.0;
    double gainWeight = 2.0;
    double hitPenalty = 1.0;
    template <class V> void fields(V& v) {
        v.num("approach", approachWeight, Range::nonNegative(1000), "weight of the distance closed toward the belief's peak");
        v.num("time", timePenalty, Range::nonNegative(1000), "penalty per step");
        v.num("visit", visitBonus, Range::nonNegative(1000), "bonus per target visited");
        v.num("gain", gainWeight, Range::nonNegative(1000), "weight of the belief's mass in view");
        v.num("hit", hitPenalty, Range::nonNegative(1000), "penalty per obstacle hit");
    }
};

// Who labels the states (and flies the demonstrated episodes): a planner that sees only what the
// UAV may know (planners/search_planners.h), or (expert iteration) the look-ahead planner guided
// by the policy being trained, whose choices become the policy's next labels.
enum class GeneralistTeacher { BeliefGreedy, BeliefLookahead, GuidedLookahead };
inline const char* generalistTeacherName(GeneralistTeacher t) {
    return t == GeneralistTeacher::BeliefGreedy      ? "belief-greedy"
           : t == GeneralistTeacher::BeliefLookahead ? "belief-lookahead"
                                                     : "generalist-lookahead";
}

// Which random missions it trains on (gen/mission_generator.h): SEARCH.md's 55 x 55 ones, SCALE.md's
// real-scale fields (150 to 400 units, probabilistic detection and endurance on a third each), or
// both, one mission in two of each.
enum class GeneralistFamily { Classic, Field, Mixed };
inline const char* generalistFamilyName(GeneralistFamily f) {
    return f == GeneralistFamily::Classic ? "classic" : f == GeneralistFamily::Field ? "field" : "mixed";
}

// How the collector flies the actor's output in the episodes the teacher does not fly: as it is
// (through the shield), or as the product flies the generalist alone (agent/generalist_file.h's
// ActorFlight: the whole step with the last move added), so that DAgger labels the states the
// flown file meets.
enum class CollectorFlight { Raw, Flown };

struct GeneralistConfig {
    uint64_t seed = 1;
    int64_t steps = 400000;  // environment steps to train for
    double maxHours = 3.0;   // and at most this wall time
    int threads = 2;         // 2: a collector and a learner thread; 1: both in turn on one
    int batch = 128;
    int buffer = 200000;
    int warmup = 5000;            // uniform random actions first
    double updatesPerStep = 1.0;  // learner updates per environment step (both modes)
    int64_t evalEvery = 20000;    // environment steps between evaluations
    int evalMissions = 24;        // validation missions (seeds 1 500 000 + k; the final test uses 1 000 000 + k)
    // Demonstrations (DAgger): the teacher (a planner) labels every state the collector meets
    // with its own action, kept in a demonstration buffer; it also flies a share of the episodes
    // (all of them during the warm-up), from demoShare at the start down to demoFinal by demoUntil
    // of the run. Each update adds bcWeight x the squared distance of the actor's action to
    // demoBatch labelled ones; rlWeight 0 trains by imitation alone (no critic, the collector's
    // actions the actor's own plus noise 0.1). demoShare 0: SAC from its own episodes only.
    double demoShare = 0.5, demoFinal = 0.1, demoUntil = 0.5;  // the CLI sets demoFinal = demoShare / 5
    // The default is imitation alone (docs/agent.md, "The generalist": measured against SAC with
    // and without the imitation term).
    double bcWeight = 1.0, rlWeight = 0.0;
    // With rlWeight above 0: for this many updates after the start or a resume the critics learn
    // SAC's objective while the actor still imitates alone and the temperature rests, so a resumed
    // imitation's actor is not pulled by critics that have not yet learnt (docs/agent.md).
    int64_t criticWarmup = 0;
    int demoBatch = 128;  // labelled states per update
    int64_t checkpointEvery = 20000;
    int episodesPerMission = 4;
    int minTargets = 1, maxTargets = 5;
    int maxLevel = 4;         // clutter levels 1..maxLevel, the top level unlocked in turn (curriculum)
    double worldSize = 55.0;  // of the classic family's missions
    int observation = 4;      // the search observation's version (env/search_observation.h: kLatestSearchObservation)
    GeneralistTeacher teacher = GeneralistTeacher::BeliefLookahead;
    GeneralistFamily family = GeneralistFamily::Mixed;
    CollectorFlight collectorFlight = CollectorFlight::Raw;
    GeneralistReward reward;
    SacConfig sac;

    // Every setting once: the file header's reader and writer (agent/generalist_file.h) and the
    // range checks of validateGeneralistConfig walk this list.
    template <class V> void fields(V& v) {
        v.count("seed", seed, uint64_t(0), std::numeric_limits<uint64_t>::max(), "training seed");
        v.count("steps", steps, int64_t(1000), int64_t(100000000), "environment steps to train for");
        v.num("max_hours", maxHours, Range::positive(10000), "wall-time cap (hours)");
        v.integer("threads", threads, 1, 2, "2: collector and learner threads; 1: both in turn");
        v.integer("batch", batch, 1, 65536, "SAC's minibatch");
        v.integer("buffer", buffer, 1, 10000000, "replay buffer capacity (transitions)");
        v.integer("warmup", warmup, 0, 100000000, "uniform random actions first");
        v.num("updates_per_step", updatesPerStep, Range::positive(16), "learner updates per environment step");
        v.count("eval_every", evalEvery, int64_t(1), int64_t(1) << 50, "environment steps between evaluations");
        v.integer("eval_missions", evalMissions, 1, 100000, "held-out missions per evaluation");
        v.count("checkpoint_every", checkpointEvery, int64_t(1), int64_t(1) << 50, "environment steps between checkpoints");
        GeneralistDemonstrationFields d{*this};
        v.group("demonstrations", d);
        v.integer("episodes_per_mission", episodesPerMission, 1, 100000, "episodes flown on each training mission");
        v.intRange("targets", minTargets, maxTargets, 1, 16, "targets per training mission [min, max]");
        v.integer("max_level", maxLevel, 1, 4, "clutter levels 1..max unlocked in turn");
        v.num("world_size", worldSize, Range::closed(10, 100000), "side of the classic training missions' worlds");
        v.integer("observation", observation, kOldestSearchObservation, kNewestSearchObservation,
                  "the search observation's version: 2 (55 x 55 reach), 3 (scale-free), 4 (scale-free with the motion law's forecast) or 5 "
                  "(4 with the UAV's last move)");
        v.choice("teacher", teacher,
                 {{"belief-greedy", GeneralistTeacher::BeliefGreedy},
                  {"belief-lookahead", GeneralistTeacher::BeliefLookahead},
                  {"generalist-lookahead", GeneralistTeacher::GuidedLookahead}},
                 "the planner that labels the states (generalist-lookahead: guided by the policy itself)");
        v.choice("family", family, {{"classic", GeneralistFamily::Classic}, {"field", GeneralistFamily::Field}, {"mixed", GeneralistFamily::Mixed}},
                 "the random missions trained on: 55 x 55, real-scale fields, or both");
        v.choice("collector_flight", collectorFlight, {{"raw", CollectorFlight::Raw}, {"flown", CollectorFlight::Flown}},
                 "how the collector flies the actor's output: as it is, or as the generalist flies alone");
        v.group("reward", reward);
        v.group("sac", sac);
    }

private:
    struct GeneralistDemonstrationFields {
        GeneralistConfig& c;
        template <class V> void fields(V& v) {
            v.num("share", c.demoShare, Range::closed(0, 1), "share of early episodes the teacher flies");
            v.num("final", c.demoFinal, Range::closed(0, 1), "the teacher's share at the end of the fall");
            v.num("until", c.demoUntil, Range::closed(0, 1), "share of the run over which the teacher's share falls");
            v.num("bc_weight", c.bcWeight, Range::closed(0, 100), "weight of imitating the teacher's labels");
            v.num("rl_weight", c.rlWeight, Range::closed(0, 100), "weight of SAC's own objective (0: imitation alone)");
            v.integer("batch", c.demoBatch, 1, 65536, "labelled states per update");
            v.count("critic_warmup", c.criticWarmup, int64_t(0), int64_t(1) << 50,
                    "updates after the start or a resume in which the critics learn and the actor only imitates");
        }
    };
};

// The settings of a file written before they could be chosen (observation 2, taught by
// belief-greedy on the classic family): what a file's missing fields default to.
GeneralistConfig legacyGeneralistConfig();

// Problems with a configuration: each field's range, and that imitation alone (rl_weight 0)
// has a teacher and a weight to imitate it by. Paths as the file writes them ("sac.hidden").
std::vector<Diagnostic> validateGeneralistConfig(const GeneralistConfig& c);
// The settings as JSON, in fields() order (a file's "config", a stored run's parameters).
nlohmann::ordered_json generalistConfigJson(const GeneralistConfig& c);

// What a generalist file says of itself (agent/generalist_file.h reads and writes it).
enum class GeneralistFileKind { Policy, Checkpoint };

struct GeneralistFileHeader {
    GeneralistFileKind kind = GeneralistFileKind::Policy;
    std::string observation, programVersion, command;
    int64_t steps = 0, updates = 0, episodes = 0;
    double validationFoundAll = -1, validationMedianSteps = 0;
    nlohmann::json adamSteps = nlohmann::json::object();  // checkpoints: the optimizers' step counts
    GeneralistConfig config;
};

constexpr uint64_t kFirstValidationMissionSeed = 1'500'000;

// One finished training episode of the collector's, for a live view: its mission, seed and
// applied moves (flown again by replayEpisode, env/rollout.h, for the trace and the belief).
struct GeneralistEpisode {
    std::shared_ptr<const Scenario> mission;
    uint64_t seed = 0;
    std::vector<Action> actions;
    bool demonstrated = false;  // flown by the teacher, not the actor
    int visited = 0, targets = 0;
};

struct GeneralistProgress {
    int64_t steps = 0, updates = 0, episodes = 0, totalSteps = 0;
    double trainingFoundShare = 0;                  // the collector's episodes: moving average of the targets found (%)
    double demoShare = 0;                           // the share of episodes the teacher flies now (%)
    std::shared_ptr<const GeneralistEpisode> live;  // the last finished episode (GeneralistHooks::liveEpisodes)
    double elapsedSeconds = 0, etaSeconds = 0, stepsPerSecond = 0, updatesPerSecond = 0;
    double criticLoss = 0, actorLoss = 0, alpha = 0, entropy = 0, cloningLoss = 0;
    int maxLevel = 1;
    bool evaluated = false;
    double evalFoundAll = -1, evalMedianSteps = 0, evalHits = 0, bestFoundAll = -1;
    // The validation's found-all over each family's missions alone (-1: none of that family):
    // the real-scale share moves least with the classic maps' near-certain finds.
    double evalFoundAllClassic = -1, evalFoundAllField = -1;
};

class Store;

struct GeneralistHooks {
    std::function<void(const GeneralistProgress&)> progress;  // every reportEvery steps and after each evaluation
    std::function<bool()> cancel;                             // polled between steps; the checkpoint is written
    std::function<bool()> paused;                             // while true both threads wait
    bool liveEpisodes = false;                                // fill GeneralistProgress::live
    int64_t reportEvery = 1000;                               // environment steps
    // Between validations the checkpoint is also written every this many seconds of training
    // (not counting pauses), so a kill or a crash loses at most that much of the run.
    double checkpointSeconds = 300.0;
    // Where the run is recorded (kind "train-generalist": its settings, its series by episode,
    // its status, the policy and checkpoint files), on the thread that calls run; nullptr: nowhere.
    Store* store = nullptr;
};

}  // namespace seeker
