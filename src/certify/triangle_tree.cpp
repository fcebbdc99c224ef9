#include "certify/triangle_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace boundlod::certify {
namespace {

// A box is skipped when its squared distance (rounded: a few ulps off the true one at most) is
// ≥ best²·kPruneFactor, so a skipped triangle is at least best·(1 − 1e-12) away; the result is
// scaled by kResultFactor to stay a lower bound of the distance to every triangle.
constexpr double kPruneFactor = 1 + 1e-12;
constexpr double kResultFactor = 1 - 2e-12;

inline double box_distance2(const Vec3& lo, const Vec3& hi, Vec3 p) {
  const double gx = std::max(std::max(lo.x - p.x, p.x - hi.x), 0.0);
  const double gy = std::max(std::max(lo.y - p.y, p.y - hi.y), 0.0);
  const double gz = std::max(std::max(lo.z - p.z, p.z - hi.z), 0.0);
  return gx * gx + gy * gy + gz * gz;
}

// ≤ the distance from p to the exact plane of the triangle (plane.h: the normal's proven error,
// the dot's rounding taken as 4ε of Σ|terms|); 0 when in doubt.
double plane_lower(Vec3 p, const Plane& plane) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const Vec3 w = p - plane.origin;
  const Vec3 n = plane.normal;
  const double aw = std::fabs(w.x) + std::fabs(w.y) + std::fabs(w.z);
  const double slack = 4 * kEps * (std::fabs(w.x * n.x) + std::fabs(w.y * n.y) + std::fabs(w.z * n.z)) +
                       (1 + 2 * kEps) * aw * plane.error;
  const double num = std::fabs(dot(w, n)) - slack;
  if (!(num > 0)) return 0;
  return num / (std::sqrt(dot(n, n)) * (1 + 4 * kEps) + plane.error) * (1 - 4 * kEps);
}

}  // namespace

double max_abs_coordinate(const Mesh& a, const Mesh& b) {
  double m = 0;
  for (const Mesh* mesh : {&a, &b})
    for (const Tri& t : mesh->triangles)
      for (uint32_t v : t) {
        const Vec3& p = mesh->positions[v];
        m = std::max({m, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
      }
  return m;
}

TriangleTree::TriangleTree(const Mesh& mesh, double abs_error) : abs_error_(abs_error) {
  if (mesh.triangles.empty()) return;
  std::vector<BuildItem> items(mesh.triangles.size());
  for (uint32_t i = 0; i < items.size(); ++i) {
    const Tri& t = mesh.triangles[i];
    items[i] = {.centroid = (1.0 / 3) * (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]),
                .triangle = i};
  }
  nodes_.reserve(items.size());
  nodes_.push_back({});
  build(0, 0, static_cast<uint32_t>(items.size()), items);
  std::vector<uint32_t> order(items.size());
  corners_.reserve(items.size());
  for (size_t slot = 0; slot < items.size(); ++slot) {
    const Tri& t = mesh.triangles[items[slot].triangle];
    order[slot] = items[slot].triangle;
    corners_.push_back({mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]});
  }
  bound_boxes(0);
  weld_and_plane(mesh, order);
}

// Equal positions get one id (−0 and +0 alike; by sorting the vertices, far cheaper than hashing
// every corner), and every slot its plane.
void TriangleTree::weld_and_plane(const Mesh& mesh, const std::vector<uint32_t>& order) {
  struct Keyed {
    std::array<double, 3> key;
    uint32_t vertex;
  };
  std::vector<Keyed> by_position(mesh.positions.size());
  for (uint32_t v = 0; v < by_position.size(); ++v) {
    const Vec3& p = mesh.positions[v];
    by_position[v] = {.key = {p.x + 0.0, p.y + 0.0, p.z + 0.0}, .vertex = v};
  }
  std::sort(by_position.begin(), by_position.end(), [](const Keyed& x, const Keyed& y) { return x.key < y.key; });
  std::vector<uint32_t> id(mesh.positions.size());
  for (size_t i = 0; i < by_position.size(); ++i)
    id[by_position[i].vertex] = i > 0 && by_position[i].key == by_position[i - 1].key ? id[by_position[i - 1].vertex]
                                                                                      : static_cast<uint32_t>(i);
  ids_.reserve(order.size());
  planes_.reserve(order.size());
  for (size_t slot = 0; slot < order.size(); ++slot) {
    const Tri& t = mesh.triangles[order[slot]];
    ids_.push_back({id[t[0]], id[t[1]], id[t[2]]});
    planes_.push_back(plane_of(corners_[slot]));
  }
}

void TriangleTree::collect(const Vec3& lo, const Vec3& hi, std::vector<uint32_t>& out) const {
  if (nodes_.empty()) return;
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.lo.x > hi.x || n.lo.y > hi.y || n.lo.z > hi.z || n.hi.x < lo.x || n.hi.y < lo.y || n.hi.z < lo.z) continue;
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) out.push_back(i);
      continue;
    }
    stack[top++] = n.first;
    stack[top++] = n.first + 1;
  }
}

// The items (centroid and triangle, side by side: the partition touches nothing else) are
// split at the median centroid of the longest axis; boxes come after, bottom up (bound_boxes).
void TriangleTree::build(uint32_t node, uint32_t begin, uint32_t end, std::vector<BuildItem>& items) {
  if (end - begin <= 4) {
    nodes_[node].first = begin;
    nodes_[node].count = end - begin;
    return;
  }
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (uint32_t i = begin; i < end; ++i) {
    const Vec3& g = items[i].centroid;
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], g[k]), hi[k] = std::max(hi[k], g[k]);
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                   [axis](const BuildItem& x, const BuildItem& y) { return x.centroid[axis] < y.centroid[axis]; });
  const uint32_t left = static_cast<uint32_t>(nodes_.size());
  nodes_[node].first = left;
  nodes_[node].count = 0;
  nodes_.push_back({});
  nodes_.push_back({});
  build(left, begin, mid, items);
  build(left + 1, mid, end, items);
}

// A leaf's box is the exact min / max of its corners, an inner node's the union of its children's.
void TriangleTree::bound_boxes(uint32_t node) {
  Node& n = nodes_[node];
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  if (n.count > 0) {
    for (uint32_t i = n.first; i < n.first + n.count; ++i)
      for (const Vec3& p : corners_[i])
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  } else {
    bound_boxes(n.first);
    bound_boxes(n.first + 1);
    for (const Node* c : {&nodes_[n.first], &nodes_[n.first + 1]})
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c->lo[k]), hi[k] = std::max(hi[k], c->hi[k]);
  }
  nodes_[node].lo = lo;
  nodes_[node].hi = hi;
}

Nearest TriangleTree::nearest(Vec3 p, uint32_t hint) const {
  Nearest best{.lower = point_triangle_lower(p, corners_[hint], abs_error_), .triangle = hint};
  struct Entry {
    uint32_t node;
    double d2;  // its box's squared distance, computed once when pushed
  };
  Entry stack[128];
  int top = 0;
  stack[top++] = {.node = 0, .d2 = box_distance2(nodes_[0].lo, nodes_[0].hi, p)};
  while (top > 0) {
    if (best.lower == 0) break;  // nothing is nearer
    const Entry e = stack[--top];
    if (e.d2 >= best.lower * best.lower * kPruneFactor) continue;
    const Node& n = nodes_[e.node];
    if (n.count > 0) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        // The plane is no farther than the triangle: a cheap proven lower bound skips most.
        if (plane_lower(p, planes_[i]) >= best.lower) continue;
        const double d = point_triangle_lower(p, corners_[i], abs_error_);
        if (d < best.lower) best = {.lower = d, .triangle = i};
      }
      continue;
    }
    const Entry l{.node = n.first, .d2 = box_distance2(nodes_[n.first].lo, nodes_[n.first].hi, p)};
    const Entry r{.node = n.first + 1, .d2 = box_distance2(nodes_[n.first + 1].lo, nodes_[n.first + 1].hi, p)};
    const bool left_first = l.d2 <= r.d2;
    stack[top++] = left_first ? r : l;  // the nearer child is popped first
    stack[top++] = left_first ? l : r;
  }
  best.lower *= kResultFactor;
  return best;
}

}  // namespace boundlod::certify
