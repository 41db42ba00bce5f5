#pragma once
// An obstacle of a scenario as geometry: its outline, its exact convex shapes, its bounds.
#include <vector>

#include "core/vec.h"
#include "geometry/shape.h"
#include "scenario/scenario.h"

namespace seeker {

// A rect or polygon's outline in counter-clockwise order; empty for circles.
std::vector<Vec2> obstacleOutline(const Obstacle& o);
const char* obstacleTypeName(const Obstacle& o);

// The convex shape of a circle, a rect or a convex polygon (for a non-convex polygon: its
// convex hull's outline as given, which is wrong; use makeShapes).
Shape makeShape(const Obstacle& o);
// An obstacle as convex pieces whose union it is (one piece unless it is a non-convex polygon);
// polygons with more than 8 vertices stay one exact piece when convex.
std::vector<Shape> makeShapes(const Obstacle& o);
Aabb obstacleBounds(const Obstacle& o);

}  // namespace seeker
