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

// The desktop's flight on the map: a plan edited after the simulation, exported as edited.
TEST(Preflight, EditsKeepTheTakeOffAndOneWaypointAndCountThemselves) {
    FlownEpisode e = flight({{20, 20}, {20, 40}, {40, 40}});
    e.hitSteps = {2};
    e.lost = true;
    EXPECT_FALSE(moveWaypoint(e, 0, {1, 1}));  // the take-off is where the UAV starts
    EXPECT_FALSE(moveWaypoint(e, 3, {1, 1}));
    EXPECT_FALSE(moveWaypoint(e, 1, {std::nan(""), 1}));
    EXPECT_EQ(e.edits, 0);
    ASSERT_TRUE(moveWaypoint(e, 1, {30, 20}));
    EXPECT_TRUE(e.hitSteps.empty());  // the simulated hits were on legs that are gone
    EXPECT_NEAR(e.flown, 10 + std::hypot(10.0, 20.0), 1e-9);
    ASSERT_TRUE(setWaypointLeg(e, 2, 80, 5));
    ASSERT_TRUE(insertWaypoint(e, 2, {35, 30}));  // splits the leg into waypoint 2: its altitude and speed
    ASSERT_EQ(e.path.size(), 4u);
    EXPECT_EQ(waypointAltitude(e, 2, 50), 80);
    EXPECT_EQ(legSpeed(e, 2, 15), 5);
    EXPECT_EQ(waypointAltitude(e, 1, 50), 50);  // not set: the plan's own
    EXPECT_TRUE(deleteWaypoint(e, 1));
    EXPECT_TRUE(deleteWaypoint(e, 1));
    EXPECT_FALSE(deleteWaypoint(e, 1));  // one waypoint after the take-off remains
    EXPECT_EQ(e.path.size(), 2u);
    EXPECT_EQ(e.altitude.size(), 2u);
    EXPECT_EQ(e.edits, 5);
}

TEST(Preflight, AnEditedPlanIsCheckedAndWrittenAsEdited) {
    Checked c;
    FlownEpisode e = flight({{20, 20}, {20, 40}, {40, 40}});
    FlightOptions o;
    o.cruiseSpeed = 10;
    ASSERT_TRUE(setWaypointLeg(e, 2, 60, 5));  // 200 m at 5 m/s: 40 s instead of 20
    Preflight p = c.run(e, o);
    EXPECT_TRUE(p.passed()) << p.summary();
    EXPECT_EQ(item(p, PreflightCheck::FlightTime).text, "flight time 1 min 28 s at 5 to 10 m/s");
    EXPECT_NE(item(p, PreflightCheck::Altitude).text.find("50 to 60 m above take-off"), std::string::npos) << item(p, PreflightCheck::Altitude).text;
    // The plan: the speed change before waypoint 2, each waypoint at its altitude, numbered in order.
    const auto plan = nlohmann::json::parse(exportFlight(c.s, *c.t, e, FlightFormat::Plan, o));
    const auto& items = plan["mission"]["items"];
    ASSERT_EQ(items.size(), 5u);  // take-off, waypoint 1, speed, waypoint 2, return
    EXPECT_EQ(items[2]["command"], MavCommand::ChangeSpeed);
    EXPECT_EQ(items[2]["params"][1], 5.0);
    EXPECT_EQ(items[3]["Altitude"], 60.0);
    EXPECT_EQ(items[1]["Altitude"], 50.0);
    for (size_t i = 0; i < items.size(); ++i) EXPECT_EQ(items[i]["doJumpId"], int(i) + 1);
    const std::string wpl = exportFlight(c.s, *c.t, e, FlightFormat::Wpl, o);
    EXPECT_NE(wpl.find("\t178\t1\t5\t"), std::string::npos) << wpl;
    // A waypoint moved onto the obstacle and one too high: named.
    ASSERT_TRUE(moveWaypoint(e, 1, {50, 50}));
    ASSERT_TRUE(setWaypointLeg(e, 2, 150, 5));
    p = c.run(e, o);
    EXPECT_FALSE(item(p, PreflightCheck::Obstacles).passed);
    EXPECT_NE(item(p, PreflightCheck::Obstacles).text.find("waypoint 1 of 2"), std::string::npos) << item(p, PreflightCheck::Obstacles).text;
    EXPECT_FALSE(item(p, PreflightCheck::Altitude).passed);
    EXPECT_NE(item(p, PreflightCheck::Altitude).text.find("150 m above take-off at waypoint 2 of 2"), std::string::npos)
        << item(p, PreflightCheck::Altitude).text;
    const std::string kml = exportFlight(c.s, *c.t, e, FlightFormat::Kml, o);
    EXPECT_NE(kml.find("Edited by the operator after the simulation (3 edits)"), std::string::npos);
    EXPECT_NE(kml.find(",150.000 "), std::string::npos);  // the path's altitude per point
}
