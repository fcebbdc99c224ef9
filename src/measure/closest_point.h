// Exact closest point on a triangle or segment (internal to measure/).
#pragma once

#include "boundlod/mesh.h"

namespace boundlod::measure {

// The point of segment [a, b] nearest to p (a when a == b).
Vec3 closest_point_on_segment(Vec3 p, Vec3 a, Vec3 b);

// The point of triangle (a, b, c) nearest to p: Ericson, "Real-Time Collision Detection" §5.1.5 —
// find the Voronoi region of p (3 vertex regions, 3 edge regions, the face) from the signs of a
// few dot products, taken from the corner with the largest angle (where they are best
// conditioned). Triangles with zero area (collinear or repeated corners) have no face region;
// they are handled as the union of their three edges, and so are those within √ε of it. Caps
// (the largest angle's sine below 0.1) take the plane's foot if it is inside, else the edges.
Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

inline double distance_squared(Vec3 a, Vec3 b) { return dot(a - b, a - b); }

}  // namespace boundlod::measure
