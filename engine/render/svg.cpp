#include "render/svg.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/shape.h"
#include "targets/targets.h"
#include "world/world.h"

namespace seeker {

namespace {

class Canvas {
public:
    Canvas(double X, double Y, double ppu) : X_(X), Y_(Y), k_(ppu) {}
    double x(double v) const { return v * k_; }
    double y(double v) const { return (Y_ - v) * k_; }
    std::string pt(const Vec2& p) const {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f,%.2f", x(p.x()), y(p.y()));
        return buf;
    }
    std::string num(double v) const {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2f", v * k_);
        return buf;
    }

private:
    double X_, Y_, k_;
};

std::string escapeXml(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string polyline(const Canvas& cv, const std::vector<Vec2>& pts) {
    std::string s;
    for (const auto& p : pts) s += cv.pt(p) + " ";
    return s;
}

// The heat map's cells as rectangles, shaded by value relative to the largest (zeros left out).
void heatMap(std::ostringstream& o, const Canvas& cv, const SvgOptions& opt) {
    float top = 0;
    for (float v : opt.heat) top = std::max(top, v);
    if (top <= 0) return;
    o << "<g shape-rendering=\"crispEdges\"><title>belief</title>\n";
    for (int j = 0; j < opt.heatNy; ++j)
        for (int i = 0; i < opt.heatNx; ++i) {
            const float v = opt.heat[size_t(j) * size_t(opt.heatNx) + size_t(i)];
            if (v <= 0) continue;
            const double a = std::sqrt(double(v / top));  // square root: faint mass stays visible
            o << "<rect x=\"" << cv.x(i * opt.heatCell) << "\" y=\"" << cv.y((j + 1) * opt.heatCell) << "\" width=\""
              << cv.num(opt.heatCell) << "\" height=\"" << cv.num(opt.heatCell) << "\" fill=\"#e6550d\" fill-opacity=\""
              << std::round(a * 0.85 * 1000) / 1000 << "\"/>\n";
        }
    o << "</g>\n";
}

}  // namespace

std::string renderScenarioSvg(const Scenario& s, const SvgOptions& opt) {
    const double X = s.world.width, Y = s.world.height;
    const Canvas cv(X, Y, opt.pixelsPerUnit);
    const double legendH = (opt.showLegend ? 28.0 : 0.0) + (opt.caption.empty() ? 0.0 : 18.0);
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << cv.num(X) << "\" height=\"" << cv.x(Y) + legendH
      << "\" viewBox=\"0 0 " << cv.num(X) << " " << cv.x(Y) + legendH << "\">\n";
    o << "<title>" << escapeXml(s.name.empty() ? "scenario" : s.name) << "</title>\n";
    o << "<rect x=\"0\" y=\"0\" width=\"" << cv.num(X) << "\" height=\"" << cv.num(Y)
      << "\" fill=\"#fbfbf8\" stroke=\"#333\" stroke-width=\"2\"/>\n";
    if (!opt.heat.empty()) heatMap(o, cv, opt);
    // The targets' prior area, the goal (3 sigma, or its area) and the UAV's start area.
    o << "<polygon points=\"" << polyline(cv, s.targets.prior.outline())
      << "\" fill=\"#2ca02c\" fill-opacity=\"0.18\" stroke=\"#2ca02c\"><title>targets' prior area</title></polygon>\n";
    if (s.goal.isArea)
        o << "<polygon points=\"" << polyline(cv, s.goal.area.outline())
          << "\" fill=\"#9467bd\" fill-opacity=\"0.08\" stroke=\"#9467bd\" stroke-dasharray=\"4 3\"><title>goal area</title></polygon>\n";
    else
        o << "<circle cx=\"" << cv.x(s.goal.mean.x()) << "\" cy=\"" << cv.y(s.goal.mean.y()) << "\" r=\""
          << cv.num(std::max(3 * s.goal.sigma, 0.3)) << "\" fill=\"#9467bd\" fill-opacity=\"0.18\" stroke=\"#9467bd\" stroke-dasharray=\"4 3\"/>\n";
    if (s.uav.startArea)
        o << "<polygon points=\"" << polyline(cv, s.uav.startArea->outline())
          << "\" fill=\"#ff7f0e\" fill-opacity=\"0.15\" stroke=\"#ff7f0e\"><title>UAV start area</title></polygon>\n";
    for (const auto& ob : s.obstacles) {
        if (auto c = std::get_if<CircleObstacle>(&ob)) {
            o << "<circle cx=\"" << cv.x(c->center.x()) << "\" cy=\"" << cv.y(c->center.y()) << "\" r=\"" << cv.num(c->radius)
              << "\" fill=\"#7f7f7f\" stroke=\"#444\"/>\n";
        } else {
            o << "<polygon points=\"" << polyline(cv, obstacleOutline(ob)) << "\" fill=\"#7f7f7f\" stroke=\"#444\"/>\n";
        }
    }
    if (opt.showRoutes) {
        World world(s);
        TargetPlanner planner(s, world);
        TargetPlan plan = planner.plan(opt.routeSeed);
        for (size_t i = 0; i < plan.routes.size(); ++i) {
            const char* color = i == 0 ? "#1f77b4" : "#17becf";
            o << "<polyline points=\"" << polyline(cv, plan.routes[i].points()) << "\" fill=\"none\" stroke=\"" << color
              << "\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/>\n";
            o << "<circle cx=\"" << cv.x(plan.starts[i].x()) << "\" cy=\"" << cv.y(plan.starts[i].y()) << "\" r=\"3\" fill=\"" << color
              << "\"/>\n";
            o << "<circle cx=\"" << cv.x(plan.ends[i].x()) << "\" cy=\"" << cv.y(plan.ends[i].y())
              << "\" r=\"3\" fill=\"none\" stroke=\"" << color << "\"/>\n";
        }
    }
    for (const auto& p : opt.paths) {
        if (p.points.empty()) continue;
        o << "<polyline points=\"" << polyline(cv, p.points) << "\" fill=\"none\" stroke=\"" << p.color << "\" stroke-width=\""
          << cv.num(p.width) << "\" stroke-linejoin=\"round\"><title>" << escapeXml(p.label) << "</title></polyline>\n";
        if (p.markEnds)
            o << "<circle cx=\"" << cv.x(p.points.back().x()) << "\" cy=\"" << cv.y(p.points.back().y()) << "\" r=\"3.5\" fill=\""
              << p.color << "\"/>\n";
    }
    for (const auto& m : opt.marks)
        o << "<path d=\"M " << cv.x(m.x()) - 5 << " " << cv.y(m.y()) - 5 << " l 10 10 m -10 0 l 10 -10\" stroke=\"#d62728\" stroke-width=\"2\"/>\n";
    // UAV start and its field of observation.
    const Vec2& u = opt.uavStarts.empty() ? s.uav.start : opt.uavStarts.front();
    if (opt.showFieldOfObservation)
        o << "<circle cx=\"" << cv.x(u.x()) << "\" cy=\"" << cv.y(u.y()) << "\" r=\"" << cv.num(s.sensing.foRadius)
          << "\" fill=\"#ff7f0e\" fill-opacity=\"0.07\" stroke=\"#ff7f0e\" stroke-dasharray=\"2 3\"/>\n";
    o << "<polygon points=\"" << cv.pt(u + Vec2(0, 0.9)) << " " << cv.pt(u + Vec2(-0.7, -0.6)) << " " << cv.pt(u + Vec2(0.7, -0.6))
      << "\" fill=\"#ff7f0e\" stroke=\"#a04000\"/>\n";
    if (opt.showLegend) {
        const double ly = cv.x(Y) + 18;
        o << "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#222\">";
        o << "<rect x=\"6\" y=\"" << ly - 10 << "\" width=\"12\" height=\"12\" fill=\"#2ca02c\" fill-opacity=\"0.3\"/><text x=\"22\" y=\""
          << ly << "\">targets' prior</text>";
        o << "<circle cx=\"124\" cy=\"" << ly - 4 << "\" r=\"6\" fill=\"#9467bd\" fill-opacity=\"0.3\"/><text x=\"134\" y=\"" << ly
          << "\">goal area</text>";
        o << "<line x1=\"210\" y1=\"" << ly - 4 << "\" x2=\"232\" y2=\"" << ly - 4
          << "\" stroke=\"#1f77b4\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/><text x=\"236\" y=\"" << ly << "\">target routes</text>";
        o << "<polygon points=\"330," << ly - 10 << " 324," << ly + 1 << " 336," << ly + 1
          << "\" fill=\"#ff7f0e\"/><text x=\"342\" y=\"" << ly << "\">UAV start, FO r=" << s.sensing.foRadius << "</text>";
        o << "</g>\n";
    }
    if (!opt.caption.empty())
        o << "<text x=\"6\" y=\"" << cv.x(Y) + legendH - 6 << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#222\">"
          << escapeXml(opt.caption) << "</text>\n";
    o << "</svg>\n";
    return o.str();
}

}  // namespace seeker
