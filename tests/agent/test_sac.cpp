// engine/agent/sac.cpp: what a critic warm-up (GeneralistConfig::criticWarmup) relies on in one
// update: without SAC's weight and labels the actor takes no step, a held temperature stays, the
// critics learn all the same; with labels the actor imitates them, and SAC's term beside them is
// normalized.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "agent/generalist_config.h"
#include "agent/sac.h"

namespace seeker {
namespace {

struct Batch {
    torch::Tensor obs, act, rew, next, notDone;
};

Batch randomBatch(int n, int inputs) {
    return {torch::rand({n, inputs}), torch::rand({n, 2}) * 2 - 1, torch::rand({n, 1}), torch::rand({n, inputs}), torch::ones({n, 1})};
}

std::vector<torch::Tensor> copyOf(torch::nn::Module& m) {
    std::vector<torch::Tensor> out;
    for (const auto& p : m.parameters()) out.push_back(p.detach().clone());
    return out;
}

bool unchanged(const std::vector<torch::Tensor>& before, torch::nn::Module& m) {
    const auto now = m.parameters();
    for (size_t k = 0; k < now.size(); ++k)
        if (!torch::equal(before[k], now[k].detach())) return false;
    return true;
}

struct SacUpdate : ::testing::Test {
    void SetUp() override {
        torch::manual_seed(11);
        SacConfig c;
        c.hidden = 32;
        agent = std::make_unique<SacAgent>(c, 3);
        inputs = agent->actor()->enc->inputs();
        b = randomBatch(16, inputs);
    }
    std::unique_ptr<SacAgent> agent;
    int inputs = 0;
    Batch b;
};

TEST_F(SacUpdate, AWarmUpWithoutLabelsTeachesTheCriticsAndHoldsTheActorAndTheTemperature) {
    const auto actor = copyOf(*agent->actor());
    const double alpha = agent->alpha();
    double first = 0, last = 0;
    for (int k = 0; k < 60; ++k) {
        const SacLosses l = agent->update(b.obs, b.act, b.rew, b.next, b.notDone, {}, {}, 1.0, 0.0, false);
        (k == 0 ? first : last) = l.critic;
    }
    EXPECT_TRUE(unchanged(actor, *agent->actor()));
    EXPECT_EQ(agent->alpha(), alpha);
    EXPECT_LT(last, 0.5 * first);  // the critics fit the batch's targets
    // SAC's own update moves both: the warm-up's holding is the flags', not the batch's.
    agent->update(b.obs, b.act, b.rew, b.next, b.notDone);
    EXPECT_FALSE(unchanged(actor, *agent->actor()));
    EXPECT_NE(agent->alpha(), alpha);
}

TEST_F(SacUpdate, AWarmUpWithLabelsImitatesThemAndHoldsTheTemperature) {
    const torch::Tensor labels = torch::full({16, 2}, 0.5);
    const double alpha = agent->alpha();
    double first = 0, last = 0;
    for (int k = 0; k < 60; ++k) {
        const SacLosses l = agent->update(b.obs, b.act, b.rew, b.next, b.notDone, b.obs, labels, 1.0, 0.0, false);
        (k == 0 ? first : last) = l.cloning;
    }
    EXPECT_EQ(agent->alpha(), alpha);
    EXPECT_LT(last, 0.25 * first);
}

// Beside imitation, SAC's term is over the batch's mean |Q|: with rewards in the thousands the
// labels still lead (raw, the critics' values outweigh a cloning loss near 0.04).
TEST_F(SacUpdate, BesideImitationLargeRewardsDoNotOutweighTheLabels) {
    const torch::Tensor labels = torch::full({16, 2}, 0.5);
    const torch::Tensor large = b.rew * 1000.0;
    SacLosses first, last;
    for (int k = 0; k < 200; ++k) {
        const SacLosses l = agent->update(b.obs, b.act, large, b.next, b.notDone, b.obs, labels, 1.0, 1.0);
        (k == 0 ? first : last) = l;
    }
    EXPECT_LT(last.cloning, 0.25 * first.cloning);
    // What the actor's loss holds beyond the cloning term: SAC's, normalized to about 1.
    EXPECT_LT(std::abs(last.actor - last.cloning), 2.0);
}

}  // namespace
}  // namespace seeker
