#pragma once
// A live chart's axes kept around its data with a paper figure's ticks (render/axis.h): labels
// are placed on the tick values by QCategoryAxis, so they read as plain numbers ("0", "2.5",
// "15k"), never "-1e-09"; a percent axis stays in [0, 100]; reset() starts a new run's range.
#include <QString>

class QCategoryAxis;
class QChart;

namespace seeker::ui {

class ChartFrame {
public:
    // Adds titled axes to the chart (x at the bottom, y at the left) and returns the frame.
    ChartFrame(QChart* chart, const QString& xTitle, const QString& yTitle, bool percent);
    QCategoryAxis* x() const { return x_; }
    QCategoryAxis* y() const { return y_; }
    // Widens the range to include the point (finite values only); re-labels when the ticks change.
    void include(double x, double y);
    void reset();
    // What the chart shows changes (the generalist's curves instead of a map's): new axis titles.
    void setTitles(const QString& xTitle, const QString& yTitle, bool percent);

    // Ticks along x for a plot this many pixels wide: one label per 55 px, 2 to 5 of them (at
    // 1024 x 600 five labels did not fit and read "...").
    static int xTicksFor(double plotWidth);

private:
    void apply();
    void setPercentTicks();
    QCategoryAxis *x_, *y_;
    int xTarget_ = 5;
    bool percent_;
    bool any_ = false;
    double x0_ = 0, x1_ = 0, y0_ = 0, y1_ = 0;
    double shownX_ = -1, shownY0_ = 1, shownY1_ = -1;
};

// A category axis labelled on nice ticks over [lo, hi] (about `target` of them).
void setNiceTicks(QCategoryAxis* axis, double lo, double hi, int target);

}  // namespace seeker::ui
