#include "editor/generator_dialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "editor/map_scene.h"
#include "editor/map_view.h"
#include "editor/scenario_document.h"
#include "gen/generator.h"

namespace seeker::ui {

GeneratorDialog::GeneratorDialog(const Scenario& base, QWidget* parent) : QDialog(parent), base_(base) {
    setWindowTitle("Generate clutter");
    auto* v = new QVBoxLayout(this);
    auto* f = new QFormLayout;
    level_ = new QSpinBox;
    level_->setRange(1, 4);
    level_->setToolTip("1: a few obstacles ... 4: dense clutter");
    seed_ = new QSpinBox;
    seed_->setRange(0, 1000000000);
    seed_->setValue(1);
    f->addRow("clutter level", level_);
    f->addRow("seed", seed_);
    v->addLayout(f);
    previewDoc_ = new ScenarioDocument(this);
    previewScene_ = new MapScene(previewDoc_, this);
    previewScene_->setShowFieldOfObservation(false);
    previewView_ = new MapView(previewScene_);
    previewView_->setMinimumSize(360, 360);
    previewView_->setInteractive(false);
    v->addWidget(previewView_, 1);
    info_ = new QLabel;
    info_->setWordWrap(true);
    v->addWidget(info_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText("Apply to the scenario");
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        if (result_) accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    v->addWidget(buttons);
    connect(level_, qOverload<int>(&QSpinBox::valueChanged), this, &GeneratorDialog::regenerate);
    connect(seed_, qOverload<int>(&QSpinBox::valueChanged), this, &GeneratorDialog::regenerate);
    regenerate();
}

void GeneratorDialog::setLevelAndSeed(int level, int seed) {
    level_->setValue(level);
    seed_->setValue(seed);
    regenerate();
}

void GeneratorDialog::regenerate() {
    GeneratorConfig g;
    g.level = level_->value();
    g.seed = uint64_t(seed_->value());
    Status err;
    result_ = generateScenario(g, base_, &err);
    if (!result_) {
        info_->setText("No map: " + QString::fromStdString(err.error));
        return;
    }
    result_->name = base_.name;
    previewDoc_->reset(*result_, {});
    previewView_->fitWorld();
    info_->setText(
        QString("%1 obstacles; S0, the goal area and the UAV start kept free; a route for the targets exists.").arg(result_->obstacles.size()));
}

}  // namespace seeker::ui
