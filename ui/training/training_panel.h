#pragma once
// Live training: configure a run, start, pause, resume and cancel it while it trains in a worker
// thread; watch its curves (reward and moving average, evaluation success, losses, epsilon), its
// progress with steps per second and ETA, and the current episode's path on the map. Past runs
// reopen from the database with their curves redrawn.
#include <QElapsedTimer>
#include <QThread>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <vector>

#include "agent/train_config.h"
#include "agent/train_types.h"
#include "training/train_metatypes.h"

class QChart;
class QLineSeries;
class QFormLayout;
class QGridLayout;
class QVBoxLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QDoubleSpinBox;
class QComboBox;
class QLineEdit;
class QListWidget;

namespace seeker {
class Store;
}

namespace seeker::ui {

class ScenarioDocument;
class TrainingWorker;
class ChartFrame;

class TrainingPanel : public QWidget {
    Q_OBJECT
public:
    TrainingPanel(ScenarioDocument* doc, QString databasePath, QWidget* parent = nullptr);
    ~TrainingPanel() override;

    // Starts a run of the open scenario (false with a reason when it cannot start).
    bool start(const TrainConfig& cfg, const QString& checkpoint, QString& error);
    void setPaused(bool on);
    void cancel();
    // Cancels a running training and waits for its worker (it saves its checkpoint and run row).
    void shutdown();
    bool isRunning() const { return thread_ != nullptr; }
    TrainConfig configFromForm() const;
    // Never sized by height-for-width: in its dock's scroll area the panel takes the visible
    // height (Start and the charts in sight), not the preferred one (label_lines.h).
    bool hasHeightForWidth() const override { return false; }

    // For tests and the latency benchmark.
    int pointCount(const QString& series) const;
    double latencyP99Ms() const;
    const std::vector<double>& latencySamplesMs() const { return latency_; }
    bool showRun(qint64 runId);  // redraw a past run's curves from the database
    QString policyOfRun(qint64 runId) const;  // its checkpoint, empty when none was recorded
    void refreshRuns();

signals:
    void trailChanged(const std::vector<Vec2>& uavPath);
    void trainingFinished(const seeker::TrainOutcome& outcome);
    // A policy file chosen to fly elsewhere (a past run's, or the one just trained).
    void policyChosen(const QString& path);
    void progressed(const seeker::TrainProgress& p);

private:
    void onProgress(const TrainProgress& p);
    void onFinished(const TrainOutcome& o);
    void clearCharts();
    void append(QLineSeries* s, double x, double y);
    QWidget* makeChart(const QString& title, const QString& yTitle, std::vector<QLineSeries*> series, bool percent);
    QFormLayout* buildSettings();
    void buildControls(QVBoxLayout* v);
    QGridLayout* buildCharts();
    void connectSignals();

    ScenarioDocument* doc_;
    QString databasePath_;
    std::unique_ptr<Store> reader_;
    QThread* thread_ = nullptr;
    TrainingWorker* worker_ = nullptr;

    QSpinBox *episodes_, *seed_, *hidden_;
    QComboBox *algorithm_, *reward_;
    QDoubleSpinBox *actorLr_, *criticLr_, *epsStart_, *epsMin_, *epsDecay_;
    QSpinBox *warmup_, *evalEvery_;
    QLineEdit* checkpoint_;
    QString runningCheckpoint_;  // the policy file of the run in progress
    QPushButton *startButton_, *pauseButton_, *cancelButton_;
    QProgressBar* progress_;
    QLabel* status_;
    QListWidget* runs_;
    QLineSeries *reward_s_, *rewardAvg_s_, *eval_s_, *critic_s_, *actor_s_, *eps_s_;
    std::vector<double> recentRewards_;
    std::vector<std::unique_ptr<ChartFrame>> frames_;  // one per chart

    QTimer ticker_;  // measures the event loop's lateness while training
    QElapsedTimer tickClock_;
    std::vector<double> latency_;
};

}  // namespace seeker::ui
