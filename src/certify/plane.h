// Planes, orientation along a direction and distances along it, each with a proven rounding bound
// (internal to certify/; used by the cover bound, cover.h).
#pragma once

#include <array>

#include "boundlod/mesh.h"

namespace boundlod::certify {

// The plane of a triangle (a, b, c) as computed: origin a, normal fl((b − a) × (c − a)), and
// error ≥ |normal − N| for the exact N = (b − a) × (c − a) of the same corners.
struct Plane {
  Vec3 origin;
  Vec3 normal;
  double error = 0;
  double normal_length = 0;  // |normal| as computed (only to judge steepness, never in a bound)
};
Plane plane_of(const std::array<Vec3, 3>& corners);

// The sign of ((q − p) × (r − p)) · n, that is of the orientation of p, q, r seen along n: +1 or
// −1 when certain, 0 when the rounding leaves it in doubt (never a wrong sign).
int orient_along(Vec3 p, Vec3 q, Vec3 r, Vec3 n);

// The directed line a → b seen along n, made once so that many points are tested cheaply:
// side(w) is orient_along(a, b, w, n) (the same exact value, (w − a) · (n × (b − a)), with its
// own rounding bound).
class SideOf {
 public:
  SideOf(Vec3 a, Vec3 b, Vec3 n);
  int operator()(Vec3 w) const;
  // The computed value and a bound of its error.
  double value(Vec3 w, double& error) const;
  // The computed value alone: for choices that need no proof (which triangles to try).
  double raw(Vec3 w) const { return dot(w - a_, m_); }

 private:
  Vec3 a_, m_, f_;  // m = fl(n × (b − a)); f per component bounds the error of w's value
};

// Distances along n from one plane to many points y, the denominator n·N bounded once. x is the
// point of the plane on the line through y along n (n exact as given, |n| ≤ n_length). When n is
// too close to parallel to the plane (the line meets it far off, or not at all) every gap is +∞.
struct SignedGap {
  double value = 0, error = 0;
};
class GapsTo {
 public:
  GapsTo(const Plane& plane, Vec3 n, double n_length);
  // An upper bound of |x − y|.
  double gap(Vec3 y) const;
  // The exact t with y − t·n on the plane, t = (y − o)·N / (n·N) (in units of |n|), as a
  // computed value and a bound of its error (+∞ when too close to parallel).
  SignedGap signed_gap(Vec3 y) const;

 private:
  // The computed y − o, (y − o)·N and a bound of that dot's error.
  double numerator(Vec3 y, double& error) const;

  const Plane& plane_;
  Vec3 a_normal_;
  double n_length_;
  double gap_den_ = 0;  // ≤ |n·N|, rounded down; 0: too close to parallel
  double den_ = 0, den_error_ = 0, den_low_ = 0;
  bool steep_ = false;  // signed gaps are given
};

// |n| rounded up.
double length_up(Vec3 n);

}  // namespace boundlod::certify
