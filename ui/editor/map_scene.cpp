#include "editor/map_scene.h"

#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QGraphicsSceneHelpEvent>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QToolTip>
#include <QKeyEvent>
#include <QPainter>

#include <cmath>

#include "draw/scene_items.h"
#include "geometry/polygon.h"
#include "scenario/obstacle.h"
#include "json/json_reader.h"
#include "scenario/describe.h"
#include "scenario_io/scenario_io.h"
#include "sensing/detection.h"
#include "world/world.h"

namespace seeker::ui {

namespace {

QPointF qp(const Vec2& v) { return {v.x(), v.y()}; }
Vec2 vp(const QPointF& p) { return {p.x(), p.y()}; }

// The scene's palette (render/scene_draw.h), with the editor's own selection and problem colours.
const QColor kObstacleSelected = qcolor(palette::selected), kUav = qcolor(palette::uav), kGoal = qcolor(palette::goal);
constexpr double kHandle = 0.45;  // world units

Obstacle moved(Obstacle o, double dx, double dy) {
    const Vec2 d(dx, dy);
    std::visit(
        [&](auto& ob) {
            using T = std::decay_t<decltype(ob)>;
            if constexpr (std::is_same_v<T, PolygonObstacle>) {
                for (auto& p : ob.points) p += d;
            } else {
                ob.center += d;
            }
        },
        o);
    return o;
}

// The viridis-like ramp of the paper's Fig. 2.
QColor ramp(double t) {
    t = std::clamp(t, 0.0, 1.0);
    const double r = 0.267 + t * (0.993 - 0.267) * t, g = 0.005 + t * 0.9, b = 0.33 + 0.3 * std::sin(3.0 * t) - 0.2 * t;
    return QColor::fromRgbF(float(std::clamp(r, 0.0, 1.0)), float(std::clamp(g, 0.0, 1.0)), float(std::clamp(b, 0.0, 1.0)));
}

}  // namespace

MapScene::MapScene(ScenarioDocument* doc, QObject* parent) : QGraphicsScene(parent), doc_(doc) {
    // Another mission: the previous one's training trail and background image go with it.
    connect(doc_, &ScenarioDocument::replaced, this, [this] {
        setTrail({});
        setBackgroundImage({}, {});
    });
    // The flight edited (a waypoint's drag: every mouse move): its own items drawn again, not the map.
    connect(doc_, &ScenarioDocument::flightChanged, this, [this] {
        const auto& f = doc_->flight();
        if (waypoint_ >= 0 && (!f || waypoint_ >= int(f->path.size()))) setSelectedWaypoint(-1);
        redrawFlight();
    });
    connect(doc_, &ScenarioDocument::changed, this, [this] {
        // Drop selected indices that no longer exist (after undo of an addition, say).
        std::set<Selected> keep;
        for (const auto& s : selection_)
            if ((s.part != Part::Obstacle || s.index < int(doc_->scenario().obstacles.size())) &&
                (s.part != Part::Uav || s.index < doc_->scenario().teamSize()))
                keep.insert(s);
        const bool changedSel = keep.size() != selection_.size();
        selection_ = keep;
        rebuild();
        if (changedSel) emit selectionChanged();
    });
    rebuild();
}

void MapScene::setTool(Tool t) {
    tool_ = t;
    if (!polygon_.empty()) emit statusMessage("Polygon cancelled");
    polygon_.clear();
    drag_ = Drag::None;
    rebuild();
}

QPointF MapScene::snapped(const QPointF& p) const {
    if (!snap_) return p;
    return {std::round(p.x() / grid_) * grid_, std::round(p.y() / grid_) * grid_};
}

int MapScene::obstacleAt(const QPointF& p, double tolerance) const {
    const auto& obs = doc_->scenario().obstacles;
    for (int i = int(obs.size()) - 1; i >= 0; --i)
        if (signedDistance(makeShape(obs[size_t(i)]), vp(p)) <= tolerance) return i;
    return -1;
}

std::vector<int> MapScene::selectedObstacles() const {
    std::vector<int> out;
    for (const auto& s : selection_)
        if (s.part == Part::Obstacle) out.push_back(s.index);
    return out;
}

void MapScene::setSelection(const std::set<Selected>& s) {
    selection_ = s;
    rebuild();
    emit selectionChanged();
}

void MapScene::selectAll() {
    std::set<Selected> all;
    for (int i = 0; i < int(doc_->scenario().obstacles.size()); ++i) all.insert({Part::Obstacle, i});
    setSelection(all);
}

void MapScene::selectInRect(const QRectF& r, bool add) {
    std::set<Selected> s = add ? selection_ : std::set<Selected>{};
    const auto& obs = doc_->scenario().obstacles;
    for (int i = 0; i < int(obs.size()); ++i) {
        const Aabb b = makeShape(obs[size_t(i)]).box;
        if (r.contains(QRectF(QPointF(b.lo.x(), b.lo.y()), QPointF(b.hi.x(), b.hi.y())).normalized())) s.insert({Part::Obstacle, i});
    }
    setSelection(s);
}

// The problem's field is the part named by prefix or one of its fields ("obstacles[1]" names
// "obstacles[1].radius", not "obstacles[10]").
static bool namesPart(const std::string& path, const std::string& prefix) {
    return path.rfind(prefix, 0) == 0 && (path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '[');
}

bool MapScene::problemAt(const std::string& prefix) const {
    for (const auto& d : doc_->problems())
        if (namesPart(d.path, prefix)) return true;
    return false;
}

void MapScene::rebuild() {
    preview_ = nullptr;
    trailItem_ = nullptr;
    flightItems_.clear();
    clear();
    const Scenario& s = doc_->scenario();
    setSceneRect(-0.1 * s.world.width, -0.1 * s.world.height, 1.2 * s.world.width, 1.2 * s.world.height);
    addSceneDrawing();
    if (showConfidence_) addConfidenceMap();
    addPolygonInProgress();
    addHandles();
    addFlight();
    drawTrail();
}

double MapScene::pixels(double n) const {
    if (views().isEmpty()) return n * 0.1;
    const double scale = std::abs(views().first()->transform().m11());
    return scale > 0 ? n / scale : n * 0.1;
}

void MapScene::addFlight() {
    const auto& f = doc_->flight();
    if (!showFlight_ || !f || f->path.empty()) return;
    QPainterPath path;
    path.moveTo(qp(f->path[0]));
    for (size_t k = 1; k < f->path.size(); ++k) path.lineTo(qp(f->path[k]));
    QPen line(qcolor(palette::path), 2);
    line.setCosmetic(true);
    flightItems_.push_back(addPath(path, line));
    flightItems_.back()->setZValue(10);
    // Waypoints as squares of a few pixels whatever the zoom; the selected one larger, filled.
    for (size_t k = 0; k < f->path.size(); ++k) {
        const bool sel = int(k) == waypoint_;
        const double h = sel ? 5.0 : 3.0;
        auto* r = addRect(QRectF(-h, -h, 2 * h, 2 * h), QPen(qcolor(palette::path), 1),
                          QBrush(k == 0 ? kUav
                                 : sel  ? kObstacleSelected
                                        : QColor(Qt::white)));
        r->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        r->setPos(qp(f->path[k]));
        r->setZValue(sel ? 12 : 11);
        r->setToolTip(k == 0 ? QString("take-off") : QString("waypoint %1 of %2").arg(k).arg(f->path.size() - 1));
        flightItems_.push_back(r);
    }
}

void MapScene::redrawFlight() {
    for (QGraphicsItem* item : flightItems_) {
        removeItem(item);
        delete item;
    }
    flightItems_.clear();
    addFlight();
}

void MapScene::setSelectedWaypoint(int k) {
    if (k == waypoint_) return;
    waypoint_ = k;
    redrawFlight();
    emit waypointSelected(k);
}

int MapScene::waypointAt(const QPointF& p) const {
    const auto& f = doc_->flight();
    if (!showFlight_ || !f) return -1;
    const double tol = pixels(6);
    int best = -1;
    double bestD = tol;
    for (size_t k = 1; k < f->path.size(); ++k)
        if (const double d = (f->path[k] - vp(p)).norm(); d <= bestD) best = int(k), bestD = d;
    return best;
}

int MapScene::legAt(const QPointF& p) const {
    const auto& f = doc_->flight();
    if (!showFlight_ || !f) return -1;
    const double tol = pixels(5);
    for (size_t k = 1; k < f->path.size(); ++k) {
        const Vec2 a = f->path[k - 1], b = f->path[k], d = b - a;
        const double t = d.squaredNorm() > 0 ? std::clamp((vp(p) - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        if ((a + t * d - vp(p)).norm() <= tol) return int(k);
    }
    return -1;
}

void MapScene::moveWaypointTo(int k, const QPointF& p, int mergeId) {
    // A drag moves the waypoint from where it was at the press: one edit, however many moves.
    auto f = mergeId >= 0 && mergeId == mergeId_ && dragFlight_ ? dragFlight_ : doc_->flight();
    if (!f || !moveWaypoint(*f, size_t(k), vp(p))) return;
    doc_->applyFlight(QString("Move waypoint %1").arg(k), f, mergeId);
}

void MapScene::insertWaypointAt(int k, const QPointF& p) {
    auto f = doc_->flight();
    if (!f || !insertWaypoint(*f, size_t(k), vp(p))) return;
    doc_->applyFlight(QString("Insert waypoint %1").arg(k), f);
    setSelectedWaypoint(k);
}

void MapScene::deleteSelectedWaypoint() {
    auto f = doc_->flight();
    const int k = waypoint_;
    if (!f || k < 1 || !deleteWaypoint(*f, size_t(k))) {
        if (f && k >= 1) emit statusMessage("The take-off and one waypoint after it stay: waypoint not deleted");
        return;
    }
    doc_->applyFlight(QString("Delete waypoint %1").arg(k), f);
    setSelectedWaypoint(std::min(k, int(f->path.size()) - 1));
}

SceneMarks MapScene::marks() const {
    SceneMarks m;
    for (int i = 0; i < int(doc_->scenario().obstacles.size()); ++i) {
        if (selection_.count({Part::Obstacle, i})) m.selectedObstacles.push_back(i);
        if (problemAt(jsonPathIndex("obstacles", size_t(i)))) m.invalidObstacles.push_back(i);
    }
    m.priorSelected = selection_.count({Part::StartZone, -1}) > 0;
    m.priorInvalid = problemAt("start_zone") || problemAt("targets.prior");
    m.goalSelected = selection_.count({Part::Goal, -1}) > 0;
    m.goalInvalid = problemAt("goal");
    const Scenario& s = doc_->scenario();
    m.uavSelected = selection_.count({Part::Uav, -1}) > 0 || selection_.count({Part::Uav, 0}) > 0;
    m.uavInvalid = s.teamSize() > 1 ? problemAt("uavs[0]") : problemAt("uav");
    for (int k = 1; k < s.teamSize(); ++k) {
        if (selection_.count({Part::Uav, k})) m.selectedTeam.push_back(k);
        if (problemAt(jsonPathIndex("uavs", size_t(k)))) m.invalidTeam.push_back(k);
    }
    return m;
}

void MapScene::addSceneDrawing() {
    // The scene's one drawing (render/scene_draw.h) with the selection and the problems marked;
    // the world's fill, its grid and any background image are the scene's background.
    seeker::SceneLayers layers;  // not QGraphicsScene's
    layers.worldFill = false;
    layers.fieldOfObservation = showFo_;
    layers.uavGiven = true;  // the preview episode's take-off point (a start area's free point)
    layers.uav = doc_->previewStart();
    auto* item = new SceneItem(doc_->scenario(), layers);
    item->setMarks(marks());
    if (showRoutes_) item->setRoutes(doc_->routes());
    addItem(item);
}

void MapScene::addConfidenceMap() {
    // Fig. 2: D around the UAV start, as the detector sees it (occlusion included).
    const Scenario& s = doc_->scenario();
    const Vec2 u = doc_->previewStart();
    const Detector det(s.sensing);
    World w(s);
    const double r = det.radius();
    const int n = 160;
    QImage img(n, n, QImage::Format_ARGB32);
    img.fill(Qt::transparent);
    const double dmax = det.dMax();
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const Vec2 p = u + Vec2((i + 0.5) / n * 2 * r - r, r - (j + 0.5) / n * 2 * r);
            if ((p - u).norm() > r || !w.inside(p)) continue;
            const double D = det.sense(w, u, p);
            // A log scale: D spans four decades inside the FO.
            const double t = D > 0 ? std::clamp(std::log10(D / dmax) / 4.0 + 1.0, 0.0, 1.0) : 0.0;
            QColor c = ramp(t);
            c.setAlphaF(0.75f);
            img.setPixelColor(i, n - 1 - j, c);
        }
    auto* pix = addPixmap(QPixmap::fromImage(img));
    pix->setTransformationMode(Qt::SmoothTransformation);
    pix->setScale(2 * r / n);
    pix->setPos(u.x() - r, u.y() - r);
    pix->setZValue(1);
    // The visit boundary D = D_min.
    const double vd = det.visitDistance();
    addEllipse(QRectF(u.x() - vd, u.y() - vd, 2 * vd, 2 * vd), QPen(Qt::white, 0, Qt::DashLine))->setZValue(1);
}

void MapScene::addPolygonInProgress() {
    if (!isPolygonTool(tool_) || polygon_.empty()) return;
    QPainterPath path;
    path.moveTo(polygon_[0]);
    for (size_t k = 1; k < polygon_.size(); ++k) path.lineTo(polygon_[k]);
    addPath(path, QPen(kObstacleSelected, 0.1))->setZValue(6);
    for (const auto& p : polygon_) addEllipse(QRectF(p.x() - 0.2, p.y() - 0.2, 0.4, 0.4), Qt::NoPen, QBrush(kObstacleSelected))->setZValue(6);
}

void MapScene::helpEvent(QGraphicsSceneHelpEvent* e) {
    // What is under the pointer, in words (scenario/describe.h), with its problem if it has one.
    const int i = obstacleAt(e->scenePos(), 0.1);
    QString text;
    if (i >= 0) {
        const std::string path = jsonPathIndex("obstacles", size_t(i));
        text = QString::fromStdString(describeField(doc_->scenario(), path));
        if (!text.isEmpty()) text[0] = text[0].toUpper();
        for (const auto& d : doc_->problems())
            if (namesPart(d.path, path)) text += "\n" + QString::fromStdString(operatorMessage(doc_->scenario(), d));
    }
    if (text.isEmpty())
        QToolTip::hideText();
    else
        QToolTip::showText(e->screenPos(), text);
    e->setAccepted(!text.isEmpty());
}

void MapScene::setTrail(const std::vector<Vec2>& points) {
    trail_ = points;
    drawTrail();
}

void MapScene::drawTrail() {
    if (trailItem_) {
        removeItem(trailItem_);
        delete trailItem_;
        trailItem_ = nullptr;
    }
    if (trail_.size() < 2) return;
    QPainterPath path;
    path.moveTo(qp(trail_[0]));
    for (size_t k = 1; k < trail_.size(); ++k) path.lineTo(qp(trail_[k]));
    trailItem_ = addPath(path, QPen(qcolor(palette::path), 0.25, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    trailItem_->setZValue(7);
}

std::vector<Vec2>* MapScene::verticesOf(Scenario& s) const {
    if (selection_.size() != 1) return nullptr;
    const Selected& one = *selection_.begin();
    auto polygonOf = [](Area& a) { return a.isRect() ? nullptr : &a.points; };
    switch (one.part) {
        case Part::Obstacle:
            if (one.index < 0 || one.index >= int(s.obstacles.size())) return nullptr;
            if (auto* p = std::get_if<PolygonObstacle>(&s.obstacles[size_t(one.index)])) return &p->points;
            return nullptr;
        case Part::StartZone: return polygonOf(s.targets.prior);
        case Part::Goal: return s.goal.isArea ? polygonOf(s.goal.area) : nullptr;
        case Part::Uav: {
            const int k = std::max(0, one.index);
            if (k >= s.teamSize() || !s.uavAt(k).startArea) return nullptr;
            return polygonOf(*s.uavAt(k).startArea);
        }
    }
    return nullptr;
}

int MapScene::vertexAt(const QPointF& p) const {
    Scenario s = doc_->scenario();
    const std::vector<Vec2>* v = verticesOf(s);
    if (!v || tool_ != Tool::Select) return -1;
    for (size_t k = 0; k < v->size(); ++k)
        if (((*v)[k] - vp(p)).norm() <= pixels(6)) return int(k);
    return -1;
}

void MapScene::moveVertexTo(int k, const QPointF& p, int mergeId) {
    Scenario s = mergeId >= 0 && mergeId == mergeId_ ? dragScenario_ : doc_->scenario();
    std::vector<Vec2>* v = verticesOf(s);
    if (!v || k < 0 || k >= int(v->size())) return;
    (*v)[size_t(k)] = vp(p);
    doc_->apply(QString("Move vertex %1").arg(k + 1), s, mergeId);
}

void MapScene::addHandles() {
    if (tool_ == Tool::Select) {
        // A selected polygon's vertices (an obstacle's or an area's), dragged one at a time.
        Scenario s = doc_->scenario();
        if (const std::vector<Vec2>* v = verticesOf(s))
            for (const Vec2& at : *v) {
                auto* r = addRect(QRectF(-4, -4, 8, 8), QPen(Qt::white, 1), QBrush(kObstacleSelected));
                r->setFlag(QGraphicsItem::ItemIgnoresTransformations);
                r->setPos(qp(at));
                r->setZValue(9);
            }
    }
    const auto sel = selectedObstacles();
    if (sel.size() != 1 || tool_ != Tool::Select) return;
    const Obstacle& o = doc_->scenario().obstacles[size_t(sel[0])];
    auto handle = [&](const QPointF& p) {
        addRect(QRectF(p.x() - kHandle / 2, p.y() - kHandle / 2, kHandle, kHandle), QPen(Qt::white, 0), QBrush(kObstacleSelected))->setZValue(8);
    };
    if (auto c = std::get_if<CircleObstacle>(&o)) handle(QPointF(c->center.x() + c->radius, c->center.y()));
    if (auto r = std::get_if<RectObstacle>(&o)) {
        const auto pts = obstacleOutline(o);
        handle(qp(pts[2]));  // the +x +y corner resizes
        const Vec2 up(-std::sin(r->angle), std::cos(r->angle));
        const Vec2 rot = r->center + (r->halfSize.y() + 1.2) * up;
        addEllipse(QRectF(rot.x() - kHandle / 2, rot.y() - kHandle / 2, kHandle, kHandle), QPen(Qt::white, 0), QBrush(kUav))->setZValue(8);
    }
}

void MapScene::setBackgroundImage(const QImage& image, const QTransform& pixelsToMap) {
    background_ = image;
    backgroundTransform_ = pixelsToMap;
    invalidate(sceneRect(), QGraphicsScene::BackgroundLayer);
    update();
}

void MapScene::drawBackground(QPainter* p, const QRectF& rect) {
    QGraphicsScene::drawBackground(p, rect);
    const Scenario& s = doc_->scenario();
    p->fillRect(QRectF(0, 0, s.world.width, s.world.height), qcolor(palette::world));
    if (!background_.isNull()) {
        p->save();
        p->setTransform(backgroundTransform_ * p->transform());
        p->setRenderHint(QPainter::SmoothPixmapTransform);
        p->drawImage(QPointF(0, 0), background_);
        p->restore();
    }
    if (!snap_) return;
    // A light grid inside the world, at least 6 px apart on screen.
    const double scale = p->transform().m11();
    double step = grid_;
    while (step * std::fabs(scale) < 6) step *= 2;
    QPen pen(background_.isNull() ? QColor(228, 228, 220) : QColor(255, 255, 255, 60), 0);
    p->setPen(pen);
    for (double x = 0; x <= s.world.width; x += step) p->drawLine(QPointF(x, 0), QPointF(x, s.world.height));
    for (double y = 0; y <= s.world.height; y += step) p->drawLine(QPointF(0, y), QPointF(s.world.width, y));
}

Scenario MapScene::translated(const Scenario& s0, const std::set<Selected>& sel, double dx, double dy) const {
    Scenario s = s0;
    for (const auto& e : sel) {
        switch (e.part) {
            case Part::Obstacle:
                if (e.index < int(s.obstacles.size())) s.obstacles[size_t(e.index)] = moved(s.obstacles[size_t(e.index)], dx, dy);
                break;
            case Part::StartZone: s.targets.prior.translate(Vec2(dx, dy)); break;
            case Part::Goal: s.goal.mean += Vec2(dx, dy); break;
            case Part::Uav: {  // the start, or its area with it (index: the team's UAV k; -1 the first)
                if (std::max(0, e.index) >= s.teamSize()) break;
                UavConfig& u = s.uavAt(std::max(0, e.index));
                u.start += Vec2(dx, dy);
                if (u.startArea) u.startArea->translate(Vec2(dx, dy));
                break;
            }
        }
    }
    return s;
}

void MapScene::addObstacle(const Obstacle& o, const QString& what) {
    Scenario s = doc_->scenario();
    s.obstacles.push_back(o);
    doc_->apply(what, s);
    setSelection({{Part::Obstacle, int(s.obstacles.size()) - 1}});
}

bool MapScene::finishPolygon(QString& error) {
    std::vector<Vec2> pts;
    for (const auto& p : polygon_) pts.push_back(vp(p));
    // A double-click also lands as a click: drop a repeated last point.
    while (pts.size() >= 2 && (pts.back() - pts[pts.size() - 2]).norm() < 1e-9) pts.pop_back();
    if (pts.size() < 3) {
        error = "a polygon needs at least 3 points";
        return false;
    }
    std::string why;
    if (!isSimplePolygon(pts, &why)) {
        error = "the polygon " + QString::fromStdString(why) + ": move or remove a point";  // "crosses itself (edge from point 1 ...)"
        return false;
    }
    polygon_.clear();
    Scenario s = doc_->scenario();
    switch (tool_) {
        case Tool::PriorPolygon:
            s.targets.prior = Area::polygon(pts);
            doc_->apply("Set the targets' prior area", s);
            break;
        case Tool::GoalPolygon:
            s.goal.isArea = true;
            s.goal.area = Area::polygon(pts);
            s.goal.mean = s.goal.area.centroid();
            doc_->apply("Set the goal area", s);
            break;
        case Tool::UavArea: {
            UavConfig& u = s.uavAt(doc_->activeUav());
            u.startArea = Area::polygon(pts);
            if (!u.startArea->contains(u.start)) u.start = u.startArea->centroid();
            doc_->apply(s.teamSize() > 1 ? QString("Set UAV %1's start area").arg(doc_->activeUav() + 1) : QString("Set the UAV start area"), s);
            break;
        }
        default: addObstacle(PolygonObstacle{pts}, "Add polygon"); break;
    }
    rebuild();
    // The drawing's "Polygon: N points" hint does not outlive it.
    emit statusMessage(QString("Polygon closed: %1 points").arg(pts.size()));
    return true;
}

void MapScene::deleteSelection() {
    if (waypoint_ >= 1) return deleteSelectedWaypoint();  // a waypoint picked on the map goes first
    const auto sel = selectedObstacles();
    if (sel.empty()) return;
    Scenario s = doc_->scenario();
    for (auto it = sel.rbegin(); it != sel.rend(); ++it) s.obstacles.erase(s.obstacles.begin() + *it);
    selection_.clear();
    doc_->apply(sel.size() == 1 ? "Delete obstacle" : QString("Delete %1 obstacles").arg(sel.size()), s);
    emit selectionChanged();
}

void MapScene::nudgeSelection(double dx, double dy) {
    if (selection_.empty()) return;
    doc_->apply("Move", translated(doc_->scenario(), selection_, dx, dy));
}

QString MapScene::copySelection() const {
    std::vector<Obstacle> out;
    for (int i : selectedObstacles()) out.push_back(doc_->scenario().obstacles[size_t(i)]);
    if (out.empty()) return {};
    return QString::fromStdString(obstaclesToText(out));
}

bool MapScene::paste(const QString& text, QString& error, const QPointF& offset) {
    auto r = parseObstacles(text.toStdString(), "clipboard");
    if (!r.ok()) {
        error = r.errors.empty() ? "nothing to paste" : QString::fromStdString(r.errors.front().str());
        return false;
    }
    Scenario s = doc_->scenario();
    std::set<Selected> sel;
    for (const auto& o : *r.value) {
        s.obstacles.push_back(moved(o, offset.x(), offset.y()));
        sel.insert({Part::Obstacle, int(s.obstacles.size()) - 1});
    }
    doc_->apply(r.value->size() == 1 ? "Paste obstacle" : QString("Paste %1 obstacles").arg(r.value->size()), s);
    setSelection(sel);
    return true;
}

void MapScene::duplicateSelection() {
    const QString text = copySelection();
    QString err;
    if (!text.isEmpty()) paste(text, err, QPointF(grid_ * 2, -grid_ * 2));
}

void MapScene::updatePreview(const QPointF& p) {
    if (preview_) {
        removeItem(preview_);
        delete preview_;
        preview_ = nullptr;
    }
    const QPen pen(kObstacleSelected, 0, Qt::DashLine);
    const QPointF a = dragStart_, b = snapped(p);
    switch (tool_) {
        case Tool::Circle: {
            const double r = std::hypot(b.x() - a.x(), b.y() - a.y());
            preview_ = addEllipse(QRectF(a.x() - r, a.y() - r, 2 * r, 2 * r), pen);
            break;
        }
        case Tool::Rect:
        case Tool::StartZone: preview_ = addRect(QRectF(a, b).normalized(), pen); break;
        case Tool::Goal: {
            const double r = std::hypot(b.x() - a.x(), b.y() - a.y());
            preview_ = addEllipse(QRectF(a.x() - r, a.y() - r, 2 * r, 2 * r), QPen(kGoal, 0, Qt::DashLine));
            break;
        }
        default: break;
    }
    if (preview_) preview_->setZValue(9);
}

MapScene::Drag MapScene::handleAt(const QPointF& p) const {
    const auto sel = selectedObstacles();
    if (sel.size() != 1) return Drag::None;
    const Obstacle& o = doc_->scenario().obstacles[size_t(sel[0])];
    if (auto c = std::get_if<CircleObstacle>(&o); c && QLineF(p, QPointF(c->center.x() + c->radius, c->center.y())).length() < kHandle)
        return Drag::Radius;
    if (auto r = std::get_if<RectObstacle>(&o)) {
        const Vec2 up(-std::sin(r->angle), std::cos(r->angle));
        if ((vp(p) - obstacleOutline(o)[2]).norm() < kHandle) return Drag::RectCorner;
        if ((vp(p) - (r->center + (r->halfSize.y() + 1.2) * up)).norm() < kHandle) return Drag::RectRotate;
    }
    return Drag::None;
}

std::optional<Selected> MapScene::partAt(const QPointF& p) const {
    const Scenario& s = doc_->scenario();
    if ((vp(p) - doc_->previewStart()).norm() < 0.9) return Selected{Part::Uav, -1};
    for (int k = 1; k < s.teamSize(); ++k) {  // a team's other UAVs, at their markers
        const UavConfig& u = s.uavAt(k);
        if ((vp(p) - (u.startArea ? u.startArea->centroid() : u.start)).norm() < 0.9) return Selected{Part::Uav, k};
    }
    if (int i = obstacleAt(p, 0.05); i >= 0) return Selected{Part::Obstacle, i};
    if ((vp(p) - s.goal.mean).norm() < std::max(3 * s.goal.sigma, 0.5)) return Selected{Part::Goal, -1};
    for (int k = 0; k < s.teamSize(); ++k)  // inside a start area: its UAV (a shared one: the first)
        if (s.uavAt(k).startArea && s.uavAt(k).startArea->contains(vp(p))) return Selected{Part::Uav, k == 0 ? -1 : k};
    if (s.targets.prior.contains(vp(p))) return Selected{Part::StartZone, -1};
    return std::nullopt;
}

void MapScene::pressSelect(QGraphicsSceneMouseEvent* e) {
    const QPointF p = e->scenePos();
    // The flight's waypoints over everything (they are drawn on top).
    if (const int k = waypointAt(p); k >= 1) {
        setSelectedWaypoint(k);
        dragFlight_ = doc_->flight();
        drag_ = Drag::Waypoint;
        e->accept();
        return;
    }
    if (waypoint_ >= 0) setSelectedWaypoint(-1);
    // A selected polygon's vertices, then the handles of a single selected obstacle.
    if (const int k = vertexAt(p); k >= 0) {
        vertex_ = k;
        drag_ = Drag::Vertex;
        e->accept();
        return;
    }
    if (const Drag d = handleAt(p); d != Drag::None) {
        drag_ = d;
        e->accept();
        return;
    }
    const std::optional<Selected> hit = partAt(p);
    const bool shift = e->modifiers() & Qt::ShiftModifier;
    if (!hit) {
        if (!shift && !selection_.empty()) setSelection({});
        e->ignore();  // empty space: the view draws a rubber band
        return;
    }
    if (shift) {
        auto sel2 = selection_;
        if (sel2.count(*hit))
            sel2.erase(*hit);
        else
            sel2.insert(*hit);
        setSelection(sel2);
    } else if (!selection_.count(*hit)) {
        setSelection({*hit});
    }
    if (selection_.count(*hit)) drag_ = Drag::Move;
    if (hit->part == Part::Uav) doc_->setActiveUav(std::max(0, hit->index));  // the properties show the UAV picked
    e->accept();
}

void MapScene::mousePressEvent(QGraphicsSceneMouseEvent* e) {
    if (e->button() != Qt::LeftButton) return QGraphicsScene::mousePressEvent(e);
    const QPointF p = e->scenePos();
    dragStart_ = snapped(p);
    dragScenario_ = doc_->scenario();
    mergeId_ = doc_->newMergeId();
    if (tool_ == Tool::Select) return pressSelect(e);
    e->accept();
    if (isPolygonTool(tool_)) {
        polygon_.push_back(snapped(p));
        rebuild();
        emit statusMessage(QString("Polygon: %1 points; double-click to close, Backspace removes the last, Esc cancels").arg(polygon_.size()));
    } else if (tool_ == Tool::Uav) {
        Scenario n = doc_->scenario();
        UavConfig& u = n.uavAt(doc_->activeUav());
        u.start = vp(snapped(p));
        const bool hadArea = u.startArea.has_value();
        u.startArea.reset();  // a point placed is a fixed start: it replaces a start area
        const QString which = n.teamSize() > 1 ? QString("UAV %1's start").arg(doc_->activeUav() + 1) : QString("UAV start");
        doc_->apply("Place " + which + (hadArea ? " (instead of its area)" : ""), n);
    } else {
        drag_ = Drag::Create;
    }
}

void MapScene::mouseMoveEvent(QGraphicsSceneMouseEvent* e) {
    const QPointF p = e->scenePos();
    if (drag_ == Drag::None) return QGraphicsScene::mouseMoveEvent(e);
    const QPointF b = snapped(p);
    Scenario s = dragScenario_;
    const auto sel = selectedObstacles();
    switch (drag_) {
        case Drag::Move: {
            const double dx = b.x() - dragStart_.x(), dy = b.y() - dragStart_.y();
            doc_->apply("Move", translated(dragScenario_, selection_, dx, dy), mergeId_);
            break;
        }
        case Drag::Radius: {
            auto& c = std::get<CircleObstacle>(s.obstacles[size_t(sel[0])]);
            c.radius = std::max(0.05, std::hypot(b.x() - c.center.x(), b.y() - c.center.y()));
            doc_->apply("Resize circle", s, mergeId_);
            break;
        }
        case Drag::RectCorner: {
            auto& r = std::get<RectObstacle>(s.obstacles[size_t(sel[0])]);
            const Vec2 d = vp(b) - r.center;
            const double c = std::cos(r.angle), sn = std::sin(r.angle);
            r.halfSize = Vec2(std::max(0.05, std::fabs(c * d.x() + sn * d.y())), std::max(0.05, std::fabs(-sn * d.x() + c * d.y())));
            doc_->apply("Resize rectangle", s, mergeId_);
            break;
        }
        case Drag::RectRotate: {
            auto& r = std::get<RectObstacle>(s.obstacles[size_t(sel[0])]);
            double ang = std::atan2(p.y() - r.center.y(), p.x() - r.center.x()) - kPi / 2;
            if (snap_) ang = std::round(ang / (kPi / 36)) * (kPi / 36);  // 5 degree steps
            r.angle = ang;
            doc_->apply("Rotate rectangle", s, mergeId_);
            break;
        }
        case Drag::Create: updatePreview(p); break;
        case Drag::Waypoint: moveWaypointTo(waypoint_, b, mergeId_); break;
        case Drag::Vertex: moveVertexTo(vertex_, b, mergeId_); break;
        default: break;
    }
    e->accept();
}

void MapScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* e) {
    if (drag_ != Drag::Create) {
        drag_ = Drag::None;
        return QGraphicsScene::mouseReleaseEvent(e);
    }
    drag_ = Drag::None;
    const QPointF a = dragStart_, b = snapped(e->scenePos());
    Scenario s = doc_->scenario();
    switch (tool_) {
        case Tool::Circle: {
            const double r = std::hypot(b.x() - a.x(), b.y() - a.y());
            if (r < 0.05) break;
            addObstacle(CircleObstacle{vp(a), r}, "Add circle");
            break;
        }
        case Tool::Rect: {
            const QRectF q = QRectF(a, b).normalized();
            if (q.width() < 0.1 || q.height() < 0.1) break;
            RectObstacle r;
            r.center = vp(q.center());
            r.halfSize = Vec2(q.width() / 2, q.height() / 2);
            addObstacle(r, "Add rectangle");
            break;
        }
        case Tool::StartZone: {
            const QRectF q = QRectF(a, b).normalized();
            if (q.width() < 0.1 || q.height() < 0.1) break;
            s.targets.prior = Area::rect(vp(q.topLeft()).cwiseMin(vp(q.bottomRight())), vp(q.topLeft()).cwiseMax(vp(q.bottomRight())));
            doc_->apply("Set start zone", s);
            break;
        }
        case Tool::Goal: {
            s.goal.mean = vp(a);
            const double r = std::hypot(b.x() - a.x(), b.y() - a.y());
            if (r >= 0.1) s.goal.sigma = r / 3.0;
            doc_->apply("Set goal area", s);
            break;
        }
        default: break;
    }
    rebuild();
    e->accept();
}

void MapScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* e) {
    if (isPolygonTool(tool_)) {
        QString err;
        if (!finishPolygon(err))
            emit statusMessage(err);
        else
            emit statusMessage(tool_ == Tool::Polygon ? "Polygon added" : "Area set");
        e->accept();
        return;
    }
    if (tool_ == Tool::Select && waypointAt(e->scenePos()) < 0)
        if (const int k = legAt(e->scenePos()); k >= 1) {
            insertWaypointAt(k, snapped(e->scenePos()));
            e->accept();
            return;
        }
    QGraphicsScene::mouseDoubleClickEvent(e);
}

void MapScene::keyPressEvent(QKeyEvent* e) {
    const double step = snap_ ? grid_ : 0.1;
    switch (e->key()) {
        case Qt::Key_Left: nudgeSelection(-step, 0); break;
        case Qt::Key_Right: nudgeSelection(step, 0); break;
        case Qt::Key_Up: nudgeSelection(0, step); break;
        case Qt::Key_Down: nudgeSelection(0, -step); break;
        case Qt::Key_Delete: deleteSelection(); break;
        case Qt::Key_Backspace:
            if (!polygon_.empty()) {
                polygon_.pop_back();
                rebuild();
            } else {
                deleteSelection();
            }
            break;
        case Qt::Key_Escape:
            if (!polygon_.empty()) {
                polygon_.clear();
                rebuild();
                emit statusMessage("Polygon cancelled");
            } else {
                setSelectedWaypoint(-1);
                setSelection({});
            }
            break;
        case Qt::Key_Return:
        case Qt::Key_Enter:
            if (isPolygonTool(tool_)) {
                QString err;
                if (!finishPolygon(err)) emit statusMessage(err);
            }
            break;
        default: QGraphicsScene::keyPressEvent(e); return;
    }
    e->accept();
}

}  // namespace seeker::ui
