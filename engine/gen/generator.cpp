#include "gen/generator.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "scenario/obstacle.h"
#include "scenario_io/validate.h"

namespace seeker {

int obstacleCountForLevel(int level) {
    static const int counts[] = {0, 5, 10, 16, 24};
    return counts[std::clamp(level, 1, 4)];
}

int obstacleCountForLevel(int level, double area) {
    const double n = std::round(obstacleCountForLevel(level) * area / (55.0 * 55.0));
    return int(std::clamp(n, 1.0, double(ScenarioLimits::maxObstacles)));
}

namespace {

// Regions that stay free, as shapes, each with its margin already added. Areas (a search
// mission's prior, goal and start areas) may hold obstacles: draws are made in their free space.
// Version 1's box, Gaussian goal and start point stay clear.
std::vector<Shape> keepFreeShapes(const GeneratorConfig& cfg, const Scenario& base) {
    const double m = cfg.keepFreeMargin;
    std::vector<Shape> keepFree;
    if (cfg.keepPriorFree) {
        const Aabb z = base.targets.prior.bounds();
        keepFree.push_back(Shape::polygon({z.lo - Vec2(m, m), {z.hi.x() + m, z.lo.y() - m}, z.hi + Vec2(m, m), {z.lo.x() - m, z.hi.y() + m}}));
    }
    if (!base.goal.isArea)
        keepFree.push_back(Shape::circle(base.goal.mean, std::max(3.0 * base.goal.sigma, base.targets.formation.radius) + m + 1.0));
    if (!base.uav.startArea) keepFree.push_back(Shape::circle(base.uav.start, base.uav.bodyRadius + m));
    return keepFree;
}

// A circle or a rotated rectangle anywhere in the X x Y world, its numbers rounded so that the
// file reads cleanly (the draws in the order every generated map's seed depends on).
Obstacle randomObstacle(Rng& rng, double X, double Y) {
    Obstacle o;
    if (rng.uniform() < 0.5) {
        CircleObstacle c;
        c.radius = rng.uniform(1.2, 3.2);
        c.center = Vec2(rng.uniform(0, X), rng.uniform(0, Y));
        o = c;
    } else {
        RectObstacle r;
        r.halfSize = Vec2(rng.uniform(0.8, 3.5), rng.uniform(0.8, 3.5));
        r.angle = rng.uniform(0.0, kPi);
        r.center = Vec2(rng.uniform(0, X), rng.uniform(0, Y));
        // Round the numbers so the file reads cleanly.
        r.angle = std::round(r.angle * 1000.0) / 1000.0;
        o = r;
    }
    std::visit(
        [](auto& ob) {
            using T = std::decay_t<decltype(ob)>;
            auto r2 = [](double v) { return std::round(v * 100.0) / 100.0; };
            if constexpr (std::is_same_v<T, CircleObstacle>) {
                ob.center = Vec2(r2(ob.center.x()), r2(ob.center.y()));
                ob.radius = r2(ob.radius);
            } else if constexpr (std::is_same_v<T, RectObstacle>) {
                ob.center = Vec2(r2(ob.center.x()), r2(ob.center.y()));
                ob.halfSize = Vec2(r2(ob.halfSize.x()), r2(ob.halfSize.y()));
            }
        },
        o);
    return o;
}

// Inside the edge margin, clear of the regions kept free and cfg.gap from every obstacle placed.
bool fits(const Shape& sh, const GeneratorConfig& cfg, double X, double Y, const std::vector<Shape>& keepFree, const std::vector<Shape>& placed) {
    const Aabb& b = sh.box;
    if (b.lo.x() < cfg.edgeMargin || b.lo.y() < cfg.edgeMargin || b.hi.x() > X - cfg.edgeMargin || b.hi.y() > Y - cfg.edgeMargin) return false;
    for (const auto& f : keepFree)
        if (shapesCloserThan(sh, f, 0.0)) return false;
    for (const auto& p : placed)
        if (shapesCloserThan(sh, p, cfg.gap)) return false;
    return true;
}

}  // namespace

std::optional<Scenario> generateScenario(const GeneratorConfig& cfg, const Scenario& base, Status* error) {
    if (cfg.level < 1 || cfg.level > 4) {
        if (error) *error = Status::failure("level must be 1 to 4", ErrorKind::BadInput);
        return std::nullopt;
    }
    const double X = base.world.width, Y = base.world.height;
    const int wanted = cfg.perArea ? obstacleCountForLevel(cfg.level, X * Y) : obstacleCountForLevel(cfg.level);
    const std::vector<Shape> keepFree = keepFreeShapes(cfg, base);
    std::string lastProblem = "no attempt made";
    for (int attempt = 0; attempt < cfg.maxAttempts; ++attempt) {
        Rng rng = Rng::derived(cfg.seed, 1000 + uint64_t(attempt));
        Scenario s = base;
        s.obstacles.clear();
        std::vector<Shape> placed;
        for (int k = 0; k < wanted; ++k) {
            for (int tries = 0; tries < 500; ++tries) {
                const Obstacle o = randomObstacle(rng, X, Y);
                Shape sh = makeShape(o);
                if (!fits(sh, cfg, X, Y, keepFree, placed)) continue;
                placed.push_back(sh);
                s.obstacles.push_back(o);
                break;
            }
        }
        if (int(s.obstacles.size()) < wanted) {
            lastProblem = "could not fit " + std::to_string(wanted) + " obstacles";
            continue;
        }
        auto problems = validateScenario(s);
        if (problems.empty()) {
            s.name = "generated-level" + std::to_string(cfg.level) + "-seed" + std::to_string(cfg.seed);
            s.description = "Clutter level " + std::to_string(cfg.level) + " generated with seed " + std::to_string(cfg.seed) + " (attempt " +
                            std::to_string(attempt + 1) + ")";
            return s;
        }
        lastProblem = problems.front().path + ": " + problems.front().message;
    }
    if (error)
        *error =
            Status::failure("no valid map in " + std::to_string(cfg.maxAttempts) + " attempts; last problem: " + lastProblem, ErrorKind::BadInput);
    return std::nullopt;
}

}  // namespace seeker
