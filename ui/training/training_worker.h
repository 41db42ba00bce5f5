#pragma once
// The bridge between the GUI and a training run: a worker lives on its own QThread and runs
// the engine's training there (a per-map TrainingSession, or the generalist's trainer).
// Snapshots of the progress go into a mailbox (a queue under a std::mutex) and a queued signal
// tells the GUI to take them; the GUI steers the run through atomics (cancel, pause). Nothing
// mutable is shared, and every hand-off is one that ThreadSanitizer can see: Qt's own queue is
// locked inside libQt6Core, where it cannot.
#include <QObject>
#include <QString>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "agent/session.h"
#include "agent/train_config.h"

namespace seeker {
class Store;
}

namespace seeker::ui {

// Snapshots posted by one thread, taken by another, oldest first.
template <class T> class Mailbox {
public:
    void put(T v) {
        std::lock_guard<std::mutex> lock(m_);
        items_.push_back(std::move(v));
    }
    std::vector<T> take() {
        std::lock_guard<std::mutex> lock(m_);
        std::vector<T> out;
        out.swap(items_);
        return out;
    }

private:
    std::mutex m_;
    std::vector<T> items_;
};

class TrainingWorkerBase : public QObject {
    Q_OBJECT
public:
    // Thread-safe: called from the GUI thread while run() works on the worker's.
    void requestCancel() { cancel_ = true; }
    void setPaused(bool on) { paused_ = on; }
    bool paused() const { return paused_; }
    // The run's outcome, once finished() has been emitted.
    std::optional<TrainOutcome> takeOutcome();
    // True once run() has returned: the GUI thread deletes the worker only then.
    bool hasReturned() const { return returned_.load(std::memory_order_acquire); }

public slots:
    virtual void run() = 0;

signals:
    void progressPosted();  // something waits in the mailbox
    void finished();        // the outcome waits in takeOutcome(); run() is about to return

protected:
    void finish(TrainOutcome o);
    // At most ~20 per second of the snapshots that carry an episode cross the thread boundary.
    bool trailDue();
    // The run's database on this thread (none for an empty path); false when it cannot be
    // opened, the run then finished as failed with the reason.
    bool openStore(const QString& path, std::unique_ptr<Store>& store);
    std::atomic<bool> cancel_{false}, paused_{false}, returned_{false};

private:
    std::chrono::steady_clock::time_point lastTrail_{};
    std::mutex outcomeMutex_;
    std::optional<TrainOutcome> outcome_;
};

// A policy for one map (DDPG or TD3), its run recorded in the database.
class TrainingWorker : public TrainingWorkerBase {
    Q_OBJECT
public:
    TrainingWorker(const Scenario& scenario, const TrainConfig& cfg, const QString& checkpoint, const QString& databasePath);
    std::vector<TrainProgress> takeProgress() { return mailbox_.take(); }
    void run() override;

private:
    Scenario scenario_;
    TrainConfig cfg_;
    QString checkpoint_, databasePath_;
    Mailbox<TrainProgress> mailbox_;
};

// The generalist on random missions (docs/agent.md), its last training episode kept for the
// live view, the run recorded in the database; resumable from its checkpoint.
class GeneralistWorker : public TrainingWorkerBase {
    Q_OBJECT
public:
    GeneralistWorker(const GeneralistConfig& cfg, const QString& policy, const QString& checkpoint, bool resume, const QString& databasePath);
    std::vector<GeneralistProgress> takeProgress() { return mailbox_.take(); }
    void run() override;

private:
    GeneralistConfig cfg_;
    QString policy_, checkpoint_, databasePath_;
    bool resume_;
    Mailbox<GeneralistProgress> mailbox_;
};

}  // namespace seeker::ui
