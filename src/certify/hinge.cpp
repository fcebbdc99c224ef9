#include "certify/hinge.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "certify/round.h"

namespace boundlod::certify {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The shared edge of two triangles by their welded corner ids: its ends' slots in t1 (a, b) and
// in t2, and each one's corner off the edge. False when they share fewer than two corners.
struct Shared {
  uint32_t a = 0, b = 0;  // corner indices in t1 of the edge's ends
  uint32_t off1 = 0, off2 = 0;
  bool same_direction = false;  // a → b runs the same way in both: orientations disagree
};

bool shared_edge(const TriangleTree& to, uint32_t t1, uint32_t t2, Shared& s) {
  const auto& i1 = to.corner_ids(t1);
  const auto& i2 = to.corner_ids(t2);
  int in2[3] = {-1, -1, -1};  // per corner of t1: its index in t2
  int count = 0;
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k)
      if (i1[j] == i2[k]) in2[j] = k;
  for (int j = 0; j < 3; ++j) count += in2[j] >= 0;
  if (count != 2 || i1[0] == i1[1] || i1[1] == i1[2] || i1[0] == i1[2]) return false;
  for (uint32_t j = 0; j < 3; ++j)
    if (in2[j] < 0) s.off1 = j;
  s.a = (s.off1 + 1) % 3;
  s.b = (s.off1 + 2) % 3;
  const int ka = in2[s.a], kb = in2[s.b];
  s.off2 = static_cast<uint32_t>(3 - ka - kb);
  s.same_direction = (ka + 1) % 3 == kb;
  return true;
}

double largest_upper(const TriangleTree& to, uint32_t t, std::initializer_list<Vec3> points) {
  double worst = 0;
  for (const Vec3& v : points) worst = std::max(worst, to.upper(v, t));
  return worst;
}

}  // namespace

double hinge_upper(const Corners& piece, const TriangleTree& to, uint32_t t1, uint32_t t2, double cut_slack) {
  Shared s;
  if (t1 == t2 || !shared_edge(to, t1, t2, s)) return kInf;
  const Corners& c1 = to.corners(t1);
  const Corners& c2 = to.corners(t2);
  const Vec3 e0 = c1[s.a], d = c1[s.b] - c1[s.a];
  const Vec3 n1 = to.plane(t1).normal, n2 = to.plane(t2).normal;
  const double l1 = length(n1), l2 = length(n2);
  if (!(l1 > 0 && l2 > 0)) return kInf;
  // In t2 the edge runs b → a when both are oriented alike; then n2 is on the same side.
  const Vec3 m = (1 / l1) * n1 + ((s.same_direction ? -1.0 : 1.0) / l2) * n2;
  const Vec3 h = cross(d, m);  // the cut plane's normal: it holds the edge and m
  const double side1 = dot(c1[s.off1] - e0, h), side2 = dot(c2[s.off2] - e0, h);
  if (!(side1 * side2 < 0)) return kInf;  // a fold: both triangles on one side of the cut
  double value[3];
  bool on1[3];
  for (int i = 0; i < 3; ++i) {
    value[i] = dot(piece[i] - e0, h);
    on1[i] = (value[i] >= 0) == (side1 > 0);
  }
  if (on1[0] == on1[1] && on1[1] == on1[2])
    return largest_upper(to, on1[0] ? t1 : t2, {piece[0], piece[1], piece[2]});  // P itself: no cut
  // The corner alone on its side: k; the cut crosses its two edges.
  const int k = on1[0] != on1[1] && on1[0] != on1[2] ? 0 : on1[1] != on1[0] && on1[1] != on1[2] ? 1 : 2;
  const int j1 = (k + 1) % 3, j2 = (k + 2) % 3;
  auto cut = [&](int j) {
    const double t = std::clamp(value[k] / (value[k] - value[j]), 0.0, 1.0);
    return piece[k] + t * (piece[j] - piece[k]);
  };
  const Vec3 x1 = cut(j1), x2 = cut(j2);
  const uint32_t tk = on1[k] ? t1 : t2, tj = on1[k] ? t2 : t1;
  const double u =
      std::max(largest_upper(to, tk, {piece[k], x1, x2}), largest_upper(to, tj, {x1, piece[j1], piece[j2], x2}));
  return up(u + cut_slack);
}

}  // namespace boundlod::certify
