#pragma once
// The static world: obstacles as Box2D static fixtures. Box2D's broad-phase answers
// "what is near here", its ray casts serve the observation; contact times and distances
// come from the exact shapes in geometry/shape.h.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/vec.h"
#include "geometry/shape.h"
#include "scenario/scenario.h"

class b2World;

namespace seeker {

struct SweepResult {
    Vec2 end{0, 0};        // where the disk stops
    bool hit = false;      // an obstacle stopped it
    int obstacle = -1;     // which one
    bool clamped = false;  // the world's edge cut the move short
};

// "2.4.1": the Box2D this build links.
std::string box2dVersion();

class World {
public:
    World(double width, double height, const std::vector<Obstacle>& obstacles);
    explicit World(const Scenario& s) : World(s.world.width, s.world.height, s.obstacles) {}
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    double width() const { return width_; }
    double height() const { return height_; }
    // Convex pieces of the obstacles (a non-convex polygon is several), and whose each is.
    const std::vector<Shape>& shapes() const { return shapes_; }
    int owner(size_t piece) const { return owner_[piece]; }
    size_t obstacleCount() const { return obstacleCount_; }

    // Moves a disk of the given radius from `from` toward `to`: the move is cut where it
    // would leave the world, then stopped just before the first contact with an obstacle.
    SweepResult sweep(const Vec2& from, const Vec2& to, double radius) const;

    // Distance to the first obstacle along the ray (Box2D ray cast), capped at maxLen.
    double rayObstacles(const Vec2& origin, const Vec2& unitDir, double maxLen) const;
    // Same, including the world's edges.
    double rayWithWalls(const Vec2& origin, const Vec2& unitDir, double maxLen) const;

    // Number of distinct obstacles the segment a-b passes through (0 = clear line of sight).
    int obstaclesCrossed(const Vec2& a, const Vec2& b) const;
    bool segmentClear(const Vec2& a, const Vec2& b, double inflate) const;

    // Index of an obstacle within `clearance` of p, or -1.
    int obstacleNear(const Vec2& p, double clearance) const;
    bool isFree(const Vec2& p, double clearance) const { return obstacleNear(p, clearance) < 0; }
    bool inside(const Vec2& p) const { return p.x() >= 0 && p.y() >= 0 && p.x() <= width_ && p.y() <= height_; }

    // Uniform free point of the region (rejection sampling); nullopt after maxTries.
    std::optional<Vec2> sampleFree(Rng& rng, const Aabb& region, double clearance, int maxTries = 1000) const;

    // Piece indices whose fixtures' boxes overlap box (sorted, unique).
    void candidates(const Aabb& box, std::vector<int>& out) const;

private:
    double width_, height_;
    std::vector<Shape> shapes_;
    std::vector<int> owner_;
    size_t obstacleCount_ = 0;
    std::unique_ptr<b2World> b2_;
    mutable std::vector<int> scratch_;
};

// Area of the region's points that keep `clearance` from every obstacle, estimated on a lattice
// (spacing chosen so at most about 40 000 points are tested, never coarser than needed for 1 unit^2).
double freeArea(const World& world, const Area& area, double clearance);

// A uniform free point of the area (rejection sampling in its bounds), or, when rejection keeps
// failing, a random free point of a lattice over it; nullopt when there is none.
std::optional<Vec2> sampleFreeIn(const World& world, const Area& area, double clearance, Rng& rng);

}  // namespace seeker
