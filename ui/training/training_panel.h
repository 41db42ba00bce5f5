#pragma once
// Live training: a policy for the open map (DDPG or TD3) or the generalist on random missions;
// configure a run, start, pause, resume and cancel it while it trains in a worker thread; watch
// its curves, its progress with steps per second and ETA, and its training episodes flown again
// in a live view with the belief over the targets as a heat map (and, for the open map, the
// path on the editor's map). Past runs reopen from the database with their curves redrawn.
#include <QElapsedTimer>
#include <QThread>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <vector>

#include "agent/generalist_config.h"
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
class QCheckBox;
class QStackedWidget;

namespace seeker {
class Store;
}

namespace seeker::ui {

class ScenarioDocument;
class TrainingWorker;
class ChartFrame;
class ReplayPane;
class TrainingWorkerBase;

enum class TrainMode { ThisMap, Generalist };

class TrainingPanel : public QWidget {
    Q_OBJECT
public:
    TrainingPanel(ScenarioDocument* doc, QString databasePath, QWidget* parent = nullptr);
    ~TrainingPanel() override;

    // Starts a run of the open scenario (false with a reason when it cannot start).
    bool start(const TrainConfig& cfg, const QString& checkpoint, QString& error);
    // Starts the generalist (to policy, its checkpoint at checkpoint or, when empty, at
    // defaultGeneralistCheckpoint(policy); resume continues that checkpoint).
    bool startGeneralist(const GeneralistConfig& cfg, const QString& policy, bool resume, QString& error, const QString& checkpoint = {});
    void setMode(TrainMode m);
    TrainMode mode() const;
    GeneralistConfig generalistConfigFromForm() const;
    ReplayPane* liveView() const { return live_; }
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
    bool showRun(qint64 runId);               // redraw a past run's curves from the database
    QString policyOfRun(qint64 runId) const;  // its checkpoint, empty when none was recorded
    void refreshRuns();

signals:
    void trailChanged(const std::vector<Vec2>& uavPath);
    void trainingFinished(const seeker::TrainOutcome& outcome);
    // A past run's policy file, chosen to fly elsewhere (double-click in the past runs).
    void policyChosen(const QString& path);
    // The policy a training just completed: offered to the comparison, not swapped in.
    void policyTrained(const QString& path);
    void progressed(const seeker::TrainProgress& p);
    void generalistProgressed(const seeker::GeneralistProgress& p);

private:
    void onProgress(const TrainProgress& p);
    void onGeneralistProgress(const GeneralistProgress& p);
    void launch(TrainingWorkerBase* worker, int64_t total, const QString& policy);
    void drain();
    void applyMode();
    void onStartClicked();
    // Shows a training episode in the live view when it is free (the last one played out).
    bool offerLive(const Scenario& s, uint64_t seed, const std::vector<Action>& actions, const QString& title);
    void advanceLive();
    QWidget* buildGeneralistSettings();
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
    TrainingWorkerBase* worker_ = nullptr;
    Scenario trainingScenario_;       // the open map as it was when its training started
    quint64 trainingGeneration_ = 0;  // and which document it was (ScenarioDocument::generation)

    QSpinBox *episodes_, *seed_, *hidden_;
    QComboBox *algorithm_, *reward_;
    QDoubleSpinBox *actorLr_, *criticLr_, *epsStart_, *epsMin_, *epsDecay_;
    QSpinBox *warmup_, *evalEvery_;
    QLineEdit* checkpoint_;
    QComboBox* mode_;
    QStackedWidget* settingsPages_;
    QSpinBox *genSteps_, *genSeed_, *genThreads_;
    QDoubleSpinBox* genHours_;
    QLineEdit* genPolicy_;
    QLabel* genCheckpoint_;
    QCheckBox* genResume_;
    ReplayPane* live_ = nullptr;
    QTimer liveTimer_;
    bool liveIdle_ = true;
    QString liveEndNote_;  // set when the run ends: the live view's last episode is shown to its end
    void finishLive();
    int liveHold_ = 0;
    QString runningCheckpoint_;  // the policy file of the run in progress
    QPushButton *startButton_, *pauseButton_, *cancelButton_;
    QProgressBar* progress_;
    QLabel* status_;
    QListWidget* runs_;
    QLineSeries *reward_s_, *rewardAvg_s_, *eval_s_, *critic_s_, *actor_s_, *eps_s_;
    std::vector<double> recentRewards_;
    QString lastValidation_;  // the generalist's last validation, by family: "; last 82.3 % (55 x 55 97.9 %, real-scale 66.7 %)"
    std::vector<std::unique_ptr<ChartFrame>> frames_;  // one per chart

    QTimer ticker_;  // measures the event loop's lateness while training
    QElapsedTimer tickClock_;
    std::vector<double> latency_;
};

}  // namespace seeker::ui
