#include "measure/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "measure/closest_point.h"

namespace boundlod::measure {

void Box::add(Vec3 p) {
  lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
  hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
}

void Box::add(const Box& b) {
  add(b.lo);
  add(b.hi);
}

double box_distance_squared(const Box& b, Vec3 p) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    double d = std::max({b.lo[i] - p[i], 0.0, p[i] - b.hi[i]});
    d2 += d * d;
  }
  return d2;
}

Bvh::Bvh(std::vector<Vec3> positions, std::vector<Tri> triangles)
    : positions_(std::move(positions)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) return;
  std::vector<Vec3> centroids(triangles_.size());
  order_.resize(triangles_.size());
  for (uint32_t t = 0; t < triangles_.size(); ++t) {
    const Tri& tri = triangles_[t];
    centroids[t] = (1.0 / 3.0) * (positions_[tri[0]] + positions_[tri[1]] + positions_[tri[2]]);
    order_[t] = t;
  }
  nodes_.reserve(4 * triangles_.size() / kLeafSize + 2);
  build(0, static_cast<uint32_t>(triangles_.size()), centroids);
}

// Builds the subtree over order_[begin, end) and returns its node index.
uint32_t Bvh::build(uint32_t begin, uint32_t end, std::vector<Vec3>& centroids) {
  const auto index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Box box, cbox;
  for (uint32_t i = begin; i < end; ++i) {
    for (uint32_t v : triangles_[order_[i]]) box.add(positions_[v]);
    cbox.add(centroids[order_[i]]);
  }
  nodes_[index].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  Vec3 extent = cbox.hi - cbox.lo;
  int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](uint32_t l, uint32_t r) { return centroids[l][axis] < centroids[r][axis]; });
  uint32_t left = build(begin, mid, centroids);
  uint32_t right = build(mid, end, centroids);
  nodes_[index].first = left;
  nodes_[index].second = right;
  return index;
}

ClosestPoint Bvh::closest(Vec3 p) const {
  ClosestPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  double best_d2 = std::numeric_limits<double>::infinity();
  // Depth ≤ log2(n / kLeafSize) + 1 < 40 for any 32-bit triangle count; the stack holds at most
  // one pending sibling per level.
  struct Pending {
    uint32_t node;
    double d2;
  };
  Pending stack[64];
  int top = 0;
  stack[top++] = {0, box_distance_squared(nodes_[0].box, p)};
  while (top > 0) {
    Pending cur = stack[--top];
    if (cur.d2 >= best_d2) continue;
    const Node& node = nodes_[cur.node];
    if (node.count > 0) {
      for (uint32_t i = node.first; i < node.first + node.count; ++i) {
        const Tri& tri = triangles_[order_[i]];
        Vec3 q = closest_point_on_triangle(p, positions_[tri[0]], positions_[tri[1]], positions_[tri[2]]);
        double d2 = distance_squared(p, q);
        if (d2 < best_d2) {
          best_d2 = d2;
          best.point = q;
          best.triangle = order_[i];
        }
      }
      continue;
    }
    double dl = box_distance_squared(nodes_[node.first].box, p);
    double dr = box_distance_squared(nodes_[node.second].box, p);
    // Push the farther child first so the nearer one is explored first.
    if (dl <= dr) {
      stack[top++] = {node.second, dr};
      stack[top++] = {node.first, dl};
    } else {
      stack[top++] = {node.first, dl};
      stack[top++] = {node.second, dr};
    }
  }
  best.distance = std::sqrt(best_d2);
  return best;
}

}  // namespace boundlod::measure
