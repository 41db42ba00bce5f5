#pragma once
// Simple polygons, convex or not: the checks a file's polygon must pass, point membership,
// and the split into convex pieces that Box2D and the exact shape code take (Box2D holds at
// most 8 vertices per polygon).
#include <string>
#include <vector>

#include "core/vec.h"

namespace seeker {

// A closed polygon with no repeated vertex, no edge touching a non-adjacent edge and no two
// adjacent edges folding back on each other. On failure `why` says what, and `where` the
// first vertex involved.
bool isSimplePolygon(const std::vector<Vec2>& pts, std::string* why = nullptr, size_t* where = nullptr);

// Convexity of a closed polygon; ccw is set to its winding. Collinear runs are rejected.
bool isConvexPolygon(const std::vector<Vec2>& pts, bool* ccw = nullptr);
double polygonSignedArea(const std::vector<Vec2>& pts);

// Even-odd membership (points on the boundary may go either way).
bool pointInPolygon(const Vec2& p, const std::vector<Vec2>& pts);

// Convex pieces (counter-clockwise, at most maxVertices each, collinear vertices dropped)
// whose union is the simple polygon pts: ear clipping, then merging neighbouring pieces
// across their shared diagonal while the union stays convex (Hertel-Mehlhorn).
std::vector<std::vector<Vec2>> convexPieces(const std::vector<Vec2>& pts, size_t maxVertices = 8);

}  // namespace seeker
