// The cover bound: one proof for a whole piece P of `from` against the many triangles of `to`
// under it (internal to certify/; docs/certify.md, "The cover bound").
//
// The per-candidate bound of branch_bound.h needs one triangle of `to` near all of P, so a piece
// spanning many small triangles of `to` must be split until each child sits over one of them.
// Here instead: project along P's normal n. If a set S of triangles of `to` covers P's shadow,
// every x of P lies over some c in S, and d(x, to) ≤ |x − y|, y the point of c on x's line along
// n. On the convex region of P over c that gap is affine, so it is largest at the region's
// corners: P's corners over c (their gap to c's plane), c's corners over P (their gap to P's
// plane), and edge crossings, bounded by either side's two ends. So
//   U(P) ≤ max over c in S meeting P's shadow of  max(corners of P over c: gap to c's plane,
//            corners of c over P: gap to P's plane, min(all of P's corner gaps, all of c's)).
// Covering is proven by parity, not assumed: S is a mod-2 chain; the number of its triangles
// over a point of the plane (mod 2) can change only across the shadow of an edge of S that
// bounds an odd number of its triangles. When no such edge's shadow meets P's and the count at
// one inner point of P is odd, every point of P's shadow is covered (degenerate shadows add 0
// mod 2 everywhere). Every sign is certain (orient_along) or the bound is not given.
#pragma once

#include <cstdint>
#include <vector>

#include "certify/triangle_tree.h"

namespace boundlod::certify {

struct CoverScratch {
  // After a bound is given: kept is S, meeting the part of S that may meet P's shadow (the rest
  // is proven apart from it), so meeting alone covers the shadow and the bound holds against it.
  std::vector<uint32_t> candidates, kept, meeting;
  struct Edge {
    uint64_t key = 0;   // its welded ids, smaller first
    uint32_t slot = 0;  // 3 × triangle + the corner it starts at
  };
  std::vector<Edge> edges;
};

// An upper bound of max over the points x of the triangle `piece` of d(x, to) when one ≤ tau can
// be proven this way, +∞ otherwise. tau bounds the work and the triangles considered.
double cover_upper(const Corners& piece, const TriangleTree& to, double tau, CoverScratch& scratch);

}  // namespace boundlod::certify
