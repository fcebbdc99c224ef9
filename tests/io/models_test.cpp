// Real models from ../shared/models (skipped when absent); counts from models/README.md.
#include <gtest/gtest.h>

#include "io_test_util.h"

namespace boundlod::test {
namespace {

size_t triangle_count(const Scene& s) {
  size_t n = 0;
  for (const Part& p : s.parts) n += p.mesh.triangles.size();
  return n;
}

TEST(RealModels, BunnyIsOnePartWithUnreferencedVerticesDropped) {
  BOUNDLOD_REQUIRE_MODEL(path, "stanford-bunny.obj");
  Scene s = read_scene(path);
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].mesh.positions.size(), 34834u);
  EXPECT_EQ(s.parts[0].mesh.triangles.size(), 69451u);
}

TEST(RealModels, SpotHasUvs) {
  BOUNDLOD_REQUIRE_MODEL(path, "spot/spot_triangulated.obj");
  Scene s = read_scene(path);
  EXPECT_EQ(triangle_count(s), 5856u);
  for (const Part& p : s.parts) EXPECT_TRUE(p.mesh.has_uvs());
}

TEST(RealModels, SuzanneQuadsAreTriangulated) {
  BOUNDLOD_REQUIRE_MODEL(path, "suzanne.obj");
  EXPECT_EQ(triangle_count(read_scene(path)), 968u);
}

TEST(RealModels, TeapotTriangleCount) {
  BOUNDLOD_REQUIRE_MODEL(path, "teapot.obj");
  EXPECT_EQ(triangle_count(read_scene(path)), 6320u);
}

TEST(RealModels, BunnyRoundTripsThroughPly) {
  BOUNDLOD_REQUIRE_MODEL(path, "stanford-bunny.obj");
  Scene s = read_scene(path);
  auto out = temp_dir() / "bunny.ply";
  write_scene(out, s);
  Scene back = read_scene(out);
  ASSERT_EQ(back.parts.size(), 1u);
  EXPECT_EQ(back.parts[0].mesh.triangles, s.parts[0].mesh.triangles);
}

}  // namespace
}  // namespace boundlod::test
