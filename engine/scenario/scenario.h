#pragma once
// The whole problem of one mission, with MODEL.md's defaults in class. Each config struct
// lists its fields once, in fields(); the file reader, the writer, the validator's range
// checks and the editor's property panel all walk that list.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/vec.h"

namespace seeker {

// The admissible range of one numeric field; the reader reports "must be > 0" and the like.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loOpen = false;  // lo itself excluded
    static Range any() { return {}; }
    static Range positive(double hi = std::numeric_limits<double>::infinity()) { return {0.0, hi, true}; }
    static Range nonNegative(double hi = std::numeric_limits<double>::infinity()) { return {0.0, hi, false}; }
    static Range closed(double lo, double hi) { return {lo, hi, false}; }
    bool contains(double v) const { return (loOpen ? v > lo : v >= lo) && v <= hi; }
};

struct CircleObstacle {
    Vec2 center{0, 0};
    double radius = 1.0;
};
struct RectObstacle {
    Vec2 center{0, 0};
    Vec2 halfSize{1, 1};
    double angle = 0.0;  // radians, counter-clockwise
};
struct PolygonObstacle {
    std::vector<Vec2> points;  // simple, either winding; convex in version 1 files
};
using Obstacle = std::variant<CircleObstacle, RectObstacle, PolygonObstacle>;

// The admissible-size limits that keep a file from asking for absurd work.
struct ScenarioLimits {
    static constexpr double maxWorldSize = 10000.0;
    static constexpr size_t maxObstacles = 5000;
    static constexpr size_t maxPolygonPoints = 64;     // obstacles of version 1 files
    static constexpr size_t maxPolygonPointsV2 = 256;  // any polygon of a version 2 file
    static constexpr int maxTargets = 64;
    static constexpr int maxSteps = 100000;
    static constexpr int maxRays = 360;
    static constexpr size_t maxRouteGridCells = 4'000'000;
    static constexpr int maxUavs = 8;  // a team (SCALE.md, "Teams")
    // A geo-referenced map's ground extent (width or height x metres_per_unit): a transverse
    // Mercator about the map's origin places it within centimetres up to here, and far beyond
    // it PROJ gives no finite position at all.
    static constexpr double maxGeoExtentMetres = 500000.0;
    static constexpr double maxGeoLatitudeReach = 89.0;  // no corner of the map within 1 degree of a pole
};

struct WorldConfig {
    double width = 55.0;
    double height = 55.0;
    template <class V> void fields(V& v) {
        v.num("width", width, Range::positive(ScenarioLimits::maxWorldSize), "world extent along x");
        v.num("height", height, Range::positive(ScenarioLimits::maxWorldSize), "world extent along y");
    }
};

// A region of the plane: an axis-aligned rectangle or a simple polygon (convex or not).
// Draws from an area are made in its free space.
struct Area {
    enum class Kind { Rect, Polygon };
    Kind kind = Kind::Rect;
    Vec2 min{0, 0};
    Vec2 max{6, 6};
    std::vector<Vec2> points;  // Kind::Polygon
    static Area rect(const Vec2& lo, const Vec2& hi) {
        Area a;
        a.min = lo;
        a.max = hi;
        return a;
    }
    static Area polygon(std::vector<Vec2> pts) {
        Area a;
        a.kind = Kind::Polygon;
        a.points = std::move(pts);
        return a;
    }
    bool isRect() const { return kind == Kind::Rect; }
    bool contains(const Vec2& p) const;
    Aabb bounds() const;
    std::vector<Vec2> outline() const;  // counter-clockwise
    double area() const;                // ignoring obstacles
    Vec2 centroid() const;
    void translate(const Vec2& d);
    bool operator==(const Area& o) const { return kind == o.kind && (isRect() ? min == o.min && max == o.max : points == o.points); }
};

// S0 of version 1 files: where the targets start (axis-aligned box); loads as a rect prior.
struct StartZone {
    Vec2 min{0, 0};
    Vec2 max{6, 6};
    template <class V> void fields(V& v) {
        v.vec("min", min, "lower-left corner");
        v.vec("max", max, "upper-right corner");
    }
};

// The leader's end point: drawn from N(mean, sigma^2 I), or (isArea) uniform in the free
// space of an area. The file holds either {"mean", "sigma"} or an area object.
struct GoalArea {
    Vec2 mean{55, 55};
    double sigma = 0.8;
    bool isArea = false;
    Area area;
    template <class V> void fields(V& v) {
        v.vec("mean", mean, "centre of the leader's end-point distribution");
        v.num("sigma", sigma, Range::nonNegative(1000), "spread (standard deviation) of the end point");
    }
};

// Where the UAV must be when the episode ends (SCALE.md, "Endurance and return to launch").
enum class ReturnMode { None, Launch };

struct UavConfig {
    Vec2 start{27, 10};             // the start point, or (startArea) the area's reference point
    std::optional<Area> startArea;  // version 2: a free point of this area drawn per episode
    double bodyRadius = 0.3;
    double maxStep = 5.0;         // L
    double boundaryMargin = 1.0;  // ending a step this close to an edge is penalised
    // Version 2, optional (absent from files that do not set them, so their hashes stay):
    double endurance = std::numeric_limits<double>::infinity();  // the longest path flown, world units
    ReturnMode returnTo = ReturnMode::None;
    double returnRadius = std::numeric_limits<double>::infinity();  // infinity: 2 L
    template <class V> void fields(V& v) {
        v.place("start", start, startArea, "UAV start position p0, or an area to draw it from");
        v.num("body_radius", bodyRadius, Range::nonNegative(100), "radius swept by the UAV's body");
        v.num("max_step", maxStep, Range::positive(1000), "longest move per step (L)");
        v.num("boundary_margin", boundaryMargin, Range::nonNegative(1000), "distance to an edge that is penalised");
        if (v.since(2) && v.present(limited())) {
            v.numOrNone("endurance", endurance, Range::positive(1e7), "the longest path the UAV may fly, world units (null: no limit)");
            v.choice("return", returnTo, {{"none", ReturnMode::None}, {"launch", ReturnMode::Launch}},
                     "none: the UAV may end anywhere; launch: it must end near where it took off, or it is lost");
            v.numOrNone("return_radius", returnRadius, Range::positive(1000), "how near its take-off point it must end (null: 2 L)");
        }
    }
    // Endurance or a return set: the fields written to a file.
    bool limited() const { return std::isfinite(endurance) || returnTo != ReturnMode::None || std::isfinite(returnRadius); }
    bool mustReturn() const { return returnTo == ReturnMode::Launch; }
    double homeRadius() const { return std::isfinite(returnRadius) ? returnRadius : 2.0 * maxStep; }
};

// Two UAVs of a team closer than this count as a collision, a hit for both (SCALE.md, "Teams").
inline double teamSeparation(const UavConfig& a, const UavConfig& b) { return a.bodyRadius + b.bodyRadius + 0.5; }

struct FormationConfig {
    double radius = 1.5;           // followers' end points on a ring around the leader's
    double startSeparation = 1.0;  // targets start at least this far apart
    // Followers start evenly on a ring of this radius around the leader's start; infinity
    // (null in the file, what version 1 files load as) draws every target on its own in the prior.
    double startRadius = 1.5;
    template <class V> void fields(V& v) {
        v.num("radius", radius, Range::nonNegative(1000), "followers' end points lie on a ring of this radius");
        v.num("start_separation", startSeparation, Range::nonNegative(100), "least distance between target starts");
        if (v.since(2))
            v.numOrNone("start_radius", startRadius, Range::nonNegative(1000),
                        "followers start on a ring of this radius around the leader (null: each drawn on its own)");
    }
};

enum class MotionMode { Goal, Roam };

struct MotionConfig {
    double alpha = 0.2;     // leader's gain
    double beta = 0.2;      // followers' gain
    double maxSpeed = 1.0;  // arc length per step of every target; infinity = no cap (the paper's preset)
    MotionMode mode = MotionMode::Goal;
    template <class V> void fields(V& v) {
        v.num("alpha", alpha, Range{0.0, 1.0, true}, "leader's gain toward its end point");
        v.num("beta", beta, Range{0.0, 1.0, true}, "followers' gain toward the leader's progress");
        v.numOrNone("max_speed", maxSpeed, Range::positive(), "speed cap per step of every target (null: no cap)");
        if (v.since(2))
            v.choice("mode", mode, {{"goal", MotionMode::Goal}, {"roam", MotionMode::Roam}},
                     "goal: the leader stops at its end point; roam: it draws a new one from the goal area");
    }
};

struct RouteConfig {
    double clearance = 0.5;  // obstacles inflated by this for the targets' shortest paths
    double smoothing = 2.0;  // how far before a corner its Bezier curve may start
    double gridCell = 0.5;   // resolution of the route search
    template <class V> void fields(V& v) {
        v.num("clearance", clearance, Range::nonNegative(100), "margin kept from obstacles by target routes");
        v.num("smoothing", smoothing, Range::nonNegative(100), "corner rounding length of the Bezier smoothing");
        v.num("grid_cell", gridCell, Range{0.01, 100, false}, "cell size of the route search grid");
    }
};

struct TargetsConfig {
    int count = 3;
    Area prior;  // where the leader starts (version 1: start_zone)
    FormationConfig formation;
    MotionConfig motion;
    RouteConfig route;
    template <class V> void fields(V& v) {
        v.integer("count", count, 1, ScenarioLimits::maxTargets, "number of targets H (one leader, H-1 followers)");
        if (v.since(2)) v.area("prior", prior, "where the leader may start: drawn uniformly from its free space");
        v.group("formation", formation);
        v.group("motion", motion);
        v.group("route", route);
    }
};

enum class Occlusion { None, Block, Attenuate };
enum class Detection { Deterministic, Probabilistic };

struct SensingConfig {
    double k = 512.0;
    double d0 = 1.5;
    double foRadius = 10.0;  // r, the field of observation
    double dMin = 2.0;       // a target is visited at D >= dMin
    Occlusion occlusion = Occlusion::None;
    double attenuation = 0.5;  // factor per obstacle crossed, for Occlusion::Attenuate
    int rays = 16;
    Detection detection = Detection::Deterministic;
    double dRef = 2.0;  // probabilistic: p = 1 - exp(-D / d_ref)
    template <class V> void fields(V& v) {
        v.num("k", k, Range::positive(1e6), "confidence scale: D = k / max(d, d0)^4");
        // D(0) = k / d0^4 stays below 1e18 (k up to 1e6): rewards that sum D cannot overflow.
        v.num("d0", d0, Range::closed(1e-3, 1000), "distance below which D saturates");
        v.num("fo_radius", foRadius, Range::positive(10000), "field of observation radius r");
        v.num("d_min", dMin, Range::positive(), "confidence at which a target counts as visited");
        v.choice("occlusion", occlusion, {{"none", Occlusion::None}, {"block", Occlusion::Block}, {"attenuate", Occlusion::Attenuate}},
                 "how obstacles affect sensing");
        v.num("attenuation", attenuation, Range::closed(0.0, 1.0), "factor per obstacle crossed (attenuate)");
        v.integer("rays", rays, 1, ScenarioLimits::maxRays, "obstacle-distance rays in the observation");
        if (v.since(2)) {
            v.choice("detection", detection, {{"deterministic", Detection::Deterministic}, {"probabilistic", Detection::Probabilistic}},
                     "deterministic: every target in sight is seen; probabilistic: seen with p = 1 - exp(-D / d_ref)");
            v.num("d_ref", dRef, Range::positive(1e6), "probabilistic detection's scale: p = 1 - exp(-D / d_ref)");
        }
    }
    double dMax() const;  // D(0)
};

enum class RewardVariant { Paper, Shaped };

struct RewardConfig {
    RewardVariant variant = RewardVariant::Paper;
    double chi = 400.0;
    double boundaryFactor = 2.0;
    double progressWeight = 20.0;  // shaped: per unit closed toward the nearest seen target
    double visitBonus = 200.0;     // shaped: once per visit
    template <class V> void fields(V& v) {
        v.choice("variant", variant, {{"paper", RewardVariant::Paper}, {"shaped", RewardVariant::Shaped}},
                 "paper: eq. 11-12 only; shaped: adds progress and visit terms");
        // Bounded so that no step's reward, nor T = 100 000 steps of them, overflows (a penalty
        // of 1e308 made every reward -inf and the training "diverged at update 1").
        v.num("chi", chi, Range::nonNegative(1e6), "penalty for an obstacle hit (chi)");
        v.num("boundary_factor", boundaryFactor, Range::nonNegative(1e3), "boundary penalty as a multiple of chi");
        v.num("progress_weight", progressWeight, Range::nonNegative(1e6), "shaped: reward per unit of progress");
        v.num("visit_bonus", visitBonus, Range::nonNegative(1e6), "shaped: reward per target visited");
    }
};

struct EpisodeConfig {
    int maxSteps = 200;  // T
    template <class V> void fields(V& v) { v.integer("max_steps", maxSteps, 1, ScenarioLimits::maxSteps, "episode length T in steps"); }
};

// Where the map lies on Earth (version 2, optional): the map's point (0, 0) at a WGS 84
// latitude/longitude, its +x axis on a compass bearing, a scale, and the altitude flown. The
// projection is a transverse Mercator centred on the origin (engine/geo/geo_transform.h).
struct GeoReference {
    double latitude = 0.0;       // degrees north, of the map's (0, 0)
    double longitude = 0.0;      // degrees east
    double xAxisBearing = 90.0;  // degrees clockwise from true north of the map's +x axis (90: x east, y north)
    double metresPerUnit = 1.0;  // ground metres per map unit
    double altitude = 50.0;      // cruise altitude above the take-off point, metres
    template <class V> void fields(V& v) {
        v.num("latitude", latitude, Range::closed(-85.0, 85.0), "latitude of the map's (0, 0), degrees (WGS 84)");
        v.num("longitude", longitude, Range::closed(-180.0, 180.0), "longitude of the map's (0, 0), degrees (WGS 84)");
        v.num("x_axis_bearing", xAxisBearing, Range::closed(-360.0, 360.0), "compass bearing of the map's x axis, degrees (90: east)");
        v.num("metres_per_unit", metresPerUnit, Range::positive(10000.0), "ground metres per map unit");
        v.num("altitude", altitude, Range::closed(1.0, 10000.0), "cruise altitude above the take-off point, metres");
    }
    bool operator==(const GeoReference& o) const {
        return latitude == o.latitude && longitude == o.longitude && xAxisBearing == o.xAxisBearing && metresPerUnit == o.metresPerUnit &&
               altitude == o.altitude;
    }
};

// A team's radio (SCALE.md, "Teams"; version 2 files' "comms"): UAVs share sightings only
// with teammates within `range` (directly or through teammates in range, a relay), each group
// keeping its own belief, merged when they meet. Absent: every sighting is shared at once.
struct CommsConfig {
    double range = 50.0;

    template <class V> void fields(V& v) {
        v.num("range", range, Range::positive(2 * ScenarioLimits::maxWorldSize),
              "UAVs share what they sense only with teammates this close (map units), relayed through teammates in range");
    }
    bool operator==(const CommsConfig& o) const { return range == o.range; }
};

struct Scenario {
    std::string name;
    std::string description;
    WorldConfig world;
    std::vector<Obstacle> obstacles;
    GoalArea goal;
    UavConfig uav;
    TargetsConfig targets;
    SensingConfig sensing;
    RewardConfig reward;
    EpisodeConfig episode;
    std::optional<GeoReference> geo;  // version 2 only; absent: abstract units
    // A team (SCALE.md, "Teams"; version 2 files' "uavs"): UAVs 2..N, `uav` being the first. Empty
    // for a team of one (a file with "uav"), which flies exactly as before.
    std::vector<UavConfig> otherUavs;
    std::optional<CommsConfig> comms;  // version 2 only; absent: one team belief, sightings shared at once

    int teamSize() const { return 1 + int(otherUavs.size()); }
    const UavConfig& uavAt(int k) const { return k == 0 ? uav : otherUavs[size_t(k - 1)]; }
    UavConfig& uavAt(int k) { return k == 0 ? uav : otherUavs[size_t(k - 1)]; }
    // UAV k's view of the mission: this scenario with `uav` set to UAV k and no other UAV (what
    // a planner flying one UAV of a team reads).
    Scenario memberView(int k) const {
        Scenario m = *this;
        m.uav = uavAt(k);
        m.otherUavs.clear();
        return m;
    }

    // Everything but obstacles and texts, in file order (version 1's start_zone is its loader's).
    template <class V> void groups(V& v) {
        v.group("world", world);
        v.goal("goal", goal);
        v.group("uav", uav);
        v.group("targets", targets);
        v.group("sensing", sensing);
        v.group("reward", reward);
        v.group("episode", episode);
    }
};

// "rect [0, 25] x [0, 25]" or "polygon of 7 points around (12.5, 30.0)".
std::string describeArea(const Area& a);

// What a fields() visitor that has no use for version tags, areas or goal shapes inherits:
// every field exists, an area is skipped, a place is its point, a goal its Gaussian.
template <class Derived> struct FieldVisitorDefaults {
    bool since(int) const { return true; }
    // Optional fields are walked when present(is set) is true: always, except for the writer,
    // which leaves unset ones out of the file.
    bool present(bool) const { return true; }
    void area(const char*, Area&, const char*) {}
    void place(const char* key, Vec2& point, std::optional<Area>&, const char* help) { static_cast<Derived*>(this)->vec(key, point, help); }
    void goal(const char* key, GoalArea& g) { static_cast<Derived*>(this)->group(key, g); }
};

bool operator==(const Scenario& a, const Scenario& b);
inline bool operator!=(const Scenario& a, const Scenario& b) { return !(a == b); }

}  // namespace seeker
