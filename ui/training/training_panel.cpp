#include "training/training_panel.h"
#include "core/format.h"
#include "run_time.h"

#include "label_lines.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGraphicsLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLoggingCategory>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QStackedWidget>
#include <QTabWidget>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>

#include <algorithm>
#include <cmath>

#include "core/install_paths.h"
#include "editor/scenario_document.h"
#include "replay/replay_pane.h"
#include "store/store.h"
#include "training/chart_frame.h"
#include "training/training_worker.h"

// Developer figures, off unless asked for: QT_LOGGING_RULES="seeker.ui.latency.info=true".
Q_LOGGING_CATEGORY(lcLatency, "seeker.ui.latency", QtWarningMsg)

namespace seeker::ui {

namespace {
QString duration(double s) { return QString::fromStdString(durationText(s)); }
}  // namespace

TrainingPanel::TrainingPanel(ScenarioDocument* doc, QString databasePath, QWidget* parent)
    : QWidget(parent), doc_(doc), databasePath_(std::move(databasePath)) {
    // Start, progress and status at the top of the left column (in sight in a short dock), the
    // settings below them, the four charts beside.
    auto* outer = new QHBoxLayout(this);
    auto* leftWidget = new QWidget;
    leftWidget->setMaximumWidth(420);
    auto* v = new QVBoxLayout(leftWidget);
    v->setContentsMargins(0, 0, 0, 0);
    buildControls(v);
    // The settings and the past runs share the rest of the column as tabs, each scrolling.
    auto* tabs = new QTabWidget;
    tabs->setObjectName("training.tabs");
    auto* settings = new QWidget;
    settings->setLayout(buildSettings());
    settingsPages_ = new QStackedWidget;
    settingsPages_->addWidget(settings);
    settingsPages_->addWidget(buildGeneralistSettings());
    auto* scroll = new QScrollArea;
    scroll->setWidget(settingsPages_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    tabs->addTab(scroll, "Settings");
    runs_ = new QListWidget;
    runs_->setToolTip("Click a run to redraw its curves, double-click to fly its policy in the comparison");
    tabs->addTab(runs_, "Past runs");
    v->addWidget(tabs, 1);
    outer->addWidget(leftWidget);
    outer->addLayout(buildCharts(), 1);
    connectSignals();
    Status err;
    if (!databasePath_.isEmpty()) reader_ = Store::open(databasePath_.toStdString(), Store::Mode::ReadWrite, err);
    refreshRuns();
}

QFormLayout* TrainingPanel::buildSettings() {
    auto* form = new QFormLayout;
    TrainConfig def;
    episodes_ = new QSpinBox;
    episodes_->setRange(1, 10000000);
    episodes_->setValue(def.episodes);
    seed_ = new QSpinBox;
    seed_->setRange(0, 2000000000);
    seed_->setValue(int(def.seed));
    algorithm_ = new QComboBox;
    algorithm_->addItems({"ddpg", "td3"});
    reward_ = new QComboBox;
    reward_->addItems({"scenario", "paper", "shaped"});
    hidden_ = new QSpinBox;
    hidden_->setRange(8, 4096);
    hidden_->setValue(def.hiddenUnits);
    actorLr_ = new QDoubleSpinBox;
    actorLr_->setDecimals(6);
    actorLr_->setRange(1e-6, 1);
    actorLr_->setSingleStep(1e-5);
    actorLr_->setValue(def.actorLr);
    criticLr_ = new QDoubleSpinBox;
    criticLr_->setDecimals(6);
    criticLr_->setRange(1e-6, 1);
    criticLr_->setSingleStep(1e-4);
    criticLr_->setValue(def.criticLr);
    auto dspin = [](double lo, double hi, double step, double value, int decimals) {
        auto* sb = new QDoubleSpinBox;
        sb->setDecimals(decimals);
        sb->setRange(lo, hi);
        sb->setSingleStep(step);
        sb->setValue(value);
        return sb;
    };
    epsStart_ = dspin(0, 1, 0.05, def.epsilonStart, 3);
    epsMin_ = dspin(0, 1, 0.01, def.epsilonMin, 3);
    epsDecay_ = dspin(0.01, 1, 0.05, def.epsilonDecayFraction, 2);
    epsDecay_->setToolTip("epsilon reaches its minimum at this share of the episodes");
    warmup_ = new QSpinBox;
    warmup_->setRange(0, 100000000);
    warmup_->setValue(def.warmupSteps);
    evalEvery_ = new QSpinBox;
    evalEvery_->setRange(1, 1000000);
    evalEvery_->setValue(def.evalEvery);
    // Trained policies go to the user's data folder (XDG), not loose into $HOME.
    const QString policies = QString::fromStdString(userFolder(UserFolder::Policies));
    checkpoint_ = new QLineEdit(QDir(policies).filePath("seeker-policy.ckpt"));
    form->addRow("Episodes", episodes_);
    form->addRow("Training seed", seed_);
    form->addRow("Algorithm", algorithm_);
    form->addRow("Reward", reward_);
    form->addRow("Hidden units", hidden_);
    form->addRow("Actor learning rate", actorLr_);
    form->addRow("Critic learning rate", criticLr_);
    form->addRow("Exploration start / end", [&] {
        auto* w = new QWidget;
        auto* h = new QHBoxLayout(w);
        h->setContentsMargins(0, 0, 0, 0);
        h->addWidget(epsStart_);
        h->addWidget(epsMin_);
        return w;
    }());
    form->addRow("Exploration decay share", epsDecay_);
    form->addRow("Random warm-up steps", warmup_);
    form->addRow("Evaluate every (episodes)", evalEvery_);
    form->addRow("Policy file", checkpoint_);
    return form;
}

QWidget* TrainingPanel::buildGeneralistSettings() {
    auto* w = new QWidget;
    auto* form = new QFormLayout(w);
    GeneralistConfig def;
    genSteps_ = new QSpinBox;
    genSteps_->setRange(1000, 100000000);
    genSteps_->setSingleStep(10000);
    genSteps_->setValue(int(def.steps));
    genSteps_->setToolTip("Environment steps on random missions (the shipped policy: 320 000)");
    genHours_ = new QDoubleSpinBox;
    genHours_->setRange(0.01, 100);
    genHours_->setDecimals(2);
    genHours_->setValue(def.maxHours);
    genHours_->setSuffix(" h");
    genSeed_ = new QSpinBox;
    genSeed_->setRange(0, 2000000000);
    genSeed_->setValue(int(def.seed));
    genThreads_ = new QSpinBox;
    genThreads_->setRange(1, 2);
    genThreads_->setValue(def.threads);
    genThreads_->setToolTip("2: one thread flies the missions while the other learns");
    genPolicy_ = new QLineEdit(QDir(QString::fromStdString(userFolder(UserFolder::Policies))).filePath("seeker-generalist.policy"));
    genCheckpoint_ = new LinesLabel("", 2);
    genResume_ = new QCheckBox("Continue from the checkpoint");
    genResume_->setToolTip("Resume a stopped run of the same seed from its checkpoint");
    auto showCheckpoint = [this] {
        genCheckpoint_->setText("checkpoint: " + QString::fromStdString(defaultGeneralistCheckpoint(genPolicy_->text().toStdString())));
    };
    connect(genPolicy_, &QLineEdit::textChanged, this, showCheckpoint);
    showCheckpoint();
    form->addRow("Steps", genSteps_);
    form->addRow("At most", genHours_);
    form->addRow("Training seed", genSeed_);
    form->addRow("Threads", genThreads_);
    form->addRow("Policy file", genPolicy_);
    form->addRow("", genCheckpoint_);
    form->addRow("", genResume_);
    return w;
}

GeneralistConfig TrainingPanel::generalistConfigFromForm() const {
    GeneralistConfig c;
    c.steps = genSteps_->value();
    c.maxHours = genHours_->value();
    c.seed = uint64_t(genSeed_->value());
    c.threads = genThreads_->value();
    return c;
}

void TrainingPanel::buildControls(QVBoxLayout* v) {
    mode_ = new QComboBox;
    mode_->setObjectName("training.mode");
    mode_->addItem("A policy for this map (DDPG / TD3)");
    mode_->addItem("The generalist (flies any map; random missions)");
    v->addWidget(mode_);
    auto* side = new QHBoxLayout;
    startButton_ = new QPushButton("Start");
    pauseButton_ = new QPushButton("Pause");
    cancelButton_ = new QPushButton("Cancel");
    pauseButton_->setEnabled(false);
    cancelButton_->setEnabled(false);
    side->addWidget(startButton_);
    side->addWidget(pauseButton_);
    side->addWidget(cancelButton_);
    v->addLayout(side);
    progress_ = new QProgressBar;
    v->addWidget(progress_);
    status_ = new LinesLabel("Not training.", 3);
    status_->setObjectName("training.status");
    v->addWidget(status_);
}

QGridLayout* TrainingPanel::buildCharts() {
    reward_s_ = new QLineSeries;
    reward_s_->setName("episode reward");
    rewardAvg_s_ = new QLineSeries;
    rewardAvg_s_->setName("moving average (20)");
    eval_s_ = new QLineSeries;
    eval_s_->setName("evaluation success %");
    // Evaluations are sparse: each one a marker, so that the first (or only) one is seen, not an
    // empty chart beside "best validation 91.7 %" (a line needs two points).
    eval_s_->setPointsVisible(true);
    critic_s_ = new QLineSeries;
    critic_s_->setName("critic loss");
    actor_s_ = new QLineSeries;
    actor_s_->setName("actor loss");
    eps_s_ = new QLineSeries;
    eps_s_->setName("epsilon");
    auto* grid = new QGridLayout;
    grid->addWidget(makeChart("Reward", "reward", {reward_s_, rewardAvg_s_}, false), 0, 0);
    grid->addWidget(makeChart("Evaluation", "visited (%)", {eval_s_}, true), 0, 1);
    grid->addWidget(makeChart("Losses", "loss", {critic_s_, actor_s_}, false), 1, 0);
    grid->addWidget(makeChart("Exploration", "epsilon", {eps_s_}, false), 1, 1);
    // The training episodes flown again, the belief over the targets as a heat map.
    // Another mission: a finished run's charts and replay go with the previous one; a running
    // one keeps training its own map (the panel says which) but no longer draws on this one.
    connect(doc_, &ScenarioDocument::replaced, this, [this] {
        if (!thread_) {
            clearCharts();
            live_->clear();
        }
    });
    live_ = new ReplayPane("Training episode", 3);
    live_->setObjectName("training.live");
    live_->setMinimumWidth(220);
    live_->setPlaceholder("While training runs, its episodes are flown again here, with the belief over the targets.");
    grid->addWidget(live_, 0, 2, 2, 1);
    grid->setColumnStretch(0, 3), grid->setColumnStretch(1, 3), grid->setColumnStretch(2, 2);
    return grid;
}

void TrainingPanel::connectSignals() {
    connect(startButton_, &QPushButton::clicked, this, &TrainingPanel::onStartClicked);
    connect(mode_, &QComboBox::currentIndexChanged, this, [this] { applyMode(); });
    liveTimer_.setInterval(70);
    connect(&liveTimer_, &QTimer::timeout, this, &TrainingPanel::advanceLive);
    connect(live_, &ReplayPane::episodeReady, this, [this] {
        liveHold_ = 0;
        if (!liveEndNote_.isEmpty()) finishLive();
    });
    connect(pauseButton_, &QPushButton::clicked, this, [this] { setPaused(pauseButton_->text() == "Pause"); });
    connect(cancelButton_, &QPushButton::clicked, this, &TrainingPanel::cancel);
    connect(runs_, &QListWidget::itemClicked, this, [this](QListWidgetItem* it) { showRun(it->data(Qt::UserRole).toLongLong()); });
    connect(runs_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* it) {
        const QString p = policyOfRun(it->data(Qt::UserRole).toLongLong());
        if (p.isEmpty())
            status_->setText("That run recorded no policy file.");
        else
            emit policyChosen(p);
    });
    ticker_.setInterval(10);
    connect(&ticker_, &QTimer::timeout, this, [this] {
        const double ms = tickClock_.nsecsElapsed() / 1e6;
        tickClock_.restart();
        latency_.push_back(std::max(0.0, ms - 10.0));
    });
}

TrainingPanel::~TrainingPanel() { shutdown(); }

QWidget* TrainingPanel::makeChart(const QString& title, const QString& yTitle, std::vector<QLineSeries*> series, bool percent) {
    auto* chart = new QChart;
    // No title row: the y axis's title names the chart, and a short dock keeps the tick labels.
    chart->setObjectName(title);
    frames_.push_back(std::make_unique<ChartFrame>(chart, "episode", yTitle, percent));
    for (auto* s : series) {
        chart->addSeries(s);
        s->attachAxis(frames_.back()->x());
        s->attachAxis(frames_.back()->y());
    }
    // Compact: a short dock shows both rows of charts.
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    chart->setBackgroundRoundness(0);
    chart->legend()->setAlignment(Qt::AlignRight);  // beside the plot: a short chart keeps its axis labels
    chart->legend()->setVisible(series.size() > 1);
    QFont lf = chart->legend()->font();
    lf.setPointSizeF(lf.pointSizeF() * 0.8);
    chart->legend()->setFont(lf);
    auto* view = new QChartView(chart);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumHeight(110);
    view->setToolTip(title);
    view->setMinimumWidth(200);
    return view;
}

void TrainingPanel::append(QLineSeries* s, double x, double y) {
    if (!std::isfinite(y)) return;
    s->append(x, y);
    // Keep both axes around everything the chart shows.
    for (const auto& f : frames_)
        if (s->attachedAxes().contains(static_cast<QAbstractAxis*>(f->x()))) f->include(x, y);
}

void TrainingPanel::clearCharts() {
    for (auto* s : {reward_s_, rewardAvg_s_, eval_s_, critic_s_, actor_s_, eps_s_}) s->clear();
    for (const auto& f : frames_) f->reset();  // a new run starts from its own range
    recentRewards_.clear();
    lastValidation_.clear();
}

int TrainingPanel::pointCount(const QString& name) const {
    for (auto* s : {reward_s_, rewardAvg_s_, eval_s_, critic_s_, actor_s_, eps_s_})
        if (s->name() == name) return s->count();
    return -1;
}

TrainConfig TrainingPanel::configFromForm() const {
    TrainConfig c;
    c.episodes = episodes_->value();
    c.seed = uint64_t(seed_->value());
    c.algorithm = algorithm_->currentText() == "td3" ? Algorithm::Td3 : Algorithm::Ddpg;
    c.reward = reward_->currentText() == "paper"    ? RewardChoice::Paper
               : reward_->currentText() == "shaped" ? RewardChoice::Shaped
                                                    : RewardChoice::Scenario;
    c.hiddenUnits = hidden_->value();
    c.actorLr = actorLr_->value();
    c.criticLr = criticLr_->value();
    c.epsilonStart = epsStart_->value();
    c.epsilonMin = epsMin_->value();
    c.epsilonDecayFraction = epsDecay_->value();
    c.warmupSteps = warmup_->value();
    c.evalEvery = evalEvery_->value();
    return c;
}

bool TrainingPanel::start(const TrainConfig& cfg, const QString& checkpoint, QString& error) {
    if (thread_) return error = "a training run is already going", false;
    if (!doc_->isValid()) return error = "the scenario has problems (see the Validation panel): fix them before training", false;
    auto problems = validateTrainConfig(cfg);
    if (!problems.empty()) return error = QString::fromStdString(problems.front().str()), false;
    if (checkpoint.isEmpty()) return error = "choose a policy file", false;
    setMode(TrainMode::ThisMap);
    trainingScenario_ = doc_->scenario();
    trainingGeneration_ = doc_->generation();
    launch(new TrainingWorker(doc_->scenario(), cfg, checkpoint, databasePath_), cfg.episodes, checkpoint);
    return true;
}

bool TrainingPanel::startGeneralist(const GeneralistConfig& cfg, const QString& policy, bool resume, QString& error, const QString& checkpoint) {
    if (thread_) return error = "a training run is already going", false;
    if (policy.trimmed().isEmpty()) return error = "choose a file for the generalist's policy", false;
    if (!(cfg.steps >= 1000 && cfg.maxHours > 0 && cfg.threads >= 1 && cfg.threads <= 2))
        return error = "the generalist needs at least 1 000 steps, a time limit above 0 and 1 or 2 threads", false;
    const QString ckpt = !checkpoint.isEmpty() ? checkpoint : QString::fromStdString(defaultGeneralistCheckpoint(policy.toStdString()));
    if (resume && !QFileInfo::exists(ckpt)) return error = "there is no checkpoint to continue at " + ckpt, false;
    setMode(TrainMode::Generalist);
    launch(new GeneralistWorker(cfg, policy, ckpt, resume, databasePath_), cfg.steps, policy);
    return true;
}

void TrainingPanel::onStartClicked() {
    QString err;
    bool ok = false;
    // The policies folder is made when first used; any other folder must exist (the trainer says so).
    const QString policies = QString::fromStdString(userFolder(UserFolder::Policies));
    for (const QString& f : {checkpoint_->text(), genPolicy_->text()})
        if (QFileInfo(f).absolutePath() == QDir(policies).absolutePath()) QDir().mkpath(policies);
    if (mode() == TrainMode::ThisMap) {
        // A policy file already there is replaced only when the operator says so.
        if (QFileInfo::exists(checkpoint_->text())) {
            QMessageBox ask(QMessageBox::Question, "Train a policy for this map",
                            "A policy is already at\n" + checkpoint_->text() + "\n\nReplace it with the one this training makes?",
                            QMessageBox::NoButton, this);
            QPushButton* replace = ask.addButton("Replace it", QMessageBox::DestructiveRole);
            ask.addButton(QMessageBox::Cancel);
            ask.setDefaultButton(QMessageBox::Cancel);
            ask.exec();
            if (ask.clickedButton() != replace) return;
        }
        ok = start(configFromForm(), checkpoint_->text(), err);
    } else {
        const QString ckpt = QString::fromStdString(defaultGeneralistCheckpoint(genPolicy_->text().toStdString()));
        bool resume = genResume_->isChecked();
        if (!resume && QFileInfo::exists(ckpt)) {
            // An earlier run's checkpoint: nothing is replaced without the operator's word.
            QMessageBox ask(QMessageBox::Question, "Train the generalist",
                            "A checkpoint of an earlier run is at\n" + ckpt + "\n\nContinue that run, or start afresh and replace it?",
                            QMessageBox::NoButton, this);
            QPushButton* continueRun = ask.addButton("Continue that run", QMessageBox::AcceptRole);
            QPushButton* afresh = ask.addButton("Start afresh, replace it", QMessageBox::DestructiveRole);
            ask.addButton(QMessageBox::Cancel);
            ask.setDefaultButton(continueRun);
            ask.exec();
            if (ask.clickedButton() != continueRun && ask.clickedButton() != afresh) return;
            resume = ask.clickedButton() == continueRun;
        }
        ok = startGeneralist(generalistConfigFromForm(), genPolicy_->text(), resume, err);
    }
    if (!ok) QMessageBox::warning(this, "Training", err);
}

void TrainingPanel::launch(TrainingWorkerBase* worker, int64_t total, const QString& policy) {
    clearCharts();
    latency_.clear();
    live_->clear();
    liveIdle_ = true;
    liveEndNote_.clear();
    runningCheckpoint_ = policy;
    thread_ = new QThread(this);
    worker_ = worker;
    worker_->moveToThread(thread_);
    connect(thread_, &QThread::started, worker_, &TrainingWorkerBase::run);
    // The signals carry nothing: the snapshots wait in the worker's mailbox (see training_worker.h).
    connect(worker_, &TrainingWorkerBase::progressPosted, this, &TrainingPanel::drain, Qt::QueuedConnection);
    connect(
        worker_, &TrainingWorkerBase::finished, this,
        [this] {
            if (!worker_) return;
            drain();
            std::optional<TrainOutcome> o = worker_->takeOutcome();
            if (!o) {
                o = TrainOutcome{};
                o->status = TrainStatus::Failed;
                o->message = "the training thread ended without an outcome";
            }
            onFinished(*o);
        },
        Qt::QueuedConnection);
    // quit() is thread-safe: called directly, so a GUI thread waiting for the worker cannot deadlock.
    connect(worker_, &TrainingWorkerBase::finished, thread_, &QThread::quit, Qt::DirectConnection);
    // The worker is deleted here, on the GUI thread, once its thread has ended (onFinished,
    // shutdown): worker_ never dangles while a click may still reach it.
    progress_->setRange(0, int(std::min<int64_t>(total, 2000000000)));
    progress_->setValue(0);
    mode_->setEnabled(false);
    startButton_->setEnabled(false);
    pauseButton_->setEnabled(true);
    pauseButton_->setText("Pause");
    cancelButton_->setEnabled(true);
    status_->setText("Starting...");
    tickClock_.start();
    ticker_.start();
    liveTimer_.start();
    thread_->start();
}

void TrainingPanel::drain() {
    if (auto* w = dynamic_cast<TrainingWorker*>(worker_))
        for (const TrainProgress& p : w->takeProgress()) onProgress(p);
    if (auto* g = dynamic_cast<GeneralistWorker*>(worker_))
        for (const GeneralistProgress& p : g->takeProgress()) onGeneralistProgress(p);
}

TrainMode TrainingPanel::mode() const { return mode_->currentIndex() == 1 ? TrainMode::Generalist : TrainMode::ThisMap; }

void TrainingPanel::setMode(TrainMode m) {
    mode_->setCurrentIndex(m == TrainMode::Generalist ? 1 : 0);
    applyMode();
}

void TrainingPanel::applyMode() {
    const bool g = mode() == TrainMode::Generalist;
    settingsPages_->setCurrentIndex(g ? 1 : 0);
    // The same four charts, titled for what each kind of training shows.
    frames_[0]->setTitles("episode", g ? "found (%)" : "reward", g);
    frames_[1]->setTitles("episode", g ? "found all (%)" : "visited (%)", true);
    frames_[2]->setTitles("episode", g ? "imitation loss" : "loss", false);
    frames_[3]->setTitles("episode", g ? "teacher (%)" : "epsilon", g);
    reward_s_->setName(g ? "training episodes: targets found %" : "episode reward");
    rewardAvg_s_->setVisible(!g);
    eval_s_->setName(g ? "validation: found all %" : "evaluation success %");
    critic_s_->setVisible(!g);
    actor_s_->setName(g ? "imitation loss" : "actor loss");
    eps_s_->setName(g ? "teacher's share %" : "epsilon");
    for (QChart* c : {reward_s_->chart(), critic_s_->chart()})
        if (c) c->legend()->setVisible(!g);
    if (!thread_) clearCharts();
}

namespace {
constexpr int kLiveTicksPerEpisode = 45;  // of 70 ms: about three seconds an episode
}  // namespace

bool TrainingPanel::offerLive(const Scenario& s, uint64_t seed, const std::vector<Action>& actions, const QString& title) {
    if (!liveIdle_ || live_->busy() || actions.empty()) return false;
    liveIdle_ = false;
    live_->setTitle(title);
    live_->setRecordedEpisode(s, seed, actions);
    return true;
}

void TrainingPanel::finishLive() {
    if (live_->hasEpisode()) {
        live_->showStep(live_->steps());
        live_->setTitle(live_->title() + liveEndNote_);
    }
    liveEndNote_.clear();
}

void TrainingPanel::advanceLive() {
    if (liveIdle_ || live_->busy() || !live_->hasEpisode()) return;
    if (live_->shownStep() < live_->steps()) {
        // About three seconds an episode whatever its length (a 2 000-step field episode at one
        // step a tick would take minutes while training runs on by hundreds of episodes).
        const int stride = std::max(1, (live_->steps() + kLiveTicksPerEpisode - 1) / kLiveTicksPerEpisode);
        live_->showStep(std::min(live_->steps(), live_->shownStep() + stride));
        return;
    }
    if (++liveHold_ >= 10) liveIdle_ = true;  // the end held for a moment, then the next episode
}

void TrainingPanel::setPaused(bool on) {
    if (!worker_) return;
    worker_->setPaused(on);
    pauseButton_->setText(on ? "Resume" : "Pause");
    status_->setText(on ? "Paused." : "Training...");
}

void TrainingPanel::cancel() {
    if (!worker_) return;
    worker_->requestCancel();
    status_->setText("Cancelling (the checkpoint is being written)...");
}

void TrainingPanel::shutdown() {
    if (!thread_) return;
    worker_->requestCancel();
    thread_->quit();
    thread_->wait();
    // The queued finished() may not have been delivered: settle the panel's state here.
    QCoreApplication::sendPostedEvents(this);
    if (thread_) {
        if (worker_->hasReturned()) delete worker_;  // else its thread could not stop: leave it be
        thread_->deleteLater();
        thread_ = nullptr;
        worker_ = nullptr;
    }
    ticker_.stop();
    liveTimer_.stop();
    mode_->setEnabled(true);
}

void TrainingPanel::onProgress(const TrainProgress& p) {
    emit progressed(p);
    append(reward_s_, p.episode, p.episodeReward);
    recentRewards_.push_back(p.episodeReward);
    if (recentRewards_.size() > 20) recentRewards_.erase(recentRewards_.begin());
    double avg = 0;
    for (double r : recentRewards_) avg += r;
    append(rewardAvg_s_, p.episode, avg / double(recentRewards_.size()));
    if (p.evaluated) append(eval_s_, p.episode, p.evalSuccess);
    append(critic_s_, p.episode, p.criticLoss);
    append(actor_s_, p.episode, p.actorLoss);
    append(eps_s_, p.episode, p.epsilon);
    progress_->setValue(p.episode);
    status_->setText(QString("episode %1 / %2, %3 steps/s, elapsed %4, ETA %5; visited %6/%7; best evaluation %8")
                         .arg(p.episode)
                         .arg(p.episodes)
                         .arg(p.stepsPerSecond, 0, 'f', 0)
                         .arg(duration(p.elapsedSeconds), duration(p.etaSeconds))
                         .arg(p.visited)
                         .arg(p.targets)
                         .arg(p.bestEvalSuccess >= 0 ? QString::number(p.bestEvalSuccess, 'f', 1) + " %" : QString("not yet")));
    // The trail is drawn on the map only while the map is the one being trained on.
    if (!p.trajectory.empty() && trainingGeneration_ == doc_->generation()) emit trailChanged(p.trajectory);
    if (offerLive(trainingScenario_, p.episodeSeed, p.actions, QString("Training episode %1").arg(p.episode)))
        live_->setToolTip("An episode of this map's training, flown again");
}

void TrainingPanel::onGeneralistProgress(const GeneralistProgress& p) {
    emit generalistProgressed(p);
    const double x = double(p.episodes);
    append(reward_s_, x, p.trainingFoundShare);
    if (p.evaluated) {
        append(eval_s_, x, p.evalFoundAll);
        lastValidation_ = QString("; last %1 %").arg(p.evalFoundAll, 0, 'f', 1);
        if (p.evalFoundAllClassic >= 0 && p.evalFoundAllField >= 0)
            lastValidation_ += QString(" (55 x 55 %1 %, real-scale %2 %)").arg(p.evalFoundAllClassic, 0, 'f', 1).arg(p.evalFoundAllField, 0, 'f', 1);
    }
    append(actor_s_, x, p.cloningLoss);
    append(eps_s_, x, p.demoShare);
    progress_->setValue(int(std::min<int64_t>(p.steps, progress_->maximum())));
    status_->setText(QString("step %1 / %2 (%3 episodes, clutter levels 1-%4), %5 steps/s, elapsed %6, ETA %7; best validation %8")
                         .arg(p.steps)
                         .arg(p.totalSteps)
                         .arg(p.episodes)
                         .arg(p.maxLevel)
                         .arg(p.stepsPerSecond, 0, 'f', 0)
                         .arg(duration(p.elapsedSeconds), duration(p.etaSeconds))
                         .arg(p.bestFoundAll >= 0 ? QString::number(p.bestFoundAll, 'f', 1) + " % found all" : QString("not yet")));
    // Three lines hold the progress; the last validation by family is in the tooltip (and in the
    // closing status).
    status_->setToolTip(lastValidation_.isEmpty() ? QString() : "Validation" + lastValidation_.mid(1));
    if (p.live && p.live->mission &&
        offerLive(*p.live->mission, p.live->seed, p.live->actions,
                  QString("Episode %1 (%2)").arg(p.episodes).arg(p.live->demonstrated ? "teacher" : "policy")))
        live_->setToolTip(p.live->demonstrated ? QString("A random training mission, flown by the teacher the policy learns from (%1)")
                                                     .arg(generalistTeacherName(generalistConfigFromForm().teacher))
                                               : "A random training mission, flown by the policy being trained");
}

void TrainingPanel::onFinished(const TrainOutcome& o) {
    ticker_.stop();
    liveTimer_.stop();
    // The episode being shown, to its end and said to be the last one: not frozen half-way (one
    // still being flown again is finished when it is ready).
    liveEndNote_ = " (training " + QString(trainStatusName(o.status)) + ")";
    if (!live_->busy()) finishLive();
    mode_->setEnabled(true);
    // A developer's figure: to the log, not in front of the operator.
    if (!latency_.empty()) qCInfo(lcLatency, "training panel: event-loop lateness p99 %.1f ms", latencyP99Ms());
    if (thread_) {
        thread_->quit();
        thread_->wait();
        if (worker_->hasReturned()) delete worker_;
        thread_->deleteLater();
    }
    thread_ = nullptr;
    worker_ = nullptr;
    startButton_->setEnabled(true);
    pauseButton_->setEnabled(false);
    cancelButton_->setEnabled(false);
    const bool g = mode() == TrainMode::Generalist;
    status_->setText(QString("Training %1 after %2 in %3%4. %5")
                         .arg(trainStatusName(o.status))
                         .arg(o.episodes == 1 ? QString("1 episode") : QString("%1 episodes").arg(o.episodes))
                         .arg(duration(o.wallSeconds))
                         .arg(g && o.bestEvalSuccess >= 0
                                  ? QString("; best validation %1 % found all").arg(o.bestEvalSuccess, 0, 'f', 1) + lastValidation_
                                  : QString())
                         .arg(QString::fromStdString(o.message)));
    status_->setToolTip(status_->text());  // in full, should three lines not hold it
    refreshRuns();
    // Only a finished training's policy is offered to the comparison (a cancelled one stays in the runs).
    if (o.status == TrainStatus::Completed) emit policyTrained(runningCheckpoint_);
    emit trainingFinished(o);
}

double TrainingPanel::latencyP99Ms() const {
    if (latency_.empty()) return 0;
    std::vector<double> s = latency_;
    std::sort(s.begin(), s.end());
    return s[std::min(s.size() - 1, size_t(0.99 * double(s.size())))];
}

void TrainingPanel::refreshRuns() {
    runs_->clear();
    if (!reader_) return;
    for (const auto& r : reader_->runs()) {
        if (!r.is(RunKind::Train) && !r.is(RunKind::TrainGeneralist)) continue;
        const QString what = r.is(RunKind::Train) ? QString::fromStdString(r.scenarioName) : QString("generalist");
        auto* it = new QListWidgetItem(QString("#%1 %2 %3 (%4)").arg(r.id).arg(what, runTimeText(r.startedAt), QString::fromStdString(r.status)));
        it->setData(Qt::UserRole, qint64(r.id));
        runs_->insertItem(0, it);
    }
}

QString TrainingPanel::policyOfRun(qint64 runId) const {
    if (!reader_) return {};
    const auto run = reader_->run(runId);
    // A per-map run's checkpoint is its policy; the generalist writes its policy apart.
    const std::string kind = run && run->is(RunKind::TrainGeneralist) ? "policy" : "checkpoint";
    for (const auto& a : reader_->artifacts(runId))
        if (a.kind == kind) return QString::fromStdString(a.path);
    return {};
}

bool TrainingPanel::showRun(qint64 runId) {
    if (!reader_ || thread_) return false;
    const auto run = reader_->run(runId);
    if (!run) return false;
    const bool generalist = run->is(RunKind::TrainGeneralist);
    setMode(generalist ? TrainMode::Generalist : TrainMode::ThisMap);
    clearCharts();
    using SeriesMap = std::vector<std::pair<Series, QLineSeries*>>;
    const SeriesMap map = generalist ? SeriesMap{{Series::TrainingFoundShare, reward_s_},
                                                 {Series::EvalFoundAll, eval_s_},
                                                 {Series::ImitationLoss, actor_s_},
                                                 {Series::DemoShare, eps_s_}}
                                     : SeriesMap{{Series::EpisodeReward, reward_s_},
                                                 {Series::EvalSuccess, eval_s_},
                                                 {Series::CriticLoss, critic_s_},
                                                 {Series::ActorLoss, actor_s_},
                                                 {Series::Epsilon, eps_s_}};
    for (const auto& [key, series] : map)
        for (const auto& p : reader_->metricSeries(runId, key)) {
            append(series, double(p.step), p.value);
            if (series == reward_s_ && !generalist) {
                recentRewards_.push_back(p.value);
                if (recentRewards_.size() > 20) recentRewards_.erase(recentRewards_.begin());
                double avg = 0;
                for (double r : recentRewards_) avg += r;
                append(rewardAvg_s_, double(p.step), avg / double(recentRewards_.size()));
            }
        }
    status_->setText(QString("Run %1 redrawn from the database.").arg(runId));
    return true;
}

}  // namespace seeker::ui
