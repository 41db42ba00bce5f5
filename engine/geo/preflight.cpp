#include "geo/preflight.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "scenario_io/field_io.h"
#include "world/world.h"

namespace seeker {

const char* const kPreflightCheckNames[int(PreflightCheck::Count)] = {"distance",  "flight time",      "endurance", "fence",
                                                                      "obstacles", "return to launch", "altitude",  "separation"};

std::vector<Vec2> flightArea(const Scenario& s) {
    const double m = std::max(s.uav.bodyRadius, 2.0 / s.geo->metresPerUnit);
    return {{-m, -m}, {s.world.width + m, -m}, {s.world.width + m, s.world.height + m}, {-m, s.world.height + m}};
}

bool Preflight::passed() const { return failures() == 0; }

int Preflight::failures() const {
    int n = 0;
    for (const auto& i : items) n += !i.passed;
    return n;
}

std::string Preflight::summary() const {
    std::string out;
    for (const auto& i : items) out += (out.empty() ? "" : "; ") + std::string(i.passed ? "" : "FAILED ") + i.text;
    return out;
}

namespace {

std::string metres(double m) {
    char buf[64];
    if (std::abs(std::round(m)) >= 1000)
        std::snprintf(buf, sizeof buf, "%.2f km", m / 1000.0);
    else
        std::snprintf(buf, sizeof buf, "%.0f m", m);
    return buf;
}

std::string duration(double seconds) {
    const long long s = std::llround(seconds);
    char buf[64];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%lld h %02lld min", s / 3600, (s % 3600) / 60);
    else
        std::snprintf(buf, sizeof buf, "%lld min %02lld s", s / 60, s % 60);
    return buf;
}

struct PlannedRoute {
    const Scenario& s;
    const GeoTransform& t;
    const FlownEpisode& e;
    const std::vector<Vec2>& path;  // [0] the take-off point
    double m;                       // metres per unit
    std::string waypoint(size_t k) const {
        return "waypoint " + std::to_string(k) + " of " + std::to_string(path.size() - 1) + " (" + formatLatLon(t.toWgs84(path[k])) + ")";
    }
    double legs() const {
        double d = 0;
        for (size_t k = 1; k < path.size(); ++k) d += (path[k] - path[k - 1]).norm();
        return d * m;
    }
    double returnLeg() const { return (path.back() - path.front()).norm() * m; }
};

// The obstacle (scenario index) within `clearance` of the segment a-b, by points along it; -1.
int obstacleAlong(const World& w, const Vec2& a, const Vec2& b, double clearance) {
    const int n = std::clamp(int(std::ceil((b - a).norm() / std::max(clearance, 1e-3))), 1, 4096);
    for (int i = 0; i <= n; ++i)
        if (const int o = w.obstacleNear(a + (b - a) * (double(i) / n), clearance); o >= 0) return o;
    return -1;
}

PreflightItem distanceItem(const PlannedRoute& r) {
    return {
        PreflightCheck::Distance, true,
        "distance " + metres(r.legs() + r.returnLeg()) + " (" + metres(r.legs()) + " of waypoints, " + metres(r.returnLeg()) + " back to launch)"};
}

// Each leg at its own speed (the cruise speed where none was set), the return at the cruise speed.
PreflightItem timeItem(const PlannedRoute& r, const FlightOptions& o) {
    auto fine = [](double v) { return std::isfinite(v) && v > 0; };
    if (!fine(o.cruiseSpeed)) return {PreflightCheck::FlightTime, false, "no flight time: the cruise speed must be a positive number of m/s"};
    double seconds = r.returnLeg() / o.cruiseSpeed, lo = o.cruiseSpeed, hi = o.cruiseSpeed;
    for (size_t k = 1; k < r.path.size(); ++k) {
        const double v = legSpeed(r.e, k, o.cruiseSpeed);
        if (!fine(v)) return {PreflightCheck::FlightTime, false, "the leg to " + r.waypoint(k) + " has no speed: give it a positive number of m/s"};
        seconds += (r.path[k] - r.path[k - 1]).norm() * r.m / v;
        lo = std::min(lo, v), hi = std::max(hi, v);
    }
    const std::string at = lo == hi ? fmtNumber(o.cruiseSpeed) + " m/s" : fmtNumber(lo) + " to " + fmtNumber(hi) + " m/s";
    return {PreflightCheck::FlightTime, true, "flight time " + duration(seconds) + " at " + at};
}

PreflightItem enduranceItem(const PlannedRoute& r, const FlownEpisode& e) {
    const UavConfig& u = r.s.uav;
    PreflightItem it{PreflightCheck::Endurance, true, ""};
    if (u.mustReturn() && e.lost && e.edits == 0)
        return it.passed = false,
               it.text = "in simulation the UAV did not get back within " + metres(u.homeRadius() * r.m) + " of the take-off point", it;
    if (!std::isfinite(u.endurance)) return it.text = "endurance not set (uav.endurance): the battery is not checked", it;
    const double need = r.legs() + r.returnLeg(), have = u.endurance * r.m;
    it.passed = need <= have;
    it.text = it.passed ? "endurance " + metres(have) + ", margin " + metres(have - need) + " (" +
                              fmtNumber(std::round(100.0 * (have - need) / have)) + " %)"
                        : "the plan needs " + metres(need) + " with the return to launch, " + metres(need - have) + " more than the endurance of " +
                              metres(have) + " (set uav.return to \"launch\" to plan the way back)";
    return it;
}

PreflightItem fenceItem(const PlannedRoute& r) {
    const std::vector<Vec2> area = flightArea(r.s);
    const Vec2 lo = area[0], hi = area[2];
    for (size_t k = 0; k < r.path.size(); ++k) {
        const Vec2& p = r.path[k];
        if (!(p.x() >= lo.x() && p.y() >= lo.y() && p.x() <= hi.x() && p.y() <= hi.y()))
            return {PreflightCheck::Fence, false, r.waypoint(k) + " lies outside the inclusion fence (the map)"};
    }
    return {PreflightCheck::Fence, true, "every waypoint inside the inclusion fence (the map)"};
}

PreflightItem obstaclesItem(const PlannedRoute& r, const World& w, const FlownEpisode& e) {
    const double clearance = 0.5 * r.s.uav.bodyRadius;
    for (size_t k = 1; k < r.path.size(); ++k) {
        if (w.segmentClear(r.path[k - 1], r.path[k], clearance)) continue;
        const int o = obstacleAlong(w, r.path[k - 1], r.path[k], clearance);
        return {PreflightCheck::Obstacles, false,
                "the leg to " + r.waypoint(k) + " passes " + (o >= 0 ? "obstacles[" + std::to_string(o) + "]" : std::string("an obstacle")) +
                    " closer than half the UAV's body radius"};
    }
    if (!e.hitSteps.empty()) {
        std::string where;
        for (size_t i = 0; i < e.hitSteps.size() && i < 5; ++i) where += (i ? ", " : "") + std::to_string(e.hitSteps[i]);
        return {PreflightCheck::Obstacles, false,
                "in simulation the UAV's body met an obstacle " + std::to_string(e.hitSteps.size()) + " time" + (e.hitSteps.size() > 1 ? "s" : "") +
                    " (at waypoint" + (e.hitSteps.size() > 1 ? "s " : " ") + where + (e.hitSteps.size() > 5 ? ", ..." : "") + ")"};
    }
    return {PreflightCheck::Obstacles, true, "every leg clear of the obstacles (exclusion fences)"};
}

PreflightItem returnItem(const PlannedRoute& r, const World& w) {
    const Vec2 &from = r.path.back(), &home = r.path.front();
    if ((from - home).norm() < 1e-9 || w.segmentClear(from, home, 0.0))
        return {PreflightCheck::Return, true, "the straight return to launch is clear of obstacles"};
    const int o = obstacleAlong(w, from, home, 1e-6);
    return {PreflightCheck::Return, false,
            "the return to launch flies straight from " + r.waypoint(r.path.size() - 1) + " across " +
                (o >= 0 ? "obstacles[" + std::to_string(o) + "]" : std::string("an obstacle")) +
                " (set uav.return to \"launch\" to plan the way back, or raise the vehicle's return altitude above it)"};
}

// Every waypoint's altitude (the geo-reference's where none was set) above the ground and within
// the limit; the first one that is not named.
PreflightItem altitudeItem(const PlannedRoute& r, const FlightOptions& o) {
    const double base = r.s.geo->altitude;
    double lo = base, hi = base;
    for (size_t k = 0; k < r.path.size(); ++k) {
        const double a = waypointAltitude(r.e, k, base);
        const bool ok = std::isfinite(a) && a > 0 && a <= o.maxAltitude;
        if (!ok) {
            // The plan's own altitude is everywhere's; a waypoint's own is named.
            const bool own = k < r.e.altitude.size() && std::isfinite(r.e.altitude[k]);
            const std::string who = !own ? std::string() : k == 0 ? " at the take-off point" : " at " + r.waypoint(k);
            return {
                PreflightCheck::Altitude, false,
                "altitude " + fmtNumber(a) + " m above take-off" + who +
                    (!(a > 0) ? ", which is not above the ground" : ", above the " + fmtNumber(o.maxAltitude) + " m allowed (open category: 120 m)")};
        }
        lo = std::min(lo, a), hi = std::max(hi, a);
    }
    return {PreflightCheck::Altitude, true,
            "altitude " + (lo == hi ? fmtNumber(lo) : fmtNumber(lo) + " to " + fmtNumber(hi)) + " m above take-off (at most " +
                fmtNumber(o.maxAltitude) + " m)"};
}

}  // namespace

Preflight preflightChecks(const Scenario& s, const GeoTransform& t, const FlownEpisode& e, const FlightOptions& options) {
    Preflight out;
    if (e.path.empty() || !s.geo) {
        out.items.push_back({PreflightCheck::Distance, false, "no flight to check"});
        return out;
    }
    const PlannedRoute r{s, t, e, e.path, s.geo->metresPerUnit};
    const World w(s);
    out.items = {distanceItem(r),        timeItem(r, options), enduranceItem(r, e),     fenceItem(r),
                 obstaclesItem(r, w, e), returnItem(r, w),     altitudeItem(r, options)};
    return out;
}

PreflightItem teamSeparationCheck(const Scenario& team, const std::vector<FlownEpisode>& flights) {
    PreflightItem it;
    it.check = PreflightCheck::Separation;
    const double mpu = team.geo ? team.geo->metresPerUnit : 1.0;
    double worst = std::numeric_limits<double>::infinity(), worstNeed = 0.0;
    int wa = 0, wb = 1, wt = 0;
    for (size_t a = 0; a < flights.size(); ++a)
        for (size_t b = a + 1; b < flights.size(); ++b) {
            const auto &pa = flights[a].path, &pb = flights[b].path;
            const double need = teamSeparation(team.uavAt(int(a)), team.uavAt(int(b)));
            const size_t n = std::min(pa.size(), pb.size());
            for (size_t k = 0; k + 1 < n || (n == 1 && k == 0); ++k) {
                const double d = n == 1 ? (pa[0] - pb[0]).norm() : closestApproach(pa[k], pa[k + 1], pb[k], pb[k + 1]);
                if (d - need < worst - worstNeed || std::isinf(worst)) worst = d, worstNeed = need, wa = int(a), wb = int(b), wt = int(k);
                if (n == 1) break;
            }
        }
    if (!std::isfinite(worst)) {
        it.text = "one UAV: no separation to keep";
        return it;
    }
    it.passed = worst >= worstNeed;
    const std::string pair = "UAV " + std::to_string(wa + 1) + " and UAV " + std::to_string(wb + 1);
    const std::string when = " at step " + std::to_string(wt + 1);
    it.text = it.passed
                  ? "every pair of UAVs at least " + metres(worstNeed * mpu) + " apart (closest: " + pair + ", " + metres(worst * mpu) + when + ")"
                  : pair + " come within " + metres(worst * mpu) + when + ", closer than their separation " + metres(worstNeed * mpu);
    return it;
}

}  // namespace seeker
