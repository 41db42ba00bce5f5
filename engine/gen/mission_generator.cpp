#include "gen/mission_generator.h"

#include <algorithm>
#include <cmath>

#include "core/rng.h"
#include "gen/generator.h"
#include "sensing/detection.h"

namespace seeker {

namespace {

constexpr uint64_t kStreamLayout = 11;
constexpr double kStartSide = 10.0;
constexpr double kStartDistance = 25.0;  // least distance between the prior's and the start area's centres

double round2(double v) { return std::round(v * 100.0) / 100.0; }

Area randomPrior(Rng& rng, double W) {
    if (rng.uniform() < 0.7) {
        const double w = round2(rng.uniform(10.0, 35.0)), h = round2(rng.uniform(10.0, 35.0));
        const double x = round2(rng.uniform(0.0, W - w)), y = round2(rng.uniform(0.0, W - h));
        return Area::rect(Vec2(x, y), Vec2(x + w, y + h));
    }
    // A star-shaped polygon: 5 to 9 vertices at increasing angles, radii 0.55..1 of R.
    const int n = 5 + int(rng.below(5));
    const double R = rng.uniform(7.0, 17.0);
    const Vec2 c(rng.uniform(R, W - R), rng.uniform(R, W - R));
    std::vector<Vec2> pts;
    for (int k = 0; k < n; ++k) {
        const double ang = 2.0 * kPi * (k + rng.uniform(0.1, 0.9)) / n;
        const double r = R * rng.uniform(0.55, 1.0);
        pts.emplace_back(round2(c.x() + r * std::cos(ang)), round2(c.y() + r * std::sin(ang)));
    }
    return Area::polygon(pts);
}

// A 10 x 10 start area whose centre is at least kStartDistance from the prior's (the farthest
// of 64 candidates when none is).
Area startAwayFrom(Rng& rng, const Area& prior, double W) {
    const Vec2 pc = prior.centroid();
    Vec2 best(0, 0);
    double bestDist = -1;
    for (int k = 0; k < 64; ++k) {
        const Vec2 lo(round2(rng.uniform(0.0, W - kStartSide)), round2(rng.uniform(0.0, W - kStartSide)));
        const double d = (lo + Vec2(0.5 * kStartSide, 0.5 * kStartSide) - pc).norm();
        if (d >= kStartDistance) return Area::rect(lo, lo + Vec2(kStartSide, kStartSide));
        if (d > bestDist) bestDist = d, best = lo;
    }
    return Area::rect(best, best + Vec2(kStartSide, kStartSide));
}

// A search mission's layout around its prior: the formation roaming the whole W x W world, a start
// area away from the prior (drawn next from rng), occlusion.
Scenario roamingBase(Rng& rng, double W, int targets, const Area& prior) {
    Scenario base;
    base.world.width = base.world.height = W;
    base.targets.count = targets;
    base.targets.prior = prior;
    base.targets.motion.mode = MotionMode::Roam;
    base.goal.isArea = true;
    base.goal.area = Area::rect(Vec2(0, 0), Vec2(W, W));
    base.uav.startArea = startAwayFrom(rng, base.targets.prior, W);
    base.uav.start = base.uav.startArea->centroid();
    base.sensing.occlusion = Occlusion::Block;
    return base;
}

}  // namespace

int missionStepsRuleOfThumb(const Scenario& s, int most) {
    const double L = s.uav.maxStep, r = Detector(s.sensing).radius();
    const Vec2 start = s.uav.startArea ? s.uav.startArea->centroid() : s.uav.start;
    const double transit = (s.targets.prior.centroid() - start).norm() / L;
    // A sweep with tracks 2r apart covers 2 r L per step; occlusion and pursuit roughly double it.
    const double sweep = 2.0 * s.targets.prior.area() / (2.0 * r * L);
    // Clutter slows both: one step more per obstacle per 250 unit^2 (about 3 per level on 55 x 55).
    const double clutter = double(s.obstacles.size()) * 250.0 / (s.world.width * s.world.height);
    return std::clamp(int(std::ceil(30.0 + transit + sweep + 1.5 * clutter)), 30, most);
}

namespace {

// A real-scale mission (MissionFamily::Field): everything drawn from its own stream, so the
// classic family's draws are untouched.
std::optional<Scenario> generateFieldMission(const MissionConfig& cfg, Status* error) {
    constexpr uint64_t kStreamField = 29;
    Status last;
    for (int attempt = 0; attempt < 20; ++attempt) {
        Rng rng = Rng::derived(cfg.seed, kStreamField + 100 * uint64_t(attempt));
        const double W = std::round(rng.uniform(150.0, 400.0));
        // A rectangle covering 5 to 25 % of the world, sides within 1:2.
        const double share = rng.uniform(0.05, 0.25), aspect = rng.uniform(0.5, 2.0);
        const double pw = round2(std::min(W, W * std::sqrt(share * aspect))), ph = round2(std::min(W, W * W * share / pw));
        const double px = round2(rng.uniform(0.0, W - pw)), py = round2(rng.uniform(0.0, W - ph));
        Scenario base = roamingBase(rng, W, cfg.targets, Area::rect(Vec2(px, py), Vec2(px + pw, py + ph)));
        const bool noisy = rng.uniform() < 1.0 / 3.0, endurance = rng.uniform() < 1.0 / 3.0;
        if (noisy) base.sensing.detection = Detection::Probabilistic;
        GeneratorConfig g;
        g.level = cfg.level;
        g.seed = rng.next();
        g.keepPriorFree = false;
        g.perArea = true;
        auto s = generateScenario(g, base, &last);
        if (!s) continue;
        s->episode.maxSteps = std::min(ScenarioLimits::maxSteps, missionStepsRuleOfThumb(*s, 2000) * (noisy ? 2 : 1));
        if (endurance) {
            // Enough for 80 % of the episode at full speed, and a return to launch.
            s->uav.endurance = std::round(0.8 * s->episode.maxSteps * s->uav.maxStep);
            s->uav.returnTo = ReturnMode::Launch;
        }
        s->name = "field-mission-level" + std::to_string(cfg.level) + "-seed" + std::to_string(cfg.seed);
        s->description = "Random real-scale search mission, " + std::to_string(int(W)) + " x " + std::to_string(int(W)) + ", clutter level " +
                         std::to_string(cfg.level) + ", seed " + std::to_string(cfg.seed) + " (" + missionSeedSetName(missionSeedSet(cfg.seed)) +
                         " set)";
        return s;
    }
    if (error) *error = Status::failure("no valid real-scale mission in 20 attempts; last problem: " + last.error, ErrorKind::BadInput);
    return std::nullopt;
}

}  // namespace

std::optional<Scenario> generateMission(const MissionConfig& cfg, Status* error) {
    if (cfg.level < 1 || cfg.level > 4) {
        if (error) *error = Status::failure("level must be 1 to 4", ErrorKind::BadInput);
        return std::nullopt;
    }
    if (cfg.family == MissionFamily::Field) return generateFieldMission(cfg, error);
    const double W = cfg.worldSize;
    Status last;
    for (int attempt = 0; attempt < 20; ++attempt) {
        Rng rng = Rng::derived(cfg.seed, kStreamLayout + 100 * uint64_t(attempt));
        const Area prior = randomPrior(rng, W);
        Scenario base = roamingBase(rng, W, cfg.targets, prior);
        GeneratorConfig g;
        g.level = cfg.level;
        g.seed = rng.next();
        g.keepPriorFree = false;
        auto s = generateScenario(g, base, &last);
        if (!s) continue;
        s->episode.maxSteps = missionStepsRuleOfThumb(*s);
        s->name = "mission-level" + std::to_string(cfg.level) + "-seed" + std::to_string(cfg.seed);
        s->description = "Random search mission, clutter level " + std::to_string(cfg.level) + ", seed " + std::to_string(cfg.seed) + " (" +
                         missionSeedSetName(missionSeedSet(cfg.seed)) + " set)";
        return s;
    }
    if (error) *error = Status::failure("no valid mission in 20 attempts; last problem: " + last.error, ErrorKind::BadInput);
    return std::nullopt;
}

}  // namespace seeker
