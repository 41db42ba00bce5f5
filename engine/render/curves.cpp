#include "render/curves.h"

#include "render/axis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace seeker {

namespace {
const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '&')
            o += "&amp;";
        else
            o += c;
    }
    return o;
}

}  // namespace

std::string foundAllCurvesSvg(const std::vector<Curve>& curves, const std::string& title, const std::string& yLabel) {
    const double W = 720, H = 420, left = 64, right = 170, top = 40, bottom = 56;
    const double pw = W - left - right, ph = H - top - bottom;
    size_t steps = 1;
    for (const auto& c : curves) steps = std::max(steps, c.percent.size());
    const double maxX = double(steps - 1);
    auto X = [&](double t) { return left + pw * (maxX > 0 ? t / maxX : 0); };
    auto Y = [&](double p) { return top + ph * (1.0 - p / 100.0); };
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"" << W << "\" height=\"" << H << "\" fill=\"white\"/>\n";
    o << "<text x=\"" << left << "\" y=\"24\" font-size=\"14\">" << esc(title) << "</text>\n";
    for (int p = 0; p <= 100; p += 20) {
        o << "<line x1=\"" << left << "\" y1=\"" << Y(p) << "\" x2=\"" << left + pw << "\" y2=\"" << Y(p) << "\" stroke=\"#e5e5e5\"/>\n";
        o << "<text x=\"" << left - 8 << "\" y=\"" << Y(p) + 4 << "\" text-anchor=\"end\">" << p << "</text>\n";
    }
    const double xs = niceStep(maxX, 8);
    for (double t = 0; t <= maxX + 1e-9; t += xs) {
        o << "<line x1=\"" << X(t) << "\" y1=\"" << top + ph << "\" x2=\"" << X(t) << "\" y2=\"" << top + ph + 5 << "\" stroke=\"#333\"/>\n";
        o << "<text x=\"" << X(t) << "\" y=\"" << top + ph + 18 << "\" text-anchor=\"middle\">" << tickLabel(t, xs) << "</text>\n";
    }
    o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph << "\" fill=\"none\" stroke=\"#333\"/>\n";
    o << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 14 << "\" text-anchor=\"middle\">step</text>\n";
    o << "<text transform=\"translate(18 " << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << esc(yLabel) << "</text>\n";
    size_t colour = 0;
    for (size_t k = 0; k < curves.size(); ++k) {
        const auto& c = curves[k];
        if (k > 0 && !c.dashed) ++colour;
        const char* col = kColors[colour % 8];
        const char* dash = c.dashed ? "\" stroke-dasharray=\"6 4" : "";
        o << "<polyline fill=\"none\" stroke=\"" << col << dash << "\" stroke-width=\"2\" points=\"";
        // A step function: the share holds until the next step.
        for (size_t t = 0; t < c.percent.size(); ++t) {
            if (t > 0) o << X(double(t)) << "," << Y(c.percent[t - 1]) << " ";
            o << X(double(t)) << "," << Y(c.percent[t]) << " ";
        }
        o << "\"><title>" << esc(c.label) << "</title></polyline>\n";
        if (c.dashed) continue;  // the planner's legend entry is its solid curve's
        const double ly = top + 14 + 18 * double(colour);
        o << "<line x1=\"" << left + pw + 12 << "\" y1=\"" << ly << "\" x2=\"" << left + pw + 32 << "\" y2=\"" << ly << "\" stroke=\"" << col
          << "\" stroke-width=\"2\"/><text x=\"" << left + pw + 38 << "\" y=\"" << ly + 4 << "\">" << esc(c.label) << "</text>\n";
    }
    o << "</svg>\n";
    return o.str();
}

}  // namespace seeker
