#pragma once
// Several planners at once (issue 29): the benchmark's table in the desktop, every checked
// planner (classical and learned) flown on the same seeds of the open mission in a worker thread,
// with progress and the time left; any two rows replayed side by side on one episode. The same
// rows as `seeker-cli benchmark` (eval/benchmark.h); the run is stored as a benchmark run.
#include <QFutureWatcher>
#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>

#include "eval/benchmark.h"
#include "replay/replay_pane.h"

class QComboBox;
class QLabel;
class QLayout;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableWidget;

namespace seeker::ui {

class ScenarioDocument;

struct BenchmarkOutcome {
    Scenario scenario;
    BenchmarkTable table;
    std::string generalist;  // the file the learned planners flew (empty: the shipped one)
    std::string error;
};

class BenchmarkView : public QWidget {
    Q_OBJECT
public:
    BenchmarkView(ScenarioDocument* doc, QString databasePath, QWidget* parent = nullptr);
    ~BenchmarkView() override;
    bool hasHeightForWidth() const override { return false; }

    // The planners checked (names makeAnyPlanner knows).
    QStringList planners() const;
    void setPlanners(const QStringList& names);
    // Flies them (synchronously when wait, for tests); false with the reason when it cannot start.
    bool run(uint64_t seed, int episodes, QString& error, bool wait = false);
    void cancel();
    bool running() const { return watcher_ != nullptr; }
    const std::optional<BenchmarkOutcome>& outcome() const { return outcome_; }
    QTableWidget* table() const { return table_; }
    QString statusText() const;
    // Replays rows a and b of the table on episode k (0-based) side by side.
    bool replay(int a, int b, int episode);
    ReplayPane* pane(int i) const { return i == 0 ? left_ : right_; }

signals:
    void benchmarkFinished();

private:
    QLayout* buildControls();  // the constructor's parts, top to bottom
    QWidget* buildResults();
    void onFinished(BenchmarkOutcome o, quint64 generation);
    void fillTable();
    void fillReplayChoices();
    void showStep(int t);
    QString storeResult(const BenchmarkOutcome& o) const;

    ScenarioDocument* doc_;
    QString databasePath_;
    QListWidget* list_;
    QSpinBox *seed_, *count_, *episode_;
    QPushButton *run_, *cancel_, *replayButton_;
    QComboBox *rowA_, *rowB_;
    QLabel* status_;
    QTableWidget* table_;
    ReplayPane *left_, *right_;
    QSlider* timeline_;
    QFutureWatcher<BenchmarkOutcome>* watcher_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancelled_;
    std::optional<BenchmarkOutcome> outcome_;
};

}  // namespace seeker::ui
