// The hinge bound (src/certify/hinge.h) against a brute force: random pieces over random pairs
// of triangles sharing an edge (folded either way, oriented alike or not, slivers), each piece
// sampled on a fine grid with every sample's exact distance to both triangles (the referee's
// closest point). The samples' maximum is ≤ the true max over the piece, so a bound below it is
// wrong; and a piece lying on the two triangles (a flat hinge) must get a bound near 0, which
// fails when a part is measured against the wrong triangle or the cut points are left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "brute_max.h"
#include "certify/hinge.h"
#include "certify/point_triangle.h"
#include "certify/triangle_tree.h"
#include "geom/test_rng.h"
#include "measure/closest_point.h"

namespace boundlod {
namespace {

using geom::test::Rng;

constexpr int kGrid = 24;

double brute_max(const certify::Corners& p, const Mesh& to) { return test::brute_max(p, to, kGrid); }

Vec3 random_point(Rng& rng, double s) { return {rng.uniform(-s, s), rng.uniform(-s, s), rng.uniform(-s, s)}; }

// Two triangles on the edge (0,0,0)–(1,0,0): one in the plane z = 0 toward −y, the other bent
// by `angle` about the edge; the second one's winding agrees with the first or not.
Mesh hinge(double angle, bool agree, double reach) {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.4, -reach, 0}, {0.6, reach * std::cos(angle), reach * std::sin(angle)}};
  m.triangles = {{0, 2, 1}, agree ? Tri{0, 1, 3} : Tri{1, 0, 3}};
  return m;
}

double cut_slack(const Mesh& m, const certify::Corners& p) {
  double big = 0;
  for (const Vec3& v : m.positions) big = std::max({big, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  for (const Vec3& v : p) big = std::max({big, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  return 8 * std::numeric_limits<double>::epsilon() * big + std::numeric_limits<double>::min();
}

double bound_of(const Mesh& m, const certify::Corners& p) {
  double big = 1;
  for (const Vec3& v : p) big = std::max({big, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  const certify::TriangleTree tree(m, certify::absolute_error(big));
  // Two triangles make one leaf: slots 0 and 1 are the mesh's triangles in order.
  return certify::hinge_upper(p, tree, 0, 1, cut_slack(m, p));
}

TEST(HingeBound, NeverBelowTheBruteForce) {
  Rng rng(31);
  int bounded = 0, total = 0;
  for (int round = 0; round < 1500; ++round) {
    const double angle = rng.uniform(-3.0, 3.0);
    const Mesh m = hinge(angle, rng.integer(0, 1) == 1, rng.uniform(0.05, 2));
    // Pieces near the edge (the case the bound is for), some far, some slivers.
    const double spread = rng.uniform(0.05, 1.5);
    certify::Corners p{Vec3{rng.uniform(0, 1), 0, 0} + random_point(rng, spread),
                       Vec3{rng.uniform(0, 1), 0, 0} + random_point(rng, spread),
                       Vec3{rng.uniform(0, 1), 0, 0} + random_point(rng, spread)};
    if (round % 7 == 0) p[2] = p[0] + rng.uniform(0, 1) * (p[1] - p[0]) + 1e-9 * random_point(rng, 1);
    const double u = bound_of(m, p);
    ++total;
    if (!std::isfinite(u)) continue;
    ++bounded;
    EXPECT_GE(u, brute_max(p, m)) << "round " << round;
  }
  EXPECT_EQ(total, 1500);
  EXPECT_GT(bounded, 1000);  // the bound is given for most pairs, not only in easy cases
}

TEST(HingeBound, APieceOnAFlatHingeIsAtDistanceZero) {
  Rng rng(32);
  int cut = 0;
  for (int round = 0; round < 500; ++round) {
    const Mesh m = hinge(0, rng.integer(0, 1) == 1, 1.0);  // flat: the two triangles tile a quad
    // A piece inside the quad's inner part, across the edge y = 0.
    auto inside = [&] { return Vec3{rng.uniform(0.35, 0.65), rng.uniform(-0.3, 0.3), 0}; };
    const certify::Corners p{inside(), inside(), inside()};
    const bool crosses = std::min({p[0].y, p[1].y, p[2].y}) < 0 && std::max({p[0].y, p[1].y, p[2].y}) > 0;
    cut += crosses;
    const double u = bound_of(m, p);
    ASSERT_TRUE(std::isfinite(u));
    EXPECT_LT(u, 1e-12) << "round " << round;
  }
  EXPECT_GT(cut, 200);
}

TEST(HingeBound, TrianglesWithoutASharedEdgeGiveNoBound) {
  Mesh m = hinge(0.5, true, 1.0);
  m.positions.push_back({5, 5, 5});
  m.triangles[1] = {0, 3, 4};  // shares one corner only
  const certify::Corners p{Vec3{0.5, -0.1, 0}, {0.5, 0.1, 0}, {0.6, 0, 0.01}};
  EXPECT_TRUE(std::isinf(bound_of(m, p)));
}

}  // namespace
}  // namespace boundlod
