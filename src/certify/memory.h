// What earlier certifications against one CertifyTarget lend the next (internal to certify/;
// docs/certify.md, "Reuse across levels"). The levels an --error search probes, or a chain
// certifies, share most of their triangles and fail at the same places, and b never changes:
//   give-up points: a point of b, or of a triangle of an earlier a, farther than a limit from the
//          other side; tried first when the next run has a limit (a point of a only while the
//          next a has a triangle with the same corners);
//   proven bounds: per triangle of an earlier a (by its corners), the U proven for its points
//          against b. A triangle with the same corners is the same point set at the same distance
//          from b, so the bound seeds the next a → b direction.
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
  std::vector<double> a_uppers;  // per triangle of a: its proven U (empty: none)
};

class TargetMemory {
 public:
  explicit TargetMemory(const Mesh& b) : b_(b) {}
  // The largest lower bound of H proven by the give-up points still on their side (0: none).
  double witnessed_lower(const TriangleTree& tree_a, const TriangleTree& tree_b);
  // Per triangle of a: the smallest of its given seed (`given`: empty or one per triangle) and
  // the bound proven for the same corners before (+∞: neither).
  std::vector<double> seeds(const Mesh& a, std::span<const double> given);
  void remember(const Mesh& a, const RunRecord& run);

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
};

}  // namespace boundlod::certify
