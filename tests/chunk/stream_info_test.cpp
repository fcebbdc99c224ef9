// `boundlod info --stream` against the in-memory `info` on every figure both report.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "boundlod/stats.h"
#include "chunk/stream_stats.h"
#include "chunk_test_util.h"
#include "support/cli_run.h"

namespace boundlod::test {
namespace {

// Two components, a degenerate triangle by a repeated index and one of zero area, and vertices
// no triangle uses (listed, not used; one far outside, so the bbox must skip it).
std::filesystem::path awkward_file(const std::filesystem::path& dir, Variant v) {
  Mesh m = make_wrinkled_torus(20);
  const Mesh s = make_sphere(8, 10);
  const auto base = static_cast<uint32_t>(m.positions.size());
  for (const Vec3& p : s.positions) m.positions.push_back({p.x + 3, p.y, p.z});
  for (const Tri& t : s.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  m.triangles.push_back({0, 0, 1});
  const auto n = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back({10, 10, 10});
  m.positions.push_back({11, 10, 10});
  m.positions.push_back({12, 10, 10});  // collinear: zero area
  m.triangles.push_back({n, n + 1, n + 2});
  m.positions.push_back({-100, 0, 0});  // unused
  return write_variant(dir, "awkward", m.positions, faces_of(m), v);
}

TEST(StreamInfo, AgreesWithInMemoryInfoOnEveryFigureBothReport) {
  const std::filesystem::path dir = temp_dir();
  const char* figures[] = {"vertices", "listed_vertices", "triangles", "degenerate_triangles", "components", "bbox_min",
                           "bbox_max", "bbox_diagonal",   "has_uvs",   "has_normals",          "has_colors"};
  for (Variant v : {Variant::PlyLittle, Variant::PlyAscii}) {
    SCOPED_TRACE(variant_name(v));
    const auto file = awkward_file(dir, v);
    const CliRun whole = run_cli(dir, "info \"" + file.string() + "\" --json");
    const CliRun streamed = run_cli(dir, "info \"" + file.string() + "\" --stream --json");
    ASSERT_EQ(whole.exit_code, 0) << whole.out;
    ASSERT_EQ(streamed.exit_code, 0) << streamed.out;
    const auto a = nlohmann::json::parse(whole.out)["total"];
    const auto streamed_json = nlohmann::json::parse(streamed.out);
    const auto b = streamed_json["total"];
    for (const char* f : figures) EXPECT_EQ(a[f], b[f]) << f;
    EXPECT_EQ(b["degenerate_triangles"], 2);
    EXPECT_EQ(b["components"], 3);
    EXPECT_EQ(streamed_json["streamed"], true);
  }
}

// OBJ: the in-memory reader keeps only the vertices a part uses, so its listed count is the used
// count; every other figure is compared.
TEST(StreamInfo, ObjAgreesWithInMemoryStats) {
  const std::filesystem::path dir = temp_dir();
  const auto file = awkward_file(dir, Variant::Obj);
  const Scene scene = read_scene(file, {.apply_transforms = true, .weld = false, .warnings = nullptr, .lod_level = 0});
  const MeshStats a = compute_stats(scene).total;
  const detail::StreamStats b = detail::stream_stats(file);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.degenerate_triangles, b.degenerate_triangles);
  EXPECT_EQ(a.components, b.components);
  EXPECT_TRUE(a.bbox_min == b.bbox_min && a.bbox_max == b.bbox_max);
  EXPECT_EQ(a.bbox_diagonal, b.bbox_diagonal);
  EXPECT_EQ(b.listed_vertices, a.vertices + 1);  // the file lists the unused vertex too
}

TEST(StreamInfo, BadFileExitsWithInputError) {
  const std::filesystem::path dir = temp_dir();
  const auto file = write_file(dir, "bad.ply", "ply\nformat ascii 1.0\nelement vertex 1\nend_header\n");
  const CliRun r = run_cli(dir, "info \"" + file.string() + "\" --stream");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("bad.ply"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace boundlod::test
