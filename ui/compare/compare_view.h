#pragma once
// Side by side: a trained policy (DDPG) and the Dijkstra benchmark flying the same seed in
// lockstep (play, pause, step, scrub, speed), with fields of observation, target trails, visits
// and hits; and a batch comparison over N seeds in Table II's layout, whose rows open that
// episode in the maps. The batch runs in a worker thread; its results are stored as a run.
#include <QFutureWatcher>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

#include "eval/compare.h"
#include "eval/evaluate.h"
#include "replay/replay_pane.h"

class QGraphicsView;
class QGraphicsScene;
class QLabel;
class QLayout;
class QLineEdit;
class QPushButton;
class QSlider;
class QSpinBox;
class QComboBox;
class QTableWidget;
class QGraphicsEllipseItem;
class QGraphicsPathItem;
class QGraphicsPixmapItem;
class QGraphicsPolygonItem;

namespace seeker::ui {

class ScenarioDocument;

struct ComparisonResult {
    Scenario scenario;
    EvalResult ddpg, bench;         // the policy, then the planner it is measured against
    std::string generalist;         // the file a learned planner flew (empty: the shipped one, or none)
    std::optional<PaperRow> paper;  // the paper's row for its benchmark on its own map, unedited
    Verdict verdict;
    std::string error;
};

class CompareView : public QWidget {
    Q_OBJECT
public:
    CompareView(ScenarioDocument* doc, QString databasePath, QWidget* parent = nullptr);
    ~CompareView() override;
    // In its dock's scroll area: the visible height, not the preferred one (as TrainingPanel).
    bool hasHeightForWidth() const override { return false; }

    // Runs the batch comparison (synchronously when wait is true, for tests and the CLI's twin).
    bool compare(const QString& policyFile, uint64_t seed, int episodes, QString& error, bool wait = false);
    const std::optional<ComparisonResult>& result() const { return result_; }
    void showEpisode(int index);
    void setPolicyFile(const QString& path);
    // A policy just trained: offered above the comparison ("Compare with it"), the policy field
    // left as the operator set it until they accept.
    void offerPolicy(const QString& path);
    QString offeredPolicy() const { return offered_; }
    QPushButton* offerButton() const { return offerUse_; }
    // Shown beside it when the file is a generalist: the learned planners fly it from now on
    // (Tools > Generalist file...), and learnedFileChosen is emitted.
    QPushButton* offerLearnedButton() const { return offerLearned_; }
    // The planner the policy is measured against (a name makePlanner knows); dijkstra by default.
    void setPlanner(const QString& name);
    QString planner() const;
    QString verdictText() const;
    QString statusText() const;
    bool running() const { return watcher_ != nullptr; }
    QString policyFile() const;
    void setStep(int t);
    int step() const { return step_; }
    int stepCount() const;
    QString readout(int pane) const;
    QTableWidget* summaryTable() const { return summary_; }
    ReplayPane* pane(int i) const { return i == 0 ? left_ : right_; }
    // The two replays in a window of their own, as large as the operator makes it (the dock's
    // are as tall as the dock); they follow the dock's episode, step and belief. Null until opened.
    void openLargeReplays();
    QWidget* largeReplays() const { return large_; }
    ReplayPane* largePane(int i) const { return i == 0 ? bigLeft_ : bigRight_; }
    QTableWidget* episodeTable() const { return episodes_; }

signals:
    void comparisonFinished();
    void learnedFileChosen(const QString& path);

private:
    // A finished comparison of the document of `generation`: shown only if that is still the open one.
    void onFinished(ComparisonResult r, quint64 generation);
    QString storeResult(const ComparisonResult& r) const;  // ", stored as run N" or why not
    void clearResult(const QString& status);
    // The constructor's parts, top to bottom.
    QLayout* buildControls();
    QWidget* buildOfferBar();
    QLayout* buildPlayer();
    QWidget* buildPanes();
    void connectPlayer();
    QWidget* offerBar_ = nullptr;
    QLabel* offerText_ = nullptr;
    QPushButton* offerUse_ = nullptr;
    QPushButton* offerLearned_ = nullptr;
    QString offered_;
    void fillTables();

    ScenarioDocument* doc_;
    QString databasePath_;
    QLineEdit* policy_;
    QSpinBox *seed_, *count_;
    QPushButton *run_, *play_, *stepButton_;
    QSlider* timeline_;
    QComboBox *speed_, *planner_;
    QLabel *frame_, *status_, *verdict_;
    ReplayPane *left_, *right_;
    QWidget* large_ = nullptr;
    ReplayPane *bigLeft_ = nullptr, *bigRight_ = nullptr;
    // The dock's two panes and, when open, the large window's.
    std::vector<ReplayPane*> panes() const;
    QTableWidget *summary_, *episodes_;
    QTimer player_;
    int step_ = 0;
    int episode_ = 0;
    std::optional<ComparisonResult> result_;
    QFutureWatcher<ComparisonResult>* watcher_ = nullptr;
};

}  // namespace seeker::ui
