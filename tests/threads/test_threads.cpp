// The threaded parts under ThreadSanitizer: a training run steered from another thread, and
// the GUI's bridge (TrainingWorker on a QThread, its mailbox and queued signals) driven as the
// training panel drives it. The store's concurrency tests come from tests/engine/test_store.cpp.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <atomic>
#include <chrono>
#include <thread>

#include "agent/session.h"
#include "agent/small_config.h"
#include "agent/torch_setup.h"
#include "engine/test_util.h"
#include "env/vector_environment.h"
#include "store/store.h"
#include "training/training_worker.h"

using namespace seeker;
using namespace seeker::test;

namespace {

TrainConfig quickConfig(int episodes) {
    TrainConfig c = smallConfig(episodes);
    c.evalEvery = 3;  // evaluations and checkpoints while the other thread steers
    c.evalEpisodes = 1;
    c.checkpointEvery = 2;
    return c;
}

// Spins the Qt event loop until done() or the deadline.
template <class F> bool pumpUntil(F done, int ms) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(1);
    }
    return done();
}

}  // namespace

TEST(Threads, TrainingSteeredFromAnotherThread) {
    TempDir d;
    Status err;
    auto store = Store::open(d.path + "/t.db", Store::Mode::ReadWrite, err);
    ASSERT_TRUE(store) << err;
    std::atomic<bool> cancel{false}, paused{false};
    std::atomic<int> episodes{0};
    TrainOutcome outcome;
    std::thread worker([&] {
        TrainingSession session(loadShipped("env1.json"), quickConfig(500), d.path + "/t.ckpt", store.get());
        TrainHooks h;
        h.cancel = [&] { return cancel.load(); };
        h.paused = [&] { return paused.load(); };
        h.progress = [&](const TrainProgress& p) { episodes = p.episode; };
        outcome = session.run(h);
    });
    // Waits (with a deadline, so a failed run fails the test rather than hanging it).
    auto waitFor = [&](int n) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while (episodes < n && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(2));
        return episodes >= n;
    };
    if (!waitFor(3)) cancel = true;
    EXPECT_GE(episodes, 3) << "training did not get going";
    paused = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const int atPause = episodes;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_LE(episodes - atPause, 1);  // at most the episode in flight finishes
    paused = false;
    EXPECT_TRUE(waitFor(atPause + 2)) << "training did not resume";
    cancel = true;
    worker.join();
    EXPECT_EQ(outcome.status, TrainStatus::Cancelled);
    auto run = store->run(outcome.runId, &err);
    ASSERT_TRUE(run) << err;
    EXPECT_EQ(run->status, "cancelled");
}

TEST(Threads, TrainingWorkerOnAQThreadAsTheGuiDrivesIt) {
    TempDir d;
    {
        Status err;
        ASSERT_TRUE(Store::open(d.path + "/w.db", Store::Mode::ReadWrite, err)) << err;
    }
    auto* worker = new ui::TrainingWorker(loadShipped("env1.json"), quickConfig(500), QString::fromStdString(d.path + "/w.ckpt"),
                                          QString::fromStdString(d.path + "/w.db"));
    QThread thread;
    worker->moveToThread(&thread);
    int progressSeen = 0, lastEpisode = 0;
    bool finished = false;
    TrainOutcome outcome;
    QObject receiver;  // lives on this thread: the signals arrive queued, as in the panel
    QObject::connect(&thread, &QThread::started, worker, &ui::TrainingWorker::run);
    QObject::connect(worker, &ui::TrainingWorker::progressPosted, &receiver, [&] {
        for (const TrainProgress& p : worker->takeProgress()) {
            ++progressSeen;
            lastEpisode = p.episode;
        }
    });
    QObject::connect(worker, &ui::TrainingWorker::finished, &receiver, [&] {
        outcome = worker->takeOutcome().value_or(TrainOutcome{});
        finished = true;
    });
    QObject::connect(worker, &ui::TrainingWorker::finished, &thread, &QThread::quit, Qt::DirectConnection);
    thread.start();
    ASSERT_TRUE(pumpUntil([&] { return lastEpisode >= 3; }, 60000));
    worker->setPaused(true);
    pumpUntil([] { return false; }, 150);
    const int atPause = lastEpisode;
    pumpUntil([] { return false; }, 250);
    EXPECT_LE(lastEpisode - atPause, 1);
    worker->setPaused(false);
    ASSERT_TRUE(pumpUntil([&] { return lastEpisode >= atPause + 2; }, 60000));
    worker->requestCancel();
    ASSERT_TRUE(pumpUntil([&] { return finished; }, 60000));
    EXPECT_TRUE(thread.wait(10000));
    ASSERT_TRUE(worker->hasReturned());
    delete worker;  // as the panel does: on this thread, once the worker's has ended
    EXPECT_EQ(outcome.status, TrainStatus::Cancelled);
    EXPECT_GE(progressSeen, 5);
    Status err;
    auto store = Store::open(d.path + "/w.db", Store::Mode::ReadOnly, err);
    ASSERT_TRUE(store) << err;
    auto run = store->run(outcome.runId, &err);
    ASSERT_TRUE(run) << err;
    EXPECT_EQ(run->status, "cancelled");
}

int main(int argc, char** argv) {
    useSingleThreadedMath();
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

// The vector environment's pool (env/vector_environment.h): batches stepped and reset across two
// threads, the workers spinning and sleeping between them, then destroyed while idle.
TEST(Threads, VectorEnvironmentStepsAcrossThreads) {
    MissionSource src;
    src.fixed = Mission::build(loadShipped("search1.json"));
    VectorEnvironment v(std::vector<MissionSource>(4, src), ObservationKind::Search, ActionKind::Unit, 2);
    ASSERT_EQ(v.threads(), 2);
    Status error;
    ASSERT_TRUE((error = v.reset({1, 2, 3, 4}))) << error;
    std::vector<double> a(8, 0.3);
    for (int k = 0; k < 150; ++k) {
        ASSERT_TRUE((error = v.step(a.data()))) << error;
        if (k % 50 == 49) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the workers fall asleep
    }
    ASSERT_TRUE((error = v.reset({5, 6, 7, 8}))) << error;
    EXPECT_EQ(v.at(3).seed(), 8u);
}
