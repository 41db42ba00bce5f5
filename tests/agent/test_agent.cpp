#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "agent/checkpoint.h"
#include "core/blob_file.h"
#include "agent/ddpg.h"
#include "agent/mlp.h"
#include "agent/session.h"
#include "agent/torch_setup.h"
#include "agent/trainer.h"
#include "agent/small_config.h"
#include "engine/fs_faults.h"
#include "engine/test_util.h"
#include "store/store.h"

using namespace seeker;
using namespace seeker::test;

namespace {

// The autograd reference of an Mlp over a leaf copy of its flat parameters.
torch::Tensor autogradForward(const Mlp& m, const torch::Tensor& leaf, const torch::Tensor& x, bool tanhOut) {
    torch::Tensor flat = leaf;
    auto W = m.weightViews(flat);
    auto b = m.biasViews(flat);
    torch::Tensor h = x;
    for (size_t l = 0; l < W.size(); ++l) {
        h = torch::addmm(b[l], h, W[l].t());
        if (l + 1 < W.size()) h = torch::relu(h);
    }
    return tanhOut ? torch::tanh(h) : h;
}

}  // namespace

TEST(ReplayBuffer, WrapsAroundAndSamplesInBounds) {
    ReplayBuffer b(5, 2, 1);
    for (int k = 0; k < 7; ++k) {
        const float o[2] = {float(k), float(k)}, a[1] = {float(k)}, n[2] = {float(k + 1), 0};
        b.add(o, a, float(k), n, k == 6);
    }
    EXPECT_EQ(b.size(), 5);
    EXPECT_EQ(b.head(), 2);
    EXPECT_EQ(b.added(), 7);
    // Slots 0 and 1 hold transitions 5 and 6 (the oldest, 0 and 1, were overwritten).
    EXPECT_EQ(b.rew()[0], 5.0f);
    EXPECT_EQ(b.rew()[1], 6.0f);
    EXPECT_EQ(b.notDone()[1], 0.0f);
    EXPECT_EQ(b.notDone()[0], 1.0f);
    Rng r1(9), r2(9);
    std::vector<int> i1, i2;
    b.sampleIndices(r1, 1000, i1);
    b.sampleIndices(r2, 1000, i2);
    EXPECT_EQ(i1, i2);
    std::vector<int> hist(5, 0);
    for (int i : i1) {
        ASSERT_GE(i, 0);
        ASSERT_LT(i, 5);
        ++hist[size_t(i)];
    }
    for (int h : hist) EXPECT_GT(h, 150);  // roughly uniform
    // A half-full buffer never hands out empty slots.
    ReplayBuffer half(100, 1, 1);
    const float z[1] = {0};
    for (int k = 0; k < 10; ++k) half.add(z, z, 0, z, false);
    half.sampleIndices(r1, 500, i1);
    for (int i : i1) EXPECT_LT(i, 10);
}

TEST(Mlp, BackwardMatchesAutograd) {
    useSingleThreadedMath();
    torch::manual_seed(3);
    for (bool tanhOut : {false, true}) {
        Mlp m(7, 3, 2, 16, tanhOut, 0.5);
        torch::Tensor x = torch::randn({5, 7});
        torch::Tensor gOut = torch::randn({5, 3});
        Mlp::Cache c;
        const torch::Tensor y = m.forward(x, c).clone();
        Mlp::Grad grad = m.makeGrad();
        m.backward(c, gOut, &grad, 4, 3);
        torch::Tensor leaf = m.flat().clone().set_requires_grad(true);
        torch::Tensor xr = x.clone().set_requires_grad(true);
        torch::Tensor ref = autogradForward(m, leaf, xr, tanhOut);
        EXPECT_TRUE(torch::allclose(ref, y, 1e-5, 1e-6));
        (ref * gOut).sum().backward();
        EXPECT_TRUE(torch::allclose(leaf.grad(), grad.flat, 1e-4, 1e-6)) << (leaf.grad() - grad.flat).abs().max().item<float>();
        EXPECT_TRUE(torch::allclose(xr.grad().narrow(1, 4, 3), c.inputGrad, 1e-4, 1e-6));
    }
}

TEST(FlatAdam, MatchesTorchAdam) {
    torch::manual_seed(4);
    torch::Tensor p = torch::randn({50});
    torch::Tensor q = p.clone().set_requires_grad(true);
    FlatAdam mine(p, 1e-2);
    torch::optim::Adam ref({q}, torch::optim::AdamOptions(1e-2));
    for (int k = 0; k < 10; ++k) {
        torch::Tensor g = torch::randn({50});
        mine.step(p, g);
        ref.zero_grad();
        q.mutable_grad() = g.clone();
        ref.step();
    }
    EXPECT_TRUE(torch::allclose(p, q.detach(), 1e-5, 1e-6));
}

TEST(DdpgAgent, SoftUpdateAndCriticTargetMath) {
    torch::Tensor t = torch::full({4}, 1.0), s = torch::full({4}, 3.0);
    DdpgAgent::softUpdate(t, s, 0.25);
    EXPECT_TRUE(torch::allclose(t, torch::full({4}, 1.5)));

    torch::manual_seed(5);
    TrainConfig c = smallConfig();
    c.batchSize = 4;
    DdpgAgent a(3, c);
    torch::Tensor obs = torch::randn({4, 3}), act = torch::rand({4, 2}) * 2 - 1, rew = torch::randn({4, 1}), next = torch::randn({4, 3});
    torch::Tensor notDone = torch::tensor({1.0f, 0.0f, 1.0f, 1.0f}).view({4, 1});
    // Hand computation before the update: y = r + gamma * notDone * Q'(s', pi'(s')).
    Mlp::Cache c1, c2, c3;
    torch::Tensor nextAct = a.actorTarget().forward(next, c1).clone();
    torch::Tensor qNext = a.criticTarget().forward(torch::cat({next, nextAct}, 1), c2).clone();
    torch::Tensor y = rew + c.gamma * notDone * qNext;
    torch::Tensor q = a.critic().forward(torch::cat({obs, act}, 1), c3).clone();
    const double expectedLoss = (q - y).square().mean().item<double>();
    const torch::Tensor criticBefore = a.critic().flat().clone(), targetBefore = a.criticTarget().flat().clone();
    const UpdateLosses l = a.updateOn(obs, act, rew, next, notDone);
    EXPECT_NEAR(l.critic, expectedLoss, 1e-6 * std::max(1.0, expectedLoss));
    EXPECT_TRUE(l.actorUpdated);
    // Targets moved by tau toward the updated networks.
    torch::Tensor expectTarget = targetBefore * (1 - c.tau) + a.critic().flat() * c.tau;
    EXPECT_TRUE(torch::allclose(a.criticTarget().flat(), expectTarget, 1e-6, 1e-7));
    EXPECT_FALSE(torch::equal(a.critic().flat(), criticBefore));
}

TEST(DdpgAgent, Td3DelaysTheActor) {
    torch::manual_seed(6);
    TrainConfig c = smallConfig();
    c.algorithm = Algorithm::Td3;
    c.batchSize = 8;
    DdpgAgent a(3, c);
    torch::Tensor obs = torch::randn({8, 3}), act = torch::zeros({8, 2}), rew = torch::ones({8, 1}), next = torch::randn({8, 3}),
                  nd = torch::ones({8, 1});
    EXPECT_FALSE(a.updateOn(obs, act, rew, next, nd).actorUpdated);
    EXPECT_TRUE(a.updateOn(obs, act, rew, next, nd).actorUpdated);
}

TEST(Trainer, TruncationIsStoredAsNotTerminal) {
    Scenario s;
    s.episode.maxSteps = 5;
    TrainConfig c = smallConfig(2);
    Trainer t(s, c, "/tmp/seeker-trunc.ckpt");
    t.run();
    const ReplayBuffer& b = t.buffer();
    ASSERT_EQ(b.size(), 10);
    for (int k = 0; k < 10; ++k) EXPECT_EQ(b.notDone()[size_t(k)], 1.0f) << k;  // time limit, not terminal
    // An episode that ends by visiting every target is terminal.
    Scenario near;
    near.targets.count = 1;
    near.targets.prior.min = Vec2(30, 10);
    near.targets.prior.max = Vec2(31, 11);
    near.targets.motion.maxSpeed = 1e-6;
    TrainConfig c2 = smallConfig(1);
    Trainer t2(near, c2, "/tmp/seeker-term.ckpt");
    t2.run();
    EXPECT_EQ(t2.buffer().notDone()[size_t(t2.buffer().size() - 1)], 0.0f);
    std::filesystem::remove("/tmp/seeker-trunc.ckpt");
    std::filesystem::remove("/tmp/seeker-term.ckpt");
}

TEST(Trainer, SameSeedSameTrainingCurve) {
    const Scenario s = loadShipped("env2.json");
    auto curve = [&](uint64_t seed) {
        TrainConfig c = smallConfig(15);
        c.seed = seed;
        TempDir d;
        Trainer t(s, c, d.path + "/p.ckpt");
        std::vector<double> v;
        TrainHooks h;
        h.progress = [&](const TrainProgress& p) {
            v.push_back(p.episodeReward);
            v.push_back(p.criticLoss);
            v.push_back(p.actorLoss);
        };
        t.run(h);
        v.push_back(t.agent().actor().flat().sum().item<double>());
        return v;
    };
    EXPECT_EQ(curve(3), curve(3));
    EXPECT_NE(curve(3), curve(4));
}

// What a live view draws: a training episode flown again from its seed and applied moves is
// the episode that was trained on (the same path, visits and belief), on a search mission.
TEST(Trainer, ATrainingEpisodeFlownAgainIsTheSameEpisode) {
    const Scenario s = loadShipped("search1.json");
    TrainConfig c = smallConfig(6);
    TempDir d;
    Trainer t(s, c, d.path + "/p.ckpt");
    std::vector<TrainProgress> seen;
    TrainHooks h;
    h.keepTrajectories = true;
    h.progress = [&](const TrainProgress& p) { seen.push_back(p); };
    t.run(h);
    ASSERT_EQ(seen.size(), 6u);
    for (const TrainProgress& p : seen) {
        ASSERT_EQ(p.actions.size() + 1, p.trajectory.size());
        const ReplayedEpisode r = replayEpisode(s, p.episodeSeed, p.actions);
        ASSERT_EQ(r.trace.uav.size(), p.trajectory.size());
        for (size_t k = 0; k < p.trajectory.size(); ++k) EXPECT_LT((r.trace.uav[k] - p.trajectory[k]).norm(), 1e-9) << k;
        EXPECT_EQ(r.outcome.visited, p.visited);
        EXPECT_EQ(r.belief.frames.size(), p.trajectory.size());  // the belief after the reset and after each step
    }
}

TEST(Checkpoint, RoundTripBitForBitAndResumeContinuesTheSameRun) {
    const Scenario s = loadShipped("env1.json");
    TempDir d;
    TrainConfig full = smallConfig(20);
    Trainer straight(s, full, d.path + "/straight.ckpt");
    straight.run();

    // The same run, stopped after ten episodes (its checkpoint written), then resumed.
    Trainer first(s, full, d.path + "/half.ckpt");
    bool stop = false;
    TrainHooks h;
    h.progress = [&](const TrainProgress& p) { stop = p.episode == 10; };
    h.cancel = [&] { return stop; };
    EXPECT_EQ(first.run(h).status, TrainStatus::Cancelled);
    Trainer resumed(s, full, d.path + "/resumed.ckpt");
    const Status resumedOk = resumed.resume(d.path + "/half.ckpt");
    ASSERT_TRUE(resumedOk) << resumedOk;
    EXPECT_EQ(resumed.episodesDone(), 10);
    EXPECT_TRUE(torch::equal(resumed.agent().actor().flat(), first.agent().actor().flat()));
    EXPECT_TRUE(torch::equal(resumed.agent().critic().flat(), first.agent().critic().flat()));
    EXPECT_TRUE(torch::equal(resumed.agent().criticOptimizer().expAvgSq(), first.agent().criticOptimizer().expAvgSq()));
    EXPECT_EQ(resumed.agent().updates(), first.agent().updates());
    EXPECT_EQ(resumed.buffer().obs(), first.buffer().obs());
    resumed.run();
    // Ten episodes, a checkpoint, ten more: the same networks as twenty straight.
    EXPECT_TRUE(torch::equal(resumed.agent().actor().flat(), straight.agent().actor().flat()));
    EXPECT_TRUE(torch::equal(resumed.agent().critic().flat(), straight.agent().critic().flat()));
    EXPECT_EQ(resumed.totalSteps(), straight.totalSteps());
}

TEST(Checkpoint, ASecondTrainingToTheSameCheckpointIsRefusedWhileTheFirstRuns) {
    TempDir d;
    const std::string path = d.path + "/p.ckpt";
    {
        FileLock first;  // what the first training holds while it runs
        ASSERT_TRUE(lockOutputFile(path, "the checkpoint " + path, first));
        Trainer second(loadShipped("env1.json"), smallConfig(2), path);
        const TrainOutcome o = second.run();
        EXPECT_EQ(o.status, TrainStatus::Failed);
        EXPECT_NE(o.message.find("the checkpoint " + path + " is in use by another process"), std::string::npos) << o.message;
        EXPECT_FALSE(std::filesystem::exists(path));  // the first's checkpoint is not written over
    }
    Trainer after(loadShipped("env1.json"), smallConfig(2), path);
    EXPECT_EQ(after.run().status, TrainStatus::Completed);
    EXPECT_TRUE(std::filesystem::exists(path));
}

TEST(Checkpoint, PolicyLoadsAndRefusesAMismatchedLayout) {
    TempDir d;
    Trainer t(loadShipped("env1.json"), smallConfig(10), d.path + "/p.ckpt");
    t.run();
    Status err;
    Environment same(loadShipped("env2.json"));  // 3 targets, 16 rays: same layout, another map
    EXPECT_TRUE(makeTrainedPolicy(d.path + "/p.ckpt", same, err)) << err;
    Environment other(loadShipped("env3-targets-5.json"));
    EXPECT_FALSE(makeTrainedPolicy(d.path + "/p.ckpt", other, err));
    EXPECT_NE(err.error.find("targets:3x9"), std::string::npos) << err;
    EXPECT_NE(err.error.find("targets:5x9"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::BadInput) << err;
    EXPECT_FALSE(makeTrainedPolicy(d.path + "/missing.ckpt", same, err));
    EXPECT_EQ(err.kind, ErrorKind::NotFound) << err;
    Trainer wrong(loadShipped("env3-targets-5.json"), smallConfig(10), d.path + "/w.ckpt");
    err = wrong.resume(d.path + "/p.ckpt");
    EXPECT_FALSE(err);
    EXPECT_NE(err.error.find("observation layout"), std::string::npos);
    EXPECT_EQ(err.kind, ErrorKind::BadInput) << err;
    // Another map of the same layout flies the policy, but a run is resumed only on its own map.
    Trainer elsewhere(loadShipped("env2.json"), smallConfig(10), d.path + "/e.ckpt");
    err = elsewhere.resume(d.path + "/p.ckpt");
    EXPECT_NE(err.error.find("a resumed run continues on its own map"), std::string::npos) << err;
    EXPECT_EQ(elsewhere.episodesDone(), 0);
}

TEST(Checkpoint, DamagedAndForeignFilesAreRefused) {
    TempDir d;
    Trainer t(loadShipped("env1.json"), smallConfig(5), d.path + "/good.ckpt");
    t.run();
    std::ifstream in(d.path + "/good.ckpt", std::ios::binary);
    const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto write = [&](const std::string& name, const std::string& bytes) {
        std::ofstream f(d.path + "/" + name, std::ios::binary);
        f << bytes;
        return d.path + "/" + name;
    };
    Environment env(loadShipped("env1.json"));
    Status err;
    for (size_t cut : {size_t(0), size_t(10), good.size() / 3, good.size() / 2, good.size() - 100}) {
        EXPECT_FALSE(makeTrainedPolicy(write("cut.ckpt", good.substr(0, cut)), env, err)) << cut;
        EXPECT_NE(err.error.find("cut.ckpt"), std::string::npos);
        EXPECT_EQ(err.kind, cut < 8 ? ErrorKind::BadInput : ErrorKind::Damaged) << err;
    }
    EXPECT_FALSE(makeTrainedPolicy(write("scenario.ckpt", "{\"format\": \"seeker-scenario\"}"), env, err));
    EXPECT_NE(err.error.find("not a Seeker policy file (neither a per-map checkpoint nor a generalist file)"), std::string::npos);
    EXPECT_EQ(err.kind, ErrorKind::BadInput) << err;
    std::string flipped = good;
    for (size_t k = 200; k < flipped.size(); k += 997) flipped[k] = char(flipped[k] ^ 0x5A);
    EXPECT_FALSE(makeTrainedPolicy(write("flipped.ckpt", flipped), env, err));
    EXPECT_NE(err.error.find("fails its checksum"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::Damaged) << err;
    // A LibTorch archive (what PyTorch and LibTorch save) is refused unread.
    torch::serialize::OutputArchive ar;
    ar.write("weights", torch::ones({3}));
    ar.save_to(d.path + "/foreign.ckpt");
    EXPECT_FALSE(makeTrainedPolicy(d.path + "/foreign.ckpt", env, err));
    EXPECT_NE(err.error.find("not a Seeker checkpoint (a LibTorch/PyTorch archive"), std::string::npos) << err;
    // Bytes added at the end, or an array cut short, are found.
    EXPECT_FALSE(makeTrainedPolicy(write("longer.ckpt", good + "x"), env, err));
    EXPECT_NE(err.error.find("beyond its last array"), std::string::npos) << err;
}

// Flying a per-map checkpoint reads its header and its policy, not the critic, the optimizers or
// the replay buffer (a checkpoint may hold up to kMaxCheckpointBytes): damage elsewhere does
// not stop the policy flying, damage to the policy does, and resuming still checks every array.
TEST(Checkpoint, FlyingReadsOnlyThePolicy) {
    TempDir d;
    Trainer t(loadShipped("env1.json"), smallConfig(5), d.path + "/good.ckpt");
    t.run();
    std::ifstream in(d.path + "/good.ckpt", std::ios::binary);
    const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    uint64_t headerBytes = 0;
    for (int k = 7; k >= 0; --k) headerBytes = (headerBytes << 8) | uint8_t(good[8 + size_t(k)]);
    const auto header = nlohmann::json::parse(good.substr(16, size_t(headerBytes)));
    const size_t data = 20 + size_t(headerBytes);
    auto damaged = [&](const std::string& blob) {
        for (const auto& b : header["blobs"]) {
            if (b["name"] != blob || b["bytes"].get<size_t>() == 0) continue;
            std::string bytes = good;
            bytes[data + b["offset"].get<size_t>() + b["bytes"].get<size_t>() / 2] ^= 0x5A;
            const std::string path = d.path + "/" + blob + ".ckpt";
            std::ofstream(path, std::ios::binary) << bytes;
            return path;
        }
        ADD_FAILURE() << "no blob " << blob;
        return std::string();
    };
    Environment env(loadShipped("env1.json"));
    Status err;
    const std::string critic = damaged("critic");
    EXPECT_TRUE(makeTrainedPolicy(critic, env, err)) << err;
    Trainer resumed(loadShipped("env1.json"), smallConfig(10), d.path + "/r.ckpt");
    err = resumed.resume(critic);
    EXPECT_NE(err.error.find("'critic' fails its checksum"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::Damaged) << err;
    EXPECT_FALSE(makeTrainedPolicy(damaged("policy"), env, err));
    EXPECT_NE(err.error.find("'policy' fails its checksum"), std::string::npos) << err;
    EXPECT_EQ(err.kind, ErrorKind::Damaged) << err;
}

// Trains with the disk full (no file may grow past 4 KB) from the given episode on.
TrainOutcome runWithDiskFullFrom(Trainer& t, int episode) {
    std::unique_ptr<FileSizeCap> disk;
    TrainHooks h;
    h.progress = [&](const TrainProgress& p) {
        if (p.episode == episode) disk = std::make_unique<FileSizeCap>(4096);
    };
    return t.run(h);
}

TEST(Checkpoint, DiskFullFailsTheRunAndKeepsTheLastGoodCheckpoint) {
    TempDir d;
    const std::string path = d.path + "/full.ckpt";
    Trainer t(loadShipped("env1.json"), smallConfig(20), path);  // a checkpoint every 5 episodes
    // After the first checkpoint is written, the disk fills: the next one cannot be.
    const TrainOutcome o = runWithDiskFullFrom(t, 6);
    EXPECT_EQ(o.status, TrainStatus::Failed);
    EXPECT_EQ(o.episodes, 10);
    EXPECT_NE(o.message.find(path), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("write failed"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("the last good checkpoint, episode 5"), std::string::npos) << o.message;
    // The checkpoint of episode 5 is whole: it loads and a new run resumes from it.
    Status err;
    Environment env(loadShipped("env1.json"));
    EXPECT_TRUE(makeTrainedPolicy(path, env, err)) << err;
    Trainer again(loadShipped("env1.json"), smallConfig(20), d.path + "/again.ckpt");
    ASSERT_TRUE((err = again.resume(path))) << err;
    EXPECT_EQ(again.episodesDone(), 5);
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(d.path))
        files += e.path().filename().string().find(".tmp") == std::string::npos ? 1 : 100;
    EXPECT_EQ(files, 1) << "a temporary file was left behind";
}

TEST(Checkpoint, ReadOnlyDirectoryFailsTheRunWithAClearMessage) {
    TempDir d;
    std::filesystem::create_directory(d.path + "/ro");
    const std::string path = d.path + "/ro/r.ckpt";
    Trainer t(loadShipped("env1.json"), smallConfig(10), path);
    ReadOnlyDir ro(d.path + "/ro");
    const TrainOutcome o = t.run();
    EXPECT_EQ(o.status, TrainStatus::Failed);
    EXPECT_EQ(o.episodes, 0);  // refused before training, not after
    EXPECT_NE(o.message.find(path), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("Permission denied"), std::string::npos) << o.message;
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Checkpoint, AMissingFolderFailsTheRunBeforeItStarts) {
    TempDir d;
    Trainer t(loadShipped("env1.json"), smallConfig(5), d.path + "/missing-folder/p.ckpt");
    const TrainOutcome o = t.run();
    EXPECT_EQ(o.status, TrainStatus::Failed);
    EXPECT_EQ(o.episodes, 0);
    EXPECT_NE(o.message.find("missing-folder"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("No such file or directory"), std::string::npos) << o.message;
}

TEST(Checkpoint, AFailedFinalCheckpointFailsTheRunAndNamesTheLastGoodOne) {
    TempDir d;
    const std::string path = d.path + "/final.ckpt";
    Trainer t(loadShipped("env1.json"), smallConfig(7), path);  // checkpoints at 5, then the final one at 7
    const TrainOutcome o = runWithDiskFullFrom(t, 6);
    EXPECT_EQ(o.status, TrainStatus::Failed);
    EXPECT_EQ(o.episodes, 7);
    EXPECT_NE(o.message.find("write failed"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("the last good checkpoint, episode 5, is " + path), std::string::npos) << o.message;
    Trainer again(loadShipped("env1.json"), smallConfig(7), d.path + "/again.ckpt");
    const Status err = again.resume(path);
    ASSERT_TRUE(err) << err;
    EXPECT_EQ(again.episodesDone(), 5);
}

TEST(Checkpoint, ResumeKeepsTheRunsSeed) {
    TempDir d;
    TrainConfig c = smallConfig(5);
    c.seed = 3;
    Trainer first(loadShipped("env1.json"), c, d.path + "/s.ckpt");
    ASSERT_EQ(first.run().status, TrainStatus::Completed);
    TrainConfig other = c;
    other.seed = 4;
    Trainer wrong(loadShipped("env1.json"), other, d.path + "/w.ckpt");
    Status err = wrong.resume(d.path + "/s.ckpt");
    EXPECT_FALSE(err);
    EXPECT_NE(err.error.find("trained with seed 3"), std::string::npos) << err;
    PolicyInfo info;
    ASSERT_TRUE((err = readPolicyInfo(d.path + "/s.ckpt", info))) << err;
    EXPECT_EQ(info.config.seed, 3u);
}

TEST(Checkpoint, ACraftedHeaderIsRefusedNotThrown) {
    TempDir d;
    Environment env(loadShipped("env1.json"));
    Status err;
    // Sound containers whose header has fields of the wrong type or asks for a huge network.
    const float weights[4] = {1, 2, 3, 4};
    for (const std::string header :
         {R"({"format": 7})", R"({"format": "seeker-checkpoint", "version": "two"})",
          R"({"format": "seeker-checkpoint", "version": 2, "train_config": {}, "observation_size": "big"})",
          R"({"format": "seeker-checkpoint", "version": 2, "train_config": {"hidden_units": 4096, "hidden_layers": 8}, "observation_size": 99999})",
          R"({"format": "seeker-checkpoint", "version": 2, "train_config": {}, "observation_size": 3, "buffer": 5})",
          R"({"format": "seeker-checkpoint", "version": 1})"}) {
        BlobFileWriter w;
        w.addF32("policy", weights, 4);
        const std::string bytes = w.finish("SEEKCKPT", nlohmann::json::parse(header));
        std::ofstream(d.path + "/crafted.ckpt", std::ios::binary) << bytes;
        EXPECT_FALSE(makeTrainedPolicy(d.path + "/crafted.ckpt", env, err)) << header;
        EXPECT_NE(err.error.find("crafted.ckpt: "), std::string::npos) << err;
        Trainer t(loadShipped("env1.json"), smallConfig(5), d.path + "/t.ckpt");
        EXPECT_FALSE(t.resume(d.path + "/crafted.ckpt")) << header;
        EXPECT_EQ(t.episodesDone(), 0);
    }
}

TEST(Trainer, DivergenceStopsTheRunWithAReason) {
    TrainConfig c = smallConfig(30);
    c.criticLr = 1.0;
    c.actorLr = 1.0;
    c.rewardScale = 1e6;
    c.maxLoss = 1e3;
    TempDir d;
    Trainer t(loadShipped("env1.json"), c, d.path + "/div.ckpt");
    const TrainOutcome o = t.run();
    EXPECT_EQ(o.status, TrainStatus::Diverged);
    EXPECT_NE(o.message.find("diverged"), std::string::npos) << o.message;
}

TEST(Trainer, CancelIsPromptAndPauseWaits) {
    TempDir d;
    Trainer t(loadShipped("env1.json"), smallConfig(1000), d.path + "/c.ckpt");
    int polls = 0;
    TrainHooks h;
    h.cancel = [&] { return ++polls > 300; };
    const TrainOutcome o = t.run(h);
    EXPECT_EQ(o.status, TrainStatus::Cancelled);
    EXPECT_LE(o.steps, 300);                                   // stopped at the step it was asked to
    EXPECT_TRUE(std::filesystem::exists(d.path + "/c.ckpt"));  // and saved its state
    Trainer p(loadShipped("env1.json"), smallConfig(2), d.path + "/p.ckpt");
    int pausedPolls = 0;
    TrainHooks ph;
    ph.paused = [&] { return ++pausedPolls < 5; };
    EXPECT_EQ(p.run(ph).status, TrainStatus::Completed);
    EXPECT_GE(pausedPolls, 5);
}

TEST(Trainer, RecordsTheRunAndItsSeriesInTheStore) {
    TempDir d;
    Status err;
    auto store = Store::open(d.path + "/s.db", Store::Mode::ReadWrite, err);
    ASSERT_TRUE(store) << err;
    Trainer t(loadShipped("env1.json"), smallConfig(12), d.path + "/p.ckpt", store.get());
    const TrainOutcome o = t.run();
    ASSERT_GT(o.runId, 0);
    auto run = store->run(o.runId);
    ASSERT_TRUE(run);
    EXPECT_EQ(run->kind, "train");
    EXPECT_EQ(run->status, "completed");
    EXPECT_EQ(store->metricSeries(o.runId, Series::EpisodeReward).size(), 12u);
    EXPECT_EQ(store->metricSeries(o.runId, Series::EvalSuccess).size(), 2u);  // episodes 10 and 12
    EXPECT_EQ(store->params(o.runId).at("actor_lr"), "0.0001");
}

TEST(TrainConfigFile, RoundTripAndErrors) {
    TrainConfig c;
    c.algorithm = Algorithm::Td3;
    c.episodes = 77;
    c.seed = 12345678901ull;
    auto back = parseTrainConfig(trainConfigToText(c), "c.json");
    ASSERT_TRUE(back.ok()) << back.errors.front().str();
    EXPECT_EQ(trainConfigToText(*back.value), trainConfigToText(c));
    auto bad = parseTrainConfig(R"({"format": "seeker-train-config", "version": 1, "gama": 0.9, "tau": 0})", "bad.json");
    ASSERT_EQ(bad.errors.size(), 2u);
    EXPECT_EQ(bad.errors[0].str(), "bad.json:1:57: error: gama: unknown field");
    EXPECT_NE(bad.errors[1].str().find("tau: must be > 0"), std::string::npos);
}

// The learning test: no obstacles, one slow target near the start.
TEST(Learning, TinyScenarioIsLearnedToNinetyPercent) {
    Scenario s;
    s.name = "tiny";
    s.targets.count = 1;
    s.targets.prior.min = Vec2(32, 14);
    s.targets.prior.max = Vec2(38, 20);
    s.targets.motion.maxSpeed = 0.2;
    TrainConfig c;
    c.episodes = 120;
    c.hiddenUnits = 64;
    c.evalEvery = 20;
    TempDir d;
    Trainer t(s, c, d.path + "/tiny.ckpt");
    const TrainOutcome o = t.run();
    ASSERT_EQ(o.status, TrainStatus::Completed);
    Status err;
    Environment env(s);
    auto p = makeTrainedPolicy(d.path + "/tiny.ckpt", env, err);
    ASSERT_TRUE(p) << err;
    EvalConfig ec;
    ec.episodes = 50;
    ec.seed = 5000;
    const EvalResult flown = evaluate(env, *p, ec);
    const double success = flown.summary().successRate.mean;
    EXPECT_GE(success, 90.0) << "trained " << o.episodes << " episodes in " << o.wallSeconds << " s";
    // The time-optimal oracle is a lower bound for the trained policy too.
    auto oracle = makePlanner("oracle", env);
    const EvalResult best = evaluate(env, *oracle, ec);
    for (size_t k = 0; k < flown.episodes.size(); ++k) {
        const EpisodeOutcome& a = flown.episodes[k].outcome;
        const EpisodeOutcome& b = best.episodes[k].outcome;
        ASSERT_TRUE(b.success) << "seed " << ec.seed + k;
        if (a.success) EXPECT_GE(a.steps, b.steps) << "the policy beat the oracle on seed " << ec.seed + k;
    }
}

TEST(Trainer, WhatTheDatabaseKeepsPerRunIsBounded) {
    int kept = 0;
    for (int e = 1; e <= 10000000; ++e) kept += keptInSeries(e);
    EXPECT_LE(kept, 280000);
    EXPECT_TRUE(keptInSeries(1) && keptInSeries(100000) && keptInSeries(100010) && !keptInSeries(100011));
}

// A per-map policy is not a generalist: the learned planners refuse it by name (it would fly
// under the generalist's name, or guide a search it was never trained for), with the file named.
TEST(Trainer, APerMapPolicyIsRefusedByTheLearnedPlanners) {
    const Scenario s = loadShipped("search1.json");
    const std::string path = "/tmp/seeker-permap-learned.ckpt";
    Trainer t(s, smallConfig(1), path);
    t.run();
    ASSERT_TRUE(std::filesystem::exists(path));
    Environment env(s);
    Status err;
    EXPECT_TRUE(makeTrainedPolicy(path, env, err)) << err;  // it flies as the trained policy it is
    EXPECT_FALSE(makeAnyPlanner("generalist", env, err, path));
    EXPECT_NE(err.error.find(path + ": a policy for one map, not a generalist file"), std::string::npos) << err;
    EXPECT_FALSE(makeAnyPlanner("generalist-lookahead", env, err, path));
    EXPECT_NE(err.error.find("cannot guide the search"), std::string::npos) << err;
    std::filesystem::remove(path);
}
