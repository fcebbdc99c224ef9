// The boxes as the simplifier stores them (mapping/stored_box.h): six floats rounded outward. On
// thousands of random boxes of every magnitude, each stored box holds the computed double box,
// is the tightest float box that does, and gives bounds (eq. 8, PropagateBox) no smaller than
// the double box's. Checked against the float grid with nextafter, not against the formula.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "mapping/stored_box.h"

namespace boundlod {
using namespace detail;  // internals under test
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kFloatInf = std::numeric_limits<float>::infinity();

// A random double of random sign and magnitude (2^-160 … 2^140: below, across and above the
// float range), or a float exactly, or one of the edge values.
double random_value(std::mt19937_64& rng) {
  const double edges[] = {0.0, -0.0, 1e-46, -1e-46, 3.4028234663852886e38, 3.5e38, -3.5e38, 1e300, -1e300};
  switch (rng() % 4) {
    case 0: return edges[rng() % std::size(edges)];
    case 1: return static_cast<double>(static_cast<float>(std::ldexp(static_cast<double>(rng() >> 11), -60)));
    default: {
      const double m = std::ldexp(static_cast<double>(rng() >> 11), -53);  // [0, 1)
      const double v = std::ldexp(m, static_cast<int>(rng() % 300) - 160);
      return rng() % 2 ? v : -v;
    }
  }
}

Box random_box(std::mt19937_64& rng) {
  Box b;
  for (int i = 0; i < 3; ++i) {
    double x = random_value(rng), y = random_value(rng);
    if (x > y) std::swap(x, y);
    b.lo[i] = x, b.hi[i] = y;
  }
  return b;
}

TEST(StoredBox, HoldsTheDoubleBoxAndIsTheTightestFloatBoxThatDoes) {
  std::mt19937_64 rng(2026);
  int inexact = 0;
  for (int n = 0; n < 20000; ++n) {
    const Box b = random_box(rng);
    const StoredBox s = store_outward(b);
    const Box l = load(s);
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(l.lo[i], b.lo[i]) << n;
      ASSERT_GE(l.hi[i], b.hi[i]) << n;
      // Tightest: the next float inward no longer holds the double end (or the end is a float's
      // range limit, where a finite double saturates at FLT_MAX on the inside).
      const float in_lo = std::nextafter(s.lo[i], kFloatInf), in_hi = std::nextafter(s.hi[i], -kFloatInf);
      if (s.lo[i] != kFloatInf && s.lo[i] != -kFloatInf) {
        ASSERT_GT(static_cast<double>(in_lo), b.lo[i]) << n;
      }
      if (s.hi[i] != kFloatInf && s.hi[i] != -kFloatInf) {
        ASSERT_LT(static_cast<double>(in_hi), b.hi[i]) << n;
      }
      inexact += l.lo[i] != b.lo[i];
    }
  }
  EXPECT_GT(inexact, 10000);  // most ends did need rounding
}

TEST(StoredBox, BoundsFromStoredBoxesAreNoSmaller) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int grown = 0;
  for (int n = 0; n < 5000; ++n) {
    Box a = random_box(rng), o = random_box(rng);
    const Vec3 offset{u(rng), u(rng), u(rng)};
    // eq. 8 on one box, and PropagateBox (Figure 9) from the stored boxes against the double ones.
    ASSERT_GE(farthest_corner(load(store_outward(a))), farthest_corner(a)) << n;
    Box from_double = a, from_stored = load(store_outward(a));
    grow_to_contain(from_double, o, offset);
    grow_to_contain(from_stored, load(store_outward(o)), offset);
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(from_stored.lo[i], from_double.lo[i]) << n;
      ASSERT_GE(from_stored.hi[i], from_double.hi[i]) << n;
    }
    ASSERT_GE(farthest_corner(from_stored), farthest_corner(from_double)) << n;
    grown += farthest_corner(from_stored) > farthest_corner(from_double);
  }
  EXPECT_GT(grown, 100);  // the rounding did move bounds, upward
}

TEST(StoredBox, InfinitiesStayAndAFreshBoxIsEmptyAtTheOrigin) {
  const StoredBox s = store_outward({.lo = {-kInf, 0, 1}, .hi = {kInf, 0, 1}});
  EXPECT_EQ(s.lo[0], -kFloatInf);
  EXPECT_EQ(s.hi[0], kFloatInf);
  EXPECT_EQ(s.lo[1], 0.0f);
  EXPECT_EQ(s.hi[2], 1.0f);
  const Box fresh = load(StoredBox{});
  EXPECT_EQ(farthest_corner(fresh), 0.0);
}

}  // namespace
}  // namespace boundlod
