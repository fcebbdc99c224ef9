#include <gtest/gtest.h>

#include "io_test_util.h"

namespace boundlod::test {
namespace {

TEST(ObjRead, NoGroupsGivesOnePartNamedAfterTheFile) {
  auto path = write_file(temp_dir(), "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Scene s = read_scene(path);
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].name, "tri");
  EXPECT_EQ(s.parts[0].mesh.triangles, tris({{0, 1, 2}}));
  EXPECT_EQ(s.parts[0].mesh.positions[1], (Vec3{1, 0, 0}));
}

TEST(ObjRead, GroupsBecomePartsWithTheirOwnVertices) {
  auto path = write_file(temp_dir(), "two.obj",
                         "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nv 6 5 5\nv 5 6 5\n"
                         "g left\nf 1 2 3\no right\nf 4 5 6\n");
  Scene s = read_scene(path);
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_EQ(s.parts[0].name, "left");
  EXPECT_EQ(s.parts[1].name, "right");
  ASSERT_EQ(s.parts[1].mesh.positions.size(), 3u);
  EXPECT_EQ(s.parts[1].mesh.positions[0], (Vec3{5, 5, 5}));
  EXPECT_EQ(s.parts[1].mesh.triangles, tris({{0, 1, 2}}));
}

TEST(ObjRead, QuadsAndPolygonsAreFanTriangulated) {
  auto path = write_file(temp_dir(), "poly.obj",
                         "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4 5\n");
  EXPECT_EQ(read_scene(path).parts[0].mesh.triangles, tris({{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
}

TEST(ObjRead, NegativeIndicesCountBack) {
  auto path = write_file(temp_dir(), "neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  EXPECT_EQ(read_scene(path).parts[0].mesh.triangles, tris({{0, 1, 2}}));
}

TEST(ObjRead, UvsAndNormalsArePerCorner) {
  auto path = write_file(temp_dir(), "attr.obj",
                         "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\nvn 0 0 1\n"
                         "f 1/1/1 2/2/1 3/3/1\nf 2/4/1 4/2/1 3/3/1\n");
  const Mesh m = read_scene(path).parts[0].mesh;
  ASSERT_TRUE(m.has_uvs() && m.has_normals());
  EXPECT_EQ(m.uv_triangles, tris({{0, 1, 2}, {3, 1, 2}}));
  EXPECT_EQ(m.uvs[3], (Vec2{0.5, 0.5}));
  EXPECT_EQ(m.normal_triangles, tris({{0, 0, 0}, {0, 0, 0}}));
  EXPECT_EQ(m.normals[0], (Vec3{0, 0, 1}));
}

TEST(ObjRead, MaterialsComeFromTheMtlAndSplitGroups) {
  auto dir = temp_dir();
  write_file(dir, "box.mtl", "newmtl red\nKd 1 0 0\nmap_Kd red.png\nnewmtl blue\nKd 0 0 1\n");
  auto path = write_file(dir, "box.obj",
                         "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                         "g lid\nusemtl red\nf 1 2 3\nusemtl blue\nf 2 4 3\nusemtl red\nf 1 3 4\n");
  Scene s = read_scene(path);
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_EQ(s.parts[0].name, "lid");
  EXPECT_EQ(s.parts[0].material, "red");
  EXPECT_EQ(s.parts[0].mesh.triangles.size(), 2u);
  EXPECT_EQ(s.parts[1].material, "blue");
  ASSERT_EQ(s.materials.size(), 2u);
  const Material& red = s.materials[0].name == "red" ? s.materials[0] : s.materials[1];
  EXPECT_EQ(red.base_color[0], 1.0);
  EXPECT_EQ(red.base_color[2], 0.0);
  EXPECT_EQ(red.base_color_texture, "red.png");
}

TEST(ObjRead, MissingMtlIsAWarningAndKeepsMaterialNames) {
  auto path = write_file(temp_dir(), "lost.obj", "mtllib nowhere.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl gold\nf 1 2 3\n");
  std::vector<std::string> warnings;
  ReadOptions o;
  o.warnings = &warnings;
  Scene s = read_scene(path, o);
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].material, "gold");
  EXPECT_TRUE(s.materials.empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_CONTAINS(warnings[0], "nowhere.mtl");
}

TEST(ObjRead, UsemtlWithoutMtllibKeepsTheName) {
  auto path = write_file(temp_dir(), "bare.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl steel\nf 1 2 3\n");
  Scene s = read_scene(path);
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].material, "steel");
}

TEST(ObjErrors, FaceIndexOutOfRangeNamesTheLine) {
  auto path = write_file(temp_dir(), "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  const std::string msg = read_error(path);
  EXPECT_CONTAINS(msg, "bad.obj: line 5");
  EXPECT_CONTAINS(msg, "vertex index 4 out of range");
}

TEST(ObjErrors, NegativeIndexBeforeTheStart) {
  const std::string msg = read_error(write_file(temp_dir(), "back.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n"));
  EXPECT_CONTAINS(msg, "back.obj: line 3");
  EXPECT_CONTAINS(msg, "out of range");
}

TEST(ObjErrors, ZeroIndex) {
  const std::string msg = read_error(write_file(temp_dir(), "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"));
  EXPECT_CONTAINS(msg, "zero.obj: line 4");
}

TEST(ObjErrors, UvIndexOutOfRange) {
  const std::string msg =
      read_error(write_file(temp_dir(), "uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/2\n"));
  EXPECT_CONTAINS(msg, "uv.obj: line 5");
  EXPECT_CONTAINS(msg, "texture coordinate index 2");
}

TEST(ObjErrors, NanCoordinateNamesTheVertex) {
  const std::string msg = read_error(write_file(temp_dir(), "nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_CONTAINS(msg, "nan.obj: line 2");
  EXPECT_CONTAINS(msg, "vertex 1: non-finite");
}

TEST(ObjErrors, InfCoordinate) {
  const std::string msg = read_error(write_file(temp_dir(), "inf.obj", "v 0 0 0\nv 1 0 -inf\n"));
  EXPECT_CONTAINS(msg, "inf.obj: line 2");
}

}  // namespace
}  // namespace boundlod::test
