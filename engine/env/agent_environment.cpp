#include "env/agent_environment.h"
#include "scenario/describe.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <limits>

namespace seeker {

std::optional<ObservationKind> observationKindFromName(const std::string& name) {
    for (size_t k = 0; k < kObservationKindNames.size(); ++k)
        if (name == kObservationKindNames[k]) return ObservationKind(k);
    return std::nullopt;
}

std::optional<ActionKind> actionKindFromName(const std::string& name) {
    for (size_t k = 0; k < kActionKindNames.size(); ++k)
        if (name == kActionKindNames[k]) return ActionKind(k);
    return std::nullopt;
}

MissionConfig RandomMissionFamily::configFor(uint64_t episodeSeed) const {
    Rng rng = Rng::derived(episodeSeed, 0x5EEC3E11ull);
    MissionConfig c;
    c.level = levelMin + int(rng.below(uint64_t(levelMax - levelMin + 1)));
    c.targets = targetsMin + int(rng.below(uint64_t(targetsMax - targetsMin + 1)));
    c.worldSize = worldMin + (worldMax - worldMin) * rng.uniform();
    c.seed = 1 + rng.below(kFirstEvaluationMissionSeed - 1);
    return c;
}

std::string RandomMissionFamily::problem() const {
    if (levelMin < 1 || levelMax > 4 || levelMin > levelMax) return "the clutter levels must lie in 1..4, the first not above the last";
    if (targetsMin < 1 || targetsMax > 12 || targetsMin > targetsMax) return "the target counts must lie in 1..12, the first not above the last";
    if (!(worldMin >= 30.0) || !(worldMax <= 400.0) || worldMin > worldMax)
        return "the world sizes must lie in 30..400 units, the first not above the last";
    return {};
}

namespace {
// A random mission for an episode seed: a few tries on derived seeds when the generator finds none.
std::shared_ptr<const Mission> randomMission(const RandomMissionFamily& f, const MissionOptions& o, uint64_t seed, std::string& error) {
    for (uint64_t attempt = 0; attempt < 16; ++attempt) {
        const MissionConfig c = f.configFor(seed + attempt * 0x9E3779B97F4A7C15ull);
        Status why;
        if (auto s = generateMission(c, &why)) return Mission::build(std::move(*s), o);
        error = why.error;
    }
    error = "no random mission could be made for episode seed " + std::to_string(seed) + ": " + error;
    return nullptr;
}
}  // namespace

AgentEnvironment::AgentEnvironment(MissionSource source, ObservationKind obs, ActionKind act)
    : source_(std::move(source)), obsKind_(obs), actKind_(act) {
    std::shared_ptr<const Mission> first = source_.fixed;
    if (!first && source_.random) {
        std::string error;
        first = randomMission(*source_.random, source_.options, 0, error);
        if (!first) throw std::runtime_error(error);
    }
    if (!first) throw std::invalid_argument("an agent environment needs a mission or a random mission family");
    bind(first);
}

void AgentEnvironment::bind(std::shared_ptr<const Mission> m) {
    search_.reset();
    env_ = std::make_unique<Environment>(std::move(m));
    ++missions_;
    // The observation is built from the first reset on (an environment holds no episode before).
    static const std::vector<float> kNone;
    obs_ = &kNone;
    if (obsKind_ != ObservationKind::Paper) search_ = std::make_unique<SearchObservation>(UavKnowledge(*env_), searchVersion());
    if (obsSize_ == 0) obsSize_ = obsKind_ != ObservationKind::Paper ? searchObservationShape(searchVersion()).size : env_->layout().size();
}

int AgentEnvironment::searchVersion() const { return std::max(2, int(obsKind_) + 1); }

ObservationBounds AgentEnvironment::observationBounds() const {
    constexpr float inf = std::numeric_limits<float>::infinity();
    ObservationBounds b;
    if (obsKind_ == ObservationKind::Paper) {
        b.low.assign(size_t(obsSize_), -inf);
        b.high.assign(size_t(obsSize_), inf);
        return b;
    }
    const SearchObservationShape& shape = searchObservationShape(searchVersion());
    b.low = shape.low;
    b.high = shape.high;
    return b;
}

std::array<double, 2> AgentEnvironment::actionLow() const {
    return actKind_ == ActionKind::Unit ? std::array<double, 2>{-1.0, -1.0} : std::array<double, 2>{0.0, -kPi};
}

std::array<double, 2> AgentEnvironment::actionHigh() const {
    return actKind_ == ActionKind::Unit ? std::array<double, 2>{1.0, 1.0} : std::array<double, 2>{scenario().uav.maxStep, 2 * kPi};
}

std::string AgentEnvironment::observationSignature() const {
    return obsKind_ != ObservationKind::Paper ? searchObservationShape(searchVersion()).layout.signature() : env_->layout().signature();
}

Status AgentEnvironment::reset(uint64_t seed) {
    ready_ = false;
    if (source_.random) {
        std::string error;
        auto m = randomMission(*source_.random, source_.options, seed, error);
        if (!m) return Status::failure(error, ErrorKind::BadInput);
        bind(std::move(m));
    }
    // One agent, one UAV (Gymnasium's single-agent API): a team mission is flown by the CLI's and
    // the desktop's team planners.
    if (env_->teamSize() > 1)
        return Status::failure(oneUavRefusal(env_->scenario(), "this environment", "team search: seeker-cli benchmark, evaluate, export"),
                               ErrorKind::BadInput);
    env_->reset(seed);
    buildObservation();
    ready_ = int(obs_->size()) == obsSize_;
    if (!ready_)
        return Status::failure("episode seed " + std::to_string(seed) + "'s mission has an observation of " + std::to_string(obs_->size()) +
                                   " values where the first had " + std::to_string(obsSize_) +
                                   " (the paper's observation grows with the targets: use seeker-obs/2 with random missions of several target "
                                   "counts)",
                               ErrorKind::BadInput);
    ++episodes_;
    trace_ = EpisodeTrace{};
    recorder_.begin(*env_, seed, keepTrace_ ? &trace_ : nullptr);
    return {};
}

void AgentEnvironment::buildObservation() { obs_ = search_ ? &search_->build() : &env_->observation(); }

std::vector<float> AgentEnvironment::combinedBelief() const {
    if (!env_->belief()) return {};
    if (search_ && ready_) return search_->belief();
    return env_->belief()->combined();
}

std::string AgentEnvironment::actionProblem(double a0, double a1) {
    const double v[2] = {a0, a1};
    for (int k = 0; k < 2; ++k) {
        if (std::isnan(v[k])) return "action[" + std::to_string(k) + "] is NaN: an action must be finite";
        if (std::isinf(v[k])) return "action[" + std::to_string(k) + "] is infinite: an action must be finite";
    }
    return {};
}

const StepResult& AgentEnvironment::step(double a0, double a1) {
    const Action a = actKind_ == ActionKind::Unit ? actionFromUnit(a0, a1, scenario().uav.maxStep) : Action{a0, a1};
    last_ = env_->step(a);
    buildObservation();
    recorder_.step(*env_, last_);
    return last_;
}

std::array<double, 2> AgentEnvironment::toActionForm(const Action& a) const {
    // The heading as the planner gave it when it is in [-pi, 2 pi] (so the move is the same to the
    // bit), else brought into [0, 2 pi).
    if (actKind_ == ActionKind::Paper) {
        const double h = a.heading >= -kPi && a.heading <= 2 * kPi ? a.heading : a.heading - 2 * kPi * std::floor(a.heading / (2 * kPi));
        return {a.length, h};
    }
    const double L = scenario().uav.maxStep;
    const double l = L > 0 ? std::clamp(a.length / L, 0.0, 1.0) : 0.0;
    return {l * std::cos(a.heading), l * std::sin(a.heading)};
}

}  // namespace seeker
