// One direction of the branch and bound, h(from → to) (internal to certify/).
//
// Each triangle of `from` carries an upper bound U of the distance from its points to `to`:
// min over a few candidate triangles c of `to` (the nearest triangles of its corners, then its
// parent's) of max over its corners v of d(v, c), rounded up. That holds because d(·, c) is
// convex, so its maximum over a triangle is at a corner. The lower bound L is the largest
// distance found from a point of `from` (corners, then the midpoints of split triangles). The
// driver (certify.cpp) splits the triangle with the largest U in four until U − L is within the
// tolerance.
//
// Split triangles have rounded midpoints: the four children cover their parent only up to gaps
// of δ (the midpoints' rounding), so each child's U and each midpoint's distance carry the slack
// accumulated down the tree (a point of the parent is within δ of a point of a child, and the
// other way round).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "boundlod/mesh.h"
#include "certify/cover.h"
#include "certify/triangle_tree.h"

namespace boundlod::certify {

inline constexpr int kMaxCandidates = 6;
// Below this depth a triangle is 2^-40 of its original size: far under any useful tolerance; a
// triangle that deep is kept with its bound and never split again.
inline constexpr int kMaxDepth = 40;

class Direction {
 public:
  // The point whose distance gave L: within `slack` of triangle `triangle` of `from`, at least
  // L + slack from `to` (set once L > 0).
  struct Witness {
    Vec3 point;
    double slack = 0;
    uint32_t triangle = 0;
  };
  struct Start {
    // Empty, or per triangle of `from` an upper bound already proven for its points' distance to
    // `to` (the mapping's box bounds for an LOD against its input).
    std::span<const double> seeds = {};
    // Once L exceeds it the construction stops: only lower() is then meaningful (h > give_up).
    double give_up = HUGE_VAL;
    // A proven lower bound of what the driver stops at (the other direction's L): a piece whose U
    // is at most it can never decide the result, so it is settled at once, and a corner all of
    // whose triangles are seeded at most it is not queried (its distance is below it too).
    double settle = 0;
    // Keep, per triangle of `from`, the triangles of `to` its pieces' bounds were proven with
    // (support()): a bound against a subset of `to` holds for any mesh that still has them all.
    bool record_support = false;
    // A seeded triangle above settle starts with its seed as U and is bounded (its corners
    // queried) only when taken: for seeds as tight as the bound would be (a target's memory),
    // most never are.
    bool lazy_seeds = false;
  };
  Direction(const Mesh& from, const TriangleTree& to, double midpoint_slack, const Start& start);

  double lower() const { return lower_; }
  // The largest U still in the queue (−∞ when empty).
  double top() const { return heap_.empty() ? -HUGE_VAL : heap_.front().upper; }
  // The proven upper bound of h(from → to) as things stand.
  double upper() const;
  // Works on the triangle with the largest U: first the cheap step, its centroid's nearest
  // triangle as one more candidate (and one more point for L); when U stays above `threshold`,
  // the split in four (or, kMaxDepth deep, keeping it for good).
  void refine_top(double threshold);
  uint64_t splits() const { return splits_; }
  uint64_t queries() const { return queries_; }
  uint64_t covers() const { return covers_; }
  const Witness& witness() const { return witness_; }
  // Per triangle of `from`: the largest U of its pieces as things stand, a proven upper bound of
  // the distance from its points to `to` (only once the constructor has run to the end).
  std::vector<double> root_uppers() const;
  // With Start::record_support: (triangle of `from`, triangle of `to` as a tree slot) for every
  // bound proven, in the order proven (with repeats). Seeds' own supports are the caller's.
  struct Support {
    uint32_t root = 0, to = 0;
  };
  const std::vector<Support>& support() const { return support_; }

 private:
  struct Item {
    double upper = 0;
    double slack = 0;  // how far its corners may be from the surface of `from` (rounding)
    Corners corners;
    std::array<uint32_t, 3> nearest{};  // per corner: its nearest triangle of `to`
    std::array<uint32_t, kMaxCandidates> candidates{};
    uint8_t candidate_count = 0;
    uint8_t depth = 0;
    bool probed = false;   // its centroid's nearest triangle is among the candidates
    bool covered = false;  // the cover bound was tried
    bool bounded = true;   // upper is its own (not yet: its parent's, candidates its parent's)
    bool cornered = true;  // nearest is known (not yet: a lazy seed's)
    uint32_t root = 0;     // the triangle of `from` it is part of
    // The triangles of `to` the last bound_item's U came from (one candidate, or a hinge's two;
    // kNoProof: none), for support().
    std::array<uint32_t, 2> proof{kNoProof, kNoProof};
  };
  static constexpr uint32_t kNoProof = 0xffffffffu;
  static bool lower_priority(const Item& a, const Item& b) { return a.upper < b.upper; }
  bool query_corners(const Mesh& from, std::vector<Nearest>& at, const Start& start);
  void bound_roots(const Mesh& from, const std::vector<Nearest>& at, const Start& start);
  Item root_item(const Mesh& from, const std::vector<Nearest>& at, const Start& start, uint32_t i) const;
  void bound_item(Item& item, std::span<const uint32_t> extra) const;
  void push(Item item);
  void split(const Item& p);
  Nearest query(Vec3 p, uint32_t hint, double slack, uint32_t root);

  bool try_cover(Item& item, double threshold);
  // Pieces at or below this are settled: L, or the start's settle when larger.
  double settled_below() const { return std::max(lower_, settle_); }
  void record_proof(const Item& item);

  const TriangleTree& to_;
  CoverScratch cover_scratch_;
  double midpoint_slack_;
  double lower_ = 0;
  double kept_ = 0;     // largest U of the triangles kept for good at kMaxDepth
  double settled_ = 0;  // largest U of the triangles settled below L (push)
  double settle_ = 0;   // Start::settle
  bool record_support_ = false;
  bool lazy_seeds_ = false;
  uint32_t last_hint_ = 0;  // the last lazy corner query's answer, the next one's hint
  std::vector<Support> support_;
  std::vector<Item> heap_;
  std::vector<double> root_upper_;  // per triangle of `from`: the largest U of its pieces out of the heap
  uint64_t splits_ = 0, queries_ = 0, covers_ = 0;
  Witness witness_;
};

}  // namespace boundlod::certify
