// The certifier's own BVH over one side's triangles (internal to certify/; apart from the
// referee's in src/measure on purpose: the two must not share a bug).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "boundlod/mesh.h"
#include "certify/plane.h"
#include "certify/point_triangle.h"

namespace boundlod::certify {

struct Nearest {
  double lower = 0;       // ≤ the distance from the query to the whole surface
  uint32_t triangle = 0;  // the triangle whose lower bound was smallest (a candidate for uppers)
};

// Binary tree, leaves of ≤ 4 triangles, split at the median centroid of the longest axis. Boxes
// are the exact min / max of the corners, so a box's distance is ≤ the distance to any of its
// triangles (up to the rounding of that distance, covered by kPruneSlack in the .cpp).
class TriangleTree {
 public:
  TriangleTree(const Mesh& mesh, double abs_error);

  bool empty() const { return corners_.empty(); }
  uint32_t size() const { return static_cast<uint32_t>(corners_.size()); }
  const Corners& corners(uint32_t triangle) const { return corners_[triangle]; }
  // Its corners' ids, equal exactly when the positions are equal (copies welded): the cover
  // bound's parity argument (cover.h) needs which triangles share an edge.
  const std::array<uint32_t, 3>& corner_ids(uint32_t triangle) const { return ids_[triangle]; }
  const Plane& plane(uint32_t triangle) const { return planes_[triangle]; }
  double abs_error() const { return abs_error_; }

  // min over the triangles of point_triangle_lower, found by depth-first search nearer child
  // first, pruning boxes no nearer than the best so far; `hint` (a triangle near p) starts the
  // search. Requires !empty().
  Nearest nearest(Vec3 p, uint32_t hint) const;
  double upper(Vec3 p, uint32_t triangle) const { return point_triangle_upper(p, corners_[triangle], abs_error_); }
  // Appends the triangles whose boxes meet the box [lo, hi] (a superset of those meeting it).
  void collect(const Vec3& lo, const Vec3& hi, std::vector<uint32_t>& out) const;

 private:
  struct Node {
    Vec3 lo, hi;
    uint32_t first = 0;  // leaf: first slot in corners_; inner: the left child (right = first + 1)
    uint32_t count = 0;  // leaf: triangles; inner: 0
  };
  struct BuildItem {
    Vec3 centroid;
    uint32_t triangle = 0;
  };
  void build(uint32_t node, uint32_t begin, uint32_t end, std::vector<BuildItem>& items);
  void bound_boxes(uint32_t node);
  void weld_and_plane(const Mesh& mesh, const std::vector<uint32_t>& order);

  std::vector<Corners> corners_;  // in leaf order: triangle ids here are these slots
  std::vector<std::array<uint32_t, 3>> ids_;
  std::vector<Plane> planes_;
  std::vector<Node> nodes_;
  double abs_error_;
};

// The largest |coordinate| of the corners of a's and b's triangles.
double max_abs_coordinate(const Mesh& a, const Mesh& b);

}  // namespace boundlod::certify
