#include "editor/property_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

#include "editor/map_scene.h"
#include "json/json_reader.h"
#include "scenario/obstacle.h"

namespace seeker::ui {

namespace {

// Gets or sets one field of a Scenario, found by its path, through the fields() lists.
struct FieldAccess : FieldVisitorDefaults<FieldAccess> {
    explicit FieldAccess(std::string t) : target(std::move(t)) {}
    std::string target;
    std::string prefix;
    const double* setNumber = nullptr;
    const Vec2* setVec = nullptr;
    const std::string* setChoice = nullptr;
    double gotNumber = 0;
    Vec2 gotVec{0, 0};
    std::string gotChoice;
    std::optional<Area> gotArea;  // a place's or a goal's area, when it has one
    bool found = false;

    bool here(const char* key) const { return jsonPathJoin(prefix, key) == target; }
    void num(const char* key, double& v, Range, const char*) {
        if (!here(key)) return;
        found = true;
        if (setNumber) v = *setNumber;
        gotNumber = v;
    }
    void numOrNone(const char* key, double& v, Range r, const char* h) { num(key, v, r, h); }
    void integer(const char* key, int& v, int, int, const char*) {
        if (!here(key)) return;
        found = true;
        if (setNumber) v = int(std::lround(*setNumber));
        gotNumber = v;
    }
    void vec(const char* key, Vec2& v, const char*) {
        if (!here(key)) return;
        found = true;
        if (setVec) v = *setVec;
        gotVec = v;
    }
    template <class E> void choice(const char* key, E& v, std::initializer_list<std::pair<const char*, E>> opts, const char*) {
        if (!here(key)) return;
        found = true;
        for (const auto& o : opts)
            if (setChoice && *setChoice == o.first) v = o.second;
        for (const auto& o : opts)
            if (o.second == v) gotChoice = o.first;
    }
    template <class G> void group(const char* key, G& g) {
        const std::string saved = prefix;
        prefix = jsonPathJoin(prefix, key);
        g.fields(*this);
        prefix = saved;
    }
    void place(const char* key, Vec2& point, std::optional<Area>& area, const char* help) {
        if (here(key)) gotArea = area;
        vec(key, point, help);
    }
    void goal(const char* key, GoalArea& g) {
        if (here(key) && g.isArea) gotArea = g.area;
        group(key, g);
    }
};

// The area a place or goal field holds in s, if any.
std::optional<Area> areaAt(const Scenario& s, const std::string& path) {
    Scenario c = s;
    FieldAccess a{path};
    c.groups(a);
    return a.gotArea;
}

double getNumber(const Scenario& s, const std::string& path) {
    Scenario c = s;
    FieldAccess a{path};
    c.groups(a);
    return a.gotNumber;
}

QString labelFor(const std::string& key) {
    QString t = QString::fromStdString(key);
    t.replace('_', ' ');
    return t;
}

// Builds one form row per field of a group, wired to the document.
struct FormBuilder : FieldVisitorDefaults<FormBuilder> {
    PropertyPanel* panel;
    ScenarioDocument* doc;
    std::map<std::string, std::function<void(const Scenario&)>>* refreshers;
    bool* refreshing;
    QFormLayout* form = nullptr;
    std::string prefix;

    QWidget* withReset(QWidget* editor, const std::string& path, std::function<void()> reset) {
        auto* row = new QWidget;
        auto* h = new QHBoxLayout(row);
        h->setContentsMargins(0, 0, 0, 0);
        h->addWidget(editor, 1);
        auto* b = new QToolButton;
        b->setText(QString::fromUtf8("\u21BA"));
        b->setToolTip("Reset to the default");
        b->setObjectName(QString::fromStdString("reset:" + path));
        QObject::connect(b, &QToolButton::clicked, b, reset);
        h->addWidget(b);
        editor->setObjectName(QString::fromStdString("param:" + path));
        return row;
    }

    QDoubleSpinBox* spin(double lo, double hi) {
        auto* sb = new QDoubleSpinBox;
        sb->setRange(std::isfinite(lo) ? lo : -1e9, std::isfinite(hi) ? hi : 1e9);
        sb->setDecimals(4);
        sb->setSingleStep(0.1);
        sb->setKeyboardTracking(false);
        return sb;
    }

    void setValue(const std::string& path, double v, const QString& text) {
        Scenario s = doc->scenario();
        FieldAccess a{path};
        a.setNumber = &v;
        s.groups(a);
        doc->apply(text, s, -1);
    }

    void num(const char* key, double& v, Range r, const char* help) { numImpl(key, v, r, help, false); }
    void numOrNone(const char* key, double& v, Range r, const char* help) { numImpl(key, v, r, help, true); }
    void numImpl(const char* key, double&, Range r, const char* help, bool noneAllowed) {
        const std::string path = jsonPathJoin(prefix, key);
        auto* sb = spin(noneAllowed ? 0.0 : (r.loOpen ? r.lo + 1e-4 : r.lo), r.hi);
        if (noneAllowed) sb->setSpecialValueText("none");
        sb->setToolTip(help);
        const double def = getNumber(Scenario{}, path);
        auto* d = doc;
        auto* rf = refreshing;
        QObject::connect(sb, qOverload<double>(&QDoubleSpinBox::valueChanged), sb, [this, path, noneAllowed, rf](double v) {
            if (*rf) return;
            const double value = noneAllowed && v == 0.0 ? std::numeric_limits<double>::infinity() : v;
            setValue(path, value, QString("Set %1").arg(QString::fromStdString(path)));
        });
        (*refreshers)[path] = [sb, path, noneAllowed](const Scenario& s) {
            const double v = getNumber(s, path);
            sb->setValue(noneAllowed && std::isinf(v) ? 0.0 : v);
        };
        form->addRow(labelFor(key), withReset(sb, path, [this, path, def, d] {
                         (void)d;
                         setValue(path, def, QString("Reset %1").arg(QString::fromStdString(path)));
                     }));
    }
    void integer(const char* key, int&, int lo, int hi, const char* help) {
        const std::string path = jsonPathJoin(prefix, key);
        auto* sb = new QSpinBox;
        sb->setRange(lo, hi);
        sb->setToolTip(help);
        sb->setKeyboardTracking(false);
        const double def = getNumber(Scenario{}, path);
        auto* rf = refreshing;
        QObject::connect(sb, qOverload<int>(&QSpinBox::valueChanged), sb, [this, path, rf](int v) {
            if (*rf) return;
            setValue(path, v, QString("Set %1").arg(QString::fromStdString(path)));
        });
        (*refreshers)[path] = [sb, path](const Scenario& s) { sb->setValue(int(getNumber(s, path))); };
        form->addRow(labelFor(key), withReset(sb, path, [this, path, def] { setValue(path, def, "Reset " + QString::fromStdString(path)); }));
    }
    void vec(const char* key, Vec2&, const char* help) {
        const std::string path = jsonPathJoin(prefix, key);
        auto* box = new QWidget;
        auto* h = new QHBoxLayout(box);
        h->setContentsMargins(0, 0, 0, 0);
        auto* x = spin(-1e6, 1e6);
        auto* y = spin(-1e6, 1e6);
        x->setToolTip(help);
        y->setToolTip(help);
        h->addWidget(x);
        h->addWidget(y);
        auto* rf = refreshing;
        auto* d = doc;
        auto push = [d, path, x, y, rf](const QString& text) {
            if (*rf) return;
            Scenario s = d->scenario();
            const Vec2 v(x->value(), y->value());
            FieldAccess a{path};
            a.setVec = &v;
            s.groups(a);
            d->apply(text, s, -1);
        };
        QObject::connect(x, qOverload<double>(&QDoubleSpinBox::valueChanged), x, [push, path] { push("Set " + QString::fromStdString(path)); });
        QObject::connect(y, qOverload<double>(&QDoubleSpinBox::valueChanged), y, [push, path] { push("Set " + QString::fromStdString(path)); });
        (*refreshers)[path] = [x, y, path](const Scenario& s) {
            Scenario c = s;
            FieldAccess a{path};
            c.groups(a);
            x->setValue(a.gotVec.x());
            y->setValue(a.gotVec.y());
        };
        Scenario defaults;
        FieldAccess da{path};
        defaults.groups(da);
        const Vec2 def = da.gotVec;
        form->addRow(labelFor(key), withReset(box, path, [d, path, def] {
                         Scenario s = d->scenario();
                         FieldAccess a{path};
                         a.setVec = &def;
                         s.groups(a);
                         d->apply("Reset " + QString::fromStdString(path), s, -1);
                     }));
    }
    // A place (the UAV start) shows its point, or, when it is an area, the area in words: the
    // point is then only the area's reference, not where the UAV takes off.
    void place(const char* key, Vec2& point, std::optional<Area>&, const char* help) {
        vec(key, point, help);
        QWidget* pointRow = form->itemAt(form->rowCount() - 1, QFormLayout::FieldRole)->widget();
        areaRow(jsonPathJoin(prefix, key), labelFor(key), {pointRow}, "each episode takes off from a free point of it");
    }
    // A goal is a Gaussian (mean, sigma) or an area (roaming targets' end points drawn from it).
    void goal(const char* key, GoalArea& g) {
        group(key, g);
        QWidget* box = form->itemAt(form->rowCount() - 1, QFormLayout::SpanningRole)
                           ? form->itemAt(form->rowCount() - 1, QFormLayout::SpanningRole)->widget()
                           : form->itemAt(form->rowCount() - 1, QFormLayout::FieldRole)->widget();
        areaRow(jsonPathJoin(prefix, key), labelFor(key), {box}, "the leader's end point is drawn from it");
    }
    void areaRow(const std::string& path, const QString& label, std::vector<QWidget*> pointRows, const QString& meaning) {
        auto* text = new QLabel;
        text->setWordWrap(true);
        text->setObjectName(QString::fromStdString("area:" + path));
        form->addRow(label, text);
        QFormLayout* f = form;
        (*refreshers)[path + "#area"] = [f, text, pointRows, path, meaning](const Scenario& s) {
            const auto a = areaAt(s, path);
            if (a) text->setText("an area: " + QString::fromStdString(describeArea(*a)) + "; " + meaning + " (move it on the map)");
            f->setRowVisible(text, a.has_value());
            for (QWidget* w : pointRows) f->setRowVisible(w, !a.has_value());
        };
    }
    template <class E> void choice(const char* key, E&, std::initializer_list<std::pair<const char*, E>> opts, const char* help) {
        const std::string path = jsonPathJoin(prefix, key);
        auto* cb = new QComboBox;
        for (const auto& o : opts) cb->addItem(o.first);
        cb->setToolTip(help);
        auto* rf = refreshing;
        auto* d = doc;
        QObject::connect(cb, &QComboBox::currentTextChanged, cb, [d, path, rf](const QString& t) {
            if (*rf) return;
            Scenario s = d->scenario();
            const std::string v = t.toStdString();
            FieldAccess a{path};
            a.setChoice = &v;
            s.groups(a);
            d->apply("Set " + QString::fromStdString(path), s, -1);
        });
        (*refreshers)[path] = [cb, path](const Scenario& s) {
            Scenario c = s;
            FieldAccess a{path};
            c.groups(a);
            cb->setCurrentText(QString::fromStdString(a.gotChoice));
        };
        Scenario defaults;
        FieldAccess da{path};
        defaults.groups(da);
        const std::string def = da.gotChoice;
        form->addRow(labelFor(key), withReset(cb, path, [d, path, def] {
                         Scenario s = d->scenario();
                         FieldAccess a{path};
                         a.setChoice = &def;
                         s.groups(a);
                         d->apply("Reset " + QString::fromStdString(path), s, -1);
                     }));
    }
    template <class G> void group(const char* key, G& g) {
        const std::string saved = prefix;
        prefix = jsonPathJoin(prefix, key);
        if (saved.empty()) {
            // A top-level group gets a box of its own.
            auto* box = new QGroupBox(labelFor(key));
            auto* f = new QFormLayout(box);
            f->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
            QFormLayout* outer = form;
            form = f;
            g.fields(*this);
            form = outer;
            form->addRow(box);
        } else {
            g.fields(*this);
        }
        prefix = saved;
    }
};

}  // namespace

PropertyPanel::PropertyPanel(ScenarioDocument* doc, MapScene* scene, QWidget* parent) : QWidget(parent), doc_(doc), scene_(scene) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // the fields narrow with the dock, nothing is cut off
    auto* inner = new QWidget;
    auto* v = new QVBoxLayout(inner);
    selectionBox_ = new QGroupBox("Selection");
    selectionLayout_ = new QVBoxLayout(selectionBox_);
    v->addWidget(selectionBox_);
    auto* meta = new QGroupBox("Scenario");
    auto* mf = new QFormLayout(meta);
    name_ = new QLineEdit;
    name_->setObjectName("param:name");
    description_ = new QLineEdit;
    mf->addRow("name", name_);
    mf->addRow("description", description_);
    v->addWidget(meta);
    connect(name_, &QLineEdit::editingFinished, this, [this] {
        Scenario s = doc_->scenario();
        s.name = name_->text().toStdString();
        doc_->apply("Rename scenario", s);
    });
    connect(description_, &QLineEdit::editingFinished, this, [this] {
        Scenario s = doc_->scenario();
        s.description = description_->text().toStdString();
        doc_->apply("Edit description", s);
    });
    auto* params = new QWidget;
    auto* form = new QFormLayout(params);
    form->setContentsMargins(0, 0, 0, 0);
    team_ = new QLabel;
    team_->setObjectName("properties.team");
    team_->setWordWrap(true);
    v->addWidget(team_);
    v->addWidget(params);
    v->addStretch(1);
    scroll->setWidget(inner);
    outer->addWidget(scroll);
    FormBuilder b{{}, this, doc_, &refreshers_, &refreshing_, form, ""};
    Scenario s;
    s.groups(b);
    connect(doc_, &ScenarioDocument::changed, this, [this] {
        refreshParameters();
        rebuildSelection();
    });
    connect(scene_, &MapScene::selectionChanged, this, &PropertyPanel::rebuildSelection);
    refreshParameters();
    rebuildSelection();
}

void PropertyPanel::refreshParameters() {
    refreshing_ = true;
    const Scenario& s = doc_->scenario();
    for (auto& [path, f] : refreshers_) f(s);
    if (!name_->hasFocus()) name_->setText(QString::fromStdString(s.name));
    if (!description_->hasFocus()) description_->setText(QString::fromStdString(s.description));
    team_->setVisible(s.teamSize() > 1);
    if (s.teamSize() > 1)
        team_->setText(QString("A team of %1 UAVs: the uav fields below are UAV 1's (orange on the map); UAVs 2 to %1 take off from "
                               "their own start areas, drawn in their colours, and are edited in the file's \"uavs\" list.")
                           .arg(s.teamSize()));
    refreshing_ = false;
}

bool PropertyPanel::setParameter(const std::string& path, double value) {
    Scenario s = doc_->scenario();
    FieldAccess a{path};
    a.setNumber = &value;
    s.groups(a);
    if (!a.found) return false;
    doc_->apply("Set " + QString::fromStdString(path), s);
    return true;
}

bool PropertyPanel::resetParameter(const std::string& path) {
    const double def = getNumber(Scenario{}, path);
    return setParameter(path, def);
}

void PropertyPanel::rebuildSelection() {
    // Editors are rebuilt for the current selection (cheap, and always in step with undo).
    while (QLayoutItem* it = selectionLayout_->takeAt(0)) {
        // Later, not now: the editor being changed may be the one asking for this rebuild.
        if (QWidget* w = it->widget()) {
            w->hide();
            w->deleteLater();
        }
        delete it;
    }
    const auto sel = scene_->selectedObstacles();
    if (sel.size() != 1) {
        auto* l = new QLabel(sel.empty() ? "Nothing selected: click an obstacle, or drag a box around several."
                                         : QString("%1 obstacles selected (arrow keys move them, Delete removes them)").arg(sel.size()));
        l->setWordWrap(true);
        selectionLayout_->addWidget(l);
        return;
    }
    const int idx = sel[0];
    const Obstacle& o = doc_->scenario().obstacles[size_t(idx)];
    auto* w = new QWidget;
    auto* f = new QFormLayout(w);
    f->setContentsMargins(0, 0, 0, 0);
    // Numbered as the Validation panel numbers them (from 1); the file's obstacles[i] in the tooltip.
    auto* title = new QLabel(QString("Obstacle %1: %2").arg(idx + 1).arg(obstacleTypeName(o)));
    title->setObjectName("properties.obstacle");
    title->setToolTip(QString("obstacles[%1] in the scenario file").arg(idx));
    f->addRow(title);
    const int merge = doc_->newMergeId();
    auto field = [&](const QString& label, double value, double lo, double hi, std::function<void(Obstacle&, double)> set) {
        auto* sb = new QDoubleSpinBox;
        sb->setRange(lo, hi);
        sb->setDecimals(3);
        sb->setSingleStep(0.1);
        sb->setValue(value);
        sb->setKeyboardTracking(false);
        sb->setObjectName("selection:" + label);
        connect(sb, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, idx, set, label, merge](double v) {
            Scenario s = doc_->scenario();
            if (idx >= int(s.obstacles.size())) return;
            set(s.obstacles[size_t(idx)], v);
            doc_->apply("Edit obstacle " + label, s, merge);
        });
        f->addRow(label, sb);
    };
    if (auto c = std::get_if<CircleObstacle>(&o)) {
        field("centre x", c->center.x(), -1e6, 1e6, [](Obstacle& ob, double v) { std::get<CircleObstacle>(ob).center.x() = v; });
        field("centre y", c->center.y(), -1e6, 1e6, [](Obstacle& ob, double v) { std::get<CircleObstacle>(ob).center.y() = v; });
        field("radius", c->radius, 0.01, 1e6, [](Obstacle& ob, double v) { std::get<CircleObstacle>(ob).radius = v; });
    } else if (auto r = std::get_if<RectObstacle>(&o)) {
        field("centre x", r->center.x(), -1e6, 1e6, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).center.x() = v; });
        field("centre y", r->center.y(), -1e6, 1e6, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).center.y() = v; });
        field("half width", r->halfSize.x(), 0.01, 1e6, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).halfSize.x() = v; });
        field("half height", r->halfSize.y(), 0.01, 1e6, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).halfSize.y() = v; });
        field("angle (deg)", r->angle * 180.0 / kPi, -360, 360, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).angle = v * kPi / 180.0; });
    } else {
        const auto& pts = std::get<PolygonObstacle>(o).points;
        Vec2 c(0, 0);
        for (const auto& p : pts) c += p;
        c /= double(pts.size());
        f->addRow(new QLabel(QString("%1 vertices").arg(pts.size())));
        auto shift = [c](int axis) {
            return [c, axis](Obstacle& ob, double v) {
                auto& ps = std::get<PolygonObstacle>(ob).points;
                Vec2 now(0, 0);
                for (const auto& p : ps) now += p;
                now /= double(ps.size());
                const double d = v - now[axis];
                for (auto& p : ps) p[axis] += d;
            };
        };
        field("centre x", c.x(), -1e6, 1e6, shift(0));
        field("centre y", c.y(), -1e6, 1e6, shift(1));
    }
    selectionLayout_->addWidget(w);
}

}  // namespace seeker::ui
