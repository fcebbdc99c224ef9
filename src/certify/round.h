// Rounding up for the certifier (internal to certify/, apart from geom/round_up.h on purpose: the
// certifier shares no code with the simplifier).
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

namespace boundlod::certify {

// std::nextafter(x, +∞) for every x, inline: the libm call was 6–7 % of a certification.
inline double up(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;  // +∞ and NaN stay
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? bits + 1 : bits - 1);
}

}  // namespace boundlod::certify
