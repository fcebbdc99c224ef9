// The hinge bound: a piece P over two triangles of `to` that share an edge (internal to
// certify/; docs/certify.md, "The hinge bound").
//
// The convexity bound (branch_bound.h) needs one triangle near all of P; a piece that straddles
// an edge of `to` has its corners nearest to the two triangles on either side, and is split or
// covered. Here instead P is cut by the plane through the shared edge that halves the angle of
// the two normals: each part is near its own triangle, and d(·, T) is convex, so over a part it
// is at most its largest at the part's vertices. The cut's points are computed: they are within
// `cut_slack` of exact points on P's edges, the parts with the exact points tile P, and every
// point of P is within cut_slack of a convex combination of the computed vertices, so
//   U(P) ≤ max(max over part 1's vertices of d(v, T1), max over part 2's of d(v, T2)) + cut_slack.
// Where the cut falls needs no proof (any cut tiles P); only the distances and the slack do.
#pragma once

#include <cstdint>

#include "certify/triangle_tree.h"

namespace boundlod::certify {

// +∞ when t1 and t2 share no edge, or the bound is not given (a fold, a degenerate edge). The
// piece's coordinates and the cut's are within the magnitude `to`'s allowance was made for.
// cut_slack ≥ 8 εM (M the largest coordinate): the computed cut points' distance to exact ones.
double hinge_upper(const Corners& piece, const TriangleTree& to, uint32_t t1, uint32_t t2, double cut_slack);

}  // namespace boundlod::certify
