#pragma once
// The bridge between the GUI and a training run: the worker lives on its own QThread and runs
// the engine's TrainingSession there. Snapshots of the progress go into a mailbox (a queue under
// a std::mutex) and a queued signal tells the GUI to take them; the GUI steers the run through
// atomics (cancel, pause). Nothing mutable is shared, and every hand-off is one that
// ThreadSanitizer can see: Qt's own queue is locked inside libQt6Core, where it cannot.
#include <QObject>
#include <QString>

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <vector>

#include "agent/session.h"
#include "agent/train_config.h"

namespace seeker::ui {

class TrainingWorker : public QObject {
    Q_OBJECT
public:
    TrainingWorker(const Scenario& scenario, const TrainConfig& cfg, const QString& checkpoint, const QString& databasePath);

    // Thread-safe: called from the GUI thread while run() works on the worker's.
    void requestCancel() { cancel_ = true; }
    void setPaused(bool on) { paused_ = on; }
    bool paused() const { return paused_; }
    // The snapshots posted since the last call, oldest first (after progressPosted).
    std::vector<TrainProgress> takeProgress();
    // The run's outcome, once finished() has been emitted.
    std::optional<TrainOutcome> takeOutcome();
    // True once run() has returned: the GUI thread deletes the worker only then.
    bool hasReturned() const { return returned_.load(std::memory_order_acquire); }

public slots:
    void run();

signals:
    void progressPosted();  // something waits in takeProgress()
    void finished();        // the outcome waits in takeOutcome(); run() is about to return

private:
    void post(TrainProgress p);
    void finish(TrainOutcome o);

    Scenario scenario_;
    TrainConfig cfg_;
    QString checkpoint_, databasePath_;
    std::atomic<bool> cancel_{false}, paused_{false}, returned_{false};
    std::chrono::steady_clock::time_point lastTrail_{};
    std::mutex mailboxMutex_;
    std::vector<TrainProgress> mailbox_;
    std::optional<TrainOutcome> outcome_;
};

}  // namespace seeker::ui
