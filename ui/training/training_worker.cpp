#include "training/training_worker.h"

#include "store/store.h"

namespace seeker::ui {

std::optional<TrainOutcome> TrainingWorkerBase::takeOutcome() {
    std::lock_guard<std::mutex> lock(outcomeMutex_);
    return std::exchange(outcome_, std::nullopt);
}

void TrainingWorkerBase::finish(TrainOutcome o) {
    {
        std::lock_guard<std::mutex> lock(outcomeMutex_);
        outcome_ = std::move(o);
    }
    emit finished();
    returned_.store(true, std::memory_order_release);
}

bool TrainingWorkerBase::openStore(const QString& path, std::unique_ptr<Store>& store) {
    // The worker's own connection: SQLite connections stay on the thread that opened them.
    if (path.isEmpty()) return true;
    Status err;
    store = Store::open(path.toStdString(), Store::Mode::ReadWrite, err);
    if (store) return true;
    TrainOutcome o;
    o.status = TrainStatus::Failed;
    o.message = err.error;
    finish(o);
    return false;
}

bool TrainingWorkerBase::trailDue() {
    const auto now = std::chrono::steady_clock::now();
    if (now - lastTrail_ < std::chrono::milliseconds(50)) return false;
    lastTrail_ = now;
    return true;
}

TrainingWorker::TrainingWorker(const Scenario& scenario, const TrainConfig& cfg, const QString& checkpoint, const QString& databasePath)
    : scenario_(scenario), cfg_(cfg), checkpoint_(checkpoint), databasePath_(databasePath) {}

void TrainingWorker::run() {
    std::unique_ptr<Store> store;
    if (!openStore(databasePath_, store)) return;
    TrainingSession session(scenario_, cfg_, checkpoint_.toStdString(), store.get());
    TrainHooks hooks;
    hooks.cancel = [this] { return cancel_.load(); };
    hooks.paused = [this] { return paused_.load(); };
    hooks.keepTrajectories = true;
    hooks.progress = [this](const TrainProgress& p) {
        if (p.evaluated || p.episode == p.episodes || trailDue())
            mailbox_.put(p);
        else {  // the figures only: the path and the moves are for drawing
            TrainProgress light = p;
            light.trajectory.clear();
            light.actions.clear();
            mailbox_.put(std::move(light));
        }
        emit progressPosted();
    };
    finish(session.run(hooks));
}

GeneralistWorker::GeneralistWorker(const GeneralistConfig& cfg, const QString& policy, const QString& checkpoint, bool resume,
                                   const QString& databasePath)
    : cfg_(cfg), policy_(policy), checkpoint_(checkpoint), databasePath_(databasePath), resume_(resume) {}

void GeneralistWorker::run() {
    std::unique_ptr<Store> store;
    if (!openStore(databasePath_, store)) return;
    GeneralistHooks hooks;
    hooks.store = store.get();
    hooks.cancel = [this] { return cancel_.load(); };
    hooks.paused = [this] { return paused_.load(); };
    hooks.liveEpisodes = true;
    hooks.reportEvery = 200;
    hooks.progress = [this](const GeneralistProgress& p) {
        GeneralistProgress q = p;
        if (!p.evaluated && !trailDue()) q.live.reset();
        mailbox_.put(std::move(q));
        emit progressPosted();
    };
    const std::string command =
        "seeker (desktop): train the generalist, seed " + std::to_string(cfg_.seed) + ", " + std::to_string(cfg_.steps) + " steps";
    finish(trainGeneralist(cfg_, policy_.toStdString(), checkpoint_.toStdString(), resume_, command, hooks));
}

}  // namespace seeker::ui
