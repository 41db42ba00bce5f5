#include <atomic>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "core/format.h"
#include "agent/session.h"
#include "cli/args.h"
#include "cli/commands.h"
#include "scenario_io/scenario_io.h"
#include "store/store.h"

namespace seeker::cli {

namespace {

const char* kTrainHelp = R"(Usage: seeker-cli train SCENARIO -o POLICY [--episodes N] [--seed S] [--config FILE]
                        [--resume CKPT] [--algorithm ddpg|td3] [--reward scenario|paper|shaped]
                        [--db PATH] [--no-store] [--quiet]

Trains a DDPG policy (MODEL.md, Table I) on SCENARIO and writes it to POLICY: a checkpoint
holding the networks, optimizers, replay buffer, configuration and counters, rewritten
atomically every checkpoint_every episodes and at the end, so an interrupted run resumes
with --resume POLICY. The policy kept is the one with the best periodic evaluation.

  --config FILE      a training configuration ("format": "seeker-train-config"); the options
                     below override its fields
  --episodes N       training episodes (default 1500)
  --seed S           the run seed: networks, sampling, exploration and episodes (default 1)
  --resume CKPT      continue the run saved in CKPT (same scenario layout and networks) up to
                     --episodes, or for --more N episodes beyond the checkpoint's
  --quiet            no progress output

Ctrl-C stops cleanly: the checkpoint is written and the run is recorded as cancelled.
)";

std::atomic<bool> gInterrupted{false};
void onInterrupt(int) {
    if (gInterrupted) std::_Exit(130);
    gInterrupted = true;
}

std::string duration(double s) { return durationText(s); }

}  // namespace

namespace {

// The run's settings from --config, --episodes, --seed, --algorithm, --reward and --resume's
// checkpoint; -1 when they are sound, else the exit status (the reason already said).
int trainConfigFromArgs(const Args& args, TrainConfig& cfg) {
    std::string err;
    if (auto cf = args.value("--config")) {
        auto c = loadTrainConfigFile(*cf);
        if (!c.ok()) {
            for (const auto& d : c.errors) std::cerr << d.str() << "\n";
            return kExitFailure;
        }
        cfg = *c.value;
    }
    long long episodes = cfg.episodes;
    unsigned long long seed = cfg.seed;
    if (!args.integer("--episodes", episodes, 1, 10000000, err) || !args.unsignedInt("--seed", seed, err)) return usageError("train", err);
    cfg.episodes = int(episodes);
    cfg.seed = seed;
    if (auto alg = args.value("--algorithm")) {
        if (*alg == "ddpg")
            cfg.algorithm = Algorithm::Ddpg;
        else if (*alg == "td3")
            cfg.algorithm = Algorithm::Td3;
        else
            return usageError("train", "--algorithm must be ddpg or td3");
    }
    if (auto rw = args.value("--reward")) {
        if (*rw == "scenario")
            cfg.reward = RewardChoice::Scenario;
        else if (*rw == "paper")
            cfg.reward = RewardChoice::Paper;
        else if (*rw == "shaped")
            cfg.reward = RewardChoice::Shaped;
        else
            return usageError("train", "--reward must be scenario, paper or shaped");
    }
    if (auto r = args.value("--resume")) {
        // A resumed run keeps its seed: an uninterrupted run and a resumed one are the same run.
        PolicyInfo info;
        if (Status st = readPolicyInfo(*r, info); !st) {
            return fail("train", st.error);
        }
        if (args.has("--seed") && seed != info.config.seed)
            return usageError("train", *r + " was trained with seed " + std::to_string(info.config.seed) +
                                           "; a resumed run keeps its seed (drop --seed, or start a new run without --resume)");
        cfg.seed = info.config.seed;
    }
    return -1;
}

// One line of progress on stderr: a bar redrawn in place on a terminal, else a line now and then.
void printTrainProgress(const TrainProgress& p, bool tty) {
    std::ostringstream line;
    line << std::fixed << "episode " << p.episode << "/" << p.episodes << "  reward " << std::setprecision(0) << p.episodeReward << "  visited "
         << p.visited << "/" << p.targets << "  eps " << std::setprecision(2) << p.epsilon;
    if (p.evalSuccess >= 0) line << "  eval " << std::setprecision(1) << p.evalSuccess << "% (best " << p.bestEvalSuccess << "%)";
    line << "  " << std::setprecision(0) << p.stepsPerSecond << " steps/s  elapsed " << duration(p.elapsedSeconds) << "  ETA "
         << duration(p.etaSeconds);
    if (tty) {
        const int width = 24;
        const int filled = int(double(width) * p.episode / std::max(1, p.episodes));
        std::cerr << "\r\033[K[" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), '.') << "] " << line.str() << std::flush;
        if (p.evaluated) std::cerr << "\n";
    } else if (p.evaluated || p.episode % 25 == 0 || p.episode == p.episodes) {
        std::cerr << line.str() << "\n";
    }
}

}  // namespace

int cmdTrain(const Argv& a) {
    Args args;
    std::string err;
    if (auto done = openCommand(a, "train", kTrainHelp,
                                {{"--output", "-o", true},
                                 {"--episodes", "-n", true},
                                 {"--seed", "", true},
                                 {"--config", "", true},
                                 {"--resume", "", true},
                                 {"--algorithm", "", true},
                                 {"--reward", "", true},
                                 {"--db", "", true},
                                 {"--no-store", "", false},
                                 {"--quiet", "-q", false},
                                 {"--more", "", true}},
                                args))
        return *done;
    if (args.positional().size() != 1) return usageError("train", "give exactly one SCENARIO file");
    if (!args.has("--output")) return usageError("train", "-o POLICY is required");
    TrainConfig cfg;
    if (const int status = trainConfigFromArgs(args, cfg); status >= 0) return status;
    auto loaded = loadScenarioFile(args.positional()[0]);
    if (reportFailure(loaded)) return kExitFailure;
    std::unique_ptr<Store> store;
    if (!openStoreUnlessNoStore(args, "train", store)) return kExitFailure;
    const std::string out = *args.value("--output");
    TrainingSession trainer(*loaded.value, cfg, out, store.get());
    if (auto r = args.value("--resume")) {
        if (Status st = trainer.resume(*r); !st) {
            return fail("train", st.error);
        }
        long long more = 0;
        if (!args.integer("--more", more, 1, 10000000, err)) return usageError("train", err);
        if (more > 0) trainer.setEpisodes(trainer.episodesDone() + int(more));
        std::cerr << "resuming " << *r << " at episode " << trainer.episodesDone() << "\n";
    } else if (args.has("--more")) {
        return usageError("train", "--more goes with --resume");
    }
    gInterrupted = false;
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    const bool quiet = args.has("--quiet");
    const bool tty = ::isatty(2);
    TrainHooks hooks;
    hooks.cancel = [] { return gInterrupted.load(); };
    hooks.progress = [&](const TrainProgress& p) {
        if (!quiet) printTrainProgress(p, tty);
    };
    const TrainOutcome o = trainer.run(hooks);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (tty && !quiet) std::cerr << "\n";
    std::cout << "training " << trainStatusName(o.status) << ": " << o.episodes << " episodes, " << o.steps << " steps in "
              << duration(o.wallSeconds);
    if (o.bestEpisode >= 0)
        std::cout << "; best evaluation " << std::fixed << std::setprecision(1) << o.bestEvalSuccess << "% success at episode " << o.bestEpisode;
    std::cout << "\n";
    // The policy line only names a file this run wrote with an actor worth flying (a failed run's
    // message says what is left; a run that diverged before any evaluation kept no good actor).
    if (o.status == TrainStatus::Diverged && o.bestEpisode < 0)
        std::cout << "no policy: the training diverged before its first evaluation (" << out << " keeps its state for inspection)\n";
    else if (o.status != TrainStatus::Failed)
        std::cout << "policy: " << out << "\n";
    if (o.runId) std::cout << "stored as run " << o.runId << "\n";
    if (!o.message.empty() && o.status != TrainStatus::Completed) std::cerr << "seeker-cli train: " << o.message << "\n";
    if (o.status == TrainStatus::Cancelled) return 130;
    return o.status == TrainStatus::Completed ? kExitOk : kExitFailure;
}

}  // namespace seeker::cli
