// Box2D-style determinism: 1 000 steps of a seeded random policy on each shipped scenario,
// hashed (positions, observations, rewards, flags) and compared with stored hashes.
// SEEKER_UPDATE_GOLDEN=1 rewrites tests/data/determinism.json (only after a deliberate model change).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/hash.h"
#include "env/rollout.h"
#include "test_util.h"

using namespace seeker;
using namespace seeker::test;

namespace {

std::string hashRun(const Scenario& s, uint64_t seed, int steps) {
    Environment env(s);
    RandomPolicy policy(s.uav.maxStep);
    Fnv1a64 h;
    uint64_t episodeSeed = seed;
    env.reset(episodeSeed);
    policy.beginEpisode(episodeSeed);
    for (int k = 0; k < steps; ++k) {
        if (env.done()) {
            env.reset(++episodeSeed);
            policy.beginEpisode(episodeSeed);
        }
        const StepResult r = env.step(policy.act(env.observation()));
        h.f64(env.uav().x());
        h.f64(env.uav().y());
        for (size_t i = 0; i < env.targetCount(); ++i) {
            h.f64(env.target(i).x());
            h.f64(env.target(i).y());
        }
        for (float v : env.observation()) h.bytes(&v, sizeof v);
        h.f64(r.reward);
        h.u64(uint64_t(r.terminated) | uint64_t(r.truncated) << 1 | uint64_t(r.info.obstacleHit) << 2);
    }
    return h.hex();
}

}  // namespace

TEST(Determinism, SameSeedSameRunWithinAProcess) {
    const Scenario s = loadShipped("env4.json");
    EXPECT_EQ(hashRun(s, 1, 1000), hashRun(s, 1, 1000));
    EXPECT_NE(hashRun(s, 1, 1000), hashRun(s, 2, 1000));
}

TEST(Determinism, ShippedScenariosMatchStoredHashes) {
    const std::string golden = dataPath("determinism.json");
    nlohmann::ordered_json now;
    for (const char* name : kShipped) now[name] = hashRun(loadShipped(name), 1, 1000);
    if (const char* u = std::getenv("SEEKER_UPDATE_GOLDEN"); u && std::string(u) == "1") {
        Status err;
        ASSERT_TRUE((err = writeFileAtomic(golden, now.dump(2) + "\n"))) << err;
        GTEST_SKIP() << "rewrote " << golden;
    }
    std::ifstream f(golden);
    ASSERT_TRUE(f.good()) << "missing " << golden << " (run with SEEKER_UPDATE_GOLDEN=1 once)";
    const nlohmann::json stored = nlohmann::json::parse(f);
    for (const char* name : kShipped) {
        ASSERT_TRUE(stored.contains(name)) << name;
        EXPECT_EQ(stored[name].get<std::string>(), now[name].get<std::string>()) << name << " no longer simulates as it did";
    }
}

TEST(Hash, Sha256KnownVectors) {
    EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256Hex(std::string(1000, 'a')), "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}
