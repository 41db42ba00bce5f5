#pragma once
// A training configuration small enough for tests: tiny networks and buffer, frequent
// evaluation and checkpoints.
#include "agent/train_config.h"

namespace seeker::test {

inline TrainConfig smallConfig(int episodes = 20) {
    TrainConfig c;
    c.episodes = episodes;
    c.hiddenUnits = 32;
    c.batchSize = 16;
    c.warmupSteps = 50;
    c.bufferSize = 2000;
    c.evalEvery = 10;
    c.evalEpisodes = 3;
    c.checkpointEvery = 5;
    return c;
}

}  // namespace seeker::test
