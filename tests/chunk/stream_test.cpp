// The streaming reader against read_scene: the same triangles in the same order, the same errors.
#include <gtest/gtest.h>

#include "chunk_test_util.h"

namespace boundlod::test {
namespace {

// A torus of 5,000 triangles (more than one block of the reader), a few polygons over random
// vertices (fans), degenerate faces, faces of fewer than three corners and unreferenced vertices.
struct Input {
  std::vector<Vec3> positions;
  Faces faces;
};
Input mixed_input() {
  const Mesh torus = make_wrinkled_torus(50);
  Input in{torus.positions, faces_of(torus)};
  const auto n = static_cast<uint32_t>(in.positions.size());
  uint32_t r = 12345;
  auto next = [&] { return (r = r * 1103515245u + 12345u) % n; };
  for (int k = 0; k < 40; ++k) {
    std::vector<uint32_t> polygon;
    for (int c = 0; c < 3 + k % 5; ++c) polygon.push_back(next());
    in.faces.insert(in.faces.begin() + 97 * k, polygon);
  }
  in.faces.push_back({1, 1, 2});  // repeated index
  in.faces.push_back({3, 4});     // no triangle
  in.faces.push_back({});         // no triangle
  for (int k = 0; k < 5; ++k) in.positions.push_back({9.0 + k, -1.0 / 3, 0.1 * k});
  return in;
}

std::vector<Corners> in_memory(const std::filesystem::path& file) {
  const Scene s = read_scene(file, {.apply_transforms = true, .weld = false, .warnings = nullptr, .lod_level = 0});
  EXPECT_EQ(s.parts.size(), 1u);
  return corner_list(s.parts[0].mesh.positions, s.parts[0].mesh.triangles);
}

TEST(StreamRead, SameTrianglesInTheSameOrderAsReadSceneInEveryVariant) {
  const std::filesystem::path dir = temp_dir();
  const Input in = mixed_input();
  for (Variant v : kVariants) {
    SCOPED_TRACE(variant_name(v));
    const auto path = write_variant(dir, "mixed", in.positions, in.faces, v);
    CollectSink sink;
    const detail::StreamSummary s = detail::stream_mesh(path, sink);
    const std::vector<Corners> expected = in_memory(path);
    EXPECT_GT(expected.size(), 5000u);
    EXPECT_EQ(sink.vertex_calls, 1);
    EXPECT_FALSE(sink.triangles_before_vertices);
    EXPECT_EQ(s.triangles, sink.received.size());
    EXPECT_EQ(s.listed_vertices, in.positions.size());
    EXPECT_TRUE(sink.positions == in.positions);  // float64 in every variant: bit for bit
    EXPECT_TRUE(corner_list(sink.positions, sink.received) == expected);
    if (v != Variant::Obj) {  // PLY: the file's own indices, as read_scene gives without welding
      const Scene scene =
          read_scene(path, {.apply_transforms = true, .weld = false, .warnings = nullptr, .lod_level = 0});
      EXPECT_TRUE(sink.received == scene.parts[0].mesh.triangles);
    }
  }
}

// Strips (restarts, alternating orientation, dropped join triangles) and a face element that comes
// before the vertex element, which PLY allows: the triangles wait for the positions.
TEST(StreamRead, TristripsAndFacesBeforeVerticesMatchReadScene) {
  const std::filesystem::path dir = temp_dir();
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement tristrips 1\nproperty list int int vertex_indices\n"
      "element vertex 6\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  const int32_t strip[] = {0, 1, 2, 3, 3, 4, -1, 5, 4, 2};
  put<int32_t>(ply, 10);
  for (int32_t i : strip) put<int32_t>(ply, i);
  for (int i = 0; i < 6; ++i) put<float>(ply, static_cast<float>(i)), put<float>(ply, 0.5f * i * i), put<float>(ply, 1);
  const auto path = write_file(dir, "strips.ply", ply);
  const std::vector<Corners> expected = in_memory(path);
  EXPECT_EQ(expected.size(), 3u);  // 0 1 2, 2 1 3, and 5 4 2 after the restart; the joins dropped
  CollectSink sink;
  detail::stream_mesh(path, sink);
  EXPECT_TRUE(corner_list(sink.positions, sink.received) == expected);
}

// OBJ faces may name vertices defined after them; both readers resolve them the same way.
TEST(StreamRead, ObjForwardReferencesAndNegativeIndicesMatchReadScene) {
  const std::filesystem::path dir = temp_dir();
  const std::string obj = "v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\nf -3 -2 -1 4\nv 1 1 0.5\nvt 0 0\nf 2/1 4/1 3/1\nf 1 2\n";
  const auto path = write_file(dir, "forward.obj", obj);
  CollectSink sink;
  const detail::StreamSummary s = detail::stream_mesh(path, sink);
  const std::vector<Corners> expected = in_memory(path);
  EXPECT_EQ(expected.size(), 4u);
  EXPECT_TRUE(corner_list(sink.positions, sink.received) == expected);
  EXPECT_TRUE(s.has_uvs);
  EXPECT_FALSE(s.has_normals);
}

// Bad files: the streaming reader's message is read_scene's, word for word.
void expect_same_error(const std::filesystem::path& dir, const std::string& name, const std::string& bytes) {
  SCOPED_TRACE(name);
  const auto path = write_file(dir, name, bytes);
  const std::string expected = read_error(path);
  ASSERT_FALSE(expected.empty());
  CollectSink sink;
  try {
    detail::stream_mesh(path, sink);
    ADD_FAILURE() << "streaming " << name << " did not throw";
  } catch (const InputError& e) {
    EXPECT_EQ(e.what(), expected);
  }
}

TEST(StreamErrors, TruncatedAndCorruptFilesGiveReadScenesErrors) {
  const std::filesystem::path dir = temp_dir();
  const Mesh m = make_wrinkled_torus(6);
  const std::string binary = ply_bytes(m.positions, faces_of(m), Variant::PlyLittle);
  const std::string big = ply_bytes(m.positions, faces_of(m), Variant::PlyBig);
  const std::string ascii = ply_bytes(m.positions, faces_of(m), Variant::PlyAscii);
  const std::string obj = obj_bytes(m.positions, faces_of(m));
  expect_same_error(dir, "cut-in-faces.ply", binary.substr(0, binary.size() - 100));
  expect_same_error(dir, "cut-in-header.ply", binary.substr(0, 60));
  std::string bad_index = big;
  bad_index[bad_index.size() - 4 - 5] = 0x7f;  // the last face's second index: 127 of 36 vertices
  expect_same_error(dir, "bad-index.ply", bad_index);
  std::string bad_number = ascii;
  bad_number[bad_number.find("end_header\n") + 11] = 'x';  // the first vertex's x
  expect_same_error(dir, "bad-number.ply", bad_number);
  expect_same_error(dir, "cut-ascii.ply", ascii.substr(0, ascii.size() / 2));
  expect_same_error(dir, "bad-index.obj", obj + "f 1 2 100000\n");
  expect_same_error(dir, "nan.obj", "v 0 0 nan\n" + obj);
  expect_same_error(dir, "lone-cr.obj", "v 0 0 0\rv 1 0 0\n" + obj);
  expect_same_error(dir, "empty.ply", "");
}

}  // namespace
}  // namespace boundlod::test
