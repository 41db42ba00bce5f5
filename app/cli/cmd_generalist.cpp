// seeker-cli train-generalist: one policy for any map (docs/agent.md, "The generalist").
#include <algorithm>
#include <chrono>
#include <unistd.h>

#include <climits>
#include <csignal>
#include <cstring>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "agent/generalist_config.h"
#include "agent/session.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "env/search_observation.h"
#include "store/store.h"

namespace seeker::cli {

namespace {

const char* kHelp = R"(Usage: seeker-cli train-generalist -o POLICY [--steps N] [--hours H] [--seed S]
                                 [--threads 1|2] [--checkpoint FILE] [--resume]
                                 [--targets MIN,MAX] [--max-level L] [--family F] [--teacher P]
                                 [--observation 2|3|4|5] [--collector raw|flown] [--demonstrations SHARE]
                                 [--imitation W] [--rl W] [--critic-warmup N]
                                 [--updates-per-step U] [--validation N] [--db PATH]
                                 [--no-store]

Trains the generalist: one soft actor-critic policy on the search observation, on a stream of
random missions (training seeds below 1 000 000, clutter levels 1 to L unlocked in turn, MIN to
MAX targets), validated every 20 000 steps on held-out missions of the same family (seeds
from 1 500 000); POLICY is the best validated policy so far, written atomically. With
--threads 2 (default) a collector thread steps the missions while the learner updates.
  --steps N        environment steps (default 400000)
  --hours H        wall-time cap (default 3)
  --family F       classic (55 x 55), field (real-scale, 150 to 400 units) or mixed, one of
                   each in turn (default mixed)
  --teacher P      the planner that labels the states: belief-lookahead (default),
                   belief-greedy, or generalist-lookahead (expert iteration: the look-ahead
                   search guided by the policy being trained; meant for --resume of a run that
                   imitated belief-lookahead, whose checkpoint accepts another teacher)
  --observation V  4: scale-free, egocentric maps of r/2, 2r and 8r cells with where the motion
                   law's particles are heading in each (default); 5: the same with the UAV's
                   last move; 3: version 4 without the heading; 2: the round-2 observation,
                   reaching 2.5 r around the UAV
  --collector C    how the episodes the teacher does not fly are flown: raw, the actor's output
                   as it is (default), or flown, as the generalist flies alone (the whole step,
                   its last move added at half weight), so the labels are of the states it meets
  --demonstrations SHARE
                   the share of early episodes the teacher flies, falling to a fifth of it by
                   half-way; the teacher labels every state met (default 0.5; 0: no teacher)
  --imitation W    weight of imitating the labels in the actor's loss (default 1)
  --rl W           weight of SAC's own objective beside it (default 0: imitation alone, no
                   critic; 1: SAC with the imitation term); beside labels, SAC's term is taken
                   over the batch's mean |Q|, so W compares with the imitation's weight
  --critic-warmup N
                   with --rl above 0: for N updates after the start or a resume the critics
                   learn while the actor only imitates and the temperature rests (default 0),
                   so a resumed imitation is not pulled by critics that have not learnt yet
  --updates-per-step U
                   learner updates per environment step (default 1)
  --validation N   held-out missions each validation flies, one episode each, the families
                   in turn by fours when mixed (default 24; one mission moves found-all by
                   100/N points); a resumed run keeps its count
  --checkpoint F   the training state (default $XDG_CACHE_HOME/seeker-train/POLICYNAME.gckpt, else
                   ~/.cache/seeker-train/POLICYNAME.gckpt), written at
                   each validation, every 5 minutes of training between them and at the end
                   (a kill loses at most 5 minutes); --resume continues from it (same --seed)
  --db PATH        the database the run is recorded in (default ~/.local/share/seeker/seeker.db;
                   kind train-generalist: settings, curves, status, the files); --no-store: none
The policy flies any scenario: seeker-cli evaluate|compare|benchmark ... --policy POLICY, and
guides the look-ahead search: seeker-cli evaluate|export ... --planner generalist-lookahead
--generalist POLICY (benchmark: --planners ...,generalist-lookahead --generalist POLICY).
)";

volatile std::sig_atomic_t interrupted = 0;

bool parseRange(const std::string& s, int& lo, int& hi) {
    int used = 0;
    return std::sscanf(s.c_str(), "%d,%d%n", &lo, &hi, &used) == 2 && size_t(used) == s.size();
}

// A settings problem in the words of the flag that set it ("--rl must be between 0 and 100").
std::string settingProblem(const Diagnostic& d) {
    static const std::pair<const char*, const char*> kFlags[] = {{"steps", "--steps"},
                                                                 {"max_hours", "--hours"},
                                                                 {"seed", "--seed"},
                                                                 {"threads", "--threads"},
                                                                 {"targets", "--targets"},
                                                                 {"max_level", "--max-level"},
                                                                 {"updates_per_step", "--updates-per-step"},
                                                                 {"eval_missions", "--validation"},
                                                                 {"demonstrations.share", "--demonstrations"},
                                                                 {"demonstrations.bc_weight", "--imitation"},
                                                                 {"demonstrations.rl_weight", "--rl"},
                                                                 {"demonstrations.critic_warmup", "--critic-warmup"}};
    const char* flag = nullptr;
    for (const auto& [p, f] : kFlags)
        if (d.path == p) flag = f;
    if (!flag) return d.path + " " + d.message;
    // A rule across settings names the other one by its path ("when demonstrations.rl_weight is 0").
    std::string m = d.message;
    for (const auto& [p, f] : kFlags)
        if (const size_t at = m.find(p); at != std::string::npos && std::strchr(p, '.')) m.replace(at, std::strlen(p), f);
    return std::string(flag) + " " + m;
}

// --family, --teacher, --observation and --collector, by name.
bool parseChoices(const Args& args, GeneralistConfig& cfg, std::string& err) {
    if (auto f = args.value("--family")) {
        bool known = false;
        for (GeneralistFamily x : {GeneralistFamily::Classic, GeneralistFamily::Field, GeneralistFamily::Mixed})
            if (*f == generalistFamilyName(x)) cfg.family = x, known = true;
        if (!known) return err = "--family must be classic, field or mixed, not '" + *f + "'", false;
    }
    if (auto t = args.value("--teacher")) {
        bool known = false;
        for (GeneralistTeacher x : {GeneralistTeacher::BeliefGreedy, GeneralistTeacher::BeliefLookahead, GeneralistTeacher::GuidedLookahead})
            if (*t == generalistTeacherName(x)) cfg.teacher = x, known = true;
        if (!known) return err = "--teacher must be belief-lookahead, belief-greedy or generalist-lookahead, not '" + *t + "'", false;
    }
    if (auto o = args.value("--observation")) {
        bool known = false;
        for (int v = kOldestSearchObservation; v <= kNewestSearchObservation; ++v)
            if (*o == std::to_string(v)) cfg.observation = v, known = true;
        if (!known) return err = "--observation must be " + searchObservationVersions() + ", not '" + *o + "'", false;
    }
    if (auto c = args.value("--collector")) {
        if (*c != "raw" && *c != "flown") return err = "--collector must be raw or flown, not '" + *c + "'", false;
        cfg.collectorFlight = *c == "flown" ? CollectorFlight::Flown : CollectorFlight::Raw;
    }
    return true;
}

// The flags' values into the settings (types here; ranges and rules are the settings' own,
// validateGeneralistConfig's, named by flag).
bool parseSettings(const Args& args, GeneralistConfig& cfg, std::string& err) {
    long long steps = cfg.steps, threads = cfg.threads, level = cfg.maxLevel, validation = cfg.evalMissions, warmup = cfg.criticWarmup;
    unsigned long long seed = cfg.seed;
    const long long wide = std::numeric_limits<long long>::max();
    if (!args.integer("--steps", steps, 0, wide, err) || !args.number("--hours", cfg.maxHours, err) || !args.unsignedInt("--seed", seed, err) ||
        !args.integer("--threads", threads, -wide, wide, err) || !args.integer("--max-level", level, -wide, wide, err) ||
        !args.integer("--validation", validation, -wide, wide, err) || !args.integer("--critic-warmup", warmup, -wide, wide, err))
        return false;
    if (!parseChoices(args, cfg, err)) return false;
    if (auto t = args.value("--targets"); t && !parseRange(*t, cfg.minTargets, cfg.maxTargets))
        return err = "--targets must be MIN,MAX (two integers)", false;
    if (!args.number("--demonstrations", cfg.demoShare, err) || !args.number("--imitation", cfg.bcWeight, err) ||
        !args.number("--rl", cfg.rlWeight, err) || !args.number("--updates-per-step", cfg.updatesPerStep, err))
        return false;
    if (steps > std::numeric_limits<int64_t>::max() || threads < INT_MIN || threads > INT_MAX || level < INT_MIN || level > INT_MAX ||
        validation < INT_MIN || validation > INT_MAX)
        return err = "--steps, --threads, --max-level and --validation must be integers in range", false;
    cfg.steps = steps;
    cfg.seed = seed;
    cfg.threads = int(threads);
    cfg.maxLevel = int(level);
    cfg.evalMissions = int(validation);
    cfg.criticWarmup = warmup;
    cfg.demoFinal = cfg.demoShare / 5;
    if (cfg.rlWeight > 0) cfg.demoBatch = cfg.batch / 2;  // beside SAC's batch, half as many labels
    return true;
}

// On a terminal one line redrawn; into a log, a line a minute and each validation's.
struct ProgressLines {
    bool tty = false;
    std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
    void operator()(const GeneralistProgress& p) {
        const auto now = std::chrono::steady_clock::now();
        if (!tty && !p.evaluated && now - last < std::chrono::minutes(1)) return;
        last = now;
        std::fprintf(stderr, "%s%lld/%lld steps, %lld episodes, %.0f steps/s, %.0f updates/s, levels 1-%d, alpha %.3f, imitation %.3f, ETA %.0f min",
                     tty ? "\r" : "", (long long)std::min(p.steps, p.totalSteps), (long long)p.totalSteps, (long long)p.episodes, p.stepsPerSecond,
                     p.updatesPerSecond, p.maxLevel, p.alpha, p.cloningLoss, std::max(0.0, p.etaSeconds) / 60);
        if (p.evaluated) {
            std::fprintf(stderr, "\n  validation: found all %.1f %% (best %.1f), median steps %.0f, hits %.2f / episode", p.evalFoundAll,
                         p.bestFoundAll, p.evalMedianSteps, p.evalHits);
            if (p.evalFoundAllClassic >= 0 && p.evalFoundAllField >= 0)
                std::fprintf(stderr, "; found all on 55 x 55 %.1f %%, real-scale %.1f %%", p.evalFoundAllClassic, p.evalFoundAllField);
            std::fputc('\n', stderr);
        } else if (!tty) {
            std::fputc('\n', stderr);
        }
        std::fflush(stderr);
    }
};

}  // namespace

int cmdTrainGeneralist(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "train-generalist", kHelp, {{"--output", "-o", true},      {"--steps", "", true},
                                                               {"--hours", "", true},         {"--seed", "", true},
                                                               {"--threads", "", true},       {"--checkpoint", "", true},
                                                               {"--resume", "", false},       {"--targets", "", true},
                                                               {"--max-level", "", true},     {"--family", "", true},
                                                               {"--teacher", "", true},       {"--observation", "", true},
                                                               {"--collector", "", true},     {"--demonstrations", "", true},
                                                               {"--imitation", "", true},     {"--rl", "", true},
                                                               {"--critic-warmup", "", true}, {"--updates-per-step", "", true},
                                                               {"--validation", "", true},    {"--db", "", true},
                                                               {"--no-store", "", false}},
                                args))
        return *done;
    if (!args.positional().empty()) return usageError("train-generalist", "unexpected argument '" + args.positional()[0] + "'");
    if (!args.has("--output")) return usageError("train-generalist", "-o POLICY is required");
    GeneralistConfig cfg;
    if (!parseSettings(args, cfg, err)) return usageError("train-generalist", err);
    if (const auto problems = validateGeneralistConfig(cfg); !problems.empty())
        return usageError("train-generalist", settingProblem(problems.front()));
    const std::string out = *args.value("--output");
    const std::string ckpt = args.value("--checkpoint").value_or(defaultGeneralistCheckpoint(out));
    // Both files are checked before the trainer's set-up (seconds and a gigabyte), each named.
    for (const std::string& f : {out, ckpt})
        if (Status st = checkOutputWritable(f); !st) {
            return fail("train-generalist", f, ": ", st.error);
        }
    std::string command = "seeker-cli train-generalist";
    for (const auto& s : a) command += " " + s;
    std::signal(SIGINT, [](int) { interrupted = 1; });
    std::signal(SIGTERM, [](int) { interrupted = 1; });
    const ProgressLines progress{::isatty(2) != 0};
    std::unique_ptr<Store> store;
    if (!openStoreUnlessNoStore(args, "train-generalist", store)) return kExitFailure;
    GeneralistHooks hooks;
    hooks.progress = progress;
    hooks.cancel = [] { return interrupted != 0; };
    hooks.store = store.get();
    const TrainOutcome o = trainGeneralist(cfg, out, ckpt, args.has("--resume"), command, hooks);
    if (progress.tty) std::fprintf(stderr, "\n");  // below the redrawn line
    if (o.status == TrainStatus::Failed || o.status == TrainStatus::Diverged) {
        return fail("train-generalist", o.message);
    }
    std::cout << (o.status == TrainStatus::Cancelled ? "stopped" : "finished") << " after " << o.steps << " steps (" << int(o.wallSeconds) << " s); "
              << "best validation found-all " << o.bestEvalSuccess << " %\npolicy: " << out << "\ncheckpoint: " << ckpt << "\n";
    if (o.runId) std::cout << "recorded as run " << o.runId << "\n";
    return o.status == TrainStatus::Cancelled ? kExitFailure : kExitOk;
}

}  // namespace seeker::cli
