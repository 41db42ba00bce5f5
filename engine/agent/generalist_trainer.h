#pragma once
// The generalist's trainer: one SAC policy on the search observation, trained on a stream of
// random missions (training seeds only), validated on held-out ones (docs/agent.md); its files
// and the policy that flies them are agent/generalist_file.h's.
// Training overlaps environment stepping and learning: a collector thread fills the replay
// buffer with a copy of the actor, refreshed every 1000 steps, while the learner updates.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "agent/generalist_config.h"
#include "agent/generalist_file.h"
#include "agent/replay_buffer.h"
#include "agent/sac.h"
#include "agent/train_types.h"
#include "core/file_io.h"
#include "env/rollout.h"
#include "env/search_observation.h"
#include "store/store.h"

namespace seeker {

class GeneralistTrainer {
public:
    // out: the best validated policy; checkpoint: everything to resume (the replay buffer aside).
    GeneralistTrainer(const GeneralistConfig& cfg, std::string out, std::string checkpoint, std::string command = {});
    ~GeneralistTrainer();
    Status resume();
    TrainOutcome run(const std::function<void(const GeneralistProgress&)>& progress = {}, const std::function<bool()>& cancel = {});
    TrainOutcome run(const GeneralistHooks& hooks);
    // The actor on the validation missions: found-all %, median steps, hits per episode.
    GeneralistProgress validate();

private:
    struct Collector;
    bool learnOnce(GeneralistProgress& p);
    // What the learner samples: the demonstrations when imitating, else the actor's transitions.
    ReplayBuffer& learnSource() { return imitating_ ? *demos_ : *buffer_; }
    size_t learnableSize();
    void fillProgress(GeneralistProgress& p, const Collector& c, double elapsed, int64_t startUpdates);
    Status writeFile(const std::string& path, bool full);
    void maybeEvaluate(GeneralistProgress& p, int64_t& nextEval, TrainOutcome& out);
    // run()'s phases: what must hold before it starts (writable files, demonstrations where
    // imitation alone learns, the run recorded), the updates owed to the steps taken since it
    // started, and its end (a last validation, the checkpoint, the status recorded).
    Status checkBeforeRun(const GeneralistHooks& hooks);
    int64_t owedUpdates(int64_t startUpdates) const;
    void collectBeside(Collector& collector, const std::atomic<bool>& stop, const std::atomic<bool>& holding, int64_t startUpdates);
    void finishRun(TrainOutcome& out, GeneralistProgress& p, const Collector& c, double activeSeconds, int64_t startUpdates, bool diverged,
                   bool cancelled);
    // The run in the database (GeneralistHooks::store): begun, its series as they come, ended.
    Status beginRecord(Store* store);
    void recordProgress(const GeneralistProgress& p);
    Status flushRecord();
    void endRecord(TrainOutcome& out);

    GeneralistConfig cfg_;
    std::string out_, checkpoint_, command_;
    FileLock outLock_, checkpointLock_;  // on out_ and checkpoint_ while a run writes them
    std::unique_ptr<SacAgent> agent_;
    std::unique_ptr<ReplayBuffer> buffer_, demos_;  // buffer_: SAC's (none when imitating); demos_: the labelled states
    bool imitating_ = false;                        // rlWeight 0: the actor fitted to the labels alone
    bool liveEpisodes_ = false;
    std::mutex liveMutex_;
    std::shared_ptr<const GeneralistEpisode> live_;  // the collector's last finished episode (liveEpisodes_)
    std::atomic<double> foundShare_{0.0};            // moving average of the collector's found share
    Store* store_ = nullptr;
    int64_t runId_ = 0;
    int reportsSinceFlush_ = 0;
    std::map<Series, std::vector<MetricPoint>> pending_;  // series key -> points by episode, not yet stored
    std::mutex bufferMutex_, weightsMutex_;
    std::atomic<int64_t> steps_{0}, episodes_{0}, updates_{0};  // updates_: the learner's, readable by the collector
    int64_t startSteps_ = 0;
    int64_t warmupUntil_ = 0;  // updates: until then the critics learn and the actor only imitates
    Rng samplerRng_;
    double bestFoundAll_ = -1, bestSteps_ = 1e300;
    std::vector<int> idx_;
    torch::Tensor bObs_, bAct_, bRew_, bNext_, bNotDone_;
    torch::Tensor dObs_, dAct_, dRew_, dNext_, dNotDone_;
};

}  // namespace seeker
