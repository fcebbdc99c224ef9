// The sampled Hausdorff distance on configurations whose distance is known exactly.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <limits>

#include "boundlod/generate.h"
#include "boundlod/measure.h"
#include "support/grid.h"

namespace boundlod {
namespace {

Mesh flat_grid(int n, double z, double size = 1, double x0 = 0, double y0 = 0) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.push_back({x0 + size * i / n, y0 + size * j / n, z});
  test::add_grid_triangles(m, n);
  return m;
}

Mesh scaled(Mesh m, double s) {
  for (Vec3& p : m.positions) p = s * p;
  return m;
}

const HausdorffOptions kFast{.sampling = {.samples = 20'000}};

TEST(Hausdorff, ParallelGridsOffsetByPointThree) {
  HausdorffResult r = measure_hausdorff(flat_grid(10, 0), flat_grid(7, 0.3), kFast);
  EXPECT_NEAR(r.a_to_b, 0.3, 1e-12);
  EXPECT_NEAR(r.b_to_a, 0.3, 1e-12);
  EXPECT_NEAR(r.hausdorff, 0.3, 1e-12);
  EXPECT_NEAR(r.bbox_diagonal, std::sqrt(2 + 0.09), 1e-12);
}

TEST(Hausdorff, MeshAgainstItselfIsZero) {
  Mesh torus = make_wrinkled_torus(30);
  HausdorffResult r = measure_hausdorff(torus, torus, kFast);
  EXPECT_LT(r.hausdorff, 1e-14);  // samples are recomputed points of the surface: rounding only
  EXPECT_GT(r.a_samples, 20'000u);
}

// Two UV spheres of radius 1 and 1.1 with the same tessellation. Every point of the inner one is
// within 1 of the origin, so each outer vertex (radius 1.1) is ≥ 0.1 from it, and exactly 0.1
// from the matching inner vertex: b_to_a = 0.1, reached at the (always sampled) vertices. The
// other direction is a little less than 0.1 (an inner vertex is nearer to the outer flat faces
// than to the outer vertex), by a tessellation-sized amount.
TEST(Hausdorff, SpheresOfRadiusOneAndOnePointOne) {
  Mesh inner = make_sphere(48, 96), outer = scaled(inner, 1.1);
  HausdorffResult r = measure_hausdorff(inner, outer, {.sampling = {.samples = 200'000}});
  EXPECT_NEAR(r.b_to_a, 0.1, 1e-12);
  EXPECT_NEAR(r.hausdorff, 0.1, 1e-12);
  EXPECT_LE(r.a_to_b, 0.1 + 1e-12);
  EXPECT_GT(r.a_to_b, 0.099);
  EXPECT_NEAR(r.bbox_diagonal, 2.2 * std::sqrt(3.0), 0.01);
  RecordProperty("a_to_b", std::to_string(r.a_to_b));
}

// Different tessellations of the two spheres: the measured distance is 0.1 up to the chordal
// deviation of the coarser mesh (1 − cos(π/48) ≈ 0.002 here).
TEST(Hausdorff, SpheresWithDifferentTessellations) {
  Mesh inner = make_sphere(48, 96), outer = scaled(make_sphere(40, 80), 1.1);
  HausdorffResult r = measure_hausdorff(inner, outer, kFast);
  EXPECT_NEAR(r.hausdorff, 0.1, 0.004);
}

TEST(Hausdorff, IsOneSided) {
  // A small patch inside a big grid: every point of the patch is on the grid, but the grid's far
  // corner (0, 0) is √2·0.4 from the patch's nearest corner (0.4, 0.4).
  Mesh patch = flat_grid(4, 0, 0.2, 0.4, 0.4), big = flat_grid(20, 0);
  HausdorffResult r = measure_hausdorff(patch, big, kFast);
  EXPECT_LT(r.a_to_b, 1e-14);
  EXPECT_NEAR(r.b_to_a, std::sqrt(2.0) * 0.4, 1e-12);
  EXPECT_EQ(r.hausdorff, r.b_to_a);
  HausdorffResult swapped = measure_hausdorff(big, patch, kFast);
  EXPECT_EQ(swapped.a_to_b, r.b_to_a);
  EXPECT_EQ(swapped.b_to_a, r.a_to_b);
  EXPECT_EQ(swapped.bbox_diagonal, r.bbox_diagonal);
}

TEST(Hausdorff, SamplesIncludeVerticesMidpointsAndCentroids) {
  Mesh grid = flat_grid(3, 0);
  std::vector<Vec3> s = sample_surface(grid, {.samples = 100});
  EXPECT_EQ(s.size(), 16u + 4u * 18u + 100u);
  // A grid with an unreferenced vertex far away: it is not part of the surface.
  grid.positions.push_back({9, 9, 9});
  EXPECT_EQ(sample_surface(grid, {.samples = 100}).size(), s.size());
}

TEST(Hausdorff, SamplingIsAreaProportionalAndOnTheSurface) {
  // Two unit squares, one subdivided 10×10 times finer: the sample counts per square match areas.
  Mesh m = flat_grid(1, 0);
  Mesh fine = flat_grid(10, 0, 1, 2, 0);
  auto base = static_cast<uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), fine.positions.begin(), fine.positions.end());
  for (const Tri& t : fine.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  std::vector<Vec3> s = sample_surface(m, {.samples = 10'000, .seed = 5});
  std::size_t fixed = m.positions.size() + 4 * m.triangles.size(), left = 0;
  for (std::size_t i = fixed; i < s.size(); ++i) {
    ASSERT_EQ(s[i].z, 0);
    ASSERT_TRUE(s[i].x >= 0 && s[i].x <= 3 && s[i].y >= 0 && s[i].y <= 1);
    left += s[i].x <= 1;
  }
  EXPECT_EQ(s.size() - fixed, 10'000u);
  EXPECT_NEAR(static_cast<double>(left), 5000, 1);
}

TEST(Hausdorff, IsDeterministicAcrossThreadCounts) {
  Mesh a = make_terrain(40, 0.2, 1), b = make_terrain(25, 0.2, 2);
  HausdorffResult many = measure_hausdorff(a, b, kFast);
  HausdorffResult one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = measure_hausdorff(a, b, kFast);
  }
  EXPECT_EQ(many.a_to_b, one.a_to_b);
  EXPECT_EQ(many.b_to_a, one.b_to_a);
  EXPECT_EQ(many.a_worst, one.a_worst);
  EXPECT_EQ(many.b_worst, one.b_worst);
  HausdorffResult other_seed = measure_hausdorff(a, b, {.sampling = {.samples = 20'000, .seed = 2}});
  EXPECT_NEAR(other_seed.hausdorff, many.hausdorff, 0.02 * many.hausdorff);
}

TEST(Hausdorff, EmptyMeshes) {
  Mesh grid = flat_grid(2, 0);
  HausdorffResult r = measure_hausdorff(grid, Mesh{}, kFast);
  EXPECT_EQ(r.a_to_b, std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.b_to_a, 0);
  EXPECT_EQ(measure_hausdorff(Mesh{}, Mesh{}, kFast).hausdorff, 0);
}

TEST(DistanceFromPoints, ReportsMaxWorstAndMean) {
  Mesh grid = flat_grid(4, 0);
  std::vector<Vec3> pts{{0.5, 0.5, 0.1}, {0.2, 0.3, -0.4}, {0.9, 0.1, 0.4}, {2, 0.5, 0}};
  PointsDistance d = distance_from_points(pts, grid);
  EXPECT_DOUBLE_EQ(d.max, 1.0);
  EXPECT_EQ(d.worst, 3u);
  EXPECT_DOUBLE_EQ(d.mean, (0.1 + 0.4 + 0.4 + 1.0) / 4);
  EXPECT_EQ(distance_from_points({}, grid).max, 0);
}

TEST(MergeParts, AppliesTransformsAndOffsetsIndices) {
  Scene scene;
  Part plain, moved;
  plain.mesh = moved.mesh = flat_grid(1, 0);
  scene.parts.push_back(plain);
  moved.transform = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 10, 20, 30, 1};  // scale 2, then translate
  scene.parts.push_back(moved);
  Mesh m = merge_parts(scene);
  ASSERT_EQ(m.positions.size(), 8u);
  ASSERT_EQ(m.triangles.size(), 4u);
  EXPECT_EQ(m.positions[7], (Vec3{12, 22, 30}));
  EXPECT_EQ(m.triangles[2][0], 4u);
}

}  // namespace
}  // namespace boundlod
