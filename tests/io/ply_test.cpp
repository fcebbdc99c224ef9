#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.h"

namespace boundlod::test {
namespace {

const std::string kQuadAscii =
    "ply\nformat ascii 1.0\ncomment a unit square\nelement vertex 4\n"
    "property float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";

ReadOptions no_weld() {
  ReadOptions o;
  o.weld = false;
  return o;
}

TEST(PlyRead, AsciiQuadIsFanTriangulated) {
  auto path = write_file(temp_dir(), "quad.ply", kQuadAscii);
  Scene s = read_scene(path);
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].name, "quad");
  const Mesh& m = s.parts[0].mesh;
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[2], (Vec3{1, 1, 0}));
  EXPECT_EQ(m.triangles, tris({{0, 1, 2}, {0, 2, 3}}));
  EXPECT_FALSE(m.has_uvs() || m.has_normals() || m.has_colors());
}

TEST(PlyRead, BigFaceIsFanTriangulated) {
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 6\nproperty double x\nproperty double y\nproperty double z\n"
      "element face 1\nproperty list int uint vertex_index\nend_header\n"
      "1 0 0\n0.5 0.8 0\n-0.5 0.8 0\n-1 0 0\n-0.5 -0.8 0\n0.5 -0.8 0\n6 0 1 2 3 4 5\n";
  Scene s = read_scene(write_file(temp_dir(), "hex.ply", ply));
  EXPECT_EQ(s.parts[0].mesh.triangles, tris({{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}}));
}

// The same two-triangle mesh as binary, with `double` z first and `short` y: any order and type.
std::string binary_ply(bool big_endian) {
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty double z\nproperty float32 x\nproperty int16 y\n"
                  "property uint8 flags\nelement face 2\nproperty uint32 tag\n"
                  "property list uint16 int32 vertex_indices\nend_header\n";
  const double xs[4] = {0, 1, 1, 0}, ys[4] = {0, 0, 1, 1};
  for (int i = 0; i < 4; ++i) {
    put<double>(s, 0.25 * i, big_endian);
    put<float>(s, static_cast<float>(xs[i]), big_endian);
    put<int16_t>(s, static_cast<int16_t>(ys[i]), big_endian);
    put<uint8_t>(s, 7);
  }
  const int32_t faces[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (auto& f : faces) {
    put<uint32_t>(s, 99, big_endian);
    put<uint16_t>(s, 3, big_endian);
    for (int32_t v : f) put<int32_t>(s, v, big_endian);
  }
  return s;
}

void expect_binary_mesh(const Mesh& m) {
  ASSERT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.positions[1], (Vec3{1, 0, 0.25}));
  EXPECT_EQ(m.positions[3], (Vec3{0, 1, 0.75}));
  EXPECT_EQ(m.triangles, tris({{0, 1, 2}, {0, 2, 3}}));
}

TEST(PlyRead, BinaryLittleEndianAnyPropertyOrderAndTypes) {
  expect_binary_mesh(read_scene(write_file(temp_dir(), "le.ply", binary_ply(false))).parts[0].mesh);
}

TEST(PlyRead, BinaryBigEndianAnyPropertyOrderAndTypes) {
  expect_binary_mesh(read_scene(write_file(temp_dir(), "be.ply", binary_ply(true))).parts[0].mesh);
}

TEST(PlyRead, ExtraElementsAndListsAreSkippedInBinary) {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement material 2\nproperty list uchar float coeffs\n"
      "property uchar id\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property list uchar uchar junk\nelement face 1\nproperty list uchar float texcoord\n"
      "property list uchar int vertex_indices\nproperty int flags\nelement edge 2\nproperty int a\n"
      "property int b\nend_header\n";
  for (int m = 0; m < 2; ++m) {
    put<uint8_t>(s, static_cast<uint8_t>(m + 1));
    for (int k = 0; k <= m; ++k) put<float>(s, 1.5f);
    put<uint8_t>(s, 5);
  }
  const float v[3][3] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  for (auto& p : v) {
    for (float c : p) put<float>(s, c);
    put<uint8_t>(s, 2);
    put<uint8_t>(s, 1);
    put<uint8_t>(s, 1);
  }
  put<uint8_t>(s, 6);
  for (int k = 0; k < 6; ++k) put<float>(s, 0.5f);
  put<uint8_t>(s, 3);
  for (int i : {2, 1, 0}) put<int32_t>(s, i);
  put<int32_t>(s, -5);
  for (int k = 0; k < 4; ++k) put<int32_t>(s, k);
  const Mesh m = read_scene(write_file(temp_dir(), "extra.ply", s)).parts[0].mesh;
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], (Vec3{0, 2, 0}));
  EXPECT_EQ(m.triangles, tris({{2, 1, 0}}));
}

TEST(PlyRead, TristripsRestartAndAlternateOrientation) {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 9\nproperty float x\nproperty float y\nproperty float z\n"
      "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  for (int i = 0; i < 9; ++i) s += std::to_string(i) + " " + std::to_string(i % 2) + " 0\n";
  s += "12 0 1 2 3 4 -1 5 6 7 -1 8 8\n";
  const Mesh m = read_scene(write_file(temp_dir(), "strip.ply", s), no_weld()).parts[0].mesh;
  EXPECT_EQ(m.triangles, tris({{0, 1, 2}, {2, 1, 3}, {2, 3, 4}, {5, 6, 7}}));
}

TEST(PlyRead, TristripsDropDegenerateJoinTriangles) {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "element tristrips 1\nproperty list int int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 1 0\n6 0 1 2 2 3 4\n";
  const Mesh m = read_scene(write_file(temp_dir(), "degenerate.ply", s), no_weld()).parts[0].mesh;
  // Strip positions 0..3 give (0 1 2), (2 1 2)x, (2 2 3)x, (3 2 4): the parity keeps counting.
  EXPECT_EQ(m.triangles, tris({{0, 1, 2}, {3, 2, 4}}));
}

TEST(PlyRead, VertexAttributesBecomePerCorner) {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "property float s\nproperty float t\nproperty float nx\nproperty float ny\nproperty float nz\n"
      "property float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n"
      "255 0 51 0 0 0 0 1 0 0 0\n0 255 0 1 0 0 0 1 1 0 0\n0 0 255 0 1 0 0 1 0 1 0\n3 0 1 2\n";
  const Mesh m = read_scene(write_file(temp_dir(), "attr.ply", s)).parts[0].mesh;
  ASSERT_TRUE(m.has_uvs() && m.has_normals() && m.has_colors());
  EXPECT_EQ(m.uv_triangles, m.triangles);
  EXPECT_EQ(m.uvs[1], (Vec2{1, 0}));
  EXPECT_EQ(m.normals[2], (Vec3{0, 0, 1}));
  EXPECT_DOUBLE_EQ(m.colors[0].z, 0.2);
  EXPECT_EQ(m.colors[0].w, 1.0);
  EXPECT_EQ(m.positions[1], (Vec3{1, 0, 0}));
}

std::string binary_header(int vertices, int faces) {
  return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

TEST(PlyErrors, TruncatedBinaryNamesByteAndElement) {
  std::string s = binary_header(3, 1);
  for (int i = 0; i < 9; ++i) put<float>(s, 1.0f);
  put<uint8_t>(s, 3);
  put<int32_t>(s, 0);
  put<int32_t>(s, 1);  // the third index is missing
  const std::string msg = read_error(write_file(temp_dir(), "cut.ply", s));
  EXPECT_CONTAINS(msg, "cut.ply");
  EXPECT_CONTAINS(msg, "face 0");
  EXPECT_CONTAINS(msg, "byte " + std::to_string(binary_header(3, 1).size() + 36));
  EXPECT_CONTAINS(msg, "truncated");
}

TEST(PlyErrors, HeaderCountsBeyondFileSizeNameTheElementLine) {
  std::string s = binary_header(3, 0);
  for (int i = 0; i < 7; ++i) put<float>(s, 1.0f);
  const std::string msg = read_error(write_file(temp_dir(), "short.ply", s));
  EXPECT_CONTAINS(msg, "short.ply: line 3");
  EXPECT_CONTAINS(msg, "header claims 3 vertex elements");
}

TEST(PlyErrors, IndexOutOfRangeNamesFace) {
  std::string s = binary_header(3, 2);
  for (int i = 0; i < 9; ++i) put<float>(s, static_cast<float>(i));
  for (int f = 0; f < 2; ++f) {
    put<uint8_t>(s, 3);
    for (int v : {0, 1, f == 1 ? 3 : 2}) put<int32_t>(s, v);
  }
  const std::string msg = read_error(write_file(temp_dir(), "range.ply", s));
  EXPECT_CONTAINS(msg, "range.ply");
  EXPECT_CONTAINS(msg, "face 1");
  EXPECT_CONTAINS(msg, "vertex index 3 out of range");
}

TEST(PlyErrors, NegativeIndexInFaceIsOutOfRange) {
  std::string s = kQuadAscii;
  s.replace(s.find("4 0 1 2 3"), 9, "4 0 1 -1 3");
  const std::string msg = read_error(write_file(temp_dir(), "neg.ply", s));
  EXPECT_CONTAINS(msg, "line 15 (face 0)");
  EXPECT_CONTAINS(msg, "out of range");
}

TEST(PlyErrors, NanCoordinateNamesVertex) {
  std::string s = kQuadAscii;
  s.replace(s.find("1 1 0"), 5, "1 nan 0");
  const std::string msg = read_error(write_file(temp_dir(), "nan.ply", s));
  EXPECT_CONTAINS(msg, "nan.ply: line 13 (vertex 2)");
  EXPECT_CONTAINS(msg, "non-finite");
}

TEST(PlyErrors, InfCoordinateInBinaryNamesVertex) {
  std::string s = binary_header(2, 0);
  for (int i = 0; i < 5; ++i) put<float>(s, 0.0f);
  put<float>(s, INFINITY);
  const std::string msg = read_error(write_file(temp_dir(), "inf.ply", s));
  EXPECT_CONTAINS(msg, "vertex 1");
  EXPECT_CONTAINS(msg, "non-finite z");
}

TEST(PlyErrors, AsciiTooFewLinesForHeaderCounts) {
  std::string s = kQuadAscii;
  s.replace(s.find("element face 1"), 14, "element face 3");
  const std::string msg = read_error(write_file(temp_dir(), "few.ply", s));
  EXPECT_CONTAINS(msg, "few.ply");
  EXPECT_CONTAINS(msg, "face 1");
  EXPECT_CONTAINS(msg, "end of file");
}

TEST(PlyErrors, AbsurdCountIsRejectedBeforeAllocating) {
  std::string s = binary_header(0, 0);
  s.replace(s.find("vertex 0"), 8, "vertex 4000000000");
  s += std::string(1000, '\0');
  const std::string msg = read_error(write_file(temp_dir(), "huge.ply", s));
  EXPECT_CONTAINS(msg, "huge.ply: line 3");
  EXPECT_CONTAINS(msg, "4000000000 vertex");
}

TEST(PlyErrors, UnknownPropertyType) {
  std::string s = kQuadAscii;
  s.replace(s.find("property float y"), 16, "property quad y");
  const std::string msg = read_error(write_file(temp_dir(), "type.ply", s));
  EXPECT_CONTAINS(msg, "type.ply: line 6");
  EXPECT_CONTAINS(msg, "unknown property type 'quad'");
}

TEST(PlyErrors, BadMagic) {
  const std::string msg = read_error(write_file(temp_dir(), "magic.ply", "plx\nformat ascii 1.0\n"));
  EXPECT_CONTAINS(msg, "magic.ply: byte 0");
  EXPECT_CONTAINS(msg, "bad magic");
}

TEST(PlyErrors, HeaderWithoutEnd) {
  const std::string msg = read_error(write_file(temp_dir(), "open.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"));
  EXPECT_CONTAINS(msg, "open.ply: line 4");
  EXPECT_CONTAINS(msg, "end_header");
}

}  // namespace
}  // namespace boundlod::test
