#include "agent/trainer.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "agent/checkpoint.h"
#include "core/file_io.h"
#include "agent/torch_setup.h"
#include "scenario/scenario_io.h"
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

const char* trainStatusName(TrainStatus s) {
    switch (s) {
        case TrainStatus::Completed: return "completed";
        case TrainStatus::Cancelled: return "cancelled";
        case TrainStatus::Diverged: return "failed";
        default: return "failed";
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

bool Trainer::saveCheckpoint(std::string& error) {
    if (!writeCheckpoint(*this, checkpointPath_, error)) return false;
    lastGoodEpisode_ = episode_;
    return true;
}

bool Trainer::resume(const std::string& checkpoint, std::string& error) {
    if (!readCheckpointInto(*this, checkpoint, error)) return false;
    if (checkpoint == checkpointPath_) lastGoodEpisode_ = episode_;  // the file being continued is good
    return true;
}

TrainOutcome Trainer::run(const TrainHooks& hooks) {
    TrainOutcome out;
    const auto t0 = clock_type::now();
    std::string err;
    // A checkpoint that cannot be written fails the run before it starts, not after hours.
    if (!checkOutputWritable(checkpointPath_, err)) {
        out.status = TrainStatus::Failed;
        out.message = "cannot write the checkpoint " + checkpointPath_ + ": " + err;
        out.episodes = episode_;
        return out;
    }
    if (store_) {
        int64_t sid = 0;
        Status st = store_->upsertScenario(scenario_.name, scenarioHash(scenario_), scenarioToText(scenario_), sid);
        if (st) st = store_->beginRun("train", sid, int64_t(cfg_.seed), trainConfigToJson(cfg_).dump(), runId_);
        if (st) {
            std::map<std::string, std::string> params;
            const auto cj = trainConfigToJson(cfg_);
            for (auto it = cj.begin(); it != cj.end(); ++it) params[it.key()] = it->is_string() ? it->get<std::string>() : it->dump();
            params["checkpoint"] = checkpointPath_;
            params["observation"] = env_->layout().signature();
            st = store_->setParams(runId_, params);
        }
        if (!st) {
            out.status = TrainStatus::Failed;
            out.message = st.error;
            return out;
        }
        out.runId = runId_;
    }
    std::map<std::string, std::vector<MetricPoint>> pending;
    auto flushMetrics = [&]() -> bool {
        if (!store_) return true;
        for (auto& [k, pts] : pending) {
            if (pts.empty()) continue;
            Status st = store_->appendMetrics(runId_, k, pts);
            if (!st) {
                out.status = TrainStatus::Failed;
                out.message = st.error;
                return false;
            }
            pts.clear();
        }
        return true;
    };
    auto finish = [&](TrainStatus status, const std::string& message) {
        out.status = status;
        if (!message.empty()) out.message = message;
        if (!saveCheckpoint(err)) {
            // The last write failed: the run did not complete, whatever it was doing.
            out.status = TrainStatus::Failed;
            if (out.message.empty()) out.message = err;
            out.message += lastGoodEpisode_ >= 0 ? "; the last good checkpoint, episode " + std::to_string(lastGoodEpisode_) + ", is " +
                                                       checkpointPath_
                                                 : "; no checkpoint was written";
        }
        if (status != TrainStatus::Failed || out.message.find("disk") == std::string::npos) flushMetrics();
        if (store_ && runId_) {
            store_->finishRun(runId_, trainStatusName(out.status), out.message);
            if (out.status == TrainStatus::Completed || out.status == TrainStatus::Cancelled)
                store_->addArtifact(runId_, "checkpoint", checkpointPath_, fileSha256(checkpointPath_));
        }
        out.episodes = episode_;
        out.steps = totalSteps_;
        out.bestEvalSuccess = bestEvalSuccess_;
        out.bestEpisode = bestEpisode_;
        out.wallSeconds = std::chrono::duration<double>(clock_type::now() - t0).count();
        return out;
    };

    const int obsSize = env_->layout().size();
    std::vector<float> obs(static_cast<size_t>(obsSize));
    double evalSuccess = -1, evalEpisodeSuccess = -1;
    double episodeSecondsAvg = 0;
    const int64_t startSteps = totalSteps_;
    const int startEpisode = episode_;
    while (episode_ < cfg_.episodes) {
        const auto e0 = clock_type::now();
        env_->reset(trainSeedBase_ + uint64_t(episode_));
        TrainProgress p;
        p.episodes = cfg_.episodes;
        p.epsilon = epsilonAt(episode_);
        p.targets = int(env_->targetCount());
        p.episodeSeed = trainSeedBase_ + uint64_t(episode_);
        if (hooks.keepTrajectories) p.trajectory.push_back(env_->uav());
        double lossC = 0, lossA = 0;
        int nC = 0, nA = 0;
        while (!env_->done()) {
            if (hooks.cancel && hooks.cancel()) return finish(TrainStatus::Cancelled, "cancelled at episode " + std::to_string(episode_));
            while (hooks.paused && hooks.paused()) {
                if (hooks.cancel && hooks.cancel()) return finish(TrainStatus::Cancelled, "cancelled while paused");
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
            std::memcpy(obs.data(), env_->observation().data(), sizeof(float) * obs.size());
            std::array<float, 2> u;
            const bool explore = totalSteps_ < cfg_.warmupSteps || exploreRng_.uniform() < p.epsilon;
            if (explore) u = randomUnitAction(exploreRng_);
            else u = agent_->act(obs.data());
            const StepResult r = env_->step(actionFromUnit(u[0], u[1], scenario_.uav.maxStep));
            buffer_->add(obs.data(), u.data(), float(r.reward * cfg_.rewardScale), env_->observation().data(), r.terminated);
            ++totalSteps_;
            p.episodeReward += r.reward;
            p.rewardTerms += r.terms;
            if (hooks.keepTrajectories) p.trajectory.push_back(env_->uav()), p.actions.push_back(r.info.applied);
            if (totalSteps_ >= cfg_.warmupSteps && buffer_->size() >= cfg_.batchSize) {
                for (int k = 0; k < cfg_.updatesPerStep; ++k) {
                    const UpdateLosses l = agent_->update(*buffer_, samplerRng_);
                    if (!std::isfinite(l.critic) || std::fabs(l.critic) > cfg_.maxLoss || !std::isfinite(l.actor) ||
                        std::fabs(l.actor) > cfg_.maxLoss) {
                        const char* which = !std::isfinite(l.critic) || std::fabs(l.critic) > cfg_.maxLoss ? "critic" : "actor";
                        const double v = which[0] == 'c' ? l.critic : l.actor;
                        return finish(TrainStatus::Diverged, std::string("training diverged at update ") + std::to_string(agent_->updates()) +
                                                                 ": the " + which + " loss is " + std::to_string(v) +
                                                                 " (lower the learning rates or the reward scale)");
                    }
                    lossC += l.critic;
                    ++nC;
                    if (l.actorUpdated) {
                        lossA += l.actor;
                        ++nA;
                    }
                }
            }
        }
        ++episode_;
        p.episode = episode_;
        p.totalSteps = totalSteps_;
        p.updates = agent_->updates();
        p.steps = env_->t();
        p.visited = env_->visitedCount();
        p.criticLoss = nC ? lossC / nC : 0.0;
        p.actorLoss = nA ? lossA / nA : 0.0;
        if (episode_ % cfg_.evalEvery == 0 || episode_ == cfg_.episodes) {
            const EvalResult ev = evaluatePolicy(cfg_.evalEpisodes, uint64_t(cfg_.evalSeed));
            const auto s = ev.summary();
            evalSuccess = s.successRate.mean;
            evalEpisodeSuccess = s.episodeSuccessRate.mean;
            const double steps = s.steps.mean;
            p.evaluated = true;
            if (evalSuccess > bestEvalSuccess_ || (evalSuccess == bestEvalSuccess_ && steps < bestEvalSteps_)) {
                bestEvalSuccess_ = evalSuccess;
                bestEvalSteps_ = steps;
                bestEpisode_ = episode_;
                bestActor_ = {agent_->actor().flat().clone()};
            }
            pending["eval_success"].push_back({episode_, evalSuccess});
            pending["eval_episode_success"].push_back({episode_, evalEpisodeSuccess});
            pending["eval_steps"].push_back({episode_, steps});
            pending["eval_hits"].push_back({episode_, s.obstacleHits.mean});
        }
        p.evalSuccess = evalSuccess;
        p.evalEpisodeSuccess = evalEpisodeSuccess;
        p.bestEvalSuccess = bestEvalSuccess_;
        const double elapsed = std::chrono::duration<double>(clock_type::now() - t0).count();
        const double epSec = std::chrono::duration<double>(clock_type::now() - e0).count();
        episodeSecondsAvg = episode_ - startEpisode == 1 ? epSec : 0.95 * episodeSecondsAvg + 0.05 * epSec;
        p.elapsedSeconds = elapsed;
        p.stepsPerSecond = elapsed > 0 ? double(totalSteps_ - startSteps) / elapsed : 0.0;
        p.etaSeconds = episodeSecondsAvg * double(cfg_.episodes - episode_);
        if (keptInSeries(episode_)) {
            pending["episode_reward"].push_back({episode_, p.episodeReward});
            pending["episode_steps"].push_back({episode_, double(p.steps)});
            pending["episode_visited"].push_back({episode_, double(p.visited)});
            pending["critic_loss"].push_back({episode_, p.criticLoss});
            pending["actor_loss"].push_back({episode_, p.actorLoss});
            pending["epsilon"].push_back({episode_, p.epsilon});
            pending["steps_per_second"].push_back({episode_, p.stepsPerSecond});
        }
        if (hooks.progress) hooks.progress(p);
        if (episode_ % 10 == 0 && !flushMetrics()) return finish(TrainStatus::Failed, out.message);
        if (episode_ % cfg_.checkpointEvery == 0 && !saveCheckpoint(err)) return finish(TrainStatus::Failed, err);
    }
    return finish(TrainStatus::Completed, "");
}

}  // namespace seeker
