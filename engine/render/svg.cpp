#include "render/svg.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "geometry/shape.h"
#include "render/scene_draw.h"
#include "sensing/detection.h"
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

std::string pointList(const Canvas& cv, const std::vector<Vec2>& pts) {
    std::string s;
    for (const auto& p : pts) s += cv.pt(p) + " ";
    return s;
}

std::string color(const Rgba& c) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
    return buf;
}

// The SVG back-end of the scene's painter interface (render/scene_draw.h).
class SvgPainter : public ScenePainter {
public:
    SvgPainter(std::ostringstream& o, const Canvas& cv) : o_(o), cv_(cv) {}
    void polygon(const std::vector<Vec2>& pts, const Pen& pen, const Brush& brush, const std::string& title) override {
        o_ << "<polygon points=\"" << pointList(cv_, pts) << "\"" << paint(pen, brush) << ">";
        if (!title.empty() && title != "obstacle" && title != "UAV") o_ << "<title>" << escapeXml(title) << "</title>";
        o_ << "</polygon>\n";
    }
    void circle(const Vec2& c, double r, const Pen& pen, const Brush& brush) override {
        o_ << "<circle cx=\"" << cv_.x(c.x()) << "\" cy=\"" << cv_.y(c.y()) << "\" r=\"" << cv_.num(r) << "\"" << paint(pen, brush) << "/>\n";
    }
    void polyline(const std::vector<Vec2>& pts, const Pen& pen) override {
        o_ << "<polyline points=\"" << pointList(cv_, pts) << "\"" << paint(pen, Brush::empty()) << " stroke-linejoin=\"round\"/>\n";
    }
    void cell(const Vec2& ll, double side, const Rgba& c) override {
        o_ << "<rect x=\"" << cv_.x(ll.x()) << "\" y=\"" << cv_.y(ll.y() + side) << "\" width=\"" << cv_.num(side) << "\" height=\"" << cv_.num(side)
           << "\" fill=\"" << color(c) << "\" fill-opacity=\"" << std::round(c.a * 1000) / 1000 << "\" shape-rendering=\"crispEdges\"/>\n";
    }

    void beginLayer(const std::string& name) override { o_ << "<g><title>" << escapeXml(name) << "</title>\n"; }
    void endLayer() override { o_ << "</g>\n"; }

private:
    std::string paint(const Pen& pen, const Brush& brush) const {
        std::ostringstream a;
        if (brush.none)
            a << " fill=\"none\"";
        else {
            a << " fill=\"" << color(brush.color) << "\"";
            if (brush.color.a < 1) a << " fill-opacity=\"" << std::round(brush.color.a * 1000) / 1000 << "\"";
        }
        a << " stroke=\"" << color(pen.color) << "\"";
        if (pen.color.a < 1) a << " stroke-opacity=\"" << pen.color.a << "\"";
        if (pen.width > 0) a << " stroke-width=\"" << cv_.num(pen.width) << "\"";
        if (pen.dashed) a << " stroke-dasharray=\"4 3\"";
        return a.str();
    }
    std::ostringstream& o_;
    const Canvas& cv_;
};

}  // namespace

std::string renderScenarioSvg(const Scenario& s, const SvgOptions& opt) {
    const double X = s.world.width, Y = s.world.height;
    const Canvas cv(X, Y, opt.pixelsPerUnit);
    const double legendH = (opt.showLegend ? 28.0 : 0.0) + (opt.caption.empty() ? 0.0 : 18.0);
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << cv.num(X) << "\" height=\"" << cv.x(Y) + legendH << "\" viewBox=\"0 0 " << cv.num(X)
      << " " << cv.x(Y) + legendH << "\">\n";
    o << "<title>" << escapeXml(s.name.empty() ? "scenario" : s.name) << "</title>\n";
    SvgPainter painter(o, cv);
    SceneLayers layers;
    layers.fieldOfObservation = false;  // the UAV and its field of observation drawn last, over the paths, below
    layers.uavMarker = false;
    if (!opt.heat.empty()) layers.heat = &opt.heat, layers.heatNx = opt.heatNx, layers.heatNy = opt.heatNy, layers.heatCell = opt.heatCell;
    if (!opt.uavStarts.empty()) layers.uav = opt.uavStarts.front(), layers.uavGiven = true;
    std::optional<TargetPlan> plan;
    if (opt.showRoutes) {
        World world(s);
        TargetPlanner planner(s, world);
        plan = planner.plan(opt.routeSeed);
        layers.routes = &*plan;
    }
    drawScene(s, painter, layers);
    for (const auto& p : opt.paths) {
        if (p.points.empty()) continue;
        o << "<polyline points=\"" << pointList(cv, p.points) << "\" fill=\"none\" stroke=\"" << p.color << "\" stroke-width=\"" << cv.num(p.width)
          << "\" stroke-linejoin=\"round\"><title>" << escapeXml(p.label) << "</title></polyline>\n";
        if (p.markEnds)
            o << "<circle cx=\"" << cv.x(p.points.back().x()) << "\" cy=\"" << cv.y(p.points.back().y()) << "\" r=\"3.5\" fill=\"" << p.color
              << "\"/>\n";
    }
    for (const auto& m : opt.marks) drawHit(painter, m);
    // UAV start and its field of observation.
    const Vec2& u = opt.uavStarts.empty() ? s.uav.start : opt.uavStarts.front();
    if (opt.showFieldOfObservation) drawFieldOfObservation(painter, u, Detector(s.sensing).radius());
    drawUav(painter, u);  // on top of the paths
    if (opt.showLegend) {
        const double ly = cv.x(Y) + 18;
        o << "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#222\">";
        o << "<rect x=\"6\" y=\"" << ly - 10 << "\" width=\"12\" height=\"12\" fill=\"#2ca02c\" fill-opacity=\"0.3\"/><text x=\"22\" y=\"" << ly
          << "\">targets' prior</text>";
        o << "<circle cx=\"124\" cy=\"" << ly - 4 << "\" r=\"6\" fill=\"#9467bd\" fill-opacity=\"0.3\"/><text x=\"134\" y=\"" << ly
          << "\">goal area</text>";
        o << "<line x1=\"210\" y1=\"" << ly - 4 << "\" x2=\"232\" y2=\"" << ly - 4
          << "\" stroke=\"#1f77b4\" stroke-width=\"1.5\" stroke-dasharray=\"5 3\"/><text x=\"236\" y=\"" << ly << "\">target routes</text>";
        o << "<polygon points=\"330," << ly - 10 << " 324," << ly + 1 << " 336," << ly + 1 << "\" fill=\"#ff7f0e\"/><text x=\"342\" y=\"" << ly
          << "\">UAV start, FO r=" << Detector(s.sensing).radius() << "</text>";
        o << "</g>\n";
    }
    if (!opt.caption.empty())
        o << "<text x=\"6\" y=\"" << cv.x(Y) + legendH - 6 << "\" font-family=\"sans-serif\" font-size=\"12\" fill=\"#222\">"
          << escapeXml(opt.caption) << "</text>\n";
    o << "</svg>\n";
    return o.str();
}

}  // namespace seeker
