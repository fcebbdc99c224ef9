// boundlod — a certified interval for the Hausdorff distance between two triangle soups.
//
//   CertifiedDistance d = certify_hausdorff(lod, input);          // H ∈ [d.lower, d.upper]
//   bool ok = certify_within(lod, input, 0.01);                   // proven H ≤ 0.01?
//
// Branch and bound (Tang et al. 2009; Sacht & Jacobson 2024), code apart from the simplifier and
// from the `measure` referee (docs/certify.md):
//   lower: exact point–triangle distances from vertices and subdivision points of one side to
//          the other (a BVH nearest-point query), less a proven rounding allowance;
//   upper: the distance to one fixed triangle is convex, so over a triangle t it is largest at a
//          vertex of t: max_i d(v_i, c) for the best candidate c among the nearest few, every
//          distance rounded up (a proven floating-point error bound, then next_up);
//   loop:  the triangle with the largest upper bound is split in four until max upper − lower is
//          within the tolerance.
// Inputs are soups: any topology, borders, several parts (merge_parts), degenerate triangles.
// Only the triangles' corners are read; vertices no triangle uses are not part of the surface.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <span>

#include "boundlod/mesh.h"

namespace boundlod {

struct CertifyOptions {
  double tolerance = 0;              // absolute (model units); 0: use relative_tolerance
  double relative_tolerance = 0.01;  // of the certified value (its lower end)
  // Work limit in triangle splits per direction; when reached the interval is returned as it is
  // (still certified, maybe wider than the tolerance: `converged` says so).
  uint64_t max_splits = 20'000'000;
  // Optional, per triangle of a (the first mesh): an upper bound already proven for the distance
  // from its points to b, which the a → b bound starts from (an LOD of our own progressive mesh:
  // simplify.h triangle_bounds, plus its float32 rounding). Triangles whose seed is below the
  // running lower bound then need no work at all.
  std::span<const double> a_bounds = {};
  // Decide and measure: stop as soon as H > give_up_above is proven (`exceeded`, the interval as
  // it then stands); when the tolerance's interval still holds give_up_above, refine on until H ≤
  // it is proven too. So the result is upper ≤ give_up_above, or exceeded, or not converged.
  double give_up_above = std::numeric_limits<double>::infinity();
};

struct CertifiedDistance {
  double lower = 0, upper = 0;  // of H = max(h(a → b), h(b → a))
  // Each direction's own interval. certify_hausdorff tightens the smaller direction only as far
  // as H needs: its upper is then within the tolerance of H's lower, not of its own.
  double a_to_b_lower = 0, a_to_b_upper = 0;
  double b_to_a_lower = 0, b_to_a_upper = 0;
  bool converged = true;  // upper − lower ≤ the tolerance
  bool exceeded = false;  // lower > options.give_up_above: stopped there
  uint64_t splits = 0;    // triangles split (work done)
  uint64_t queries = 0;   // nearest-point queries
  uint64_t covers = 0;    // triangles bounded at once over many of the other side's (cover bound)
};

// The symmetric Hausdorff distance between the surfaces of a and b. A side without triangles is
// at distance +infinity from a side with some (0 when both are empty).
CertifiedDistance certify_hausdorff(const Mesh& a, const Mesh& b, const CertifyOptions& options = {});

// One direction, h(from → to) = max over points of `from` of the distance to `to`, in the a_to_b
// fields (and in lower / upper); the b_to_a fields are 0.
CertifiedDistance certify_one_sided(const Mesh& from, const Mesh& to, const CertifyOptions& options = {});

// Decision form: true only when H(a, b) ≤ limit is proven. Stops as soon as either answer is
// settled (a point farther than `limit`, or every upper bound ≤ limit); false also when the work
// limit is reached undecided.
bool certify_within(const Mesh& a, const Mesh& b, double limit, const CertifyOptions& options = {});

// b prepared once for many certify_within / certify_hausdorff calls against it (its search tree is built here, not
// per call): an --error search or an LOD chain certifies many levels against one input. b must
// outlive it.
class CertifyTarget {
 public:
  explicit CertifyTarget(const Mesh& b);
  ~CertifyTarget();
  CertifyTarget(const CertifyTarget&) = delete;
  CertifyTarget& operator=(const CertifyTarget&) = delete;
  const Mesh& mesh() const;  // b
  struct Data;

 private:
  friend CertifiedDistance certify_hausdorff(const Mesh& a, const CertifyTarget& b, const CertifyOptions& options);
  std::unique_ptr<Data> data_;
};

// The same answers as with b's mesh, up to rounding allowances. A target also remembers the
// points that made earlier runs give up (give_up_above, certify_within's limit) and tries them
// first: the next level of a search is often farther than its limit at the same place.
bool certify_within(const Mesh& a, const CertifyTarget& b, double limit, const CertifyOptions& options = {});
CertifiedDistance certify_hausdorff(const Mesh& a, const CertifyTarget& b, const CertifyOptions& options = {});

}  // namespace boundlod
