#pragma once
// A scenario's scene and a flown episode as items of a QGraphicsScene in world coordinates,
// drawn with QtScenePainter (the replay's and the editor's views; Qt Widgets).
#include <QGraphicsItem>

#include <optional>

#include "draw/qt_scene_painter.h"

namespace seeker::ui {

// A scenario's scene (drawScene) as one item of a QGraphicsScene in world coordinates: the
// replay's, the reports' and the editor's (with its selection and problems marked).
class SceneItem : public QGraphicsItem {
public:
    SceneItem(const Scenario& s, SceneLayers layers);
    QRectF boundingRect() const override { return bounds_; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;
    // The heat map drawn under the areas and obstacles (nullptr: none); the frame must outlive it.
    void setHeat(const std::vector<float>* frame, int nx, int ny, double cell) {
        layers_.heat = frame, layers_.heatNx = nx, layers_.heatNy = ny, layers_.heatCell = cell;
        update();
    }
    void setMarks(SceneMarks m) {
        marks_ = std::move(m);
        layers_.marks = &marks_;
        update();
    }
    void setRoutes(const std::optional<TargetPlan>& plan) {
        routes_ = plan;
        layers_.routes = routes_ ? &*routes_ : nullptr;
        update();
    }

private:
    Scenario s_;
    SceneLayers layers_;
    SceneMarks marks_;
    std::optional<TargetPlan> routes_;
    QRectF bounds_;
};

// A flown episode at one step (drawEpisode), drawn over its scene's item.
class EpisodeItem : public QGraphicsItem {
public:
    EpisodeItem(const Scenario& s, const EpisodeTrace& trace, const std::vector<int>& visitedStep);
    QRectF boundingRect() const override { return bounds_; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override;
    void setStep(int t) {
        t_ = t;
        update();
    }

private:
    EpisodeTrace trace_;
    std::vector<int> visitedStep_;
    double foRadius_;
    int t_ = 0;
    QRectF bounds_;
};

}  // namespace seeker::ui
