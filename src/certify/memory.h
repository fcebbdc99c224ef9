// What earlier certifications against one CertifyTarget lend the next (internal to certify/;
// docs/certify.md, "Reuse across levels"). The levels an --error search probes, or a chain
// certifies, share most of their triangles and fail at the same places, and b never changes:
//   give-up points: a point of b, or of a triangle of an earlier a, farther than a limit from the
//          other side; tried first when the next run has a limit (a point of a only while the
//          next a has a triangle with the same corners);
//   proven bounds: per triangle of an earlier a (by its corners), the U proven for its points
//          against b. A triangle with the same corners is the same point set at the same distance
//          from b, so the bound seeds the next a → b direction.
//   b's proven bounds: per triangle of b, the U proven for its points against an earlier a and
//          the triangles of that a its proofs used (by corners). A bound against a subset S of a
//          is one against any a' ⊇ S (d(x, a') ≤ d(x, S)), so it seeds the next b → a direction
//          while the next a still has every triangle of S.
// Rejected (measured on the bunny's 0.1 % search): lending b → a its corners' nearest triangles
// of the last a where the next a still has all three, to skip those queries: 41 k → 10 k queries
// per probe but twice the splits (a collapse between two levels makes new, nearer triangles the
// stale ones miss), and more time.
#pragma once

#include <array>
#include <cstdint>
#include <mutex>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "boundlod/mesh.h"
#include "certify/branch_bound.h"
#include "certify/triangle_tree.h"

namespace boundlod::certify {

// A run's results worth keeping.
struct RunRecord {
  // The point whose lower bound exceeded give_up_above, and whether it lies on b.
  std::optional<Direction::Witness> gave_up;
  bool gave_up_on_b = false;
  std::vector<double> a_uppers;               // per triangle of a: its proven U (empty: none)
  std::vector<double> b_uppers;               // per triangle of b: its proven U against a (empty: none)
  std::vector<Direction::Support> b_support;  // the b → a direction's (tree slots of a)
};

class TargetMemory {
 public:
  explicit TargetMemory(const Mesh& b) : b_(b) {}
  // The largest lower bound of H proven by the give-up points still on their side (0: none).
  double witnessed_lower(const TriangleTree& tree_a, const TriangleTree& tree_b);
  // Per triangle of a: the smallest of its given seed (`given`: empty or one per triangle) and
  // the bound proven for the same corners before (+∞: neither).
  std::vector<double> seeds(const Mesh& a, std::span<const double> given);
  // Per triangle of b: the bound proven against an earlier a whose support a still has all of
  // (+∞: none); empty when nothing is known.
  struct BSeeds {
    std::vector<double> seeds;
    uint64_t generation = 0;  // of the bounds they came from
  };
  BSeeds b_seeds(const Mesh& a);
  // `tree_a`: a's tree, whose slots run.b_support names; `b_seeds`: what b_seeds gave this run.
  void remember(const Mesh& a, const TriangleTree& tree_a, const RunRecord& run, const BSeeds& b_seeds);

  using Key = std::array<double, 9>;  // a triangle's corners in lexicographic order
  struct KeyHash {
    size_t operator()(const Key& k) const;
  };

 private:
  struct GaveUp {
    bool on_b = false;
    Corners triangle;  // on a: the triangle it lies on (within slack)
    Vec3 point;
    double slack = 0;
  };
  const Mesh& b_;
  std::mutex mutex_;
  std::vector<GaveUp> gave_up_;  // newest first
  std::unordered_map<Key, double, KeyHash> proven_;
  // b's bounds: ids of the triangles of earlier a's that supports name, and per triangle of b its
  // U with its support's ids [begin, end) in b_support_.
  struct BProven {
    double upper = HUGE_VAL;
    uint32_t begin = 0, end = 0;
  };
  std::unordered_map<Key, uint32_t, KeyHash> a_ids_;
  std::vector<BProven> b_proven_;
  std::vector<uint32_t> b_support_;
  uint64_t b_generation_ = 0;  // bumped when b_proven_ is replaced
  void remember_b(const TriangleTree& tree_a, const RunRecord& run, const BSeeds& b_seeds);
};

}  // namespace boundlod::certify
