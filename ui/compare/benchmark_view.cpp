#include "compare/benchmark_view.h"
#include "core/format.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

#include <cmath>

#include <nlohmann/json.hpp>

#include "agent/session.h"
#include "editor/scenario_document.h"
#include "eval/record.h"
#include "generalist_setting.h"
#include "label_lines.h"
#include "store/store.h"

namespace seeker::ui {

namespace {

// A team mission: the team planners among the names (perfect-knowledge ones fly one UAV; the
// team lower bound is computed instead), on the same seeds.
BenchmarkOutcome flyTeamBenchmark(Scenario s, std::vector<std::string> names, std::string generalist, uint64_t seed, int episodes,
                                  std::shared_ptr<std::atomic<bool>> cancel, std::function<void(int, int)> progress) {
    BenchmarkOutcome o;
    o.scenario = s;
    o.generalist = generalist;
    Environment env(s);
    std::vector<std::unique_ptr<TeamPolicy>> owned;
    std::vector<TeamPolicy*> flying;
    for (const std::string& n : names) {
        if (isPerfectKnowledge(n)) continue;
        Status why;
        auto p = makeAnyTeamPlanner(n, env, why, generalist);
        if (!p) return o.error = why.error, o;
        flying.push_back(p.get());
        owned.push_back(std::move(p));
    }
    if (flying.empty())
        return o.error = "a team flies lawnmower, expanding-square, belief-greedy, belief-lookahead or a learned planner: tick one", o;
    EvalConfig cfg;
    cfg.episodes = episodes;
    cfg.seed = seed;
    cfg.tracesKept = episodes;
    cfg.tracesKeptMaxSteps = 5000;
    int index = -1;
    std::string last;
    const int total = int(flying.size()) + 1;  // the bound counts as one more
    o.table = runTeamBenchmark(
        s, env, flying, cfg, [cancel] { return cancel->load(); },
        [&](const std::string& planner, int done, int each) {
            if (planner != last) ++index, last = planner;
            if (progress) progress(index * each + done, total * each);
        });
    addTeamBounds(o.table, s, [cancel] { return cancel->load(); });
    return o;
}

// Every named planner on the same seeds, the learned ones flying `generalist` (empty: the shipped
// file), in whatever thread calls it; progress(done, total) counts episodes over all planners.
BenchmarkOutcome flyBenchmark(Scenario s, std::vector<std::string> names, std::string generalist, uint64_t seed, int episodes,
                              std::shared_ptr<std::atomic<bool>> cancel, std::function<void(int, int)> progress) {
    if (s.teamSize() > 1)
        return flyTeamBenchmark(std::move(s), std::move(names), std::move(generalist), seed, episodes, std::move(cancel), std::move(progress));
    BenchmarkOutcome o;
    o.scenario = s;
    o.generalist = generalist;
    Environment env(s);
    std::vector<std::unique_ptr<Policy>> owned;
    std::vector<Policy*> flying;
    for (const std::string& n : names) {
        Status why;
        auto p = makeAnyPlanner(n, env, why, generalist);
        if (!p) return o.error = why.error, o;
        flying.push_back(p.get());
        owned.push_back(std::move(p));
    }
    EvalConfig cfg;
    cfg.episodes = episodes;
    cfg.seed = seed;
    cfg.tracesKept = episodes;  // every episode can be replayed (up to 5 000 steps each)
    cfg.tracesKeptMaxSteps = 5000;
    int index = -1;
    std::string last;
    o.table = runBenchmark(
        s, env, flying, cfg, [cancel] { return cancel->load(); },
        [&](const std::string& planner, int done, int total) {
            if (planner != last) ++index, last = planner;
            if (progress) progress(index * total + done, int(names.size()) * total);
        });
    return o;
}

QString timeLeft(double seconds) { return QString::fromStdString(durationText(seconds)); }

}  // namespace

BenchmarkView::BenchmarkView(ScenarioDocument* doc, QString databasePath, QWidget* parent)
    : QWidget(parent), doc_(doc), databasePath_(std::move(databasePath)) {
    auto* v = new QVBoxLayout(this);
    v->addLayout(buildControls());
    status_ = new LinesLabel("Check the planners and press Run: each flies the same episodes of this mission.", 2);
    v->addWidget(status_);
    v->addWidget(buildResults(), 1);
    connect(run_, &QPushButton::clicked, this, [this] {
        QString err;
        if (!run(uint64_t(seed_->value()), count_->value(), err)) status_->setText("Not started: " + err);
    });
    connect(cancel_, &QPushButton::clicked, this, &BenchmarkView::cancel);
    connect(replayButton_, &QPushButton::clicked, this, [this] { replay(rowA_->currentIndex(), rowB_->currentIndex(), episode_->value() - 1); });
    connect(timeline_, &QSlider::valueChanged, this, &BenchmarkView::showStep);
    // A new mission: the last table was flown on another.
    connect(doc_, &ScenarioDocument::replaced, this, [this] {
        outcome_.reset();
        table_->setRowCount(0);
        left_->clear();
        right_->clear();
        rowA_->clear();
        rowB_->clear();
        replayButton_->setEnabled(false);
        // A run still flying lands stored, not shown over this mission (its generation differs).
        status_->setText(running() ? "The previous mission's benchmark is still flying; it will be stored, not shown here."
                                   : "Check the planners and press Run: each flies the same episodes of this mission.");
    });
}

// The planners to fly, the seeds and the Run and Cancel buttons.
QLayout* BenchmarkView::buildControls() {
    auto* top = new QHBoxLayout;
    list_ = new QListWidget;
    list_->setObjectName("benchmark.planners");
    for (const auto& names : {plannerNames(), learnedPlannerNames()})
        for (const std::string& n : names) {
            if (n == "dijkstra-exact") continue;  // the paper's variant: in the CLI
            auto* it = new QListWidgetItem(QString::fromStdString(n), list_);
            it->setFlags(it->flags() | Qt::ItemIsUserCheckable);
            const bool on = n == "oracle" || n == "lawnmower" || n == "expanding-square" || n == "belief-greedy" || n == "belief-lookahead";
            it->setCheckState(on ? Qt::Checked : Qt::Unchecked);
        }
    list_->setMaximumHeight(list_->sizeHintForRow(0) * 5 + 8);
    list_->setFlow(QListView::LeftToRight);
    list_->setWrapping(true);
    list_->setResizeMode(QListView::Adjust);
    list_->setGridSize(QSize(list_->fontMetrics().horizontalAdvance("generalist-lookahead") + 36, list_->sizeHintForRow(0) + 2));
    list_->setToolTip("The planners to fly, each on the same seeds (oracle knows everything: the bound)");
    seed_ = new QSpinBox;
    seed_->setRange(0, 2000000000);
    seed_->setValue(1000000);
    count_ = new QSpinBox;
    count_->setRange(1, 10000);
    count_->setValue(20);
    run_ = new QPushButton("Run");
    cancel_ = new QPushButton("Cancel");
    cancel_->setEnabled(false);
    top->addWidget(list_, 1);
    auto* side = new QVBoxLayout;
    auto* seeds = new QHBoxLayout;
    seeds->addWidget(new QLabel("first seed"));
    seeds->addWidget(seed_);
    seeds->addWidget(new QLabel("episodes"));
    seeds->addWidget(count_);
    side->addLayout(seeds);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    side->addLayout(buttons);
    top->addLayout(side);
    return top;
}

// The table of results beside the replay of two of its rows.
QWidget* BenchmarkView::buildResults() {
    auto* split = new QSplitter(Qt::Horizontal);
    split->setChildrenCollapsible(false);
    table_ = new QTableWidget(0, 9);
    table_->setObjectName("benchmark.table");
    table_->setHorizontalHeaderLabels({"planner", "found all %", "median", "p90", "path", "hits/ep", "score", "lost %", "ms/step"});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    split->addWidget(table_);
    auto* replayBox = new QWidget;
    auto* rv = new QVBoxLayout(replayBox);
    rv->setContentsMargins(0, 0, 0, 0);
    auto* pick = new QHBoxLayout;
    rowA_ = new QComboBox;
    rowB_ = new QComboBox;
    episode_ = new QSpinBox;
    episode_->setRange(1, 1);
    replayButton_ = new QPushButton("Replay side by side");
    replayButton_->setEnabled(false);
    pick->addWidget(rowA_, 1);
    pick->addWidget(new QLabel("beside"));
    pick->addWidget(rowB_, 1);
    pick->addWidget(new QLabel("episode"));
    pick->addWidget(episode_);
    pick->addWidget(replayButton_);
    rv->addLayout(pick);
    auto* panes = new QHBoxLayout;
    left_ = new ReplayPane("A");
    right_ = new ReplayPane("B");
    panes->addWidget(left_, 1);
    panes->addWidget(right_, 1);
    rv->addLayout(panes, 1);
    timeline_ = new QSlider(Qt::Horizontal);
    timeline_->setRange(0, 0);
    rv->addWidget(timeline_);
    split->addWidget(replayBox);
    split->setStretchFactor(0, 2), split->setStretchFactor(1, 3);
    return split;
}

BenchmarkView::~BenchmarkView() {
    if (watcher_) {
        cancel();
        watcher_->waitForFinished();
    }
}

QStringList BenchmarkView::planners() const {
    QStringList out;
    for (int i = 0; i < list_->count(); ++i)
        if (list_->item(i)->checkState() == Qt::Checked) out << list_->item(i)->text();
    return out;
}

void BenchmarkView::setPlanners(const QStringList& names) {
    for (int i = 0; i < list_->count(); ++i) list_->item(i)->setCheckState(names.contains(list_->item(i)->text()) ? Qt::Checked : Qt::Unchecked);
}

QString BenchmarkView::statusText() const { return status_->text(); }

void BenchmarkView::cancel() {
    if (cancelled_) cancelled_->store(true);
}

bool BenchmarkView::run(uint64_t seed, int episodes, QString& error, bool wait) {
    if (watcher_) return error = "a benchmark is already running", false;
    if (!doc_->isValid()) return error = "the scenario has problems (see the Validation panel)", false;
    const QStringList names = planners();
    if (names.isEmpty()) return error = "check at least one planner", false;
    std::vector<std::string> list;
    for (const QString& n : names) list.push_back(n.toStdString());
    const Scenario s = doc_->scenario();
    const quint64 generation = doc_->generation();
    // The learned planners fly the file chosen now (Tools > Generalist file...) to the run's end.
    const std::string generalist = generalistFileFor(list);
    cancelled_ = std::make_shared<std::atomic<bool>>(false);
    if (wait) {
        BenchmarkOutcome o = flyBenchmark(s, list, generalist, seed, episodes, cancelled_, {});
        const std::string failed = o.error;  // a failed run keeps the last table shown: its error is this run's
        onFinished(std::move(o), generation);
        return failed.empty() ? true : (error = QString::fromStdString(failed), false);
    }
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    QPointer<BenchmarkView> self(this);
    auto progress = [self, clock](int done, int total) {
        QMetaObject::invokeMethod(
            self,
            [self, clock, done, total] {
                if (!self || !self->running()) return;
                const double el = clock->elapsed() / 1000.0, left = done > 0 ? el * (total - done) / done : -1;
                self->status_->setText(QString("Flying: %1 of %2 episodes, %3 left").arg(done).arg(total).arg(timeLeft(left)));
            },
            Qt::QueuedConnection);
    };
    status_->setText(QString("Flying %1 planners on %2 episodes...").arg(names.size()).arg(episodes));
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    watcher_ = new QFutureWatcher<BenchmarkOutcome>(this);
    connect(watcher_, &QFutureWatcher<BenchmarkOutcome>::finished, this, [this, generation] {
        BenchmarkOutcome o = watcher_->result();
        watcher_->deleteLater();
        watcher_ = nullptr;
        run_->setEnabled(true);
        cancel_->setEnabled(false);
        onFinished(std::move(o), generation);
    });
    watcher_->setFuture(QtConcurrent::run(flyBenchmark, s, list, generalist, seed, episodes, cancelled_, progress));
    return true;
}

void BenchmarkView::onFinished(BenchmarkOutcome o, quint64 generation) {
    const bool cancelled = !o.table.results.empty() && o.table.results.back().cancelled;
    if (!o.error.empty()) {
        if (generation == doc_->generation()) status_->setText("Not flown: " + QString::fromStdString(o.error));
        return;
    }
    const QString stored = cancelled ? QString(", not stored (cancelled)") : storeResult(o);
    if (generation != doc_->generation()) {
        status_->setText("The previous mission's benchmark finished" + stored + "; open that mission to see it.");
        return;
    }
    outcome_ = std::move(o);
    fillTable();
    fillReplayChoices();
    const QString learned = outcome_->generalist.empty()
                                ? QString()
                                : ", the learned planners flying " + QFileInfo(QString::fromStdString(outcome_->generalist)).fileName();
    status_->setText(QString("%1 planners on %2 episodes (seeds %3 to %4) in %5 s%6%7%8.")
                         .arg(outcome_->table.rows.size())
                         .arg(outcome_->table.episodes)
                         .arg(outcome_->table.seed)
                         .arg(outcome_->table.seed + uint64_t(std::max(0, outcome_->table.episodes - 1)))
                         .arg(outcome_->table.wallSeconds, 0, 'f', 1)
                         .arg(cancelled ? ", cancelled part-way" : "")
                         .arg(learned)
                         .arg(stored));
    // The best planner beside the next one that could fly (not one that knows everything).
    const auto& rows = outcome_->table.rows;
    const int a = std::max(0, outcome_->table.best);
    int b = -1;
    for (int i = 0; i < int(rows.size()) && b < 0; ++i)
        if (i != a && !isPerfectKnowledge(rows[size_t(i)].planner)) b = i;
    for (int i = 0; i < int(rows.size()) && b < 0; ++i)
        if (i != a) b = i;
    replay(a, b < 0 ? a : b, 0);
    emit benchmarkFinished();
}

QString BenchmarkView::storeResult(const BenchmarkOutcome& o) const {
    if (databasePath_.isEmpty()) return {};
    Status err;
    auto store = Store::open(databasePath_.toStdString(), Store::Mode::ReadWrite, err);
    int64_t runId = 0;
    nlohmann::json planners = nlohmann::json::array();
    for (const auto& r : o.table.rows) planners.push_back(r.planner);
    nlohmann::json config = {{"planners", planners}, {"episodes", o.table.episodes}, {"seed", o.table.seed}, {"source", "gui"}};
    if (!o.generalist.empty()) config["generalist"] = o.generalist;
    const std::string cfg = config.dump();
    if (store) err = recordEvaluation(*store, o.scenario, RunKind::Benchmark, o.table.seed, cfg, o.table.results, runId);
    return err ? QString(", stored as run %1").arg(runId) : ", not stored: " + QString::fromStdString(err.error);
}

void BenchmarkView::fillTable() {
    const BenchmarkTable& t = outcome_->table;
    table_->setRowCount(0);
    auto num = [](double v, int d) { return std::isfinite(v) ? QString::number(v, 'f', d) : QString("-"); };
    // A team's table: the ratio to the team lower bound where a UAV alone's table has its score.
    const bool team = t.uavs > 1;
    table_->setHorizontalHeaderItem(6, new QTableWidgetItem(team ? "/bound" : "score"));
    table_->horizontalHeaderItem(6)->setToolTip(team ? "median over seeds of the steps over the team lower bound (no team does better)"
                                                     : "the time-discounted score: the mean over targets of 1 - t_found / T");
    for (size_t i = 0; i < t.rows.size(); ++i) {
        const PlannerSummary& r = t.rows[i];
        const int row = table_->rowCount();
        table_->insertRow(row);
        const bool best = int(i) == t.best;
        const QStringList cells = {QString::fromStdString(r.planner) + (best ? " *" : ""),
                                   num(r.foundAllPercent, 1),
                                   num(r.medianSteps, 1),
                                   num(r.p90Steps, 1),
                                   num(r.meanPath, 1),
                                   num(r.hitsPerEpisode, 2),
                                   team ? num(r.medianRatioToBound, 2) : num(r.discountedScore, 3),
                                   num(r.lostPercent, 1),
                                   num(r.decisionMsPerStep, 2)};
        for (int c = 0; c < cells.size(); ++c) {
            auto* it = new QTableWidgetItem(cells[c]);
            if (best) {
                QFont f = it->font();
                f.setBold(true);
                it->setFont(f);
            }
            if (isPerfectKnowledge(r.planner)) it->setToolTip("knows everything: a bound, not a planner to fly");
            table_->setItem(row, c, it);
        }
    }
    if (t.best >= 0) table_->item(t.best, 0)->setToolTip("the best planner that does not know everything: found all most often, then fewest steps");
}

void BenchmarkView::fillReplayChoices() {
    rowA_->clear();
    rowB_->clear();
    for (const auto& r : outcome_->table.rows) {
        rowA_->addItem(QString::fromStdString(r.planner));
        rowB_->addItem(QString::fromStdString(r.planner));
    }
    if (rowB_->count() > 1) rowB_->setCurrentIndex(1);
    episode_->setRange(1, std::max(1, outcome_->table.episodes));
    replayButton_->setEnabled(!outcome_->table.rows.empty());
}

bool BenchmarkView::replay(int a, int b, int episode) {
    if (!outcome_) return false;
    const auto& results = outcome_->table.results;
    if (a < 0 || b < 0 || size_t(a) >= results.size() || size_t(b) >= results.size() || episode < 0) return false;
    int steps = 0;
    for (const auto& [pane, k] : {std::pair<ReplayPane*, int>{left_, a}, {right_, b}}) {
        const EvalResult& r = results[size_t(k)];
        pane->setTitle(QString::fromStdString(r.planner) + QString(", seed %1").arg(r.seed + uint64_t(episode)));
        if (size_t(episode) >= r.episodes.size() || r.episodes[size_t(episode)].trace.uav.empty()) {
            pane->clear();
            pane->setPlaceholder("No trace kept of this episode (longer than 5 000 steps, or not flown).");
            continue;
        }
        const EvaluatedEpisode& e = r.episodes[size_t(episode)];
        pane->setEpisode(outcome_->scenario, e.outcome, e.trace);
        steps = std::max(steps, pane->steps());
    }
    rowA_->setCurrentIndex(a);
    rowB_->setCurrentIndex(b);
    episode_->setValue(episode + 1);
    timeline_->blockSignals(true);
    timeline_->setRange(0, steps);
    timeline_->setValue(steps);
    timeline_->blockSignals(false);
    showStep(steps);
    return true;
}

void BenchmarkView::showStep(int t) {
    for (ReplayPane* p : {left_, right_})
        if (p->hasEpisode()) p->showStep(std::min(t, p->steps()));
}

}  // namespace seeker::ui
