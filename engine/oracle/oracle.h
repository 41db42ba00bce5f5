#pragma once
// Perfect knowledge, made explicit: what the benchmark may read and a learning policy never
// gets. Built from an environment right after reset(seed); the targets' motion is replayed
// with the same code the environment runs, so every future position is exact.
#include <vector>

#include "env/environment.h"

namespace seeker {

class TargetOracle {
public:
    // Reads the environment's current episode (call after reset).
    explicit TargetOracle(const Environment& env);

    int horizon() const { return horizon_; }  // T: positions exist for steps 0..T
    size_t count() const { return positions_.empty() ? 0 : positions_[0].size(); }
    // Target i's position after t steps of motion (t clamped to [0, T]).
    const Vec2& position(size_t i, int t) const;

private:
    int horizon_;
    std::vector<std::vector<Vec2>> positions_;  // [t][i]
};

}  // namespace seeker
