#include "training/training_worker.h"

#include "store/store.h"

namespace seeker::ui {

TrainingWorker::TrainingWorker(const Scenario& scenario, const TrainConfig& cfg, const QString& checkpoint, const QString& databasePath)
    : scenario_(scenario), cfg_(cfg), checkpoint_(checkpoint), databasePath_(databasePath) {}

std::vector<TrainProgress> TrainingWorker::takeProgress() {
    std::lock_guard<std::mutex> lock(mailboxMutex_);
    std::vector<TrainProgress> out;
    out.swap(mailbox_);
    return out;
}

std::optional<TrainOutcome> TrainingWorker::takeOutcome() {
    std::lock_guard<std::mutex> lock(mailboxMutex_);
    return std::exchange(outcome_, std::nullopt);
}

void TrainingWorker::post(TrainProgress p) {
    {
        std::lock_guard<std::mutex> lock(mailboxMutex_);
        mailbox_.push_back(std::move(p));
    }
    emit progressPosted();
}

void TrainingWorker::finish(TrainOutcome o) {
    {
        std::lock_guard<std::mutex> lock(mailboxMutex_);
        outcome_ = std::move(o);
    }
    emit finished();
    returned_.store(true, std::memory_order_release);
}

void TrainingWorker::run() {
    // The worker's own connection: SQLite connections stay on the thread that opened them.
    std::unique_ptr<Store> store;
    std::string err;
    if (!databasePath_.isEmpty()) {
        store = Store::open(databasePath_.toStdString(), Store::Mode::ReadWrite, err);
        if (!store) {
            TrainOutcome o;
            o.status = TrainStatus::Failed;
            o.message = err;
            finish(o);
            return;
        }
    }
    TrainingSession session(scenario_, cfg_, checkpoint_.toStdString(), store.get());
    TrainHooks hooks;
    hooks.cancel = [this] { return cancel_.load(); };
    hooks.paused = [this] { return paused_.load(); };
    hooks.keepTrajectories = true;
    hooks.progress = [this](const TrainProgress& p) {
        // The trail is for drawing: at most ~20 per second cross the thread boundary.
        const auto now = std::chrono::steady_clock::now();
        if (now - lastTrail_ < std::chrono::milliseconds(50) && !p.evaluated && p.episode != p.episodes) {
            TrainProgress light = p;
            light.trajectory.clear();
            post(std::move(light));
            return;
        }
        lastTrail_ = now;
        post(p);
    };
    finish(session.run(hooks));
}

}  // namespace seeker::ui
