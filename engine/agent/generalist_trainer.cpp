#include "agent/generalist_trainer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <thread>
#include <tuple>

#include <nlohmann/json.hpp>

#include "agent/checkpoint.h"
#include "agent/torch_setup.h"
#include "core/file_io.h"
#include "core/hash.h"
#include "eval/evaluate.h"
#include "gen/mission_generator.h"
#include "planners/belief_lookahead.h"
#include "planners/endurance_guard.h"
#include "planners/flight.h"
#include "planners/search_planners.h"
#include "seeker_version.h"
#include "store/store.h"

namespace seeker {

using ojson = nlohmann::ordered_json;
using clock_type = std::chrono::steady_clock;

namespace {

constexpr uint64_t kStreamMissions = 21, kStreamSampler = 22;

// The family of a training or validation mission: the configured one, or for mixed one in two of each.
MissionFamily trainingFamily(GeneralistFamily f, uint64_t pick) {
    if (f == GeneralistFamily::Classic) return MissionFamily::Classic;
    if (f == GeneralistFamily::Field) return MissionFamily::Field;
    return pick % 2 ? MissionFamily::Field : MissionFamily::Classic;
}

// Uniform in the disk of unit actions (as the DDPG trainer's warm-up draws).
std::array<float, 2> randomUnit(Rng& rng) {
    const double l = std::sqrt(rng.uniform()), th = rng.uniform(0.0, 2 * kPi);
    return {float(l * std::cos(th)), float(l * std::sin(th))};
}

}  // namespace

// The collector: its own copy of the actor, a stream of training missions, one episode at a time.
struct GeneralistTrainer::Collector {
    GeneralistTrainer& t;
    SacActor actor;
    Rng rng;
    std::unique_ptr<Environment> env;
    std::unique_ptr<SearchObservation> obs;
    int episodesLeft = 0;
    std::vector<float> cur;
    std::vector<std::pair<int, float>> visible;
    int64_t lastSync = -1;
    std::unique_ptr<Policy> teacher;  // labels every state (and flies when teacherFlies)
    bool teacherFlies = false;
    std::optional<Vec2> lastMove;             // the actor's last move (ActorFlight), none at an episode's start
    std::shared_ptr<const Scenario> mission;  // for the live view: the mission being flown
    uint64_t episodeSeed = 0;
    std::vector<Action> applied;  // this episode's moves as applied

    Collector(GeneralistTrainer& tr, uint64_t stream)
        : t(tr), actor(tr.cfg_.sac.hidden, tr.cfg_.observation), rng(Rng::derived(tr.cfg_.seed, stream)) {}

    int levelCap() const {
        const double p = double(t.steps_.load()) / double(std::max<int64_t>(1, t.cfg_.steps));
        return std::clamp(1 + int(p * 2.0 * t.cfg_.maxLevel), 1, t.cfg_.maxLevel);  // all levels by half-way
    }

    void nextMission() {
        for (int attempt = 0; attempt < 10 && !env; ++attempt) {
            MissionConfig m;
            m.level = 1 + int(rng.below(uint64_t(levelCap())));
            m.seed = rng.below(kFirstEvaluationMissionSeed);  // training seeds only
            m.targets = t.cfg_.minTargets + int(rng.below(uint64_t(t.cfg_.maxTargets - t.cfg_.minTargets + 1)));
            m.worldSize = t.cfg_.worldSize;
            // Drawn only for the mixed family: a classic run draws its missions as round 2's did.
            m.family = trainingFamily(t.cfg_.family, t.cfg_.family == GeneralistFamily::Mixed ? rng.below(2) : 0);
            if (auto s = generateMission(m)) {
                env = std::make_unique<Environment>(*s);
                if (t.liveEpisodes_) mission = std::make_shared<const Scenario>(*s);
            }
        }
        episodesLeft = t.cfg_.episodesPerMission;
    }

    void beginEpisode() {
        if (!env || episodesLeft <= 0) {
            env.reset();
            nextMission();
        }
        --episodesLeft;
        const uint64_t seed = rng.next();
        env->reset(seed);
        episodeSeed = seed;
        applied.clear();
        obs = std::make_unique<SearchObservation>(UavKnowledge(*env), t.cfg_.observation);
        cur = obs->build();
        teacher.reset();
        if (t.demos_) {
            teacher = makeTeacher();
            teacher->beginEpisode(seed);
        }
        teacherFlies = teacher && rng.uniform() < demoShare();
        lastMove.reset();
    }

    // The share of episodes a demonstrator flies now: all during the warm-up, then demoShare
    // falling linearly to demoFinal at demoUntil of the run.
    double demoShare() const {
        const GeneralistConfig& c = t.cfg_;
        if (c.demoShare <= 0) return 0.0;
        const int64_t s = t.steps_.load();
        if (s < c.warmup) return 1.0;
        const double p = double(s) / double(std::max<int64_t>(1, c.steps)) / std::max(1e-9, c.demoUntil);
        return std::max(c.demoFinal, c.demoShare + (c.demoFinal - c.demoShare) * std::min(1.0, p));
    }

    // A planner, or for expert iteration the look-ahead search guided by this collector's actor
    // (refreshed with the learner's weights every 1 000 steps).
    std::unique_ptr<Policy> makeTeacher() {
        if (t.cfg_.teacher != GeneralistTeacher::GuidedLookahead) return makeSearchPlanner(generalistTeacherName(t.cfg_.teacher), *env);
        return std::make_unique<BeliefLookaheadPlanner>(UavKnowledge(*env), BeliefLookaheadPlanner::Config{},
                                                        std::make_unique<GeneralistPolicy>(actor, *env, true, 0, ActorFlight::raw()));
    }

    // The teacher's action for the current state, in unit coordinates.
    std::array<float, 2> label() {
        const Action a = teacher->act(env->observation());
        const double l = std::clamp(a.length / env->scenario().uav.maxStep, 0.0, 0.995);
        return {float(l * std::cos(a.heading)), float(l * std::sin(a.heading))};
    }

    std::array<float, 2> policyAction() {
        if (t.steps_.load() < t.cfg_.warmup) return randomUnit(rng);
        torch::NoGradGuard ng;
        auto in = torch::from_blob(cur.data(), {1, int64_t(cur.size())}).clone();
        auto [mean, logStd] = actor->forward(in);
        torch::Tensor x;
        if (t.cfg_.rlWeight > 0)
            x = torch::tanh(mean + logStd.exp() * torch::randn_like(mean));
        else
            x = torch::clamp(torch::tanh(mean) + 0.1 * torch::randn_like(mean), -1.0, 1.0);
        return {x[0][0].item<float>(), x[0][1].item<float>()};
    }

    void syncActor() {
        std::lock_guard<std::mutex> lock(t.weightsMutex_);
        torch::NoGradGuard ng;
        auto a = actor->parameters(), b = t.agent_->actor()->parameters();
        for (size_t i = 0; i < a.size(); ++i) a[i].copy_(b[i]);
        lastSync = t.steps_.load();
    }

    // The share of the belief's mass in sight of where the step ended (before this step's look).
    double gain(const std::vector<float>& pre, double preMass) {
        const BeliefModel* m = env->mission()->belief();
        if (!m || preMass <= 0) return 0.0;
        m->visibleCells(
            env->uav(), env->detector().radius(), [&](int i) { return pre[size_t(i)] > 0; }, visible);
        double g = 0;
        for (const auto& [c, d] : visible) g += pre[size_t(c)];
        return g / preMass;
    }

    void step() {
        if (!env || env->done()) beginEpisode();
        if (lastSync < 0 || t.steps_.load() - lastSync >= 1000) syncActor();
        const std::array<float, 2> taught = teacher ? label() : std::array<float, 2>{0, 0};
        std::array<float, 2> u = teacherFlies ? taught : policyAction();
        if (!teacherFlies) {  // the actor flies through the shield, as in the product (and, flown, as the product flies it)
            const double L = env->scenario().uav.maxStep;
            const ActorFlight flight = t.cfg_.collectorFlight == CollectorFlight::Flown ? ActorFlight{} : ActorFlight::raw();
            const Action a = shieldAction(env->world(), env->uav(), flyActorOutput(u[0], u[1], L, flight, lastMove), env->scenario().uav.bodyRadius);
            u = {float(a.length / L * std::cos(a.heading)), float(a.length / L * std::sin(a.heading))};
        }
        // Imitation alone reads only the labels: no reward, no transition of the actor's own.
        const bool rl = !t.imitating_;
        double reward = 0;
        const StepResult r = rl ? stepWithReward(u, reward) : env->step(actionFromUnit(u[0], u[1], env->scenario().uav.maxStep));
        const std::vector<float>& next = obs->build();
        {
            std::lock_guard<std::mutex> lock(t.bufferMutex_);
            if (rl) t.buffer_->add(cur.data(), u.data(), float(reward), next.data(), r.terminated);
            if (teacher) t.demos_->add(cur.data(), taught.data(), float(reward), next.data(), r.terminated);
        }
        cur = next;
        if (t.liveEpisodes_) applied.push_back(r.info.applied);
        ++t.steps_;
        if (env->done()) endEpisode();
    }

    // One step, and its SAC reward (GeneralistReward) in reward.
    StepResult stepWithReward(const std::array<float, 2>& u, double& reward) {
        // The belief the observation was built from is the belief before this step.
        const std::vector<float> pre = obs->belief();
        const double preMass = obs->beliefMass();
        // The peak the searchers head for, before the step: the shaping's potential is minus the distance to it.
        const BeliefModel* m = env->mission()->belief();
        const int peak = m && preMass > 0 ? beliefPeak(*m, pre, env->uav(), 0.05) : -1;
        const Vec2 goal = peak >= 0 ? m->center(peak) : env->uav();
        const double before = (goal - env->uav()).norm(), L = env->scenario().uav.maxStep;
        const StepResult r = env->step(actionFromUnit(u[0], u[1], L));
        const GeneralistReward& w = t.cfg_.reward;
        reward = -w.timePenalty + w.visitBonus * double(r.info.newlyVisited.size()) + w.gainWeight * gain(pre, preMass) +
                 (peak >= 0 ? w.approachWeight * (before - (goal - env->uav()).norm()) / L : 0.0) - (r.info.obstacleHit ? w.hitPenalty : 0.0);
        return r;
    }

    // The finished episode's figures (and, for a live view, the episode itself).
    void endEpisode() {
        ++t.episodes_;
        const double found = env->targetCount() ? double(env->visitedCount()) / double(env->targetCount()) : 1.0;
        t.foundShare_.store(0.98 * t.foundShare_.load() + 0.02 * found);
        if (!t.liveEpisodes_ || !mission) return;
        auto e = std::make_shared<GeneralistEpisode>();
        e->mission = mission;
        e->seed = episodeSeed;
        e->actions = applied;
        e->demonstrated = teacherFlies;
        e->visited = int(env->visitedCount());
        e->targets = int(env->targetCount());
        std::lock_guard<std::mutex> lock(t.liveMutex_);
        t.live_ = std::move(e);
    }
};

GeneralistTrainer::GeneralistTrainer(const GeneralistConfig& cfg, std::string out, std::string checkpoint, std::string command)
    : cfg_(cfg),
      out_(std::move(out)),
      checkpoint_(std::move(checkpoint)),
      command_(std::move(command)),
      samplerRng_(Rng::derived(cfg.seed, kStreamSampler)) {
    useSingleThreadedMath();
    torch::manual_seed(cfg.seed);
    agent_ = std::make_unique<SacAgent>(cfg.sac, cfg.observation);
    const int O = searchObservationShape(cfg.observation).size;
    if (cfg.demoShare > 0 && cfg.bcWeight > 0 && cfg.demoBatch > 0) demos_ = std::make_unique<ReplayBuffer>(cfg.buffer, O, 2);
    imitating_ = cfg.rlWeight <= 0 && demos_;
    // The actor's own transitions feed SAC only: imitation alone keeps none (0.9 GB saved).
    if (!imitating_) buffer_ = std::make_unique<ReplayBuffer>(cfg.buffer, O, 2);
    const int D = std::max(1, cfg.demoBatch);
    dObs_ = torch::empty({D, O});
    dAct_ = torch::empty({D, 2});
    dRew_ = torch::empty({D, 1});
    dNext_ = torch::empty({D, O});
    dNotDone_ = torch::empty({D, 1});
    const int B = cfg.batch;
    bObs_ = torch::empty({B, O});
    bAct_ = torch::empty({B, 2});
    bRew_ = torch::empty({B, 1});
    bNext_ = torch::empty({B, O});
    bNotDone_ = torch::empty({B, 1});
}

GeneralistTrainer::~GeneralistTrainer() = default;

GeneralistProgress GeneralistTrainer::validate() {
    GeneralistProgress p;
    SacActor copy(cfg_.sac.hidden, cfg_.observation);
    {
        std::lock_guard<std::mutex> lock(weightsMutex_);
        torch::NoGradGuard ng;
        auto a = copy->parameters(), b = agent_->actor()->parameters();
        for (size_t i = 0; i < a.size(); ++i) a[i].copy_(b[i]);
    }
    std::vector<double> steps;
    double found = 0, hits = 0;
    int n = 0;
    std::array<int, 2> familyMissions{0, 0}, familyFound{0, 0};  // classic, field
    for (int k = 0; k < cfg_.evalMissions; ++k) {
        MissionConfig m;
        m.level = 1 + k % 4;
        m.seed = kFirstValidationMissionSeed + uint64_t(k);
        m.targets = 3;
        m.worldSize = cfg_.worldSize;
        m.family = trainingFamily(cfg_.family, uint64_t(k / 4));
        auto s = generateMission(m);
        if (!s) continue;
        Environment env(*s);
        // Flown as the product flies it: home in time where the mission requires a return.
        const auto policy = withEndurance(std::make_unique<GeneralistPolicy>(copy, env), env);
        const EpisodeOutcome o = runEpisode(env, *policy, uint64_t(k) + 1);
        found += o.success ? 1 : 0;
        const size_t family = m.family == MissionFamily::Field ? 1 : 0;
        ++familyMissions[family];
        familyFound[family] += o.success ? 1 : 0;
        hits += o.obstacleHits;
        steps.push_back(o.stepsToLastVisit);
        ++n;
    }
    std::sort(steps.begin(), steps.end());
    p.evalFoundAll = n ? 100.0 * found / n : 0.0;
    p.evalHits = n ? hits / n : 0.0;
    p.evalMedianSteps = steps.empty() ? 0.0 : steps[steps.size() / 2];
    const auto share = [&](size_t f) { return familyMissions[f] ? 100.0 * familyFound[f] / familyMissions[f] : -1.0; };
    p.evalFoundAllClassic = share(0);
    p.evalFoundAllField = share(1);
    return p;
}

Status GeneralistTrainer::writeFile(const std::string& path, bool full) {
    BlobFileWriter w;
    GeneralistFileHeader h;
    {
        std::lock_guard<std::mutex> lock(weightsMutex_);
        if (full)
            agent_->writeBlobs(w, h.updates, h.adamSteps);
        else
            SacAgent::writeModule(w, "actor", *agent_->actor()), h.updates = agent_->updates();
    }
    h.kind = full ? GeneralistFileKind::Checkpoint : GeneralistFileKind::Policy;
    h.programVersion = SEEKER_VERSION;
    h.command = command_;
    h.steps = steps_.load();
    h.episodes = episodes_.load();
    h.validationFoundAll = bestFoundAll_;
    h.validationMedianSteps = bestSteps_ < 1e299 ? bestSteps_ : 0.0;
    h.config = cfg_;
    return writeFileAtomic(path, w.finish(kGeneralistMagic, generalistHeaderJson(h)));
}

Status GeneralistTrainer::resume() {
    Status st;
    auto f = GeneralistFile::read(checkpoint_, st);
    if (!f) return st.at("the checkpoint " + checkpoint_);
    const GeneralistFileHeader& h = f->header();
    if (h.kind != GeneralistFileKind::Checkpoint)
        return Status::failure(checkpoint_ + " is a policy, not a training checkpoint", ErrorKind::BadInput);
    if (h.config.seed != cfg_.seed || h.config.sac.hidden != cfg_.sac.hidden || h.config.observation != cfg_.observation)
        return Status::failure("the checkpoint was made with seed " + std::to_string(h.config.seed) + ", " + std::to_string(h.config.sac.hidden) +
                                   " hidden units and observation " + std::to_string(h.config.observation) + "; give the same to resume",
                               ErrorKind::BadInput);
    // The missions it learnt from: resuming on another family would mix two trainings unsaid.
    // The teacher may change (expert iteration continues an imitation of the look-ahead planner).
    auto family = [](const GeneralistConfig& c) {
        char buf[240];
        std::snprintf(buf, sizeof buf, "%s missions, targets %d-%d, clutter levels 1-%d, classic worlds of %g, %d episodes per mission",
                      generalistFamilyName(c.family), c.minTargets, c.maxTargets, c.maxLevel, c.worldSize, c.episodesPerMission);
        return std::string(buf);
    };
    if (family(h.config) != family(cfg_))
        return Status::failure("the checkpoint trained on " + family(h.config) + "; this run asks for " + family(cfg_) +
                                   ": give the same missions to resume, or train anew",
                               ErrorKind::BadInput);
    // The best validation so far is a found-all over these missions: another count would not compare.
    if (h.config.evalMissions != cfg_.evalMissions)
        return Status::failure("the checkpoint validated on " + std::to_string(h.config.evalMissions) + " missions; this run asks for " +
                                   std::to_string(cfg_.evalMissions) + ": give the same --validation to resume",
                               ErrorKind::BadInput);
    std::string why;
    if (!agent_->readBlobs(f->blobs(), h.updates, h.adamSteps, why))
        return Status::failure("the checkpoint cannot be read: " + why, ErrorKind::Damaged);
    steps_ = h.steps;
    episodes_ = h.episodes;
    bestFoundAll_ = h.validationFoundAll;
    bestSteps_ = bestFoundAll_ >= 0 ? h.validationMedianSteps : 1e300;
    return {};
}

bool GeneralistTrainer::learnOnce(GeneralistProgress& p) {
    bool cloning = false;
    {
        std::lock_guard<std::mutex> lock(bufferMutex_);
        if (learnSource().size() < std::max(cfg_.warmup, cfg_.batch)) return true;  // not yet: nothing learnt, nothing wrong
        if (!imitating_) {
            buffer_->sampleIndices(samplerRng_, cfg_.batch, idx_);
            buffer_->gather(idx_, bObs_.data_ptr<float>(), bAct_.data_ptr<float>(), bRew_.data_ptr<float>(), bNext_.data_ptr<float>(),
                            bNotDone_.data_ptr<float>());
        }
        cloning = demos_ && cfg_.demoBatch > 0 && demos_->size() >= cfg_.demoBatch;
        if (cloning) {
            demos_->sampleIndices(samplerRng_, cfg_.demoBatch, idx_);
            demos_->gather(idx_, dObs_.data_ptr<float>(), dAct_.data_ptr<float>(), dRew_.data_ptr<float>(), dNext_.data_ptr<float>(),
                           dNotDone_.data_ptr<float>());
        }
    }
    // A critic warm-up: the critics learn SAC's objective, the actor only imitates (before any
    // label is there, as after a resume, it rests) and the temperature rests.
    const bool warming = !imitating_ && updates_.load() < warmupUntil_;
    SacLosses l;
    {
        std::lock_guard<std::mutex> lock(weightsMutex_);
        if (imitating_)
            l.cloning = cloning ? agent_->imitate(dObs_, dAct_) : 0.0, l.alpha = agent_->alpha();
        else if (warming)
            l = agent_->update(bObs_, bAct_, bRew_, bNext_, bNotDone_, cloning ? dObs_ : torch::Tensor(), cloning ? dAct_ : torch::Tensor(),
                               cfg_.bcWeight, 0.0, false);
        else if (cloning)
            l = agent_->update(bObs_, bAct_, bRew_, bNext_, bNotDone_, dObs_, dAct_, cfg_.bcWeight, cfg_.rlWeight);
        else
            l = agent_->update(bObs_, bAct_, bRew_, bNext_, bNotDone_);
    }
    p.cloningLoss = 0.99 * p.cloningLoss + 0.01 * l.cloning;
    ++updates_;
    p.criticLoss = 0.99 * p.criticLoss + 0.01 * l.critic;
    p.actorLoss = 0.99 * p.actorLoss + 0.01 * l.actor;
    p.alpha = l.alpha;
    p.entropy = l.entropy;
    return std::isfinite(l.critic) && std::isfinite(l.actor);
}

void GeneralistTrainer::maybeEvaluate(GeneralistProgress& p, int64_t& nextEval, TrainOutcome& out) {
    p.evaluated = false;
    if (steps_.load() < nextEval) return;
    nextEval += cfg_.evalEvery;
    const GeneralistProgress v = validate();
    p.evaluated = true;
    p.evalFoundAll = v.evalFoundAll;
    p.evalMedianSteps = v.evalMedianSteps;
    p.evalHits = v.evalHits;
    p.evalFoundAllClassic = v.evalFoundAllClassic;
    p.evalFoundAllField = v.evalFoundAllField;
    if (v.evalFoundAll > bestFoundAll_ || (v.evalFoundAll == bestFoundAll_ && v.evalMedianSteps < bestSteps_)) {
        bestFoundAll_ = v.evalFoundAll;
        bestSteps_ = v.evalMedianSteps;
        if (Status st = writeFile(out_, false); !st) out.message = "cannot write " + out_ + ": " + st.error;
    }
    p.bestFoundAll = bestFoundAll_;
    if (Status st = writeFile(checkpoint_, true); !st) out.message = "cannot write the checkpoint " + checkpoint_ + ": " + st.error;
}

size_t GeneralistTrainer::learnableSize() {
    std::lock_guard<std::mutex> lock(bufferMutex_);
    return learnSource().size();
}

void GeneralistTrainer::fillProgress(GeneralistProgress& p, const Collector& c, double elapsed, int64_t startUpdates) {
    p.steps = steps_.load();
    p.updates = updates_.load();
    p.episodes = episodes_.load();
    p.elapsedSeconds = elapsed;
    p.stepsPerSecond = elapsed > 0 ? double(p.steps - startSteps_) / elapsed : 0;
    p.updatesPerSecond = elapsed > 0 ? double(p.updates - startUpdates) / elapsed : 0;
    p.etaSeconds = p.stepsPerSecond > 0 ? double(cfg_.steps - p.steps) / p.stepsPerSecond : 0;
    p.maxLevel = c.levelCap();
    p.trainingFoundShare = 100.0 * foundShare_.load();
    p.demoShare = demos_ ? 100.0 * c.demoShare() : 0.0;
    std::lock_guard<std::mutex> lock(liveMutex_);
    p.live = live_;
}

TrainOutcome GeneralistTrainer::run(const std::function<void(const GeneralistProgress&)>& progress, const std::function<bool()>& cancel) {
    GeneralistHooks hooks;
    hooks.progress = progress;
    hooks.cancel = cancel;
    return run(hooks);
}

Status GeneralistTrainer::checkBeforeRun(const GeneralistHooks& hooks) {
    if (cfg_.rlWeight <= 0 && !demos_)
        return Status::failure("imitation alone (no reinforcement) needs demonstrations: give a demonstration share above 0", ErrorKind::BadInput);
    for (const std::string* f : {&out_, &checkpoint_})
        if (Status st = checkOutputWritable(*f); !st) return st.at(*f);
    // Two trainings writing the same files would overwrite each other's work: the second is refused.
    for (auto [path, what, lock] : {std::tuple{&out_, "the policy ", &outLock_}, std::tuple{&checkpoint_, "the checkpoint ", &checkpointLock_}})
        if (Status st = lockOutputFile(*path, what + *path, *lock); !st) return st;
    liveEpisodes_ = hooks.liveEpisodes;
    return beginRecord(hooks.store);
}

int64_t GeneralistTrainer::owedUpdates(int64_t startUpdates) const {
    return int64_t((steps_.load() - startSteps_ - cfg_.warmup) * cfg_.updatesPerStep) - (updates_.load() - startUpdates);
}

// The collector's thread: steps missions until stopped, resting while the run is paused or the
// learner owes more than 2 000 updates (the buffer should hold what the current policy does).
void GeneralistTrainer::collectBeside(Collector& collector, const std::atomic<bool>& stop, const std::atomic<bool>& holding, int64_t startUpdates) {
    useSingleThreadedMath();
    while (!stop.load()) {
        if (holding.load() || owedUpdates(startUpdates) > 2000)
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        else
            collector.step();
    }
}

TrainOutcome GeneralistTrainer::run(const GeneralistHooks& hooks) {
    TrainOutcome out;
    if (Status st = checkBeforeRun(hooks); !st) {
        out.status = TrainStatus::Failed;
        out.message = st.error;
        return out;
    }
    const auto cancelled = [&] { return hooks.cancel && hooks.cancel(); };
    const auto t0 = clock_type::now();
    startSteps_ = steps_.load();
    updates_ = agent_->updates();
    const int64_t startUpdates = updates_.load();
    warmupUntil_ = startUpdates + cfg_.criticWarmup;
    std::atomic<bool> stop{false}, holding{false};
    Collector collector(*this, kStreamMissions + uint64_t(startSteps_) * 7919);
    // With two threads the learner's thread steps missions of its own whenever no update is owed
    // (the teacher's labels, not the updates, are what a step costs): both cores collect.
    std::optional<Collector> second;
    if (cfg_.threads >= 2) second.emplace(*this, kStreamMissions + 1 + uint64_t(startSteps_) * 7919);
    std::thread worker;
    if (cfg_.threads >= 2) worker = std::thread([&] { collectBeside(collector, stop, holding, startUpdates); });
    GeneralistProgress p;
    p.totalSteps = cfg_.steps;
    const int64_t every = std::max<int64_t>(1, hooks.reportEvery);
    int64_t nextEval = (steps_.load() / cfg_.evalEvery + 1) * cfg_.evalEvery, nextReport = steps_.load() + every;
    bool diverged = false;
    double pausedSeconds = 0;   // not counted in the elapsed time, the speed or the hour limit
    double lastCheckpoint = 0;  // the elapsed time of the last checkpoint written
    while (steps_.load() < cfg_.steps && !diverged) {
        if (cancelled()) break;
        if (hooks.paused && hooks.paused()) {
            holding = true;
            const auto h0 = clock_type::now();
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            pausedSeconds += std::chrono::duration<double>(clock_type::now() - h0).count();
            continue;
        }
        holding = false;
        const double elapsed = std::chrono::duration<double>(clock_type::now() - t0).count() - pausedSeconds;
        if (elapsed > cfg_.maxHours * 3600.0) break;
        const int64_t owed = owedUpdates(startUpdates);
        if (cfg_.threads < 2 && owed <= 0)
            collector.step();
        else if (owed > 0 && learnableSize() >= size_t(cfg_.batch))
            diverged = !learnOnce(p);
        else if (second && owed <= 0)
            second->step();
        else
            std::this_thread::sleep_for(std::chrono::microseconds(100));
        maybeEvaluate(p, nextEval, out);
        if (p.evaluated) lastCheckpoint = elapsed;
        // Validations are 20 000 steps apart (minutes to an hour): the checkpoint on a timer too.
        if (elapsed - lastCheckpoint >= hooks.checkpointSeconds) {
            lastCheckpoint = elapsed;
            if (Status st = writeFile(checkpoint_, true); !st) out.message = "cannot write the checkpoint " + checkpoint_ + ": " + st.error;
        }
        if (steps_.load() >= nextReport || p.evaluated) {
            nextReport = steps_.load() + every;
            fillProgress(p, collector, elapsed, startUpdates);
            recordProgress(p);
            if (hooks.progress) hooks.progress(p);
        }
    }
    stop = true;
    if (worker.joinable()) worker.join();
    out.wallSeconds = std::chrono::duration<double>(clock_type::now() - t0).count();
    finishRun(out, p, collector, out.wallSeconds - pausedSeconds, startUpdates, diverged, cancelled());
    if (hooks.progress) hooks.progress(p);  // the closing validation's figures
    endRecord(out);
    return out;
}

void GeneralistTrainer::finishRun(TrainOutcome& out, GeneralistProgress& p, const Collector& c, double activeSeconds, int64_t startUpdates,
                                  bool diverged, bool cancelled) {
    out.steps = steps_.load();
    out.episodes = int(episodes_.load());
    // A last validation, then the checkpoint: the run resumes from here.
    int64_t now = 0;
    maybeEvaluate(p, now, out);
    fillProgress(p, c, activeSeconds, startUpdates);
    recordProgress(p);
    out.bestEvalSuccess = bestFoundAll_;
    if (diverged)
        out.status = TrainStatus::Diverged, out.message = "training diverged (a loss is not finite); lower the learning rates";
    else if (cancelled)
        out.status = TrainStatus::Cancelled;
    if (!out.message.empty() && out.status == TrainStatus::Completed) out.status = TrainStatus::Failed;
}

Status GeneralistTrainer::beginRecord(Store* store) {
    store_ = store;
    if (!store_) return {};
    Status s = store_->beginRun(RunKind::TrainGeneralist, 0, int64_t(cfg_.seed), generalistConfigJson(cfg_).dump(), runId_);
    if (s)
        s = store_->setParams(runId_, {{"policy", out_},
                                       {"checkpoint", checkpoint_},
                                       {"observation", searchObservationShape(cfg_.observation).layout.signature()},
                                       {"command", command_},
                                       {"steps", std::to_string(cfg_.steps)},
                                       {"resumed_at_step", std::to_string(steps_.load())}});
    return s.at("cannot record the run");
}

void GeneralistTrainer::recordProgress(const GeneralistProgress& p) {
    if (!store_ || !runId_) return;
    auto put = [&](Series key, double v) {
        if (std::isfinite(v)) pending_[key].push_back({p.episodes, v});  // by episode
    };
    put(Series::TrainingFoundShare, p.trainingFoundShare);
    put(Series::DemoShare, p.demoShare);
    put(Series::ImitationLoss, p.cloningLoss);
    put(Series::StepsPerSecond, p.stepsPerSecond);
    if (p.evaluated) {
        put(Series::EvalFoundAll, p.evalFoundAll);
        put(Series::EvalMedianSteps, p.evalMedianSteps);
        put(Series::EvalHits, p.evalHits);
        if (p.evalFoundAllClassic >= 0) put(Series::EvalFoundAllClassic, p.evalFoundAllClassic);
        if (p.evalFoundAllField >= 0) put(Series::EvalFoundAllField, p.evalFoundAllField);
    }
    // A kill loses at most 20 reports' points; a failed write is told at the run's end (endRecord).
    if (++reportsSinceFlush_ >= 20 || p.evaluated) flushRecord();
}

Status GeneralistTrainer::flushRecord() {
    reportsSinceFlush_ = 0;
    if (!store_ || !runId_) return {};
    for (auto& [key, pts] : pending_) {
        if (pts.empty()) continue;
        if (Status s = store_->appendMetrics(runId_, key, pts); !s) return s;
        pts.clear();
    }
    return {};
}

void GeneralistTrainer::endRecord(TrainOutcome& out) {
    if (!store_ || !runId_) return;
    if (Status st = flushRecord(); !st) {
        out.status = TrainStatus::Failed;  // the record would not tell the whole run
        out.message += (out.message.empty() ? "" : "; ") + std::string("the run's series could not be recorded: ") + st.error;
    }
    std::error_code ec;
    for (const auto& [kind, path] : {std::pair<std::string, std::string>{"policy", out_}, {"checkpoint", checkpoint_}})
        if (std::filesystem::is_regular_file(path, ec)) store_->addArtifact(runId_, kind, path, fileSha256(path));
    store_->finishRun(runId_, trainRunStatus(out.status), out.message);
    out.runId = runId_;
}

}  // namespace seeker
