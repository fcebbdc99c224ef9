// The certifier against a brute force written here: every triangle of one side sampled on a fine
// barycentric grid, each sample's exact distance to every triangle of the other side (the
// referee's closest point, a linear scan, no BVH). The brute force is a lower bound of the true
// distance, and at most the grid's spacing below it (the distance is 1-Lipschitz), so a certified
// interval must satisfy lower ≤ brute + spacing, upper ≥ brute, upper ≤ brute + spacing + tolerance.
// (The certifier's lower end may exceed the brute force's: it samples other points.)
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "boundlod/certify.h"
#include "boundlod/generate.h"
#include "certify/round.h"
#include "geom/test_rng.h"
#include "measure/closest_point.h"
#include "support/grid.h"

namespace boundlod {
namespace {

using geom::test::Rng;

constexpr int kGrid = 24;  // samples per triangle edge in the brute force

double brute_distance_to(Vec3 p, const Mesh& to) {
  double best = HUGE_VAL;
  for (const Tri& t : to.triangles) {
    const Vec3 q = measure::closest_point_on_triangle(p, to.positions[t[0]], to.positions[t[1]], to.positions[t[2]]);
    best = std::min(best, length(p - q));
  }
  return best;
}

struct Brute {
  double value = 0;    // max over the samples: ≤ the true h
  double spacing = 0;  // every point of `from` is within this of a sample: true h ≤ value + spacing
};

Brute brute_one_sided(const Mesh& from, const Mesh& to) {
  Brute b;
  for (const Tri& t : from.triangles) {
    const Vec3 a = from.positions[t[0]], e = from.positions[t[1]] - a, f = from.positions[t[2]] - a;
    b.spacing = std::max({b.spacing, length(e) / kGrid, length(f) / kGrid, length(f - e) / kGrid});
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; i + j <= kGrid; ++j) {
        const Vec3 p = a + (double(i) / kGrid) * e + (double(j) / kGrid) * f;
        b.value = std::max(b.value, brute_distance_to(p, to));
      }
  }
  return b;
}

Vec3 random_point(Rng& rng, double scale = 1) {
  return {rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale)};
}

enum class Kind { Random, Degenerate, Sliver, Coplanar, FarApart, Identical, Perturbed, Count };

// A soup of 1–6 triangles of the given kind (its second mesh built from the first by the caller).
Mesh random_soup(Rng& rng, Kind kind) {
  Mesh m;
  const int n = rng.integer(1, 6);
  for (int k = 0; k < n; ++k) {
    Vec3 a = random_point(rng), b = random_point(rng), c = random_point(rng);
    if (kind == Kind::Coplanar) a.z = b.z = c.z = 0;
    if (kind == Kind::Degenerate) {
      const int which = rng.integer(0, 2);
      if (which == 0) c = a;                                 // a repeated corner
      if (which == 1) c = a + rng.uniform(-2, 2) * (b - a);  // collinear
      if (which == 2) b = c = a;                             // a point
    }
    if (kind == Kind::Sliver) c = a + rng.uniform(0, 1) * (b - a) + 1e-7 * random_point(rng);
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    m.positions.insert(m.positions.end(), {a, b, c});
    m.triangles.push_back({base, base + 1, base + 2});
  }
  return m;
}

Mesh partner_of(Rng& rng, const Mesh& a, Kind kind) {
  Mesh b = random_soup(rng, kind == Kind::Identical || kind == Kind::Perturbed ? Kind::Random : kind);
  if (kind == Kind::FarApart)
    for (Vec3& p : b.positions) p = p + Vec3{100, 0, 0};
  if (kind == Kind::Identical) b = a;
  if (kind == Kind::Perturbed) {
    b = a;
    for (Vec3& p : b.positions) p = p + 0.01 * random_point(rng);
  }
  return b;
}

void expect_brackets(const Brute& brute, double lower, double upper, double tolerance, const char* what) {
  const double rounding = 1e-9;  // the brute force's own rounding, far above its real size
  EXPECT_LE(lower, brute.value + brute.spacing + rounding) << what;
  EXPECT_GE(upper, brute.value) << what;
  EXPECT_LE(upper, brute.value + brute.spacing + tolerance + rounding) << what;
}

// The inline rounding is std::nextafter(x, +∞) bit for bit: signs, zeros, subnormals, infinities.
TEST(Certify, RoundingUpIsNextafter) {
  Rng rng(97);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> xs{0.0,
                         -0.0,
                         kInf,
                         -kInf,
                         std::numeric_limits<double>::denorm_min(),
                         -std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::max(),
                         -std::numeric_limits<double>::max(),
                         std::numeric_limits<double>::min(),
                         1.0,
                         -1.0};
  for (int i = 0; i < 10000; ++i) {
    const double m = rng.uniform(-1, 1) * std::ldexp(1.0, static_cast<int>(rng.uniform(-1070, 1020)));
    xs.push_back(m);
  }
  for (double x : xs)
    EXPECT_EQ(std::bit_cast<uint64_t>(certify::up(x)), std::bit_cast<uint64_t>(std::nextafter(x, kInf))) << x;
  EXPECT_TRUE(std::isnan(certify::up(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Certify, RandomSoupsAreBracketedByTheBruteForce) {
  Rng rng(20);
  int pairs = 0;
  uint64_t splits = 0;
  for (int round = 0; round < 300; ++round)
    for (int k = 0; k < static_cast<int>(Kind::Count); ++k) {
      const Kind kind = static_cast<Kind>(k);
      const Mesh a = random_soup(rng, kind), b = partner_of(rng, a, kind);
      const double tol = round % 2 ? 1e-3 : 0;  // absolute, or the default 1 % of the value
      const CertifyOptions options{.tolerance = tol, .relative_tolerance = 0.01, .max_splits = 20'000'000};
      const CertifiedDistance d = certify_hausdorff(a, b, options);
      const Brute ab = brute_one_sided(a, b), ba = brute_one_sided(b, a);
      const Brute h{.value = std::max(ab.value, ba.value), .spacing = std::max(ab.spacing, ba.spacing)};
      const double allowed = tol > 0 ? tol : 0.01 * d.lower + 1e-12;
      ASSERT_TRUE(d.converged);
      EXPECT_LE(d.upper - d.lower, allowed);
      expect_brackets(h, d.lower, d.upper, allowed, "symmetric");
      // Each direction's interval holds too (the nearer one may be wider than the tolerance).
      EXPECT_LE(d.a_to_b_lower, ab.value + ab.spacing + 1e-9);
      EXPECT_GE(d.a_to_b_upper, ab.value);
      EXPECT_LE(d.b_to_a_lower, ba.value + ba.spacing + 1e-9);
      EXPECT_GE(d.b_to_a_upper, ba.value);

      const CertifiedDistance one = certify_one_sided(a, b, options);
      const double allowed_one = tol > 0 ? tol : 0.01 * one.lower + 1e-12;
      EXPECT_LE(one.upper - one.lower, allowed_one);
      expect_brackets(ab, one.lower, one.upper, allowed_one, "one-sided");
      EXPECT_EQ(one.b_to_a_upper, 0);

      // The decision form is never wrong: false below what the brute force reached, and it finds
      // the proof a little above the certified upper bound.
      if (h.value > 1e-6) {
        EXPECT_FALSE(certify_within(a, b, h.value * (1 - 1e-6), options));
      }
      EXPECT_TRUE(certify_within(a, b, d.upper * 1.02 + 1e-9, options));

      // Decide and measure: far below the truth it gives up (lower above the limit, and still ≤
      // the truth); above the certified value it measures; near the truth it decides either way,
      // soundly (or runs out of work, then proves nothing).
      const CertifyTarget target(b);
      for (const double limit : {h.value * 0.5, h.value * (1 - 1e-6), d.upper, d.upper * 1.02 + 1e-9}) {
        CertifyOptions o = options;
        o.max_splits = 2'000;  // near the truth a decision can take long: then it proves nothing
        o.give_up_above = limit;
        // Through b's mesh, or a prepared target (its allowances are for twice the coordinates).
        const CertifiedDistance g = round % 2 ? certify_hausdorff(a, b, o) : certify_hausdorff(a, target, o);
        EXPECT_LE(g.lower, h.value + h.spacing + 1e-9);
        if (g.exceeded) {
          EXPECT_GT(g.lower, limit);
        } else {
          EXPECT_GE(g.upper, h.value);
          if (g.converged) {
            EXPECT_LE(g.upper, limit) << "limit " << limit << " h " << h.value;
          }
        }
        if (h.value > 1e-6 && limit == h.value * 0.5) {
          EXPECT_TRUE(g.exceeded);
        }
        if (limit > d.upper) {
          EXPECT_FALSE(g.exceeded);
          EXPECT_TRUE(g.converged);
        }
      }
      splits += d.splits;
      ++pairs;
    }
  EXPECT_EQ(pairs, 300 * static_cast<int>(Kind::Count));
  EXPECT_GT(splits, 1000u);  // the bounds were earned by subdivision, not by the corners alone
}

TEST(Certify, IdenticalSurfacesAreAtRoundingDistance) {
  const Mesh torus = make_wrinkled_torus(24);
  const CertifiedDistance d = certify_hausdorff(torus, torus);
  EXPECT_EQ(d.lower, 0);
  EXPECT_GT(d.upper, 0);  // rounded outward even here
  EXPECT_LT(d.upper, 1e-12);
  EXPECT_TRUE(d.converged);
}

Mesh flat_grid(int n, double z) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back({double(i) / n, double(j) / n, z});
  test::add_grid_triangles(m, n);
  return m;
}

TEST(Certify, ParallelGridsAreExactlyTheirOffsetApart) {
  const Mesh a = flat_grid(8, 0), b = flat_grid(5, 0.25);
  const CertifiedDistance d = certify_hausdorff(a, b, {.tolerance = 1e-9});
  EXPECT_LE(d.lower, 0.25);
  EXPECT_GE(d.upper, 0.25);
  EXPECT_LE(d.upper - d.lower, 1e-9);
  EXPECT_TRUE(certify_within(a, b, 0.25 + 1e-6));
  EXPECT_FALSE(certify_within(a, b, 0.25 - 1e-6));
}

TEST(Certify, EmptySidesAreInfinitelyFarOrZero) {
  const Mesh grid = flat_grid(2, 0), empty;
  EXPECT_EQ(certify_hausdorff(grid, empty).upper, HUGE_VAL);
  EXPECT_EQ(certify_hausdorff(empty, grid).upper, HUGE_VAL);
  EXPECT_EQ(certify_one_sided(empty, grid).upper, 0);
  EXPECT_EQ(certify_hausdorff(empty, empty).upper, 0);
  EXPECT_FALSE(certify_within(grid, empty, 1e300));
}

// A coarse sphere against a fine one: the one-sided distances differ (the fine one's vertices
// bulge out of the coarse one's faces), and both are within the tolerance of the brute force.
TEST(Certify, CoarseAndFineSpheres) {
  const Mesh coarse = make_sphere(4, 8), fine = make_sphere(12, 24);
  const CertifiedDistance d = certify_hausdorff(coarse, fine);
  const Brute ab = brute_one_sided(coarse, fine), ba = brute_one_sided(fine, coarse);
  EXPECT_TRUE(d.converged);
  EXPECT_LE(d.upper - d.lower, 0.01 * d.lower);
  expect_brackets({.value = std::max(ab.value, ba.value), .spacing = std::max(ab.spacing, ba.spacing)}, d.lower,
                  d.upper, 0.01 * d.lower, "spheres");
  EXPECT_GT(d.splits, 0u);
}

// A CertifyTarget remembers the points that made earlier runs give up: one on a triangle of a
// counts again only while a still has that triangle, one on b always counts; and neither ever
// makes a run give up when the distance is within the limit.
TEST(Certify, TargetWitnessesDecideAgainOnlyWhereTheyStillLie) {
  const Mesh b = flat_grid(8, 0);
  auto lifted = [](Mesh m, uint32_t vertex, double z) {
    m.positions[vertex].z = z;
    return m;
  };
  const CertifyTarget target(b);
  CertifyOptions o;
  o.give_up_above = 0.05;
  // a's vertex 40 is 0.3 above b: the run gives up, and remembers a point near it.
  const Mesh a = lifted(flat_grid(8, 0), 40, 0.3);
  const CertifiedDistance first = certify_hausdorff(a, target, o);
  EXPECT_TRUE(first.exceeded);
  EXPECT_GT(first.lower, 0.05);
  // The same triangles near the peak, another change far from it: decided by the witness alone.
  const Mesh again = lifted(a, 0, 0.01);
  const CertifiedDistance second = certify_hausdorff(again, target, o);
  EXPECT_TRUE(second.exceeded);
  EXPECT_EQ(second.queries, 0u);  // no search at all
  EXPECT_GT(second.lower, 0.05);
  EXPECT_LE(second.lower, 0.3 + 1e-9);
  // The peak gone: the witness's triangles are gone too, and the distance is within the limit.
  const Mesh flat = lifted(flat_grid(8, 0), 0, 0.01);
  const CertifiedDistance third = certify_hausdorff(flat, target, o);
  EXPECT_FALSE(third.exceeded);
  EXPECT_TRUE(third.converged);
  EXPECT_LE(third.upper, 0.05);
  EXPECT_GE(third.upper, 0.01 * (1 - 1e-9));

  // A witness on b: a misses a corner of b (b's far corner is 1.0 from a's square).
  const Mesh half = [] {
    Mesh m = flat_grid(4, 0);
    for (Vec3& p : m.positions) p = 0.5 * p;
    return m;
  }();
  const CertifyTarget big(b);
  const CertifiedDistance miss = certify_hausdorff(half, big, o);
  EXPECT_TRUE(miss.exceeded);
  const CertifiedDistance miss_again = certify_hausdorff(lifted(half, 0, 0.01), big, o);
  EXPECT_TRUE(miss_again.exceeded);
  EXPECT_EQ(miss_again.queries, 0u);
  // b's own grid covers every point of b: nothing remembered may make it give up.
  const CertifiedDistance covered = certify_hausdorff(lifted(b, 0, 0.01), big, o);
  EXPECT_FALSE(covered.exceeded);
  EXPECT_LE(covered.upper, 0.05);
}

// A CertifyTarget also remembers the bounds proven per triangle of a, by its corners: the same
// triangle of a later a starts from its bound, wherever it is listed. b: a 16 × 16 grid of
// [0, 1]² with a hole (cells around (0.75, 0.5) left out); a: the square in four triangles, in
// b's plane, so b → a is 0 and h(a → b) is reached inside the right half's triangles, over the
// hole (never at a corner: every corner lies on b). The left half's triangles are at 0.
TEST(Certify, TargetProvenBoundsCountOnlyForTheSameCorners) {
  Mesh b = flat_grid(16, 0);
  std::erase_if(b.triangles, [&](const Tri& t) {
    const Vec3 c = (1.0 / 3) * (b.positions[t[0]] + b.positions[t[1]] + b.positions[t[2]]);
    return std::fabs(c.x - 0.75) < 0.15 && std::fabs(c.y - 0.5) < 0.15;
  });
  Mesh a;
  a.positions = {{0, 0, 0}, {0.5, 0, 0}, {0.5, 1, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}};
  const std::vector<Tri> left{{0, 1, 2}, {0, 2, 3}}, right{{1, 4, 5}, {1, 5, 2}};
  a.triangles = {left[0], left[1], right[0], right[1]};
  Mesh swapped = a;  // the right half's triangles at the left half's indices
  swapped.triangles = {right[0], right[1], left[0], left[1]};
  const Brute brute = brute_one_sided(a, b);
  EXPECT_GT(brute.value, 0.1);
  const CertifyOptions o{.tolerance = 1e-4};
  const CertifiedDistance plain = certify_hausdorff(swapped, b, o);
  expect_brackets(brute, plain.lower, plain.upper, 1e-4, "without a target");
  EXPECT_GT(plain.splits, 0u);

  const CertifyTarget target(b);
  const CertifiedDistance first = certify_hausdorff(a, target, o);
  expect_brackets(brute, first.lower, first.upper, 1e-4, "first");
  // The same triangles listed otherwise: their bounds follow their corners, not their indices
  // (by index, the right half would start from the left half's 0), and save the work.
  const CertifiedDistance second = certify_hausdorff(swapped, target, o);
  expect_brackets(brute, second.lower, second.upper, 1e-4, "the same triangles, swapped");
  EXPECT_LT(second.splits, plain.splits);
  // A triangle moved: its corners differ, nothing it had proven counts.
  Mesh moved = swapped;
  moved.positions[5].z = 0.3;  // lifts a corner of both right-half triangles
  const Brute brute_moved = brute_one_sided(moved, b);
  const CertifiedDistance third = certify_hausdorff(moved, target, o);
  EXPECT_GE(third.upper, brute_moved.value);
  EXPECT_GE(third.upper, certify_hausdorff(moved, b, o).lower);
}

// The input → LOD direction's bounds, kept by a target, hold against the next LOD only while it
// still has every LOD triangle their proofs used: a hole in the next LOD (its triangles gone)
// leaves the input's points under it far away, which bounds carried over regardless would hide.
TEST(Certify, TargetReverseBoundsNeedEveryTriangleTheirProofUsed) {
  const Mesh b = flat_grid(16, 0);    // the input
  const Mesh a = flat_grid(5, 0.01);  // an LOD over all of it, 0.01 above (corners off the input's)
  Mesh holed = a;                     // the same LOD less the triangles over a square
  std::erase_if(holed.triangles, [&](const Tri& t) {
    const Vec3 c = (1.0 / 3) * (holed.positions[t[0]] + holed.positions[t[1]] + holed.positions[t[2]]);
    return std::fabs(c.x - 0.5) < 0.2 && std::fabs(c.y - 0.5) < 0.2;
  });
  ASSERT_LT(holed.triangles.size(), a.triangles.size());
  auto brute = [&](const Mesh& lod) {
    const Brute there = brute_one_sided(lod, b), back = brute_one_sided(b, lod);
    return Brute{.value = std::max(there.value, back.value), .spacing = std::max(there.spacing, back.spacing)};
  };
  const CertifyOptions o{.tolerance = 1e-4};
  const CertifiedDistance plain = certify_hausdorff(a, b, o);
  expect_brackets(brute(a), plain.lower, plain.upper, 1e-4, "without a target");

  const CertifyTarget target(b);
  const CertifiedDistance first = certify_hausdorff(a, target, o);
  expect_brackets(brute(a), first.lower, first.upper, 1e-4, "first");
  // The same LOD again: every input triangle starts from its bound and needs no query.
  const CertifiedDistance again = certify_hausdorff(a, target, o);
  expect_brackets(brute(a), again.lower, again.upper, 1e-4, "again");
  EXPECT_LT(again.queries, first.queries / 4);
  // The holed LOD: the input's points under the hole are ~0.1 away, not 0.01.
  const Brute holed_brute = brute(holed);
  EXPECT_GT(holed_brute.value, 0.05);
  const CertifiedDistance third = certify_hausdorff(holed, target, o);
  expect_brackets(holed_brute, third.lower, third.upper, 1e-4, "holed");
  EXPECT_GT(third.b_to_a_upper, 0.05);
}

}  // namespace
}  // namespace boundlod
