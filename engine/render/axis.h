#pragma once
// Axis ticks as a paper's figure has them: steps of 1, 2 or 5 times a power of ten, the range
// widened to whole steps, labels as plain numbers (k from ten thousand, M from a million, never
// an exponent). One rule for the SVG curves, the reports and the desktop's charts.
#include <string>
#include <vector>

namespace seeker {

struct AxisTicks {
    double min = 0, max = 1, step = 0.2;
    std::vector<double> values;  // min, min + step, ..., max
};

// A tick step of 1, 2 or 5 times a power of ten giving about `target` ticks over range.
double niceStep(double range, int target);

// Ticks covering [lo, hi] with about `target` of them; an empty or degenerate range becomes [lo,
// lo + 1]; non-finite input gives [0, 1].
AxisTicks niceAxis(double lo, double hi, int target = 5);

// A tick value as text for ticks `step` apart: "0", "2.5", "-0.04", "15k", "1.2M"; values within
// a thousandth of a step of zero are "0".
std::string tickLabel(double value, double step);

}  // namespace seeker
