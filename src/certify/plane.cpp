// Error bounds: ε = 2u (std epsilon); every bound below is at least twice the first-order
// rounding it covers (the standard model |fl(a ∘ b) − a ∘ b| ≤ u|a ∘ b|), and an absolute term of
// 2^-996 covers underflow in the products.
#include "certify/plane.h"

#include <cmath>
#include <limits>

#include "certify/round.h"

namespace boundlod::certify {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTiny = 0x1p-996;
// Below this cosine between n and the plane's normal a gap is not worth bounding (it is ≥ 10×
// the plane distance): +∞ instead.
constexpr double kMinCos = 0.1;

Vec3 abs3(Vec3 v) { return {std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}; }

// Σ_k |n_k| (|a_i||b_j| + |a_j||b_i|): the permanent of the triple product (a × b) · n, scaled by
// which its rounding is bounded. With n = (1, 1, 1) it is the per-component bound of a × b.
Vec3 cross_permanent(Vec3 a, Vec3 b) {
  const Vec3 x = abs3(a), y = abs3(b);
  return {x.y * y.z + x.z * y.y, x.z * y.x + x.x * y.z, x.x * y.y + x.y * y.x};
}

}  // namespace

Plane plane_of(const std::array<Vec3, 3>& c) {
  const Vec3 a = c[1] - c[0], b = c[2] - c[0];
  const Vec3 perm = cross_permanent(a, b);
  // Each component: the two differences, two products and the subtraction, ≤ 5u(1 + u) of the
  // permanent; 4ε = 8u.
  const Vec3 normal = cross(a, b);
  return {.origin = c[0],
          .normal = normal,
          .error = up(4 * kEps * (perm.x + perm.y + perm.z) + kTiny),
          .normal_length = length(normal)};
}

int orient_along(Vec3 p, Vec3 q, Vec3 r, Vec3 n) {
  const Vec3 a = q - p, b = r - p;
  const double v = dot(cross(a, b), n);
  // Differences (2u), products (u), subtraction (u), products with n (u), two sums (2u): ≤ 7u of
  // the permanent; 8ε = 16u.
  const double bound = 8 * kEps * dot(cross_permanent(a, b), abs3(n)) + kTiny;
  if (v > bound) return 1;
  if (v < -bound) return -1;
  return 0;
}

SideOf::SideOf(Vec3 a, Vec3 b, Vec3 n) : a_(a) {
  const Vec3 u = b - a;
  m_ = cross(n, u);
  // |m − n × (b − a)| per component: u's difference, two products and a subtraction ≤ 4u(1 + u)
  // of the permanent (2ε); a point's value (w − a) · m then adds the difference w − a (u), the
  // products and sums (3u) of Σ|w − a||m|: f = 2ε·perm + 2ε|m|, both taken twice.
  const Vec3 perm = cross_permanent(n, u);
  const Vec3 am = abs3(m_);
  f_ = {4 * kEps * (perm.x + am.x), 4 * kEps * (perm.y + am.y), 4 * kEps * (perm.z + am.z)};
}

int SideOf::operator()(Vec3 w) const {
  double bound = 0;
  const double v = value(w, bound);
  if (v > bound) return 1;
  if (v < -bound) return -1;
  return 0;
}

double SideOf::value(Vec3 w, double& error) const {
  const Vec3 d = w - a_;
  error = dot(abs3(d), f_) + kTiny;
  return dot(d, m_);
}

double length_up(Vec3 n) { return up(std::sqrt(dot(n, n)) * (1 + 4 * kEps) + kTiny); }

// Exactly |x − y| = |(y − o)·N| |n| / |n·N|. Numerator and denominator are bounded apart: the
// computed difference w = fl(y − o), the computed normal's error |N̂ − N| ≤ e, and the dots'
// rounding (≤ 3u of Σ|terms|, taken as 4ε).
GapsTo::GapsTo(const Plane& plane, Vec3 n, double n_length)
    : plane_(plane), a_normal_(abs3(plane.normal)), n_length_(n_length) {
  const Vec3 an = abs3(n);
  const double n1 = an.x + an.y + an.z;
  den_ = dot(n, plane.normal);
  const double slack = 4 * kEps * dot(an, a_normal_) + (1 + 2 * kEps) * n1 * plane.error;
  const double gap_den = (std::fabs(den_) - slack) * (1 - 4 * kEps);
  if (gap_den > kMinCos * n_length * plane.normal_length) gap_den_ = gap_den;
  den_error_ = slack * (1 + 4 * kEps);
  den_low_ = std::fabs(den_) - den_error_;
  steep_ = den_low_ > kMinCos * std::sqrt(dot(n, n)) * plane.normal_length;
}

double GapsTo::numerator(Vec3 y, double& error) const {
  const Vec3 w = y - plane_.origin;
  const Vec3 aw = abs3(w);
  error = 4 * kEps * dot(aw, a_normal_) + (1 + 2 * kEps) * (aw.x + aw.y + aw.z) * plane_.error;
  return dot(w, plane_.normal);
}

double GapsTo::gap(Vec3 y) const {
  if (!(gap_den_ > 0)) return std::numeric_limits<double>::infinity();
  double error = 0;
  const double num = (std::fabs(numerator(y, error)) + error) * (1 + 4 * kEps) + kTiny;
  return up(num * n_length_ / gap_den_ * (1 + 4 * kEps));
}

SignedGap GapsTo::signed_gap(Vec3 y) const {
  if (!steep_) return {.value = 0, .error = std::numeric_limits<double>::infinity()};
  double error = 0;
  const double num = numerator(y, error);
  const double num_error = error * (1 + 4 * kEps) + kTiny;
  const double v = num / den_;
  // |num/den − N/D| ≤ (|num − N| + |num/den|·|den − D|) / |D|, plus the division's rounding.
  return {.value = v,
          .error = up((num_error + std::fabs(v) * den_error_) / den_low_ * (1 + 4 * kEps) + 2 * kEps * std::fabs(v))};
}

}  // namespace boundlod::certify
