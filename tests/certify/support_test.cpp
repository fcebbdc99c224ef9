// The supports a direction records (src/certify/branch_bound.h, Start::record_support) against a
// brute force: a bound proven with a set S of `to`'s triangles must hold against any mesh that
// still has all of S (the target memory's b → a seeds, src/certify/memory.h, rely on it). On
// random wavy sheets, fine over coarse and coarse over fine (so convexity, hinge and cover bounds
// and splits all occur), a random fifth of `to` is removed; every triangle of `from` whose support
// survived must still have its proven U ≥ the brute-force distance of its samples to what is left.
// Leaving the cover's triangles out of the support, recording one candidate instead of the
// hinge's pair, or no support for the first bounds makes it fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "brute_max.h"
#include "certify/branch_bound.h"
#include "certify/point_triangle.h"
#include "certify/triangle_tree.h"
#include "geom/test_rng.h"
#include "support/grid.h"

namespace boundlod {
namespace {

using geom::test::Rng;
using Key = std::array<double, 9>;

Key key_of(certify::Corners c) {
  std::sort(c.begin(), c.end(), [](const Vec3& x, const Vec3& y) {
    return x.x != y.x ? x.x < y.x : x.y != y.y ? x.y < y.y : x.z < y.z;
  });
  return {c[0].x, c[0].y, c[0].z, c[1].x, c[1].y, c[1].z, c[2].x, c[2].y, c[2].z};
}

// An n × n grid over [0, 1]², heights a random sum of two waves (amplitude `wave`) plus `lift`.
Mesh wavy_sheet(int n, double lift, double wave, Rng& rng) {
  const double fx = rng.uniform(1, 4), fy = rng.uniform(1, 4), px = rng.uniform(0, 6), py = rng.uniform(0, 6);
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      m.positions.push_back({x, y, lift + wave * (std::sin(fx * x + px) + std::cos(fy * y + py))});
    }
  test::add_grid_triangles(m, n);
  return m;
}

certify::Corners corners_of(const Mesh& m, const Tri& t) {
  return {m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]};
}

struct Checked {
  size_t roots = 0, covers = 0, splits = 0;
};

// One direction run to a 1 % tolerance with supports, then checked against `to` less a fifth.
Checked check_supports(const Mesh& from, const Mesh& to, Rng& rng) {
  double m = 0;
  for (const Mesh* mesh : {&from, &to})
    for (const Vec3& p : mesh->positions) m = std::max({m, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  const certify::TriangleTree tree(to, certify::absolute_error(m));
  const double slack = std::nextafter(4 * std::numeric_limits<double>::epsilon() * m + 1e-300, HUGE_VAL);
  certify::Direction d(from, tree, slack, {.record_support = true});
  for (;;) {
    const double threshold = d.lower() * 1.01;
    if (!(d.top() > threshold)) break;
    d.refine_top(threshold);
  }
  const std::vector<double> upper = d.root_uppers();
  Mesh left = to;
  std::erase_if(left.triangles, [&](const Tri&) { return rng.uniform() < 0.2; });
  std::set<Key> kept;
  for (const Tri& t : left.triangles) kept.insert(key_of(corners_of(left, t)));
  std::vector<uint8_t> intact(from.triangles.size(), 1);
  std::vector<uint8_t> has_support(from.triangles.size(), 0);
  for (const certify::Direction::Support& s : d.support()) {
    has_support[s.root] = 1;
    if (!kept.count(key_of(tree.corners(s.to)))) intact[s.root] = 0;
  }
  Checked c{.roots = 0, .covers = d.covers(), .splits = d.splits()};
  for (uint32_t i = 0; i < from.triangles.size(); ++i) {
    EXPECT_TRUE(has_support[i]) << "triangle " << i << " has a bound " << upper[i] << " proven with nothing";
    if (!intact[i] || !has_support[i]) continue;
    ++c.roots;
    const double brute = test::brute_max(corners_of(from, from.triangles[i]), left, 12);
    EXPECT_GE(upper[i], brute) << "triangle " << i << ": its support is all there, its bound is not";
  }
  return c;
}

TEST(CertifySupport, EveryBoundHoldsAgainstAnyMeshThatKeepsItsSupport) {
  Rng rng(2026);
  Checked total;
  for (int round = 0; round < 12; ++round) {
    const bool fine_over_coarse = round % 2 == 0;
    const Mesh fine = wavy_sheet(12, 0, 0.03, rng), coarse = wavy_sheet(5, rng.uniform(-0.02, 0.02), 0.03, rng);
    const Checked c = fine_over_coarse ? check_supports(fine, coarse, rng) : check_supports(coarse, fine, rng);
    total.roots += c.roots, total.covers += c.covers, total.splits += c.splits;
  }
  // The work done: bounds of every kind were checked against what was left.
  EXPECT_GT(total.roots, 300u);
  EXPECT_GT(total.covers, 50u);
  EXPECT_GT(total.splits, 10u);
}

}  // namespace
}  // namespace boundlod
