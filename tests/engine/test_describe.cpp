// Problems in the operator's words (scenario/describe.h), the axis ticks of every chart
// (render/axis.h), and the scene's one drawing (render/scene_draw.h).
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>

#include "render/axis.h"
#include "render/scene_draw.h"
#include "scenario/describe.h"
#include "scenario_io/validate.h"

using namespace seeker;

TEST(Describe, AnObstacleOnTheUavStartIsNamedByShapeAndPlace) {
    Scenario s;
    s.obstacles.push_back(CircleObstacle{{40, 40}, 1.0});
    s.obstacles.push_back(CircleObstacle{s.uav.start, 2.0});
    bool named = false;
    for (const Diagnostic& d : validateScenario(s)) {
        const std::string m = operatorMessage(s, d);
        EXPECT_EQ(m.find("obstacles["), std::string::npos) << m;
        if (m.find("Obstacle 2 (circle at") == 0 || m.find("obstacle 2 (circle at") != std::string::npos) named = true;
    }
    EXPECT_TRUE(named);
    EXPECT_EQ(describeField(s, "obstacles[0].radius"), "obstacle 1 (circle at 40.0, 40.0, radius 1.0)");
    EXPECT_EQ(describeField(s, "uav.start"), "the UAV start");
    EXPECT_EQ(describeField(s, "targets.prior.points[2]"), "the targets' prior area");
    Diagnostic d;
    d.path = "goal.sigma";
    d.message = "lies inside obstacles[1]";
    EXPECT_EQ(operatorMessage(s, d), "The goal area: lies inside obstacle 2 (circle at 27.0, 10.0, radius 2.0)");
}

TEST(Axis, TicksAreNiceStepsAndPlainNumbers) {
    const AxisTicks t = niceAxis(-3.33e-10, 2e-9, 5);
    for (double v : t.values) EXPECT_EQ(tickLabel(v, t.step).find('e'), std::string::npos) << tickLabel(v, t.step);
    const AxisTicks p = niceAxis(0, 100, 5);
    EXPECT_EQ(p.min, 0);
    EXPECT_EQ(p.max, 100);
    EXPECT_EQ(p.step, 20);
    const AxisTicks big = niceAxis(0, 190000, 4);
    EXPECT_EQ(big.max, 200000);
    EXPECT_EQ(tickLabel(150000, 50000), "150k");
    EXPECT_EQ(tickLabel(1500, 500), "1500");
    EXPECT_EQ(tickLabel(0.25, 0.05), "0.25");
    EXPECT_EQ(tickLabel(2.5e6, 5e5), "2.5M");
    const AxisTicks flat = niceAxis(3, 3, 5);  // one value: a range of one
    EXPECT_LT(flat.min, flat.max);
    const AxisTicks bad = niceAxis(std::nan(""), 1, 5);
    EXPECT_EQ(bad.min, 0);
}

// One drawing of the scene (render/scene_draw.h): every front end gets the same primitives in
// the same order; the SVG writer is one of them.
namespace {
struct Recorder : ScenePainter {
    std::vector<std::string> calls;
    void polygon(const std::vector<Vec2>&, const Pen&, const Brush&, const std::string& title) override { calls.push_back("polygon " + title); }
    void circle(const Vec2&, double, const Pen&, const Brush&) override { calls.push_back("circle"); }
    void polyline(const std::vector<Vec2>&, const Pen&) override { calls.push_back("polyline"); }
    void cell(const Vec2&, double, const Rgba&) override { calls.push_back("cell"); }
};
}  // namespace

TEST(SceneDraw, OneDrawingInAFixedOrderForEveryFrontEnd) {
    Scenario s;
    s.obstacles = {CircleObstacle{{20, 20}, 2}, RectObstacle{{30, 30}, {2, 1}, 0.3}, PolygonObstacle{{{40, 5}, {45, 5}, {42, 9}}}};
    s.uav.startArea = Area::rect({20, 2}, {34, 8});
    Recorder r;
    drawScene(s, r);
    const std::vector<std::string> expected = {"polygon world",    "polygon targets' prior area",
                                               "circle",           "polygon UAV start area",
                                               "circle",           "polygon obstacle",
                                               "polygon obstacle", "circle",
                                               "polygon UAV"};
    EXPECT_EQ(r.calls, expected);
    // A heat map is drawn first, over the world, one cell per non-zero value.
    std::vector<float> heat = {0, 1, 0.5f, 0};
    SceneLayers l;
    l.heat = &heat, l.heatNx = 2, l.heatNy = 2, l.heatCell = 5;
    Recorder h;
    drawScene(s, h, l);
    EXPECT_EQ(std::count(h.calls.begin(), h.calls.end(), "cell"), 2);
    EXPECT_EQ(h.calls[1], "cell");
}

namespace {
// Every number field's path, as the visitor walks them.
struct NumberPaths : FieldVisitorDefaults<NumberPaths> {
    std::vector<std::string> paths;
    std::string prefix;
    void add(const char* key) { paths.push_back(prefix.empty() ? key : prefix + "." + key); }
    void num(const char* key, double&, Range, const char*) { add(key); }
    void numOrNone(const char* key, double&, Range, const char*) { add(key); }
    void integer(const char* key, int&, int, int, const char*) { add(key); }
    void vec(const char*, Vec2&, const char*) {}
    template <class E> void choice(const char*, E&, std::initializer_list<std::pair<const char*, E>>, const char*) {}
    template <class G> void group(const char* key, G& g) {
        const std::string saved = prefix;
        prefix = prefix.empty() ? key : prefix + "." + key;
        g.fields(*this);
        prefix = saved;
    }
};
}  // namespace

// The desktop shows these in metres on a geo mission: each must be a number field there is.
TEST(Describe, EveryLengthFieldIsANumberField) {
    Scenario s;
    NumberPaths v;
    s.groups(v);
    for (const std::string& p : lengthFieldPaths())
        EXPECT_NE(std::find(v.paths.begin(), v.paths.end(), p), v.paths.end()) << p << " is not a number field of the scenario";
    EXPECT_TRUE(isLengthField("sensing.fo_radius"));
    EXPECT_FALSE(isLengthField("sensing.k"));
    EXPECT_FALSE(isLengthField("targets.motion.alpha"));
}
