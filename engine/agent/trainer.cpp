#include "agent/trainer.h"
#include "scenario/describe.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "agent/checkpoint.h"
#include "core/file_io.h"
#include "agent/torch_setup.h"
#include "scenario_io/scenario_io.h"
#include "store/store.h"

namespace seeker {

namespace {
using clock_type = std::chrono::steady_clock;
constexpr uint64_t kStreamSampler = 11, kStreamExplore = 12, kStreamEpisodes = 13;

Scenario withReward(Scenario s, RewardChoice r) {
    if (r == RewardChoice::Paper) s.reward.variant = RewardVariant::Paper;
    if (r == RewardChoice::Shaped) s.reward.variant = RewardVariant::Shaped;
    return s;
}

// A uniform random action of the model (l uniform in [0, L], theta uniform), as a raw u.
std::array<float, 2> randomUnitAction(Rng& rng) {
    const double l = rng.uniform(), th = rng.uniform(0.0, 2 * kPi);
    return {float(l * std::cos(th)), float(l * std::sin(th))};
}
}  // namespace

RunStatus trainRunStatus(TrainStatus s) {
    switch (s) {
        case TrainStatus::Completed: return RunStatus::Completed;
        case TrainStatus::Cancelled: return RunStatus::Cancelled;
        default: return RunStatus::Failed;  // diverged or failed
    }
}

Action ActorPolicy::act(const std::vector<float>& obs) {
    torch::NoGradGuard ng;
    std::memcpy(in_.data_ptr<float>(), obs.data(), sizeof(float) * obs.size());
    const float* u = actor_.forward(in_, cache_).data_ptr<float>();
    return actionFromUnit(u[0], u[1], maxStep_);
}

Trainer::Trainer(const Scenario& scenario, const TrainConfig& cfg, std::string checkpointPath, Store* store)
    : scenario_(withReward(scenario, cfg.reward)),
      cfg_(cfg),
      checkpointPath_(std::move(checkpointPath)),
      store_(store),
      samplerRng_(Rng::derived(cfg.seed, kStreamSampler)),
      exploreRng_(Rng::derived(cfg.seed, kStreamExplore)) {
    useSingleThreadedMath();
    // One mission (world, route grid, belief model) for both: the episodes differ, the map does not.
    auto mission = Mission::build(scenario_);
    env_ = std::make_unique<Environment>(mission);
    evalEnv_ = std::make_unique<Environment>(mission);
    uint64_t sm = cfg.seed ^ (kStreamEpisodes * 0x9E3779B97F4A7C15ull);
    trainSeedBase_ = splitmix64(sm) >> 1;
    torch::manual_seed(cfg.seed);
    agent_ = std::make_unique<DdpgAgent>(env_->layout().size(), cfg_);
    buffer_ = std::make_unique<ReplayBuffer>(cfg.bufferSize, env_->layout().size(), DdpgAgent::kActionSize);
}

Trainer::~Trainer() = default;

// What the database keeps of a run's per-episode series: every episode up to 100 000, then every
// 10th up to 1 000 000, then every 100th: at most 280 000 points a series for the 10 million
// episodes a run may have.
bool keptInSeries(int episode) { return episode <= 100000 || (episode <= 1000000 ? episode % 10 == 0 : episode % 100 == 0); }

double Trainer::epsilonAt(int episode) const {
    const double n = std::max(1.0, cfg_.epsilonDecayFraction * cfg_.episodes);
    const double decay = std::pow(std::max(cfg_.epsilonMin, 1e-12) / std::max(cfg_.epsilonStart, 1e-12), 1.0 / n);
    return std::max(cfg_.epsilonMin, cfg_.epsilonStart * std::pow(decay, double(episode)));
}

EvalResult Trainer::evaluatePolicy(int episodes, uint64_t seed) {
    ActorPolicy p(agent_->actor(), scenario_.uav.maxStep);
    EvalConfig ec;
    ec.episodes = episodes;
    ec.seed = seed;
    return evaluate(*evalEnv_, p, ec);
}

Status Trainer::saveCheckpoint() {
    if (Status st = writeCheckpoint(*this, checkpointPath_); !st) return st;
    lastGoodEpisode_ = episode_;
    return {};
}

Status Trainer::resume(const std::string& checkpoint) {
    if (Status st = readCheckpointInto(*this, checkpoint); !st) return st;
    if (checkpoint == checkpointPath_) lastGoodEpisode_ = episode_;  // the file being continued is good
    return {};
}

// One run's bookkeeping: the outcome so far, the metrics waiting for the database, the timing.
struct Trainer::RunState {
    TrainOutcome out;
    clock_type::time_point t0 = clock_type::now();
    std::map<Series, std::vector<MetricPoint>> pending;
    double evalSuccess = -1, evalEpisodeSuccess = -1, episodeSecondsAvg = 0;
    int64_t startSteps = 0;
    int startEpisode = 0;
    std::vector<float> obs;
};

// run() is a short dispatcher of named phases (as MuJoCo's mj_step): begin, then per episode
// fly-and-learn, evaluate, record; finish on completion, cancellation, divergence or failure.
TrainOutcome Trainer::run(const TrainHooks& hooks) {
    RunState st;
    if (!beginRun(st)) return st.out;
    while (episode_ < cfg_.episodes) {
        const auto e0 = clock_type::now();
        TrainProgress p;
        if (auto stop = trainEpisode(hooks, st, p)) return finishRun(st, stop->first, stop->second);
        evaluateAfterEpisode(st, p);
        recordEpisode(st, p, e0);
        if (hooks.progress) hooks.progress(p);
        if (episode_ % 10 == 0 && !flushMetrics(st)) return finishRun(st, TrainStatus::Failed, st.out.message);
        if (episode_ % cfg_.checkpointEvery == 0)
            if (Status saved = saveCheckpoint(); !saved) return finishRun(st, TrainStatus::Failed, saved.error);
    }
    return finishRun(st, TrainStatus::Completed, "");
}

bool Trainer::beginRun(RunState& st) {
    st.out.episodes = episode_;
    st.startSteps = totalSteps_;
    st.startEpisode = episode_;
    st.obs.resize(size_t(env_->layout().size()));
    // A policy for one map flies one UAV: a team mission would train UAV 1 with the rest standing still.
    if (scenario_.teamSize() > 1) {
        st.out.status = TrainStatus::Failed;
        st.out.message = oneUavRefusal(scenario_, "a policy for one map", "a team flies the generalist, each UAV on its own observation");
        return false;
    }
    // A checkpoint that cannot be written fails the run before it starts, not after hours.
    if (Status w = checkOutputWritable(checkpointPath_); !w) {
        st.out.status = TrainStatus::Failed;
        st.out.message = "cannot write the checkpoint " + checkpointPath_ + ": " + w.error;
        return false;
    }
    // Two trainings writing the same checkpoint would overwrite each other's work: the second is refused.
    if (Status l = lockOutputFile(checkpointPath_, "the checkpoint " + checkpointPath_, lock_); !l) {
        st.out.status = TrainStatus::Failed;
        st.out.message = l.error;
        return false;
    }
    if (!store_) return true;
    int64_t sid = 0;
    Status s = store_->upsertScenario(scenario_.name, scenarioHash(scenario_), scenarioToText(scenario_), sid);
    if (s) s = store_->beginRun(RunKind::Train, sid, int64_t(cfg_.seed), trainConfigToJson(cfg_).dump(), runId_);
    if (s) {
        std::map<std::string, std::string> params;
        const auto cj = trainConfigToJson(cfg_);
        for (auto it = cj.begin(); it != cj.end(); ++it) params[it.key()] = it->is_string() ? it->get<std::string>() : it->dump();
        params["checkpoint"] = checkpointPath_;
        params["observation"] = env_->layout().signature();
        s = store_->setParams(runId_, params);
    }
    if (!s) {
        st.out.status = TrainStatus::Failed;
        st.out.message = s.error;
        return false;
    }
    st.out.runId = runId_;
    return true;
}

std::optional<std::pair<TrainStatus, std::string>> Trainer::trainEpisode(const TrainHooks& hooks, RunState& st, TrainProgress& p) {
    p.episodeSeed = trainSeedBase_ + uint64_t(episode_);
    env_->reset(p.episodeSeed);
    p.episodes = cfg_.episodes;
    p.epsilon = epsilonAt(episode_);
    p.targets = int(env_->targetCount());
    if (hooks.keepTrajectories) p.trajectory.push_back(env_->uav());
    Losses losses;
    std::vector<float>& obs = st.obs;
    while (!env_->done()) {
        if (hooks.cancel && hooks.cancel()) return std::pair{TrainStatus::Cancelled, "cancelled at episode " + std::to_string(episode_)};
        while (hooks.paused && hooks.paused()) {
            if (hooks.cancel && hooks.cancel()) return std::pair{TrainStatus::Cancelled, std::string("cancelled while paused")};
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        std::memcpy(obs.data(), env_->observation().data(), sizeof(float) * obs.size());
        std::array<float, 2> u;
        const bool explore = totalSteps_ < cfg_.warmupSteps || exploreRng_.uniform() < p.epsilon;
        if (explore)
            u = randomUnitAction(exploreRng_);
        else
            u = agent_->act(obs.data());
        const StepResult r = env_->step(actionFromUnit(u[0], u[1], scenario_.uav.maxStep));
        buffer_->add(obs.data(), u.data(), float(r.reward * cfg_.rewardScale), env_->observation().data(), r.terminated);
        ++totalSteps_;
        p.episodeReward += r.reward;
        p.rewardTerms += r.terms;
        if (hooks.keepTrajectories) p.trajectory.push_back(env_->uav()), p.actions.push_back(r.info.applied);
        if (auto diverged = learn(losses)) return std::pair{TrainStatus::Diverged, *diverged};
    }
    ++episode_;
    p.episode = episode_;
    p.totalSteps = totalSteps_;
    p.updates = agent_->updates();
    p.steps = env_->t();
    p.visited = env_->visitedCount();
    p.criticLoss = losses.nCritic ? losses.critic / losses.nCritic : 0.0;
    p.actorLoss = losses.nActor ? losses.actor / losses.nActor : 0.0;
    return std::nullopt;
}

std::optional<std::string> Trainer::learn(Losses& losses) {
    if (totalSteps_ < cfg_.warmupSteps || buffer_->size() < cfg_.batchSize) return std::nullopt;
    for (int k = 0; k < cfg_.updatesPerStep; ++k) {
        const UpdateLosses l = agent_->update(*buffer_, samplerRng_);
        const bool criticBad = !std::isfinite(l.critic) || std::fabs(l.critic) > cfg_.maxLoss;
        if (criticBad || !std::isfinite(l.actor) || std::fabs(l.actor) > cfg_.maxLoss)
            return std::string("training diverged at update ") + std::to_string(agent_->updates()) + ": the " + (criticBad ? "critic" : "actor") +
                   " loss is " + std::to_string(criticBad ? l.critic : l.actor) + " (lower the learning rates or the reward scale)";
        losses.critic += l.critic;
        ++losses.nCritic;
        if (l.actorUpdated) {
            losses.actor += l.actor;
            ++losses.nActor;
        }
    }
    return std::nullopt;
}

void Trainer::evaluateAfterEpisode(RunState& st, TrainProgress& p) {
    if (episode_ % cfg_.evalEvery == 0 || episode_ == cfg_.episodes) {
        const EvalResult ev = evaluatePolicy(cfg_.evalEpisodes, uint64_t(cfg_.evalSeed));
        const auto s = ev.summary();
        st.evalSuccess = s.successRate.mean;
        st.evalEpisodeSuccess = s.episodeSuccessRate.mean;
        const double steps = s.steps.mean;
        p.evaluated = true;
        if (st.evalSuccess > bestEvalSuccess_ || (st.evalSuccess == bestEvalSuccess_ && steps < bestEvalSteps_)) {
            bestEvalSuccess_ = st.evalSuccess;
            bestEvalSteps_ = steps;
            bestEpisode_ = episode_;
            bestActor_ = {agent_->actor().flat().clone()};
        }
        st.pending[Series::EvalSuccess].push_back({episode_, st.evalSuccess});
        st.pending[Series::EvalEpisodeSuccess].push_back({episode_, st.evalEpisodeSuccess});
        st.pending[Series::EvalSteps].push_back({episode_, steps});
        st.pending[Series::EvalHits].push_back({episode_, s.obstacleHits.mean});
    }
    p.evalSuccess = st.evalSuccess;
    p.evalEpisodeSuccess = st.evalEpisodeSuccess;
    p.bestEvalSuccess = bestEvalSuccess_;
}

void Trainer::recordEpisode(RunState& st, TrainProgress& p, std::chrono::steady_clock::time_point episodeStart) {
    const double elapsed = std::chrono::duration<double>(clock_type::now() - st.t0).count();
    const double epSec = std::chrono::duration<double>(clock_type::now() - episodeStart).count();
    st.episodeSecondsAvg = episode_ - st.startEpisode == 1 ? epSec : 0.95 * st.episodeSecondsAvg + 0.05 * epSec;
    p.elapsedSeconds = elapsed;
    p.stepsPerSecond = elapsed > 0 ? double(totalSteps_ - st.startSteps) / elapsed : 0.0;
    p.etaSeconds = st.episodeSecondsAvg * double(cfg_.episodes - episode_);
    if (!keptInSeries(episode_)) return;
    st.pending[Series::EpisodeReward].push_back({episode_, p.episodeReward});
    st.pending[Series::EpisodeSteps].push_back({episode_, double(p.steps)});
    st.pending[Series::EpisodeVisited].push_back({episode_, double(p.visited)});
    st.pending[Series::CriticLoss].push_back({episode_, p.criticLoss});
    st.pending[Series::ActorLoss].push_back({episode_, p.actorLoss});
    st.pending[Series::Epsilon].push_back({episode_, p.epsilon});
    st.pending[Series::StepsPerSecond].push_back({episode_, p.stepsPerSecond});
}

bool Trainer::flushMetrics(RunState& st) {
    if (!store_) return true;
    for (auto& [k, pts] : st.pending) {
        if (pts.empty()) continue;
        Status s = store_->appendMetrics(runId_, k, pts);
        if (!s) {
            st.out.status = TrainStatus::Failed;
            st.out.message = s.error;
            return false;
        }
        pts.clear();
    }
    return true;
}

TrainOutcome Trainer::finishRun(RunState& st, TrainStatus status, const std::string& message) {
    TrainOutcome& out = st.out;
    out.status = status;
    if (!message.empty()) out.message = message;
    if (Status saved = saveCheckpoint(); !saved) {
        // The last write failed: the run did not complete, whatever it was doing.
        out.status = TrainStatus::Failed;
        if (out.message.empty()) out.message = saved.error;
        out.message += lastGoodEpisode_ >= 0 ? "; the last good checkpoint, episode " + std::to_string(lastGoodEpisode_) + ", is " + checkpointPath_
                                             : "; no checkpoint was written";
    }
    if (status != TrainStatus::Failed || out.message.find("disk") == std::string::npos) flushMetrics(st);
    if (store_ && runId_) {
        store_->finishRun(runId_, trainRunStatus(out.status), out.message);
        if (out.status == TrainStatus::Completed || out.status == TrainStatus::Cancelled)
            store_->addArtifact(runId_, "checkpoint", checkpointPath_, fileSha256(checkpointPath_));
    }
    out.episodes = episode_;
    out.steps = totalSteps_;
    out.bestEvalSuccess = bestEvalSuccess_;
    out.bestEpisode = bestEpisode_;
    out.wallSeconds = std::chrono::duration<double>(clock_type::now() - st.t0).count();
    return out;
}

}  // namespace seeker
