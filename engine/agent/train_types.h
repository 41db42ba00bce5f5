#pragma once
// What training reports and how it is steered, without LibTorch: the CLI and the GUI see
// only these and session.h.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/vec.h"
#include "env/environment.h"
#include "store/records.h"

namespace seeker {

class Store;

struct TrainProgress {
    int episode = 0;  // episodes finished
    int episodes = 0;
    int64_t totalSteps = 0;
    int64_t updates = 0;
    double episodeReward = 0;  // unscaled
    RewardTerms rewardTerms;
    int visited = 0, targets = 0;
    int steps = 0;
    double criticLoss = 0, actorLoss = 0;
    double epsilon = 1;
    bool evaluated = false;          // an evaluation ran after this episode
    double evalSuccess = -1;         // last evaluation's success rate (%), -1 before the first
    double evalEpisodeSuccess = -1;  // last evaluation's share of episodes with every target (%)
    double bestEvalSuccess = -1;
    double stepsPerSecond = 0;
    double etaSeconds = 0;
    double elapsedSeconds = 0;
    std::vector<Vec2> trajectory;  // this episode's UAV path (for live views)
    uint64_t episodeSeed = 0;      // the episode's seed; with the applied actions it is flown
    std::vector<Action> actions;   // again (replayEpisode, env/rollout.h), e.g. for its belief
};

struct TrainHooks {
    std::function<bool()> cancel;                        // polled every step
    std::function<bool()> paused;                        // polled every step; training waits while true
    std::function<void(const TrainProgress&)> progress;  // after every episode
    bool keepTrajectories = false;                       // fill TrainProgress::trajectory and actions
};

enum class TrainStatus { Completed, Cancelled, Diverged, Failed };
// The stored status of a training that ended so (a diverged one failed).
RunStatus trainRunStatus(TrainStatus s);
inline const char* trainStatusName(TrainStatus s) { return runStatusName(trainRunStatus(s)); }

struct TrainOutcome {
    TrainStatus status = TrainStatus::Completed;
    std::string message;
    int episodes = 0;
    int64_t steps = 0;
    double bestEvalSuccess = -1;
    int bestEpisode = -1;
    double wallSeconds = 0;
    int64_t runId = 0;
};

}  // namespace seeker
