// §6 and beyond (the paper's reference 8): attributes through one collapse's mapping, and the
// bound on how far texture coordinates drift from the original surface's.
//
// Sectors: the old triangles of the neighbourhood joined across every interior edge at a or b
// that is not a seam or a border. Without seams at a and b there is one sector; a seam through
// the collapsed edge splits the disc into its two sides. The collapse keeps the seam polyline
// (pinned end, the other sliding along it onto *exactly* the new seam edge, evaluate.cpp), so
// each side's old region and new region are the same planar point set: an old triangle of one
// side meets a new triangle of the other only on the seam line, where each side has its own
// attribute values. New triangle j inherits the sector of the old triangle whose slot it keeps.
//
// UV discrepancy δ(T) of a triangle T of the current mesh: for every point q of T,
// |uv_T(q) − uv_orig(o(q))| ≤ δ(T), o the composed mapping onto the original surface (taking, on a
// seam, the original's values on q's side). Across a collapse, inside one overlay cell both UV
// fields are affine, so over each cell's vertices
//     δ(new j) ≥ |uv_new_j(x) − uv_old_k(x)| + δ(old k)        for k, j of the same sector.
#pragma once

#include <cstdint>
#include <vector>

#include "mapping/neighborhood.h"
#include "mapping/overlay.h"
#include "mapping/seams.h"

namespace boundlod {

struct AttributeView {
  const Connectivity* conn = nullptr;
  const CornerAttributes* attributes = nullptr;
  const SeamState* seams = nullptr;
  const std::vector<double>* uv_delta = nullptr;  // per triangle id, when attributes carry UVs
};

// Sector id per old triangle (indices into nb.old_tris), 0 … count − 1.
int old_sectors(const AttributeView& v, const EdgeNeighborhood& nb, std::vector<int>& sector);

// The index into nb.old_tris of the old triangle whose slot new triangle j keeps.
int slot_of_new(const EdgeNeighborhood& nb, int j);

// g's corner values in each new triangle (layout.dim per triangle, in order). Free g (fixed < 0):
// the old surface's values where g's planar position p lies (the overlay's generated point).
// Pinned on local vertex `fixed`: that vertex's own corner values on the new triangle's side.
// Returns false if a side has no corner of the pinned vertex (not expected; the caller rejects).
bool new_corner_values(const AttributeView& v, const EdgeNeighborhood& nb, const std::vector<int>& sector, int fixed,
                       const Vec2* q, Vec2 p, const std::vector<CellPoint>& points, std::vector<double>& out);

// δ of each new triangle (see above), grown by a rounding slack relative to the UVs' size.
void propagate_uv_deltas(const AttributeView& v, const EdgeNeighborhood& nb, const std::vector<int>& sector,
                         const Vec2* q, Vec2 p, const std::vector<CellPoint>& points, const std::vector<double>& g_values,
                         std::vector<double>& new_delta);

// Largest singular value of the UV → 3D map over the triangles of `mesh` (its UV → surface
// Lipschitz constant inside a chart); +infinity if a triangle with area has a degenerate UV image.
double uv_to_surface_lipschitz(const Mesh& mesh);

}  // namespace boundlod
