// The one entry point of the mapping module: can this edge be collapsed with a guaranteed
// one-to-one mapping, where does the new vertex go, and what is the resulting error bound?
//
//   find_projection → place_in_kernel → check_one_to_one → build_overlay → minimise_height
//   → propagate_boxes                                    (paper §4.1, 4.2, 4.3, 4.4, 5.2, 5.3)
#pragma once

#include <cstdint>
#include <vector>

#include "mapping/box.h"
#include "mapping/overlay.h"
#include "mapping/placement.h"
#include "mapping/scratch.h"
#include "mapping/seams.h"
#include "mapping/stored_box.h"
#include "mapping/texture.h"
#include "mesh/connectivity.h"

namespace boundlod::detail {

enum class Reject {
  None,
  LinkCondition,        // would change the topology (Dey et al.)
  Locked,               // an end is a locked vertex (a junction of non-manifold input)
  TooLarge,             // neighbourhood beyond kMaxNeighborhoodTriangles
  NoFoldFreeDirection,  // §4.1: no direction within 90° of every normal (with margin)
  FoldedProjection,     // a projected old triangle is not certainly positive
  NotOneToOne,          // §4.3: a fan of a or b covers the angle space more than once
  EmptyKernel,          // §4.2: no valid position for the generated vertex
  Uncertain,            // the overlay could not be built without numerical doubt
  SeamTopology,         // §6: an edge off the seams joining two seam/border vertices
};

const char* reject_name(Reject r);

enum class HeightRule {
  MinIncremental,  // the paper: minimise the incremental deviation (§5.2)
  MinBoxBound,     // minimise the resulting total-deviation bound directly
};

struct CollapseOptions {
  HeightRule height = HeightRule::MinBoxBound;
  bool try_all_candidates = false;                   // evaluate every valid 2D position, keep the smallest bound
  bool quadric_hint = true;                          // try the neighbourhood's quadric optimum as the first position
  std::vector<CellPoint>* record_overlay = nullptr;  // tests: receives the chosen overlay's points
  // Only `bound` is needed, as the queue's key: the rest of the result is skipped, and the bound
  // may fall short of the guaranteed one by rounding (OverlayInput::key_only). Never a bound to
  // report.
  bool cost_only = false;
  bool exhaustive_crossings = false;  // tests: the overlay tests every old/new edge pair
};

// What the simplifier's state looks like to the evaluator.
struct MeshView {
  const Connectivity* conn;
  const std::vector<Vec3>* positions;
  const std::vector<StoredBox>* boxes;           // per triangle id, rounded outward (mapping/stored_box.h)
  const std::vector<uint8_t>* locked = nullptr;  // per vertex: never collapsed (junctions)
  // §6: per-corner attributes and the seams they define (mapping/seams.h), or null. Seam edges
  // are constraint edges like borders; seam corners (`seams->pinned`) may be kept, never removed.
  const CornerAttributes* attributes = nullptr;
  const SeamState* seams = nullptr;
  // With UVs: per triangle id, the bound δ on |uv(q) − uv_orig(o(q))| (mapping/texture.h), and
  // the original's UV → surface Lipschitz constant.
  const std::vector<UvBox>* uv_boxes = nullptr;
  const std::vector<ChartStretch>* uv_stretch = nullptr;  // per triangle id: its chart's
};

struct CollapseEvaluation {
  Reject reason = Reject::None;
  bool ok() const { return reason == Reject::None; }
  uint32_t collapse_he = 0;  // the half-edge to collapse (its origin survives)
  Vec3 position;             // the generated vertex
  Vec3 direction;            // the projection direction d
  Vec3 origin;               // the frame is make_frame(origin, d)
  Vec2 planar;               // the generated vertex's planar position p
  int moved = -1;            // §5.4: 0 (a) or 1 (b) slid along the border, or −1
  Vec2 moved_to;             // its planar image
  // §6 (with attributes): g's corner values in each new triangle (layout.dim each); with UVs, each
  // new triangle's UV box and the texture bound max_j (box bound_j + reach of its UV box).
  std::vector<double> corner_values;
  std::vector<UvBox> new_uv_boxes;
  double texture_bound = 0;
  double incremental = 0;             // max deviation between the old and new neighbourhoods
  double bound = 0;                   // largest box bound among the new triangles
  std::vector<uint32_t> new_tri_ids;  // the triangles that survive, in the neighbourhood's order (not with cost_only)
  std::vector<Box> new_boxes;         // their boxes after the collapse
  // Which fast paths were taken (for the benchmark's mix).
  bool used_lp_direction = false;
  Candidate candidate = Candidate::Midpoint;
};

// `scratch` is the caller's (mapping/scratch.h): one per thread that evaluates. The result does not
// depend on what it held before.
CollapseEvaluation evaluate_collapse(const MeshView& mesh, uint32_t h, const CollapseOptions& options,
                                     EvalScratch& scratch);

}  // namespace boundlod::detail
