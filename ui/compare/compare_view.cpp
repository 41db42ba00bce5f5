#include "compare/compare_view.h"
#include "scenario/describe.h"

#include "generalist_setting.h"
#include "label_lines.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSlider>
#include <QSplitter>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include <cmath>

#include <nlohmann/json.hpp>

#include "agent/session.h"
#include "draw/qt_scene_painter.h"
#include "core/install_paths.h"
#include "editor/scenario_document.h"
#include "eval/paper_results.h"
#include "eval/record.h"
#include "geometry/shape.h"
#include "sensing/detection.h"
#include "store/store.h"

namespace seeker::ui {

namespace {

// Both planners on the same seeds, in whatever thread calls it.
// The planners a policy can be measured against, with what the operator reads.
const std::pair<const char*, const char*> kPlanners[] = {
    {"dijkstra", "Dijkstra (the paper's benchmark, knows everything)"},
    {"oracle", "Oracle (knows everything, fewest steps)"},
    {"lawnmower", "Lawnmower sweep"},
    {"expanding-square", "Expanding square"},
    {"belief-greedy", "Belief-greedy"},
    {"belief-lookahead", "Belief look-ahead (tours across the field)"},
    {"random", "Random flight"},
    {"generalist", "Generalist (learned, alone)"},
    {"generalist-lookahead", "Generalist look-ahead (guided search)"},
};

// generalist: the file a learned planner flies (empty: the shipped one).
ComparisonResult runComparison(Scenario s, std::string policy, std::string planner, std::string generalist, uint64_t seed, int episodes) {
    ComparisonResult r;
    r.scenario = s;
    r.generalist = generalist;
    if (s.teamSize() > 1) {
        r.error = oneUavRefusal(s, "a comparison", "the Planners dock flies the team planners side by side");
        return r;
    }
    Environment env(s);
    Status err;
    auto ddpg = makeTrainedPolicy(policy, env, err);
    if (!ddpg) {
        r.error = err.error;
        return r;
    }
    auto bench = makeAnyPlanner(planner, env, err, generalist);  // refuses a team mission with a sentence
    if (!bench) {
        r.error = err.error;
        return r;
    }
    EvalConfig cfg;
    cfg.episodes = episodes;
    cfg.seed = seed;
    cfg.keepTraces = true;
    Comparison c = compareOnSameSeeds(s, env, *ddpg, *bench, cfg);
    r.ddpg = std::move(c.first);
    r.bench = std::move(c.second);
    r.paper = c.paper;
    r.verdict = c.verdict;
    return r;
}
}  // namespace

namespace {
constexpr int kReplayRates[] = {2, 5, 10, 25};  // steps a second, as the speed box lists them
}  // namespace

CompareView::CompareView(ScenarioDocument* doc, QString databasePath, QWidget* parent)
    : QWidget(parent), doc_(doc), databasePath_(std::move(databasePath)) {
    auto* v = new QVBoxLayout(this);
    v->addLayout(buildControls());
    v->addWidget(buildOfferBar());
    v->addLayout(buildPlayer());
    verdict_ = new LinesLabel({}, 3);
    verdict_->setStyleSheet("font-weight: bold");
    v->addWidget(verdict_);
    v->addWidget(buildPanes(), 1);
    status_ = new LinesLabel("Choose a trained policy and press Compare.", 2);
    v->addWidget(status_);
    connectPlayer();
    connect(episodes_, &QTableWidget::cellClicked, this, [this](int row, int) { showEpisode(row); });
    // Another mission: the previous one's comparison is not shown over it.
    connect(doc_, &ScenarioDocument::replaced, this,
            [this] { clearResult(watcher_ ? "A comparison of the previous mission is still running: it will be stored, not shown here." : ""); });
}

// The policy, the planner it is compared with, the seeds and the Compare button.
QLayout* CompareView::buildControls() {
    auto* top = new QHBoxLayout;
    policy_ = new QLineEdit;
    policy_->setPlaceholderText("a trained policy file");
    // The shipped generalist flies any map at once: the default until the operator picks another.
    if (QFileInfo::exists(QString::fromStdString(shippedGeneralistPolicy()))) policy_->setText(QString::fromStdString(shippedGeneralistPolicy()));
    auto* browse = new QPushButton("...");
    seed_ = new QSpinBox;
    seed_->setRange(0, 2000000000);
    seed_->setValue(1);
    count_ = new QSpinBox;
    count_->setRange(1, 10000);
    count_->setValue(20);
    run_ = new QPushButton("Compare");
    planner_ = new QComboBox;
    for (const auto& [name, label] : kPlanners) planner_->addItem(label, QString(name));
    top->addWidget(new QLabel("policy"));
    top->addWidget(policy_, 1);
    top->addWidget(browse);
    top->addWidget(new QLabel("against"));
    top->addWidget(planner_);
    top->addWidget(new QLabel("first seed"));
    top->addWidget(seed_);
    top->addWidget(new QLabel("episodes"));
    top->addWidget(count_);
    top->addWidget(run_);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getOpenFileName(this, "Trained policy", {}, "Seeker checkpoints (*.ckpt);;All files (*)");
        if (!f.isEmpty()) policy_->setText(f);
    });
    connect(run_, &QPushButton::clicked, this, [this] {
        QString err;
        if (!compare(policy_->text(), uint64_t(seed_->value()), count_->value(), err)) QMessageBox::warning(this, "Comparison", err);
    });
    return top;
}

// A policy just trained is offered, not swapped in (issue 29).
QWidget* CompareView::buildOfferBar() {
    offerBar_ = new QWidget;
    offerBar_->setObjectName("compare.offer");
    auto* offer = new QHBoxLayout(offerBar_);
    offer->setContentsMargins(0, 0, 0, 0);
    offerText_ = new QLabel;
    offerUse_ = new QPushButton("Compare with it");
    offerLearned_ = new QPushButton("Learned planners fly it");
    offerLearned_->setToolTip(
        "generalist and generalist-lookahead fly this file from now on, in the Flight panel and the Planners dock "
        "(Tools > Generalist file...)");
    auto* dismiss = new QPushButton("Dismiss");
    offer->addWidget(offerText_, 1);
    offer->addWidget(offerUse_);
    offer->addWidget(offerLearned_);
    offer->addWidget(dismiss);
    offerBar_->hide();
    connect(offerUse_, &QPushButton::clicked, this, [this] {
        policy_->setText(offered_);
        offered_.clear();
        offerBar_->hide();
    });
    connect(offerLearned_, &QPushButton::clicked, this, [this] {
        QString why;
        if (!chooseGeneralistFile(offered_, why)) return void(offerText_->setText("Not taken by the learned planners: " + why));
        offerLearned_->hide();
        offerText_->setText("The learned planners now fly " + QFileInfo(offered_).fileName() + ".");
        emit learnedFileChosen(offered_);
    });
    connect(dismiss, &QPushButton::clicked, this, [this] {
        offered_.clear();
        offerBar_->hide();
    });
    return offerBar_;
}

// The replay's controls, in sight in a short dock.
QLayout* CompareView::buildPlayer() {
    auto* player = new QHBoxLayout;
    play_ = new QPushButton("Play");
    stepButton_ = new QPushButton("Step");
    timeline_ = new QSlider(Qt::Horizontal);
    speed_ = new QComboBox;
    for (int rate : kReplayRates) speed_->addItem(QString("%1 steps/s").arg(rate));
    speed_->setCurrentIndex(1);
    frame_ = new QLabel("step 0");
    player->addWidget(play_);
    player->addWidget(stepButton_);
    player->addWidget(timeline_, 1);
    player->addWidget(frame_);
    player->addWidget(speed_);
    auto* belief = new QCheckBox("Belief");
    belief->setObjectName("replay.belief");
    belief->setChecked(true);
    belief->setToolTip("Show where the targets may be, as the UAV believed at each step (a heat map)");
    connect(belief, &QCheckBox::toggled, this, [this](bool on) {
        for (ReplayPane* p : panes()) p->setShowBelief(on);
    });
    player->addWidget(belief);
    auto* enlarge = new QPushButton("Large");
    enlarge->setObjectName("replay.large");
    enlarge->setToolTip("The two replays in a window of their own, as large as you make it");
    connect(enlarge, &QPushButton::clicked, this, &CompareView::openLargeReplays);
    player->addWidget(enlarge);
    return player;
}

// The two replays and the tables side by side, the shares the operator's to drag.
QWidget* CompareView::buildPanes() {
    auto* maps = new QSplitter(Qt::Horizontal);
    maps->setObjectName("compare.splitter");
    maps->setChildrenCollapsible(false);
    left_ = new ReplayPane("Policy");
    right_ = new ReplayPane(QString(kPlanners[0].second));
    maps->addWidget(left_);
    maps->addWidget(right_);
    connect(planner_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int) { right_->setTitle(planner_->currentText()); });
    // The summary over the per-episode table, the divider the operator's to drag.
    auto* tables = new QSplitter(Qt::Vertical);
    tables->setObjectName("compare.tables");
    tables->setChildrenCollapsible(false);
    summary_ = new QTableWidget(0, 7);
    summary_->setHorizontalHeaderLabels({"planner", "success %", "all found %", "path", "steps", "hits/ep", "hit % steps"});
    summary_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    summary_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    episodes_ = new QTableWidget(0, 9);
    episodes_->setHorizontalHeaderLabels({"seed", "policy: visited %", "path", "steps", "hits", "planner: visited %", "path", "steps", "hits"});
    episodes_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    episodes_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    episodes_->setSelectionBehavior(QAbstractItemView::SelectRows);
    tables->addWidget(summary_);
    tables->addWidget(episodes_);
    tables->setStretchFactor(0, 1), tables->setStretchFactor(1, 2);
    maps->addWidget(tables);
    maps->setStretchFactor(0, 2), maps->setStretchFactor(1, 2), maps->setStretchFactor(2, 3);
    maps->setSizes({2000, 2000, 3000});  // scaled to the width it gets
    return maps;
}

// Play, pause, step and the speed: the timer walks the timeline.
void CompareView::connectPlayer() {
    connect(timeline_, &QSlider::valueChanged, this, &CompareView::setStep);
    connect(stepButton_, &QPushButton::clicked, this, [this] { setStep(step_ + 1); });
    connect(play_, &QPushButton::clicked, this, [this] {
        if (player_.isActive()) {
            player_.stop();
            play_->setText("Play");
        } else {
            if (step_ >= stepCount()) setStep(0);
            player_.start(1000 / kReplayRates[speed_->currentIndex()]);
            play_->setText("Pause");
        }
    });
    connect(speed_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
        if (player_.isActive()) player_.setInterval(1000 / kReplayRates[i]);
    });
    connect(&player_, &QTimer::timeout, this, [this] {
        if (step_ >= stepCount()) {
            player_.stop();
            play_->setText("Play");
            return;
        }
        setStep(step_ + 1);
    });
}

void CompareView::clearResult(const QString& status) {
    player_.stop();
    result_.reset();
    summary_->setRowCount(0);
    episodes_->setRowCount(0);
    verdict_->setText({});
    for (ReplayPane* p : panes()) p->clear();
    step_ = 0;
    timeline_->blockSignals(true);
    timeline_->setRange(0, 0);
    timeline_->blockSignals(false);
    status_->setText(status);
}

CompareView::~CompareView() {
    if (watcher_) watcher_->waitForFinished();
}

bool CompareView::compare(const QString& policyFile, uint64_t seed, int episodes, QString& error, bool wait) {
    if (watcher_) return error = "a comparison is already running", false;
    if (!doc_->isValid()) return error = "the scenario has problems (see the Validation panel)", false;
    if (policyFile.isEmpty()) return error = "choose a trained policy", false;
    policy_->setText(policyFile);
    const Scenario s = doc_->scenario();
    const quint64 generation = doc_->generation();
    // A learned planner flies the file chosen now (Tools > Generalist file...) to the comparison's end.
    const std::string generalist = generalistFileFor({planner().toStdString()});
    if (wait) {
        onFinished(runComparison(s, policyFile.toStdString(), planner().toStdString(), generalist, seed, episodes), generation);
        return result_ && result_->error.empty() ? true : (error = QString::fromStdString(result_ ? result_->error : "failed"), false);
    }
    status_->setText(QString("Flying %1 episodes with both planners...").arg(episodes));
    run_->setEnabled(false);
    watcher_ = new QFutureWatcher<ComparisonResult>(this);
    connect(watcher_, &QFutureWatcher<ComparisonResult>::finished, this, [this, generation] {
        ComparisonResult r = watcher_->result();
        watcher_->deleteLater();
        watcher_ = nullptr;
        run_->setEnabled(true);
        if (!r.error.empty() && generation == doc_->generation()) QMessageBox::warning(this, "Comparison", QString::fromStdString(r.error));
        onFinished(std::move(r), generation);
    });
    watcher_->setFuture(QtConcurrent::run(runComparison, s, policyFile.toStdString(), planner().toStdString(), generalist, seed, episodes));
    return true;
}

void CompareView::onFinished(ComparisonResult r, quint64 generation) {
    if (generation != doc_->generation()) {
        // Flown on a mission no longer open: stored with its own scenario, not shown over this one.
        if (r.error.empty()) status_->setText("The previous mission's comparison finished" + storeResult(r) + "; open that mission to see it.");
        return;
    }
    if (!r.error.empty()) {
        status_->setText("Comparison failed: " + QString::fromStdString(r.error));
        result_ = std::move(r);
        return;
    }
    result_ = std::move(r);
    left_->setTitle(QString::fromStdString(result_->ddpg.planner));  // "generalist", "ddpg", ...
    if (bigLeft_) bigLeft_->setTitle(left_->title()), bigRight_->setTitle(right_->title());
    fillTables();
    const QString stored = storeResult(*result_);
    status_->setText(QString("%1 episodes compared%2. Click an episode to replay it.").arg(result_->ddpg.episodes.size()).arg(stored));
    showEpisode(0);
    emit comparisonFinished();
}

QString CompareView::storeResult(const ComparisonResult& r) const {
    if (databasePath_.isEmpty()) return {};
    Status err;
    auto store = Store::open(databasePath_.toStdString(), Store::Mode::ReadWrite, err);
    int64_t runId = 0;
    // What the report's settings read: the policy, the planner it was measured against, how many
    // episodes from which seed.
    nlohmann::json config = {{"policy", policy_->text().toStdString()},
                             {"planner", r.bench.planner},
                             {"episodes", r.ddpg.episodes.size()},
                             {"seed", r.ddpg.seed},
                             {"source", "gui"}};
    if (!r.generalist.empty()) config["generalist"] = r.generalist;
    const std::string cfg = config.dump();
    if (store) err = recordEvaluation(*store, r.scenario, RunKind::Compare, r.ddpg.seed, cfg, {r.ddpg, r.bench}, runId);
    return err ? QString(", stored as run %1").arg(runId) : ", not stored: " + QString::fromStdString(err.error);
}

void CompareView::fillTables() {
    const auto& r = *result_;
    summary_->setRowCount(0);
    auto addRow = [&](const QString& name, double succ, double all, double path, double steps, double hits, double hitPct) {
        const int row = summary_->rowCount();
        summary_->insertRow(row);
        const QStringList cells = {name,
                                   QString::number(succ, 'f', 1),
                                   all < 0 ? "-" : QString::number(all, 'f', 1),
                                   QString::number(path, 'f', 2),
                                   QString::number(steps, 'f', 1),
                                   QString::number(hits, 'f', 2),
                                   hitPct < 0 ? "-" : QString::number(hitPct, 'f', 2)};
        for (int c = 0; c < cells.size(); ++c) summary_->setItem(row, c, new QTableWidgetItem(cells[c]));
    };
    for (const EvalResult* e : {&r.ddpg, &r.bench}) {
        const auto s = e->summary();
        addRow(QString::fromStdString(e->planner), s.successRate.mean, s.episodeSuccessRate.mean, s.pathLength.mean, s.steps.mean,
               s.obstacleHits.mean, s.hitPercentSteps.mean);
    }
    verdict_->setText(QString::fromStdString(r.verdict.sentence));
    if (const auto& p = r.paper) {
        addRow("paper DDPG", p->successDdpg, -1, p->pathDdpg, p->stepsDdpg, p->hitsDdpg, -1);
        addRow("paper benchmark", p->successBench, -1, p->pathBench, p->stepsBench, p->hitsBench, -1);
    }
    episodes_->setRowCount(int(r.ddpg.episodes.size()));
    for (size_t k = 0; k < r.ddpg.episodes.size(); ++k) {
        const auto& a = r.ddpg.episodes[k].metrics;
        const auto& b = r.bench.episodes[k].metrics;
        const QStringList cells = {QString::number(r.ddpg.episodes[k].outcome.seed),
                                   QString::number(a.successRate, 'f', 1),
                                   QString::number(a.pathLength, 'f', 2),
                                   QString::number(a.steps, 'f', 0),
                                   QString::number(a.obstacleHits, 'f', 0),
                                   QString::number(b.successRate, 'f', 1),
                                   QString::number(b.pathLength, 'f', 2),
                                   QString::number(b.steps, 'f', 0),
                                   QString::number(b.obstacleHits, 'f', 0)};
        for (int c = 0; c < cells.size(); ++c) episodes_->setItem(int(k), c, new QTableWidgetItem(cells[c]));
    }
}

void CompareView::showEpisode(int index) {
    if (!result_ || !result_->error.empty() || index < 0 || index >= int(result_->ddpg.episodes.size())) return;
    episode_ = index;
    const EvaluatedEpisode& a = result_->ddpg.episodes[size_t(index)];
    const EvaluatedEpisode& b = result_->bench.episodes[size_t(index)];
    for (ReplayPane* p : panes())
        p->setEpisode(result_->scenario, p == left_ || p == bigLeft_ ? a.outcome : b.outcome, p == left_ || p == bigLeft_ ? a.trace : b.trace);
    if (large_) large_->setWindowTitle(QString("Replays: %1, seed %2").arg(QString::fromStdString(result_->scenario.name)).arg(a.outcome.seed));
    timeline_->blockSignals(true);
    timeline_->setRange(0, stepCount());
    timeline_->setValue(0);
    timeline_->blockSignals(false);
    setStep(0);
}

void CompareView::setPolicyFile(const QString& path) { policy_->setText(path); }

void CompareView::offerPolicy(const QString& path) {
    if (path == policy_->text()) return;  // already the one compared
    offered_ = path;
    offerText_->setText("Training finished: " + QFileInfo(path).fileName() + ". The comparison still flies " +
                        (policy_->text().isEmpty() ? QString("no policy") : QFileInfo(policy_->text()).fileName()) + ".");
    offerText_->setToolTip(path);
    GeneralistFileHeader info;
    offerLearned_->setVisible(readGeneralistInfo(path.toStdString(), info) && QFileInfo(path).absoluteFilePath() != generalistFileSetting());
    offerBar_->show();
}

void CompareView::setPlanner(const QString& name) {
    const int i = planner_->findData(name);
    if (i >= 0) planner_->setCurrentIndex(i);
}

QString CompareView::planner() const { return planner_->currentData().toString(); }

QString CompareView::verdictText() const { return verdict_->text(); }
QString CompareView::statusText() const { return status_->text(); }
QString CompareView::policyFile() const { return policy_->text(); }

std::vector<ReplayPane*> CompareView::panes() const {
    std::vector<ReplayPane*> out{left_, right_};
    if (bigLeft_) out.push_back(bigLeft_), out.push_back(bigRight_);
    return out;
}

void CompareView::openLargeReplays() {
    if (!large_) {
        large_ = new QWidget(this, Qt::Window);
        large_->setObjectName("replay.largeWindow");
        large_->setWindowTitle("Replays");
        auto* h = new QHBoxLayout(large_);
        bigLeft_ = new ReplayPane(left_->title(), 2);
        bigRight_ = new ReplayPane(right_->title(), 2);
        h->addWidget(bigLeft_);
        h->addWidget(bigRight_);
        const QRect screen = window()->screen() ? window()->screen()->availableGeometry() : QRect(0, 0, 1280, 720);
        large_->resize(screen.width() * 8 / 10, screen.height() * 7 / 10);
        auto* belief = findChild<QCheckBox*>("replay.belief");
        for (ReplayPane* p : {bigLeft_, bigRight_}) p->setShowBelief(!belief || belief->isChecked());
        if (result_ && result_->error.empty()) {
            const int t = step_;
            showEpisode(episode_);
            setStep(t);
        }
    }
    large_->show();
    large_->raise();
}

int CompareView::stepCount() const { return std::max(left_->steps(), right_->steps()); }

void CompareView::setStep(int t) {
    step_ = std::clamp(t, 0, stepCount());
    for (ReplayPane* p : panes()) p->showStep(step_);
    if (timeline_->value() != step_) {
        timeline_->blockSignals(true);
        timeline_->setValue(step_);
        timeline_->blockSignals(false);
    }
    frame_->setText(QString("step %1 / %2").arg(step_).arg(stepCount()));
}

QString CompareView::readout(int pane) const { return pane == 0 ? left_->readout() : right_->readout(); }

}  // namespace seeker::ui
