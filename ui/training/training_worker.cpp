#include "training/training_worker.h"

#include "store/store.h"

namespace seeker::ui {

TrainingWorker::TrainingWorker(const Scenario& scenario, const TrainConfig& cfg, const QString& checkpoint, const QString& databasePath)
    : scenario_(scenario), cfg_(cfg), checkpoint_(checkpoint), databasePath_(databasePath) {
    static const int registered = [] {
        qRegisterMetaType<seeker::TrainProgress>();
        qRegisterMetaType<seeker::TrainOutcome>();
        return 0;
    }();
    (void)registered;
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
            emit finished(o);
            returned_.store(true, std::memory_order_release);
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
            emit progress(light);
            return;
        }
        lastTrail_ = now;
        emit progress(p);
    };
    const TrainOutcome outcome = session.run(hooks);
    emit finished(outcome);
    returned_.store(true, std::memory_order_release);
}

}  // namespace seeker::ui
