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
#include <memory>

#include "editor/map_scene.h"
#include "geo/geo_transform.h"
#include "scenario/describe.h"
#include "json/json_reader.h"
#include "scenario/obstacle.h"
#include "world/world.h"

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

// The fields of s visited with UAV k of a team as `uav` (what the uav group's rows edit): k's
// config is swapped into `uav` for the visit and back.
template <class V> void visitAs(Scenario& s, int k, V& v) {
    k = std::clamp(k, 0, s.teamSize() - 1);
    if (k > 0) std::swap(s.uav, s.uavAt(k));
    s.groups(v);
    if (k > 0) std::swap(s.uav, s.uavAt(k));
}

// The area a place or goal field holds in s (UAV k's, for the uav group), if any.
std::optional<Area> areaAt(const Scenario& s, const std::string& path, int k = 0) {
    Scenario c = s;
    FieldAccess a{path};
    visitAs(c, k, a);
    return a.gotArea;
}

double getNumber(const Scenario& s, const std::string& path, int k = 0) {
    Scenario c = s;
    FieldAccess a{path};
    visitAs(c, k, a);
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
    QWidget* vecRow = nullptr;  // the last point's row (x, y and its reset)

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

    // Static: the rows' slots outlive the builder (a stack object of the panel's constructor), so
    // they capture the document, never the builder.
    static void setValue(ScenarioDocument* doc, const std::string& path, double v, const QString& text) {
        Scenario s = doc->scenario();
        FieldAccess a{path};
        a.setNumber = &v;
        visitAs(s, doc->activeUav(), a);
        doc->apply(text, s, -1);
    }

    void num(const char* key, double& v, Range r, const char* help) { numImpl(key, v, r, help, false); }
    void numOrNone(const char* key, double& v, Range r, const char* help) { numImpl(key, v, r, help, true); }
    void numImpl(const char* key, double&, Range r, const char* help, bool noneAllowed) {
        const std::string path = jsonPathJoin(prefix, key);
        const double lo = noneAllowed ? 0.0 : (r.loOpen ? r.lo + 1e-4 : r.lo);
        auto* sb = spin(lo, r.hi);
        if (noneAllowed) sb->setSpecialValueText("none");
        sb->setToolTip(help);
        const double def = getNumber(Scenario{}, path);
        auto* d = doc;
        auto* rf = refreshing;
        // A length on a geo-referenced map is shown and typed in metres on the ground.
        const bool length = isLengthField(path);
        auto scale = [d, length] { return length && d->scenario().geo ? d->scenario().geo->metresPerUnit : 1.0; };
        QObject::connect(sb, qOverload<double>(&QDoubleSpinBox::valueChanged), sb, [d, path, noneAllowed, rf, scale](double v) {
            if (*rf) return;
            const double value = noneAllowed && v == 0.0 ? std::numeric_limits<double>::infinity() : v / scale();
            setValue(d, path, value, QString("Set %1").arg(QString::fromStdString(path)));
        });
        (*refreshers)[path] = [sb, path, noneAllowed, d, lo, hi = r.hi, scale](const Scenario& s) {
            const double k = scale();
            sb->setRange(lo * k, std::isfinite(hi) ? hi * k : 1e9);
            sb->setSuffix(k != 1.0 ? " m" : "");
            const double v = getNumber(s, path, d->activeUav());
            sb->setValue(noneAllowed && std::isinf(v) ? 0.0 : v * k);
        };
        form->addRow(labelFor(key),
                     withReset(sb, path, [path, def, d] { setValue(d, path, def, QString("Reset %1").arg(QString::fromStdString(path))); }));
    }
    void integer(const char* key, int&, int lo, int hi, const char* help) {
        const std::string path = jsonPathJoin(prefix, key);
        auto* sb = new QSpinBox;
        sb->setRange(lo, hi);
        sb->setToolTip(help);
        sb->setKeyboardTracking(false);
        const double def = getNumber(Scenario{}, path);
        auto* rf = refreshing;
        auto* d = doc;
        QObject::connect(sb, qOverload<int>(&QSpinBox::valueChanged), sb, [d, path, rf](int v) {
            if (*rf) return;
            setValue(d, path, v, QString("Set %1").arg(QString::fromStdString(path)));
        });
        (*refreshers)[path] = [sb, path, d](const Scenario& s) { sb->setValue(int(getNumber(s, path, d->activeUav()))); };
        form->addRow(labelFor(key), withReset(sb, path, [d, path, def] { setValue(d, path, def, "Reset " + QString::fromStdString(path)); }));
    }
    void vec(const char* key, Vec2&, const char* help) {
        const std::string path = jsonPathJoin(prefix, key);
        auto* box = new QWidget;
        auto* h = new QHBoxLayout(box);
        h->setContentsMargins(0, 0, 0, 0);
        // A point within twice the largest world of the origin, to the millimetre of a unit: a spin
        // box is as wide as its range's longest number, and two side by side fit a laptop's dock.
        auto* x = spin(-2 * ScenarioLimits::maxWorldSize, 2 * ScenarioLimits::maxWorldSize);
        auto* y = spin(-2 * ScenarioLimits::maxWorldSize, 2 * ScenarioLimits::maxWorldSize);
        x->setDecimals(3);
        y->setDecimals(3);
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
            visitAs(s, d->activeUav(), a);
            d->apply(text, s, -1);
        };
        QObject::connect(x, qOverload<double>(&QDoubleSpinBox::valueChanged), x, [push, path] { push("Set " + QString::fromStdString(path)); });
        QObject::connect(y, qOverload<double>(&QDoubleSpinBox::valueChanged), y, [push, path] { push("Set " + QString::fromStdString(path)); });
        (*refreshers)[path] = [x, y, path, d](const Scenario& s) {
            Scenario c = s;
            FieldAccess a{path};
            visitAs(c, d->activeUav(), a);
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
                         visitAs(s, d->activeUav(), a);
                         d->apply("Reset " + QString::fromStdString(path), s, -1);
                     }));
        vecRow = form->itemAt(form->rowCount() - 1, QFormLayout::FieldRole)->widget();
        placeRow(key, path);
    }
    // On a geo-referenced map, a point's latitude and longitude under its x and y, typed to move
    // it (one undoable edit); hidden on other maps and while the point stands for an area.
    void placeRow(const char* key, const std::string& path) {
        auto* place = new QLineEdit;
        place->setObjectName(QString::fromStdString("place:" + path));
        place->setToolTip("Latitude and longitude: type a place as 52.4730 N, 13.4010 E or 52.4730, 13.4010 (south and west negative)");
        form->addRow(labelFor(key) + " at", place);
        auto* d = doc;
        auto* f = form;
        auto geo = std::make_shared<std::pair<GeoReference, std::unique_ptr<GeoTransform>>>();
        auto transform = [geo](const Scenario& s) -> const GeoTransform* {
            if (!s.geo) return nullptr;
            if (!geo->second || !(geo->first == *s.geo)) {
                Status err;
                geo->first = *s.geo;
                geo->second = GeoTransform::make(*s.geo, err);
            }
            return geo->second.get();
        };
        (*refreshers)[path + "#place"] = [f, place, path, d, transform](const Scenario& s) {
            const GeoTransform* t = transform(s);
            f->setRowVisible(place, t && !areaAt(s, path, d->activeUav()));
            if (!t || place->hasFocus()) return;
            Scenario c = s;
            FieldAccess a{path};
            visitAs(c, d->activeUav(), a);
            place->setText(QString::fromStdString(formatLatLon(t->toWgs84(a.gotVec))));
            place->setStyleSheet({});
        };
        QObject::connect(place, &QLineEdit::editingFinished, place, [place, path, d, transform] {
            const GeoTransform* t = transform(d->scenario());
            const auto ll = parseLatLon(place->text().toStdString());
            if (!t || !ll) {
                place->setStyleSheet("border: 1px solid #b00000");
                return;
            }
            Scenario s = d->scenario();
            const Vec2 v = t->toMap(*ll);
            FieldAccess a{path};
            a.setVec = &v;
            visitAs(s, d->activeUav(), a);
            d->apply("Place " + QString::fromStdString(path) + " at " + QString::fromStdString(formatLatLon(*ll)), s, -1);
        });
    }
    // A place (the UAV start) shows its point, or, when it is an area, the area in words: the
    // point is then only the area's reference, not where the UAV takes off.
    void place(const char* key, Vec2& point, std::optional<Area>&, const char* help) {
        vec(key, point, help);
        areaRow(jsonPathJoin(prefix, key), labelFor(key), {vecRow}, "each episode takes off from a free point of it");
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
        auto* d = doc;
        (*refreshers)[path + "#area"] = [f, text, pointRows, path, meaning, d](const Scenario& s) {
            const auto a = areaAt(s, path, d->activeUav());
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
            visitAs(s, d->activeUav(), a);
            d->apply("Set " + QString::fromStdString(path), s, -1);
        });
        (*refreshers)[path] = [cb, path, d](const Scenario& s) {
            Scenario c = s;
            FieldAccess a{path};
            visitAs(c, d->activeUav(), a);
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
                         visitAs(s, d->activeUav(), a);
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
            f->setRowWrapPolicy(QFormLayout::WrapLongRows);  // a narrow dock puts a label above its field, never cuts the field off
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
    mf->setRowWrapPolicy(QFormLayout::WrapLongRows);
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
    v->addWidget(buildTeamRow());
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
    connect(doc_, &ScenarioDocument::activeUavChanged, this, &PropertyPanel::refreshParameters);
    refreshParameters();
    rebuildSelection();
}

void PropertyPanel::refreshParameters() {
    refreshing_ = true;
    const Scenario& s = doc_->scenario();
    for (auto& [path, f] : refreshers_) f(s);
    if (!name_->hasFocus()) name_->setText(QString::fromStdString(s.name));
    if (!description_->hasFocus()) description_->setText(QString::fromStdString(s.description));
    refreshTeam();
    refreshing_ = false;
}

QWidget* PropertyPanel::buildTeamRow() {
    auto* box = new QGroupBox("Team");
    box->setObjectName("properties.teamBox");
    auto* v = new QVBoxLayout(box);
    auto* row = new QHBoxLayout;
    teamPick_ = new QComboBox;
    teamPick_->setObjectName("properties.uav");
    teamPick_->setToolTip("The UAV whose fields the uav group below shows, and whose start the map's UAV tools place");
    addUav_ = new QToolButton;
    addUav_->setText("Add UAV");
    addUav_->setObjectName("properties.addUav");
    addUav_->setToolTip("Add a UAV like the one shown (same start area, or a start point clear of the others)");
    removeUav_ = new QToolButton;
    removeUav_->setText("Remove");
    removeUav_->setObjectName("properties.removeUav");
    removeUav_->setToolTip("Remove the UAV shown from the team");
    row->addWidget(teamPick_, 1);
    row->addWidget(addUav_);
    row->addWidget(removeUav_);
    v->addLayout(row);
    auto* radio = new QFormLayout;
    comms_ = new QDoubleSpinBox;
    comms_->setObjectName("param:comms.range");
    comms_->setRange(0, 2 * ScenarioLimits::maxWorldSize);
    comms_->setDecimals(1);
    comms_->setKeyboardTracking(false);
    comms_->setSpecialValueText("unlimited (one team belief)");
    comms_->setToolTip(
        "UAVs share what they sense only with teammates this close (map units), relayed through teammates in range; "
        "each group keeps its own belief, merged when they meet. At 0: every sighting is shared at once");
    radio->addRow("comms range", comms_);
    v->addLayout(radio);
    connect(comms_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double r) {
        if (refreshing_) return;
        Scenario s = doc_->scenario();
        if (r > 0)
            s.comms = CommsConfig{r};
        else
            s.comms.reset();
        doc_->apply(r > 0 ? QString("Set comms range %1").arg(r) : QString("Share sightings at once (no comms range)"), s);
    });
    team_ = new QLabel;
    team_->setObjectName("properties.team");
    team_->setWordWrap(true);
    v->addWidget(team_);
    connect(teamPick_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int k) {
        if (!refreshing_ && k >= 0) doc_->setActiveUav(k);
    });
    auto report = [this](bool ok, const QString& error) {
        if (!ok) team_->setText(error);
    };
    connect(addUav_, &QToolButton::clicked, this, [this, report] {
        QString error;
        report(addUav(error), error);
    });
    connect(removeUav_, &QToolButton::clicked, this, [this, report] {
        QString error;
        report(removeUav(error), error);
    });
    return box;
}

void PropertyPanel::refreshTeam() {
    const Scenario& s = doc_->scenario();
    const int n = s.teamSize(), k = doc_->activeUav();
    teamPick_->clear();
    for (int j = 0; j < n; ++j) teamPick_->addItem(QString("UAV %1").arg(j + 1));
    teamPick_->setCurrentIndex(k);
    teamPick_->setEnabled(n > 1);
    removeUav_->setEnabled(n > 1);
    addUav_->setEnabled(n < ScenarioLimits::maxUavs);
    comms_->setValue(s.comms ? s.comms->range : 0.0);
    comms_->setEnabled(n > 1 || s.comms);
    team_->setText(
        n == 1 ? QString("One UAV. Add UAV makes a team that moves at once and shares what it senses (up to %1).").arg(ScenarioLimits::maxUavs)
               : QString("A team of %1. The uav fields below are UAV %2's, drawn in its colour; the map's UAV tools "
                         "place its start. Click a UAV on the map to show it.")
                     .arg(n)
                     .arg(k + 1));
}

bool PropertyPanel::addUav(QString& error) {
    Scenario s = doc_->scenario();
    if (s.teamSize() >= ScenarioLimits::maxUavs) {
        error = QString("A team has at most %1 UAVs.").arg(ScenarioLimits::maxUavs);
        return false;
    }
    UavConfig u = s.uavAt(doc_->activeUav());
    if (!u.startArea) {
        // A fixed start: the free place nearest the copied one, clear of every UAV's start.
        const World world(s);
        const double step = 2 * teamSeparation(u, u);
        bool placed = false;
        for (int ring = 1; ring <= 40 && !placed; ++ring)
            for (int a = 0; a < 8 * ring && !placed; ++a) {
                const double th = 2 * kPi * a / (8 * ring);
                const Vec2 q = u.start + ring * step * Vec2(std::cos(th), std::sin(th));
                const double m = u.boundaryMargin;
                if (q.x() < m || q.y() < m || q.x() > s.world.width - m || q.y() > s.world.height - m || !world.isFree(q, u.bodyRadius + 0.1))
                    continue;
                bool clear = true;
                for (int j = 0; j < s.teamSize() && clear; ++j) clear = (s.uavAt(j).start - q).norm() >= 2 * teamSeparation(u, s.uavAt(j));
                if (clear) u.start = q, placed = true;
            }
        if (!placed) {
            error = "No free place for another UAV near this one's start: give it a start area, or move it.";
            return false;
        }
    }
    s.otherUavs.push_back(u);
    const int k = s.teamSize() - 1;
    doc_->apply(QString("Add UAV %1").arg(k + 1), s);
    doc_->setActiveUav(k);
    return true;
}

bool PropertyPanel::removeUav(QString& error) {
    Scenario s = doc_->scenario();
    if (s.teamSize() < 2) {
        error = "The mission's only UAV cannot be removed.";
        return false;
    }
    const int k = doc_->activeUav();
    if (k == 0) {
        s.uav = s.otherUavs.front();
        s.otherUavs.erase(s.otherUavs.begin());
    } else {
        s.otherUavs.erase(s.otherUavs.begin() + (k - 1));
    }
    doc_->apply(QString("Remove UAV %1").arg(k + 1), s);
    doc_->setActiveUav(std::min(k, s.teamSize() - 1));
    return true;
}

bool PropertyPanel::setParameter(const std::string& path, double value) {
    Scenario s = doc_->scenario();
    FieldAccess a{path};
    a.setNumber = &value;
    visitAs(s, doc_->activeUav(), a);
    if (!a.found) return false;
    doc_->apply("Set " + QString::fromStdString(path), s);
    return true;
}

bool PropertyPanel::resetParameter(const std::string& path) {
    const double def = getNumber(Scenario{}, path);
    return setParameter(path, def);
}

namespace {
// An obstacle's centre (a polygon's: its vertices' mean) and the obstacle moved to put it at c.
Vec2 centreOf(const Obstacle& o) {
    if (const auto* c = std::get_if<CircleObstacle>(&o)) return c->center;
    if (const auto* r = std::get_if<RectObstacle>(&o)) return r->center;
    const auto& pts = std::get<PolygonObstacle>(o).points;
    Vec2 m(0, 0);
    for (const auto& p : pts) m += p;
    return m / double(pts.size());
}
void centreAt(Obstacle& o, const Vec2& c) {
    if (auto* ci = std::get_if<CircleObstacle>(&o)) return void(ci->center = c);
    if (auto* r = std::get_if<RectObstacle>(&o)) return void(r->center = c);
    const Vec2 d = c - centreOf(o);
    for (auto& p : std::get<PolygonObstacle>(o).points) p += d;
}
}  // namespace

void PropertyPanel::addPlaceRow(QFormLayout* f, int idx) {
    const auto& geo = doc_->scenario().geo;
    if (!geo) return;
    Status err;
    auto t = std::shared_ptr<GeoTransform>(GeoTransform::make(*geo, err));
    if (!t) return;
    auto* place = new QLineEdit(QString::fromStdString(formatLatLon(t->toWgs84(centreOf(doc_->scenario().obstacles[size_t(idx)])))));
    place->setObjectName("selection:position");
    place->setToolTip("The centre's latitude and longitude: type a place as 52.4730 N, 13.4010 E or 52.4730, 13.4010 (south and west negative)");
    connect(place, &QLineEdit::editingFinished, this, [this, place, idx, t] {
        const auto ll = parseLatLon(place->text().toStdString());
        Scenario s = doc_->scenario();
        if (!ll || idx >= int(s.obstacles.size())) {
            place->setStyleSheet("border: 1px solid #b00000");
            place->setToolTip("Not a place: type latitude, longitude, as 52.4730 N, 13.4010 E or 52.4730, 13.4010");
            return;
        }
        centreAt(s.obstacles[size_t(idx)], t->toMap(*ll));
        doc_->apply("Move obstacle " + QString::number(idx + 1) + " to " + QString::fromStdString(formatLatLon(*ll)), s);
    });
    f->addRow("centre at", place);
}

void PropertyPanel::clearSelectionEditors() {
    while (QLayoutItem* it = selectionLayout_->takeAt(0)) {
        // Later, not now: the editor being changed may be the one asking for this rebuild.
        if (QWidget* w = it->widget()) {
            w->hide();
            w->deleteLater();
        }
        delete it;
    }
}

void PropertyPanel::addObstacleField(QFormLayout* f, int idx, int merge, const QString& label, double value, double lo, double hi,
                                     std::function<void(Obstacle&, double)> set, bool length) {
    // On a geo-referenced map lengths and positions are in metres on the ground (and the centre
    // in latitude and longitude, addPlaceRow); on another, in map units.
    const double mpu = doc_->scenario().geo ? doc_->scenario().geo->metresPerUnit : 1.0;
    const double k = length ? mpu : 1.0;
    auto* sb = new QDoubleSpinBox;
    sb->setRange(lo * k, hi * k);
    sb->setDecimals(mpu >= 10 && length ? 1 : 3);
    sb->setSingleStep(0.1 * k);
    sb->setValue(value * k);
    if (length) sb->setSuffix(doc_->scenario().geo ? " m" : "");
    sb->setKeyboardTracking(false);
    sb->setObjectName("selection:" + label);
    connect(sb, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, idx, set, label, merge, k](double v) {
        Scenario s = doc_->scenario();
        if (idx >= int(s.obstacles.size())) return;
        set(s.obstacles[size_t(idx)], v / k);
        doc_->apply("Edit obstacle " + label, s, merge);
    });
    f->addRow(label, sb);
}

void PropertyPanel::addShapeFields(QFormLayout* f, int idx, int merge, const Obstacle& o) {
    auto field = [&](const QString& label, double value, double lo, double hi, std::function<void(Obstacle&, double)> set, bool length = true) {
        addObstacleField(f, idx, merge, label, value, lo, hi, std::move(set), length);
    };
    // Ranges from the world's size (a spin box is as wide as its range's longest number).
    const double reach = 3.0 * std::max(doc_->scenario().world.width, doc_->scenario().world.height);
    if (auto c = std::get_if<CircleObstacle>(&o)) {
        field("centre x", c->center.x(), -reach, reach, [](Obstacle& ob, double v) { std::get<CircleObstacle>(ob).center.x() = v; });
        field("centre y", c->center.y(), -reach, reach, [](Obstacle& ob, double v) { std::get<CircleObstacle>(ob).center.y() = v; });
        field("radius", c->radius, 0.01, reach, [](Obstacle& ob, double v) { std::get<CircleObstacle>(ob).radius = v; });
    } else if (auto r = std::get_if<RectObstacle>(&o)) {
        field("centre x", r->center.x(), -reach, reach, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).center.x() = v; });
        field("centre y", r->center.y(), -reach, reach, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).center.y() = v; });
        field("half width", r->halfSize.x(), 0.01, reach, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).halfSize.x() = v; });
        field("half height", r->halfSize.y(), 0.01, reach, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).halfSize.y() = v; });
        field(
            "angle (deg)", r->angle * 180.0 / kPi, -360, 360, [](Obstacle& ob, double v) { std::get<RectObstacle>(ob).angle = v * kPi / 180.0; },
            false);
    } else {
        const auto& pts = std::get<PolygonObstacle>(o).points;
        Vec2 c(0, 0);
        for (const auto& p : pts) c += p;
        c /= double(pts.size());
        f->addRow(new QLabel(QString("%1 vertices").arg(pts.size())));
        auto shift = [](int axis) {
            return [axis](Obstacle& ob, double v) {
                auto& ps = std::get<PolygonObstacle>(ob).points;
                Vec2 now(0, 0);
                for (const auto& p : ps) now += p;
                now /= double(ps.size());
                const double d = v - now[axis];
                for (auto& p : ps) p[axis] += d;
            };
        };
        field("centre x", c.x(), -reach, reach, shift(0));
        field("centre y", c.y(), -reach, reach, shift(1));
    }
}

void PropertyPanel::rebuildSelection() {
    // Editors are rebuilt for the current selection (cheap, and always in step with undo).
    clearSelectionEditors();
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
    f->setRowWrapPolicy(QFormLayout::WrapLongRows);
    // Numbered as the Validation panel numbers them (from 1); the file's obstacles[i] in the tooltip.
    auto* title = new QLabel(QString("Obstacle %1: %2").arg(idx + 1).arg(obstacleTypeName(o)));
    title->setObjectName("properties.obstacle");
    title->setToolTip(QString("obstacles[%1] in the scenario file").arg(idx));
    f->addRow(title);
    const int merge = doc_->newMergeId();
    addPlaceRow(f, idx);
    addShapeFields(f, idx, merge, o);
    selectionLayout_->addWidget(w);
}

}  // namespace seeker::ui
