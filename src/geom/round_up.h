// The library's one way to round a non-negative bound up: every sum or product of bounds that
// guards the guarantee goes through next_up (grep for it to audit them).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace boundlod::geom {

// Smallest double > x for finite x >= 0; +inf and NaN are returned unchanged. One step up covers
// the rounding of one correctly rounded operation (half an ulp) with room to spare.
inline double next_up(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;
  return std::bit_cast<double>(std::bit_cast<uint64_t>(x) + 1);
}

// a + b for a, b >= 0, rounded up.
inline double add_up(double a, double b) { return next_up(a + b); }

// The largest float <= c, and the smallest float >= c (c itself when a float holds it; the
// infinities stay, NaN stays NaN). A double beyond the float range saturates at ±FLT_MAX on the
// side it may (float_down of 1e300 is FLT_MAX) and becomes ±infinity on the other; the range is
// tested first because converting an out-of-range double is undefined behaviour.
inline float float_down(double c) {
  constexpr double kMax = std::numeric_limits<float>::max();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  if (c > kMax) return std::isinf(c) ? kInf : std::numeric_limits<float>::max();
  if (c < -kMax) return -kInf;
  float f = static_cast<float>(c);  // in range: the nearest float, possibly above c
  if (static_cast<double>(f) > c) f = std::nextafter(f, -kInf);
  return f;
}

inline float float_up(double c) { return -float_down(-c); }

}  // namespace boundlod::geom
