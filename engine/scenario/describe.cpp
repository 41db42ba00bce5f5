#include "scenario/describe.h"

#include <algorithm>

#include <cstdio>
#include <regex>

namespace seeker {

namespace {

std::string point(const Vec2& p) {
    char b[64];
    std::snprintf(b, sizeof b, "%.1f, %.1f", p.x(), p.y());
    return b;
}

std::string obstacleWords(const Scenario& s, size_t i) {
    std::string out = "obstacle " + std::to_string(i + 1);
    if (i >= s.obstacles.size()) return out;
    char b[96];
    if (auto* c = std::get_if<CircleObstacle>(&s.obstacles[i])) {
        std::snprintf(b, sizeof b, " (circle at %s, radius %.1f)", point(c->center).c_str(), c->radius);
    } else if (auto* r = std::get_if<RectObstacle>(&s.obstacles[i])) {
        std::snprintf(b, sizeof b, " (rectangle at %s, %.1f x %.1f)", point(r->center).c_str(), 2 * r->halfSize.x(), 2 * r->halfSize.y());
    } else {
        const auto& pg = std::get<PolygonObstacle>(s.obstacles[i]);
        Vec2 c(0, 0);
        for (const auto& p : pg.points) c += p;
        if (!pg.points.empty()) c /= double(pg.points.size());
        std::snprintf(b, sizeof b, " (polygon of %zu corners around %s)", pg.points.size(), point(c).c_str());
    }
    return out + b;
}

bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

}  // namespace

std::string describeField(const Scenario& s, const std::string& path) {
    static const std::regex obstacle(R"(^obstacles\[(\d+)\])");
    std::smatch m;
    if (std::regex_search(path, m, obstacle)) return obstacleWords(s, size_t(std::stoul(m[1].str())));
    struct Name {
        const char* prefix;
        const char* words;
    };
    static const Name names[] = {{"uav.start_area", "the UAV start area"},
                                 {"uav.start", "the UAV start"},
                                 {"uav", "the UAV"},
                                 {"targets.prior", "the targets' prior area"},
                                 {"start_zone", "the targets' start zone"},
                                 {"targets.route", "the targets' routes"},
                                 {"targets", "the targets"},
                                 {"goal", "the goal area"},
                                 {"world", "the world"},
                                 {"episode", "the episode settings"},
                                 {"sensing", "the sensing settings"},
                                 {"geo", "the geo-reference"},
                                 {"obstacles", "the obstacles"}};
    for (const auto& n : names)
        if (startsWith(path, n.prefix)) return n.words;
    std::string out = path;
    for (char& c : out)
        if (c == '.' || c == '_') c = ' ';
    return out;
}

std::string operatorMessage(const Scenario& s, const Diagnostic& d) {
    // Fields the message names ("lies inside obstacles[3]") read as words too.
    static const std::regex named(R"(obstacles\[(\d+)\]|uav\.start_area|uav\.start|targets\.prior|start_zone|goal\.mean)");
    std::string msg, rest = d.message;
    std::smatch m;
    while (std::regex_search(rest, m, named)) {
        msg += m.prefix().str() + describeField(s, m[0].str());
        rest = m.suffix().str();
    }
    msg += rest;
    if (d.path.empty()) return msg;
    std::string what = describeField(s, d.path);
    if (!what.empty()) what[0] = char(std::toupper(static_cast<unsigned char>(what[0])));
    return what + ": " + msg;
}

std::string oneUavRefusal(const Scenario& s, const std::string& what, const std::string& instead) {
    return s.name + " is a team of " + std::to_string(s.teamSize()) + " UAVs; " + what + " flies one UAV (" + instead + ")";
}

const std::vector<std::string>& lengthFieldPaths() {
    static const std::vector<std::string> paths = {"world.width",
                                                   "world.height",
                                                   "goal.sigma",
                                                   "uav.body_radius",
                                                   "uav.max_step",
                                                   "uav.boundary_margin",
                                                   "uav.endurance",
                                                   "uav.return_radius",
                                                   "targets.formation.radius",
                                                   "targets.formation.start_separation",
                                                   "targets.formation.start_radius",
                                                   "targets.route.clearance",
                                                   "targets.route.smoothing",
                                                   "targets.route.grid_cell",
                                                   "sensing.d0",
                                                   "sensing.fo_radius"};
    return paths;
}

bool isLengthField(const std::string& path) {
    const auto& p = lengthFieldPaths();
    return std::find(p.begin(), p.end(), path) != p.end();
}

}  // namespace seeker
