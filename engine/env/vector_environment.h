#pragma once
// N agent environments stepped together across threads, their results in batched buffers
// (observations N x D row-major, rewards, terminations, truncations), with Gymnasium's next-step
// autoreset: a sub-environment whose episode ended at one step is reset at the next instead of
// stepped (its action ignored, reward 0, both flags false). Sub-environment i's episodes use
// the seeds s_i, s_i + N, s_i + 2N, ... from the seeds given to reset, so a run is the same
// whatever the number of threads.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "env/agent_environment.h"

namespace seeker {

class VectorEnvironment {
public:
    // One source per sub-environment (a mission given to several is built again for each: a
    // mission is not for two threads at once); threads 0: one per core, at most one per sub-environment.
    // The calling thread works too, so threads - 1 are started.
    VectorEnvironment(const std::vector<MissionSource>& sources, ObservationKind obs, ActionKind act, int threads = 0);
    ~VectorEnvironment();
    VectorEnvironment(const VectorEnvironment&) = delete;
    VectorEnvironment& operator=(const VectorEnvironment&) = delete;

    int size() const { return int(envs_.size()); }
    int threads() const { return int(workers_.size()) + 1; }
    int observationSize() const { return obsSize_; }
    AgentEnvironment& at(int i) { return *envs_[size_t(i)]; }
    const AgentEnvironment& at(int i) const { return *envs_[size_t(i)]; }

    // Every sub-environment to a new episode, i with seeds[i]. The first failure, naming its
    // sub-environment.
    Status reset(const std::vector<uint64_t>& seeds);
    // actions: N x 2 row-major in the sub-environments' action form, every value finite
    // (actionProblem). The first failure when a new mission could not be made.
    Status step(const double* actions);

    const std::vector<float>& observations() const { return obs_; }
    const std::vector<double>& rewards() const { return rewards_; }
    const std::vector<uint8_t>& terminations() const { return terminated_; }
    const std::vector<uint8_t>& truncations() const { return truncated_; }
    // Which sub-environments were reset (not stepped) by the last step.
    const std::vector<uint8_t>& wasReset() const { return wasReset_; }

private:
    void work(int part);  // a worker: its part of every batch
    void runPart(int part, const std::function<void(int)>& job);
    void runParts(const std::function<void(int)>& job);  // job(i) for every i, across the threads
    void stepOne(int i);
    void resetOne(int i, uint64_t seed);
    void copyOut(int i);

    std::vector<std::unique_ptr<AgentEnvironment>> envs_;
    int obsSize_ = 0;
    std::vector<float> obs_;
    std::vector<double> rewards_;
    std::vector<uint8_t> terminated_, truncated_, wasReset_, ended_;
    std::vector<uint64_t> nextSeed_;
    std::vector<Status> errors_;
    const double* actions_ = nullptr;

    // The pool: a generation counter starts the workers on job_, a count of the parts left ends
    // the batch, each thread steps its own block and then helps with the others'; each side spins briefly before it sleeps on its condition variable.
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, finished_;
    const std::function<void(int)>* job_ = nullptr;
    std::atomic<uint64_t> generation_{0};
    std::atomic<int> partsLeft_{0};
    struct alignas(64) Cursor {  // the next sub-environment to take of one thread's block
        std::atomic<int> next{0};
    };
    std::vector<Cursor> cursor_;
    std::atomic<bool> stop_{false};
};

}  // namespace seeker
