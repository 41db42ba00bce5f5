#include "training/chart_frame.h"

#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>

#include <algorithm>
#include <cmath>

#include "render/axis.h"

namespace seeker::ui {

void setNiceTicks(QCategoryAxis* axis, double lo, double hi, int target) {
    const AxisTicks t = niceAxis(lo, hi, target);
    for (const QString& l : axis->categoriesLabels()) axis->remove(l);
    axis->setStartValue(t.min);
    axis->setRange(t.min, t.max);
    for (double v : t.values) axis->append(QString::fromStdString(tickLabel(v, t.step)), v);
}

ChartFrame::ChartFrame(QChart* chart, const QString& xTitle, const QString& yTitle, bool percent) : percent_(percent) {
    auto make = [&](const QString& title) {
        auto* a = new QCategoryAxis;
        a->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
        a->setTitleText(title);
        QFont small = a->labelsFont();
        small.setPointSizeF(small.pointSizeF() * 0.8);
        a->setLabelsFont(small);
        a->setTitleFont(small);
        return a;
    };
    x_ = make(xTitle);
    y_ = make(yTitle);
    chart->addAxis(x_, Qt::AlignBottom);
    chart->addAxis(y_, Qt::AlignLeft);
    // Room on the right for half of the last x label, which sits on the plot's edge ("10" read "1").
    QMargins m = chart->margins();
    m.setRight(m.right() + 12);
    chart->setMargins(m);
    reset();
    // As many x labels as the plot's width holds, re-labelled when it changes.
    QObject::connect(chart, &QChart::plotAreaChanged, x_, [this](const QRectF& plot) {
        const int target = xTicksFor(plot.width());
        if (target == xTarget_) return;
        xTarget_ = target;
        shownX_ = -1;
        if (any_)
            apply();
        else
            setNiceTicks(x_, 0, 10, xTarget_);  // no data yet: the y axis keeps its empty range
    });
}

int ChartFrame::xTicksFor(double plotWidth) { return std::clamp(int(plotWidth / 55.0), 2, 5); }

// 0, 50 and 100 with a margin either side, so a curve at 0 % or 100 % is drawn inside the frame,
// not on it.
void ChartFrame::setPercentTicks() {
    setNiceTicks(y_, 0, 100, 3);
    y_->setRange(-4, 104);
}

void ChartFrame::setTitles(const QString& xTitle, const QString& yTitle, bool percent) {
    x_->setTitleText(xTitle);
    y_->setTitleText(yTitle);
    percent_ = percent;
    reset();
}

void ChartFrame::include(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    if (!any_) x0_ = x1_ = x, y0_ = y1_ = y;
    any_ = true;
    x0_ = std::min(x0_, x), x1_ = std::max(x1_, x);
    y0_ = std::min(y0_, y), y1_ = std::max(y1_, y);
    apply();
}

void ChartFrame::reset() {
    any_ = false;
    shownX_ = -1, shownY0_ = 1, shownY1_ = -1;
    setNiceTicks(x_, 0, 10, xTarget_);
    if (percent_)
        setPercentTicks();
    else
        setNiceTicks(y_, 0, 1, 4);
}

void ChartFrame::apply() {
    // Episodes from 0 to at least 10; re-labelled only when the data leave the shown range.
    const double xHi = std::max(10.0, x1_);
    if (xHi > shownX_) {
        setNiceTicks(x_, 0, xHi, xTarget_);
        shownX_ = x_->max();
    }
    if (percent_) return;
    if (y0_ < shownY0_ || y1_ > shownY1_) {
        const double pad = 0.05 * std::max(y1_ - y0_, 1e-6);
        setNiceTicks(y_, y0_ - pad, y1_ + pad, 3);
        shownY0_ = y_->min(), shownY1_ = y_->max();
    }
}

}  // namespace seeker::ui
