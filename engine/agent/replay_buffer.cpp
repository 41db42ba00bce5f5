#include "agent/replay_buffer.h"

#include <cstring>

namespace seeker {

ReplayBuffer::ReplayBuffer(int capacity, int obsSize, int actSize)
    : capacity_(capacity),
      obsSize_(obsSize),
      actSize_(actSize),
      obs_(size_t(capacity) * size_t(obsSize)),
      act_(size_t(capacity) * size_t(actSize)),
      rew_(size_t(capacity)),
      next_(size_t(capacity) * size_t(obsSize)),
      notDone_(size_t(capacity)) {}

void ReplayBuffer::add(const float* obs, const float* act, float reward, const float* nextObs, bool terminal) {
    const size_t i = size_t(head_);
    std::memcpy(&obs_[i * size_t(obsSize_)], obs, sizeof(float) * size_t(obsSize_));
    std::memcpy(&act_[i * size_t(actSize_)], act, sizeof(float) * size_t(actSize_));
    std::memcpy(&next_[i * size_t(obsSize_)], nextObs, sizeof(float) * size_t(obsSize_));
    rew_[i] = reward;
    notDone_[i] = terminal ? 0.0f : 1.0f;
    head_ = (head_ + 1) % capacity_;
    if (size_ < capacity_) ++size_;
    ++added_;
}

void ReplayBuffer::sampleIndices(Rng& rng, int batch, std::vector<int>& out) const {
    out.resize(size_t(batch));
    for (int k = 0; k < batch; ++k) out[size_t(k)] = int(rng.below(uint64_t(size_)));
}

void ReplayBuffer::gather(const std::vector<int>& idx, float* obs, float* act, float* rew, float* next, float* notDone) const {
    const size_t o = size_t(obsSize_), a = size_t(actSize_);
    for (size_t k = 0; k < idx.size(); ++k) {
        const size_t i = size_t(idx[k]);
        std::memcpy(obs + k * o, &obs_[i * o], sizeof(float) * o);
        std::memcpy(act + k * a, &act_[i * a], sizeof(float) * a);
        std::memcpy(next + k * o, &next_[i * o], sizeof(float) * o);
        rew[k] = rew_[i];
        notDone[k] = notDone_[i];
    }
}

}  // namespace seeker
