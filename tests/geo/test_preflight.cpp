// Pre-flight checks of an exported flight (engine/geo/preflight.h): figures in metres and
// seconds, and every failure naming its waypoint and obstacle.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "geo/flight_export.h"
#include "geo/preflight.h"

using namespace seeker;

namespace {

// A 100 x 100 map at 10 m per unit near Berlin, one circular obstacle (radius 5) at (50, 50).
Scenario field() {
    Scenario s;
    s.name = "preflight";
    s.world.width = 100;
    s.world.height = 100;
    s.obstacles = {CircleObstacle{{50, 50}, 5}};
    GeoReference g;
    g.latitude = 52.47;
    g.longitude = 13.40;
    g.metresPerUnit = 10;
    g.altitude = 50;
    s.geo = g;
    return s;
}

FlownEpisode flight(std::vector<Vec2> path) {
    FlownEpisode e;
    e.planner = "test";
    e.path = std::move(path);
    return e;
}

const PreflightItem& item(const Preflight& p, PreflightCheck c) {
    for (const auto& i : p.items)
        if (i.check == c) return i;
    ADD_FAILURE() << "no " << kPreflightCheckNames[int(c)] << " item";
    return p.items.front();
}

struct Checked {
    Scenario s = field();
    Status err;
    std::unique_ptr<GeoTransform> t = GeoTransform::make(*s.geo, err);
    Preflight run(const FlownEpisode& e, FlightOptions o = {}) { return preflightChecks(s, *t, e, o); }
};

}  // namespace

TEST(Preflight, AClearFlightPassesWithItsFiguresInMetresAndSeconds) {
    Checked c;
    ASSERT_TRUE(c.t) << c.err;
    FlightOptions o;
    o.cruiseSpeed = 10;
    // 40 units of legs (400 m), then 28.3 units (283 m) straight back to launch.
    const Preflight p = c.run(flight({{20, 20}, {20, 40}, {40, 40}}), o);
    EXPECT_TRUE(p.passed()) << p.summary();
    ASSERT_EQ(p.items.size(), size_t(PreflightCheck::Count) - 1);  // all but separation, a team's
    EXPECT_EQ(item(p, PreflightCheck::Distance).text, "distance 683 m (400 m of waypoints, 283 m back to launch)");
    EXPECT_EQ(item(p, PreflightCheck::FlightTime).text, "flight time 1 min 08 s at 10 m/s");
    EXPECT_NE(item(p, PreflightCheck::Endurance).text.find("not set"), std::string::npos);
    EXPECT_NE(item(p, PreflightCheck::Altitude).text.find("50 m above take-off"), std::string::npos);
}

TEST(Preflight, ALegThroughAnObstacleNamesTheWaypointAndTheObstacle) {
    Checked c;
    const Preflight p = c.run(flight({{40, 50}, {40, 60}, {60, 50}}));
    EXPECT_FALSE(p.passed());
    EXPECT_EQ(p.failures(), 2) << p.summary();  // the leg, and the straight return across the circle
    const auto& o = item(p, PreflightCheck::Obstacles);
    EXPECT_FALSE(o.passed);
    EXPECT_NE(o.text.find("the leg to waypoint 2 of 2 ("), std::string::npos) << o.text;
    EXPECT_NE(o.text.find("obstacles[0]"), std::string::npos) << o.text;
    EXPECT_NE(o.text.find(" N, "), std::string::npos) << o.text;  // where it is, in latitude and longitude
}

TEST(Preflight, AReturnToLaunchAcrossAnObstacleIsNamed) {
    Checked c;
    const Preflight p = c.run(flight({{40, 50}, {40, 60}, {60, 60}, {60, 50}}));
    EXPECT_TRUE(item(p, PreflightCheck::Obstacles).passed) << p.summary();
    const auto& r = item(p, PreflightCheck::Return);
    EXPECT_FALSE(r.passed);
    EXPECT_NE(r.text.find("from waypoint 3 of 3"), std::string::npos) << r.text;
    EXPECT_NE(r.text.find("across obstacles[0]"), std::string::npos) << r.text;
}

TEST(Preflight, ContactInSimulationFails) {
    Checked c;
    FlownEpisode e = flight({{20, 20}, {20, 30}, {20, 40}, {20, 50}, {30, 50}});
    e.hitSteps = {3};
    const Preflight p = c.run(e);  // kept: item() returns a reference into it
    const auto& o = item(p, PreflightCheck::Obstacles);
    EXPECT_FALSE(o.passed);
    EXPECT_NE(o.text.find("met an obstacle 1 time (at waypoint 3)"), std::string::npos) << o.text;
}

TEST(Preflight, EnduranceCountsTheReturnToLaunch) {
    Checked c;
    const FlownEpisode e = flight({{20, 20}, {20, 40}, {40, 40}});  // 683 m with the return
    c.s.uav.endurance = 50;                                         // 500 m
    auto p = c.run(e);
    EXPECT_FALSE(item(p, PreflightCheck::Endurance).passed);
    EXPECT_NE(item(p, PreflightCheck::Endurance).text.find("needs 683 m with the return to launch, 183 m more than the endurance of 500 m"),
              std::string::npos)
        << item(p, PreflightCheck::Endurance).text;
    c.s.uav.endurance = 100;  // 1 km
    p = c.run(e);
    EXPECT_TRUE(p.passed()) << p.summary();
    EXPECT_EQ(item(p, PreflightCheck::Endurance).text, "endurance 1.00 km, margin 317 m (32 %)");
    c.s.uav.returnTo = ReturnMode::Launch;
    FlownEpisode lost = e;
    lost.lost = true;
    EXPECT_NE(item(c.run(lost), PreflightCheck::Endurance).text.find("did not get back within"), std::string::npos);
}

TEST(Preflight, AWaypointOffTheMapAndTooHighAnAltitudeFail) {
    Checked c;
    const Preflight off = c.run(flight({{20, 20}, {-5, 20}, {20, 30}}));
    EXPECT_FALSE(item(off, PreflightCheck::Fence).passed);
    EXPECT_NE(item(off, PreflightCheck::Fence).text.find("waypoint 1 of 2"), std::string::npos) << item(off, PreflightCheck::Fence).text;
    // On the world's edge is inside (the fence is widened by the body radius, at least 2 m).
    EXPECT_TRUE(item(c.run(flight({{20, 20}, {0, 20}, {0, 0}, {100, 100}})), PreflightCheck::Fence).passed);
    c.s.geo->altitude = 150;
    const Preflight high = c.run(flight({{20, 20}, {20, 30}}));
    const auto& a = item(high, PreflightCheck::Altitude);
    EXPECT_FALSE(a.passed);
    EXPECT_NE(a.text.find("above the 120 m allowed"), std::string::npos) << a.text;
}

// Every exported file's description carries the checks; the plan its cruise speed.
TEST(Preflight, TheExportedFilesSayWhatTheChecksFound) {
    Checked c;
    FlightOptions o;
    o.cruiseSpeed = 8;
    const FlownEpisode bad = flight({{40, 50}, {40, 60}, {60, 50}});
    const auto plan = nlohmann::json::parse(exportFlight(c.s, *c.t, bad, FlightFormat::Plan, o));
    EXPECT_EQ(plan["mission"]["cruiseSpeed"], 8.0);
    const std::string d = plan["description"];
    EXPECT_NE(d.find("Pre-flight checks FAILED (2): "), std::string::npos) << d;
    EXPECT_NE(d.find("at 8 m/s"), std::string::npos) << d;
    const std::string good = nlohmann::json::parse(exportFlight(c.s, *c.t, flight({{20, 20}, {20, 40}}), FlightFormat::GeoJson))["description"];
    EXPECT_NE(good.find("Pre-flight checks passed: distance 400 m"), std::string::npos) << good;
    EXPECT_NE(exportFlight(c.s, *c.t, bad, FlightFormat::Kml).find("Pre-flight checks FAILED"), std::string::npos);
}

TEST(Preflight, ATeamsPlansKeepTheirSeparationOrSayWhereTheyDoNot) {
    Checked c;
    ASSERT_TRUE(c.t) << c.err;
    Scenario team = c.s;
    team.otherUavs = {team.uav};  // separation 0.3 + 0.3 + 0.5 = 1.1 units, 11 m
    const PreflightItem apart = teamSeparationCheck(team, {flight({{10, 10}, {10, 20}}), flight({{20, 10}, {20, 20}})});
    EXPECT_TRUE(apart.passed) << apart.text;
    EXPECT_EQ(apart.check, PreflightCheck::Separation);
    EXPECT_NE(apart.text.find("100 m"), std::string::npos) << apart.text;
    // Crossing legs flown at once: they meet half way through the first step.
    const PreflightItem met = teamSeparationCheck(team, {flight({{10, 10}, {20, 10}}), flight({{20, 10}, {10, 10}})});
    EXPECT_FALSE(met.passed);
    EXPECT_NE(met.text.find("UAV 1 and UAV 2 come within 0 m at step 1"), std::string::npos) << met.text;
}
