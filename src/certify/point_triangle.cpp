// Point–triangle distance bounds. The upper side needs no exact closest point, only a point of
// the triangle: every candidate q is evaluated as a + s·e0 + t·e1 with s, t ≥ 0 and s + t ≤ 1
// holding exactly for the doubles s and t, so the real point with those parameters is in T and
// within abs_error of the computed q; d(p, T) ≤ |p − q| + abs_error, rounded up. The lower side
// uses facts that hold for the real triangle: the distance to its plane when the foot may be
// inside, the distance to the boundary when the foot is certainly outside, and for slivers the
// distance to the longest edge less the triangle's height.
#include "certify/point_triangle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "certify/round.h"
#include "mesh/float32.h"

namespace boundlod::certify {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// A triangle counts as a sliver when sin² of its angle at corner a is below this: there the
// barycentric solve below loses up to ε/sin² of its accuracy, so its inside/outside answer is not
// trusted and the height rule is used instead (the height is then ≤ 1e-3 of an edge).
constexpr double kSliverSine2 = 1e-6;
// Barycentric coordinates within this of the triangle's border count as "maybe inside" (their
// error is ≤ ~1e-10 for non-slivers, so "outside" is certain).
constexpr double kInsideMargin = 1e-8;
// Relative allowance of the lower side for the computed normal's direction and the segment
// parameter (errors ~ε/sin ≤ 1e-13 relative for non-slivers).
constexpr double kLowerRelative = 1e-11;

// |v| rounded up (mesh/float32.h: ≤ 3 ulps of rounding in the squares, sum and root, and safe
// against underflow), times (1 + 4ε) for the rounding of the difference that produced v.
double length_up(Vec3 v) { return detail::rounding_length(v) * (1 + 4 * kEps); }

// The closest point of segment [u, u + e] (ee = |e|², > 0) by its clamped parameter.
Vec3 segment_point(Vec3 p, Vec3 u, Vec3 e, double ee) {
  const double s = std::clamp(dot(p - u, e) / ee, 0.0, 1.0);
  return u + s * e;
}

double segment_distance(Vec3 p, Vec3 u, Vec3 v) {
  const Vec3 e = v - u;
  const double ee = dot(e, e);
  if (!(ee > 0)) return length(p - u);
  return length(p - segment_point(p, u, e, ee));
}

struct Frame {
  Vec3 e0, e1;
  double d00, d01, d11, denom;
  bool sliver;
};

Frame frame_of(const Corners& t) {
  Frame f{.e0 = t[1] - t[0], .e1 = t[2] - t[0], .d00 = 0, .d01 = 0, .d11 = 0, .denom = 0, .sliver = true};
  f.d00 = dot(f.e0, f.e0);
  f.d01 = dot(f.e0, f.e1);
  f.d11 = dot(f.e1, f.e1);
  f.denom = f.d00 * f.d11 - f.d01 * f.d01;
  f.sliver = !(f.denom > kSliverSine2 * f.d00 * f.d11);
  return f;
}

// Barycentric (s, t) of p's foot on the plane: foot = a + s·e0 + t·e1.
void foot_parameters(Vec3 p, const Corners& t, const Frame& f, double& s, double& u) {
  const Vec3 w = p - t[0];
  const double d20 = dot(w, f.e0), d21 = dot(w, f.e1);
  s = (f.d11 * d20 - f.d01 * d21) / f.denom;
  u = (f.d00 * d21 - f.d01 * d20) / f.denom;
}

double upper_raw(Vec3 p, const Corners& t, const Frame& f) {
  if (!f.sliver) {
    double s = 0, u = 0;
    foot_parameters(p, t, f, s, u);
    if (s >= 0 && u >= 0 && s <= 1) {
      // s + u ≤ 1 exactly: 1 − s rounded down bounds u.
      const double room = std::nextafter(1 - s, 0.0);
      if (u <= room) return length_up(p - (t[0] + s * f.e0 + u * f.e1));
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const Vec3 a = t[static_cast<size_t>(k)], b = t[static_cast<size_t>((k + 1) % 3)];
    const Vec3 e = b - a;
    const double ee = dot(e, e);
    const Vec3 q = ee > 0 ? segment_point(p, a, e, ee) : a;
    best = std::min(best, length_up(p - q));
  }
  return best;
}

double lower_raw(Vec3 p, const Corners& t, const Frame& f) {
  if (!f.sliver) {
    double s = 0, u = 0;
    foot_parameters(p, t, f, s, u);
    if (s >= -kInsideMargin && u >= -kInsideMargin && s + u <= 1 + kInsideMargin) {
      const Vec3 n = cross(f.e0, f.e1);
      return std::fabs(dot(p - t[0], n)) / length(n);  // the plane is no farther than T
    }
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k)
      best = std::min(best, segment_distance(p, t[static_cast<size_t>(k)], t[static_cast<size_t>((k + 1) % 3)]));
    return best;  // the foot is outside: the nearest point is on the border
  }
  // Sliver: every point of T is within its height h of the longest edge (the angles at that
  // edge's ends are acute), so d(p, T) ≥ d(p, longest edge) − h.
  int longest = 0;
  double best_len2 = -1;
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = t[static_cast<size_t>((k + 1) % 3)] - t[static_cast<size_t>(k)];
    if (dot(e, e) > best_len2) best_len2 = dot(e, e), longest = k;
  }
  const Vec3 a = t[static_cast<size_t>(longest)], b = t[static_cast<size_t>((longest + 1) % 3)];
  const double d = segment_distance(p, a, b);
  if (!(best_len2 > 0)) return d;  // all corners equal: a point
  // |e0 × e1| rounded up, with the cancellation of the cross product's terms (≤ 2ε|e0||e1|).
  const double area2 = length(cross(f.e0, f.e1)) + 4 * kEps * std::sqrt(f.d00) * std::sqrt(f.d11);
  const double height = area2 / std::sqrt(best_len2) * (1 + 8 * kEps);
  return d - height;
}

double finish_lower(double raw, Vec3 p, const Corners& t, double abs_error) {
  const double scale = length(p - t[0]) + length(t[1] - t[0]) + length(t[2] - t[0]);
  const double v = raw - kLowerRelative * (std::fabs(raw) + scale) - abs_error;
  return v > 0 ? v : 0;
}

}  // namespace

double absolute_error(double max_abs_coordinate) {
  return up(64 * kEps * max_abs_coordinate + std::numeric_limits<double>::min());
}

double point_triangle_upper(Vec3 p, const Corners& t, double abs_error) {
  return up(upper_raw(p, t, frame_of(t)) + abs_error);
}

DistanceBounds point_triangle_bounds(Vec3 p, const Corners& t, double abs_error) {
  const Frame f = frame_of(t);
  return {.lower = finish_lower(lower_raw(p, t, f), p, t, abs_error), .upper = up(upper_raw(p, t, f) + abs_error)};
}

double point_triangle_lower(Vec3 p, const Corners& t, double abs_error) {
  return finish_lower(lower_raw(p, t, frame_of(t)), p, t, abs_error);
}

}  // namespace boundlod::certify
