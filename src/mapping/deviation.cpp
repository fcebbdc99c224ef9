#include "mapping/deviation.h"

#include <cmath>

#include "geom/lp.h"

namespace boundlod {

double minimise_incremental(const std::vector<CellPoint>& points, Vec3 d) {
  std::vector<double> m, b;
  m.reserve(points.size());
  b.reserve(points.size());
  for (const CellPoint& p : points) {
    m.push_back(p.slope);
    b.push_back(dot(p.base, d));
  }
  const int n = static_cast<int>(m.size());
  geom::MinimaxResult r = geom::minimize_max_abs_affine(m.data(), b.data(), n);
  // Very large overlays exceed the LP's fixed arrays: the exact envelope walk has no limit.
  if (r.status == geom::LpStatus::TooManyConstraints) r = geom::minimize_max_abs_affine_envelope(m.data(), b.data(), n);
  return r.status == geom::LpStatus::Optimal ? r.t : std::nan("");
}

double incremental_deviation(const std::vector<CellPoint>& points, Vec3 d, double t) {
  double worst = 0;
  for (const CellPoint& p : points) worst = std::max(worst, length(p.base + (p.slope * t) * d));
  return worst;
}

double propagate_boxes(const std::vector<CellPoint>& points, Vec3 d, double t, const std::vector<Box>& old_boxes,
                       int new_count, double slack, std::vector<Box>& new_boxes) {
  new_boxes.assign(new_count, Box{});
  std::vector<bool> touched(new_count, false);
  for (const CellPoint& p : points) {
    // The old surface is at the new one plus (O − N) = −D: the new box must hold the old box
    // moved by −D (eq. 9).
    const Vec3 offset = -(p.base + (p.slope * t) * d);
    for (uint64_t nm = p.new_mask; nm; nm &= nm - 1) {
      const int j = __builtin_ctzll(nm);
      for (uint64_t om = p.old_mask; om; om &= om - 1) {
        const int k = __builtin_ctzll(om);
        if (!touched[j]) {
          new_boxes[j] = {old_boxes[k].lo + offset, old_boxes[k].hi + offset};
          touched[j] = true;
        } else {
          grow_to_contain(new_boxes[j], old_boxes[k], offset);
        }
      }
    }
  }
  double worst = 0;
  for (Box& b : new_boxes) {
    b.lo = b.lo - Vec3{slack, slack, slack};
    b.hi = b.hi + Vec3{slack, slack, slack};
    worst = std::max(worst, farthest_corner(b));
  }
  return worst;
}

double minimise_box_bound(const std::vector<CellPoint>& points, Vec3 d, double t0, double radius,
                          const std::vector<Box>& old_boxes, int new_count, double slack) {
  std::vector<Box> scratch;
  auto f = [&](double t) { return propagate_boxes(points, d, t, old_boxes, new_count, slack, scratch); };
  const double phi = 0.6180339887498949;
  double lo = t0 - radius, hi = t0 + radius;
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 48; ++it) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = f(x2);
    }
  }
  double best = f1 <= f2 ? x1 : x2;
  // Never worse than the starting point (the paper's choice).
  return f(t0) <= std::min(f1, f2) ? t0 : best;
}

}  // namespace boundlod
