#include "measure/closest_point.h"

#include <cmath>

namespace boundlod::measure {

Vec3 closest_point_on_segment(Vec3 p, Vec3 a, Vec3 b) {
  Vec3 ab = b - a;
  double len2 = dot(ab, ab);
  if (len2 == 0) return a;
  double t = dot(p - a, ab) / len2;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return a + t * ab;
}

namespace {

Vec3 closest_point_on_edges(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  Vec3 best = closest_point_on_segment(p, a, b);
  double best_d = distance_squared(p, best);
  for (Vec3 q : {closest_point_on_segment(p, b, c), closest_point_on_segment(p, c, a)}) {
    double d = distance_squared(p, q);
    if (d < best_d) best = q, best_d = d;
  }
  return best;
}

}  // namespace

Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  Vec3 ab = b - a, ac = c - a;
  Vec3 n = cross(ab, ac);
  if (dot(n, n) == 0) return closest_point_on_edges(p, a, b, c);

  // Vertex region A.
  Vec3 ap = p - a;
  double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  // Vertex region B.
  Vec3 bp = p - b;
  double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  // Edge region AB.
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  // Vertex region C.
  Vec3 cp = p - c;
  double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  // Edge region AC.
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  // Edge region BC.
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  // Face region: barycentric coordinates (u, v, w) = (va, vb, vc) / (va + vb + vc).
  double sum = va + vb + vc;
  if (!(sum > 0) || !std::isfinite(sum)) return closest_point_on_edges(p, a, b, c);  // nearly flat
  double v = vb / sum, w = vc / sum;
  return a + v * ab + w * ac;
}

}  // namespace boundlod::measure
