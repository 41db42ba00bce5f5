#pragma once
// The bridge between the GUI and a training run: the worker lives on its own QThread and runs
// the engine's TrainingSession there; the GUI gets copies of the progress through queued
// signals and steers the run through atomics (cancel, pause). Nothing mutable is shared.
#include <QObject>
#include <QString>

#include <atomic>
#include <chrono>

#include "agent/session.h"
#include "agent/train_config.h"
#include "training/train_metatypes.h"

namespace seeker::ui {

class TrainingWorker : public QObject {
    Q_OBJECT
public:
    TrainingWorker(const Scenario& scenario, const TrainConfig& cfg, const QString& checkpoint, const QString& databasePath);

    // Thread-safe: called from the GUI thread while run() works on the worker's.
    void requestCancel() { cancel_ = true; }
    void setPaused(bool on) { paused_ = on; }
    bool paused() const { return paused_; }
    // True once run() has returned: the GUI thread deletes the worker only then. (The flag is
    // also the hand-off ThreadSanitizer can see; QThread::wait's own is inside Qt.)
    bool hasReturned() const { return returned_.load(std::memory_order_acquire); }

public slots:
    void run();

signals:
    void progress(const seeker::TrainProgress& p);
    void finished(const seeker::TrainOutcome& o);

private:
    Scenario scenario_;
    TrainConfig cfg_;
    QString checkpoint_, databasePath_;
    std::atomic<bool> cancel_{false}, paused_{false}, returned_{false};
    std::chrono::steady_clock::time_point lastTrail_{};
};

}  // namespace seeker::ui
