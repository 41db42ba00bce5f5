#pragma once
// A preallocated ring of transitions with uniform, seeded sampling. Time-limit truncation is
// stored as not terminal: the critic bootstraps through it.
#include <cstdint>
#include <vector>

#include "core/rng.h"

namespace seeker {

class ReplayBuffer {
public:
    ReplayBuffer(int capacity, int obsSize, int actSize);

    void add(const float* obs, const float* act, float reward, const float* nextObs, bool terminal);
    int size() const { return size_; }
    int capacity() const { return capacity_; }
    int obsSize() const { return obsSize_; }
    int actSize() const { return actSize_; }
    int64_t added() const { return added_; }

    // Uniform indices in [0, size) with replacement, drawn from rng.
    void sampleIndices(Rng& rng, int batch, std::vector<int>& out) const;
    // Copies the rows of the given indices into contiguous arrays (obs, act, rew, next, notDone).
    void gather(const std::vector<int>& idx, float* obs, float* act, float* rew, float* next, float* notDone) const;

    // Raw storage, for checkpoints.
    std::vector<float>& obs() { return obs_; }
    std::vector<float>& act() { return act_; }
    std::vector<float>& rew() { return rew_; }
    std::vector<float>& next() { return next_; }
    std::vector<float>& notDone() { return notDone_; }
    const std::vector<float>& obs() const { return obs_; }
    const std::vector<float>& rew() const { return rew_; }
    const std::vector<float>& notDone() const { return notDone_; }
    void restore(int size, int head, int64_t added) {
        size_ = size;
        head_ = head;
        added_ = added;
    }
    int head() const { return head_; }

private:
    int capacity_, obsSize_, actSize_;
    int size_ = 0, head_ = 0;
    int64_t added_ = 0;
    std::vector<float> obs_, act_, rew_, next_, notDone_;
};

}  // namespace seeker
