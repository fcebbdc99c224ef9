// The certifier tests' brute force: a piece sampled on a barycentric grid, each sample's exact
// distance to every triangle of `to` by a linear scan (the referee's closest point). The
// samples' maximum is ≤ the true max over the piece of d(x, to), so a bound below it is wrong.
#pragma once

#include <algorithm>
#include <cmath>

#include "certify/point_triangle.h"
#include "measure/closest_point.h"

namespace boundlod::test {

inline double brute_max(const certify::Corners& p, const Mesh& to, int grid) {
  double worst = 0;
  for (int i = 0; i <= grid; ++i)
    for (int j = 0; i + j <= grid; ++j) {
      const Vec3 x = p[0] + (double(i) / grid) * (p[1] - p[0]) + (double(j) / grid) * (p[2] - p[0]);
      double best = HUGE_VAL;
      for (const Tri& t : to.triangles) {
        const Vec3 q =
            measure::closest_point_on_triangle(x, to.positions[t[0]], to.positions[t[1]], to.positions[t[2]]);
        best = std::min(best, length(x - q));
      }
      worst = std::max(worst, best);
    }
  return worst;
}

}  // namespace boundlod::test
