#include "env/vector_environment.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <set>
#include <stdexcept>

namespace seeker {

VectorEnvironment::VectorEnvironment(const std::vector<MissionSource>& sources, ObservationKind obs, ActionKind act, int threads) {
    if (sources.empty()) throw std::invalid_argument("a vector environment needs at least one sub-environment");
    // A mission's world keeps scratch buffers for its queries, so no two threads may fly one:
    // a mission given to several sub-environments is built again for each after the first.
    std::set<const Mission*> taken;
    for (MissionSource s : sources) {
        if (s.fixed && !taken.insert(s.fixed.get()).second) {
            MissionOptions o;
            o.belief = s.fixed->belief() != nullptr;
            s.fixed = Mission::build(s.fixed->scenario(), o);
        }
        envs_.push_back(std::make_unique<AgentEnvironment>(s, obs, act));
        if (envs_.size() > 1 && envs_.back()->observationSize() != envs_.front()->observationSize())
            throw std::invalid_argument("sub-environment " + std::to_string(envs_.size() - 1) + " has an observation of " +
                                        std::to_string(envs_.back()->observationSize()) + " values where sub-environment 0 has " +
                                        std::to_string(envs_.front()->observationSize()) +
                                        " (the paper's observation depends on the map: use seeker-obs/2)");
    }
    const size_t n = envs_.size();
    obsSize_ = envs_.front()->observationSize();
    obs_.assign(n * size_t(obsSize_), 0.0f);
    rewards_.assign(n, 0.0);
    terminated_.assign(n, 0);
    truncated_.assign(n, 0);
    wasReset_.assign(n, 0);
    ended_.assign(n, 0);
    nextSeed_.assign(n, 0);
    errors_.assign(n, {});
    if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::min<int>(threads, int(n));
    cursor_ = std::vector<Cursor>(size_t(threads));
    for (int part = 1; part < threads; ++part) workers_.emplace_back([this, part] { work(part); });
}

VectorEnvironment::~VectorEnvironment() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_.store(true, std::memory_order_release);
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
}

namespace {
// How long a thread spins for the next batch (or for the others to finish) before it sleeps:
// waking a sleeping thread costs tens of microseconds here, as much as a step of a few
// sub-environments, while a caller that steps in a loop comes back within microseconds.
constexpr auto kSpin = std::chrono::microseconds(300);

inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// Spins until ready() or kSpin has passed; true when ready.
template <class F> bool spinUntil(F&& ready) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (int k = 0;; ++k) {
        if (ready()) return true;
        relax();
        if ((k & 63) == 63 && std::chrono::steady_clock::now() > until) return false;
    }
}
}  // namespace

// Thread part's block of sub-environments first (each sub-environment mostly stays on one
// thread, its data in that core's caches), then what is left of the other blocks.
void VectorEnvironment::runPart(int part, const std::function<void(int)>& job) {
    const int n = size(), t = threads();
    for (int k = 0; k < t; ++k) {
        const int p = (part + k) % t, end = (p + 1) * n / t;
        for (int i; (i = cursor_[size_t(p)].next.fetch_add(1, std::memory_order_relaxed)) < end;) job(i);
    }
}

void VectorEnvironment::work(int part) {
    uint64_t seen = 0;
    for (;;) {
        if (!spinUntil([&] { return stop_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen; })) {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
        }
        if (stop_.load(std::memory_order_acquire)) return;
        seen = generation_.load(std::memory_order_acquire);
        const std::function<void(int)>& job = *job_;
        runPart(part, job);
        if (partsLeft_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard<std::mutex> lock(mutex_);
            finished_.notify_one();
        }
    }
}

void VectorEnvironment::runParts(const std::function<void(int)>& job) {
    if (workers_.empty()) {
        for (int i = 0; i < size(); ++i) job(i);
        return;
    }
    job_ = &job;
    for (int p = 0; p < threads(); ++p) cursor_[size_t(p)].next.store(p * size() / threads(), std::memory_order_relaxed);
    partsLeft_.store(int(workers_.size()), std::memory_order_release);
    {
        std::lock_guard<std::mutex> lock(mutex_);  // a worker between its check and its wait sees the new generation
        generation_.fetch_add(1, std::memory_order_acq_rel);
    }
    wake_.notify_all();
    runPart(0, job);  // the calling thread works too
    if (spinUntil([&] { return partsLeft_.load(std::memory_order_acquire) == 0; })) return;
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return partsLeft_.load() == 0; });
}

void VectorEnvironment::copyOut(int i) {
    const std::vector<float>& o = envs_[size_t(i)]->observation();
    std::memcpy(obs_.data() + size_t(i) * size_t(obsSize_), o.data(), sizeof(float) * size_t(obsSize_));
}

void VectorEnvironment::resetOne(int i, uint64_t seed) {
    const size_t k = size_t(i);
    errors_[k] = envs_[k]->reset(seed);
    if (!errors_[k]) {
        ended_[k] = 1;  // tried again at the next step
        return;
    }
    nextSeed_[k] = seed + uint64_t(size());
    rewards_[k] = 0.0;
    terminated_[k] = truncated_[k] = 0;
    ended_[k] = 0;
    copyOut(i);
}

void VectorEnvironment::stepOne(int i) {
    const size_t k = size_t(i);
    if (ended_[k]) {
        wasReset_[k] = 1;
        resetOne(i, nextSeed_[k]);
        return;
    }
    wasReset_[k] = 0;
    const StepResult& r = envs_[k]->step(actions_[2 * k], actions_[2 * k + 1]);
    rewards_[k] = r.reward;
    terminated_[k] = r.terminated;
    truncated_[k] = r.truncated;
    ended_[k] = r.terminated || r.truncated;
    copyOut(i);
}

namespace {
Status firstError(const std::vector<Status>& errors) {
    for (size_t k = 0; k < errors.size(); ++k)
        if (!errors[k]) return errors[k].at("sub-environment " + std::to_string(k));
    return {};
}
}  // namespace

Status VectorEnvironment::reset(const std::vector<uint64_t>& seeds) {
    if (seeds.size() != envs_.size())
        return Status::failure("reset needs one seed per sub-environment (" + std::to_string(envs_.size()) + "), not " + std::to_string(seeds.size()),
                               ErrorKind::BadInput);
    std::fill(wasReset_.begin(), wasReset_.end(), 1);
    const std::function<void(int)> job = [&](int i) { resetOne(i, seeds[size_t(i)]); };
    runParts(job);
    return firstError(errors_);
}

Status VectorEnvironment::step(const double* actions) {
    actions_ = actions;
    const std::function<void(int)> job = [this](int i) { stepOne(i); };
    runParts(job);
    actions_ = nullptr;
    return firstError(errors_);
}

}  // namespace seeker
