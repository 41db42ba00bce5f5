// Every input the fuzzers kept (their corpora, crashes included once fixed) is fed again to the
// same loaders in the normal test run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_targets.h"

namespace {
int replay(const char* dir, void (*target)(std::string_view)) {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(std::string(SEEKER_FUZZ_CORPUS_DIR) + "/" + dir)) {
        std::ifstream f(e.path(), std::ios::binary);
        std::stringstream ss;
        ss << f.rdbuf();
        target(ss.str());
        ++n;
    }
    return n;
}
}  // namespace

TEST(FuzzCorpus, Scenario) { EXPECT_GT(replay("scenario", seeker::fuzz::scenario), 10); }
TEST(FuzzCorpus, Trajectories) { EXPECT_GT(replay("trajectories", seeker::fuzz::trajectories), 2); }
TEST(FuzzCorpus, TrainConfig) { EXPECT_GT(replay("train_config", seeker::fuzz::trainConfig), 2); }
TEST(FuzzCorpus, Checkpoint) { EXPECT_GT(replay("checkpoint", seeker::fuzz::checkpoint), 2); }
TEST(FuzzCorpus, SweepFile) { EXPECT_GT(replay("sweep", seeker::fuzz::sweepFile), 4); }
TEST(FuzzCorpus, CellResult) { EXPECT_GT(replay("cell_result", seeker::fuzz::cellResult), 4); }
// The scenario corpus again, through the flight-plan export (the geo-referenced ones export).
TEST(FuzzCorpus, FlightExport) { EXPECT_GT(replay("scenario", seeker::fuzz::flightExport), 10); }
TEST(FuzzCorpus, GisInput) { EXPECT_GT(replay("gis", seeker::fuzz::gisInput), 4); }
