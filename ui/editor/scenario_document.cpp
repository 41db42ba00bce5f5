#include "editor/scenario_document.h"

#include <QFileInfo>

#include <algorithm>

#include "env/environment.h"
#include "scenario_io/scenario_io.h"
#include "scenario_io/validate.h"
#include "world/world.h"

namespace seeker::ui {

namespace {

// An edit of one of the document's values (the scenario, the flight): before and after, set
// through the document so that it says what changed. One gesture's edits merge by id.
template <typename T, void (ScenarioDocument::*Set)(const T&)> class SnapshotCommand : public QUndoCommand {
public:
    SnapshotCommand(ScenarioDocument* doc, const QString& text, T before, T after, int mergeId)
        : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)), mergeId_(mergeId) {}
    void redo() override { (doc_->*Set)(after_); }
    void undo() override { (doc_->*Set)(before_); }
    int id() const override { return mergeId_; }
    bool mergeWith(const QUndoCommand* other) override {
        // Ids are unique per gesture, and a gesture edits one kind of value.
        const auto* same = dynamic_cast<const SnapshotCommand*>(other);
        if (!same || other->id() != id()) return false;
        after_ = same->after_;
        return true;
    }

private:
    ScenarioDocument* doc_;
    T before_, after_;
    int mergeId_;
};

using ScenarioCommand = SnapshotCommand<Scenario, &ScenarioDocument::setScenario>;
using FlightCommand = SnapshotCommand<std::optional<FlownEpisode>, &ScenarioDocument::setFlight>;

}  // namespace

void ScenarioDocument::applyFlight(const QString& text, const std::optional<FlownEpisode>& after, int mergeId) {
    if (!after && !flight_) return;
    undo_.push(new FlightCommand(this, text, flight_, after, mergeId));
}

void ScenarioDocument::setFlight(const std::optional<FlownEpisode>& f) {
    flight_ = f;
    emit flightChanged();
}

ScenarioDocument::ScenarioDocument(QObject* parent) : QObject(parent) {
    connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool) { emit modifiedChanged(isModified()); });
    scenario_.name = "untitled";
    analyse();
}

void ScenarioDocument::apply(const QString& text, const Scenario& after, int mergeId) {
    if (after == scenario_) return;
    undo_.push(new ScenarioCommand(this, text, scenario_, after, mergeId));
}

void ScenarioDocument::setScenario(const Scenario& s) {
    scenario_ = s;
    const bool shrunk = activeUav_ >= scenario_.teamSize();
    if (shrunk) activeUav_ = scenario_.teamSize() - 1;
    analyse();
    emit changed();
    if (shrunk) emit activeUavChanged(activeUav_);
}

void ScenarioDocument::setActiveUav(int k) {
    k = std::clamp(k, 0, scenario_.teamSize() - 1);
    if (k == activeUav_) return;
    activeUav_ = k;
    emit activeUavChanged(k);
}

void ScenarioDocument::reset(const Scenario& s, const QString& filePath, bool modified) {
    undo_.clear();
    if (flight_) setFlight(std::nullopt);  // the previous mission's flight goes with it
    forcedModified_ = modified;
    filePath_ = filePath;
    ++generation_;
    setScenario(s);
    emit replaced();
    emit filePathChanged(filePath_);
    emit modifiedChanged(isModified());
}

bool ScenarioDocument::open(const QString& path, QString& error) {
    // Build the new document first; the open one changes only when that succeeded. A draft
    // opens (an unfinished scene is the editor's to show, in its validation panel).
    auto r = loadScenarioFile(path.toStdString(), ScenarioChecks::Draft);
    if (!r.ok()) {
        QStringList lines;
        for (const auto& d : r.errors) lines << QString::fromStdString(d.str());
        error = lines.join('\n');
        return false;
    }
    reset(*r.value, path);
    return true;
}

bool ScenarioDocument::saveAs(const QString& path, QString& error) {
    if (path.isEmpty()) {
        error = "no file name given";
        return false;
    }
    if (Status st = saveScenarioFile(path.toStdString(), scenario_); !st) {
        error = QString::fromStdString(st.error);
        return false;
    }
    filePath_ = path;
    forcedModified_ = false;
    undo_.setClean();
    emit filePathChanged(filePath_);
    emit modifiedChanged(isModified());
    return true;
}

void ScenarioDocument::markSavedAs(const Scenario& saved) {
    if (!(saved == scenario_)) apply("Rename to " + QString::fromStdString(saved.name), saved);
    forcedModified_ = false;
    undo_.setClean();
    emit filePathChanged(filePath_);
    emit modifiedChanged(isModified());
}

QString ScenarioDocument::displayName() const {
    if (!filePath_.isEmpty()) return QFileInfo(filePath_).fileName();
    return QString::fromStdString(scenario_.name.empty() ? "untitled" : scenario_.name);
}

void ScenarioDocument::setPreviewSeed(uint64_t s) {
    previewSeed_ = s;
    analyse();
    emit changed();
}

void ScenarioDocument::analyse() {
    problems_ = validateScenario(scenario_);
    routes_.reset();
    previewStart_ = scenario_.uav.startArea ? scenario_.uav.startArea->centroid() : scenario_.uav.start;
    if (!problems_.empty()) return;
    World world(scenario_);
    TargetPlanner planner(scenario_, world);
    routes_ = planner.plan(previewSeed_);
    previewStart_ = uavStartFor(scenario_, world, previewSeed_);
}

}  // namespace seeker::ui
