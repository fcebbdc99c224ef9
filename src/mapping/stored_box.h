// The deviation boxes as the simplifier keeps them between collapses (docs/memory.md): six floats
// per triangle instead of six doubles, each end rounded OUTWARD (lo down, hi up).
//
// Why every bound stays proven (paper §4.3, §5.3): a box B of triangle t says that for every point
// X of t the corresponding point of the original surface lies in X + B. The stored box S holds B
// (S.lo <= B.lo and S.hi >= B.hi per axis), so X + S holds that point too: S is as valid a box
// for t as B. Everything computed from a box grows with it: PropagateBox (grow_to_contain) takes
// unions of old boxes moved by offsets, which contain those of the smaller boxes, and eq. 8's
// farthest corner max(|lo|, |hi|) is the largest |x| over [lo, hi], which cannot shrink when the
// interval grows. So every bound computed from stored boxes is >= the one the double boxes would
// give, which is >= the true distance. The cost: about 6e-8 of the box's size per store, which
// moves bounds in their last float digits (the output bits change; the determinism hashes moved).
#pragma once

#include <array>

#include "geom/round_up.h"
#include "mapping/box.h"

namespace boundlod::detail {

struct StoredBox {
  std::array<float, 3> lo{0, 0, 0}, hi{0, 0, 0};  // a fresh input triangle: the empty box at the origin
};

inline StoredBox store_outward(const Box& b) {
  StoredBox s;
  for (int i = 0; i < 3; ++i) {
    s.lo[i] = geom::float_down(b.lo[i]);
    s.hi[i] = geom::float_up(b.hi[i]);
  }
  return s;
}

// Exact: every float is a double.
inline Box load(const StoredBox& s) { return {.lo = {s.lo[0], s.lo[1], s.lo[2]}, .hi = {s.hi[0], s.hi[1], s.hi[2]}}; }

}  // namespace boundlod::detail
