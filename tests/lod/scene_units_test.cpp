// Bounds hold in the coordinates the user sees. A part's transform maps its coordinates to the
// scene's; OBJ and PLY bake it into the positions, a GLB puts it on the node. The progressive
// mesh's bounds are in the part's coordinates, so a command that writes a transformed part must
// carry them to the scene's (transform_stretch). Each test writes through the public API, runs
// the real command or writer, reads the file back and measures it against the input scene with the
// independent referee (measure.h), never with the simplifier's own numbers.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <sys/wait.h>

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "boundlod/error.h"
#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/lod.h"
#include "boundlod/measure.h"
#include "boundlod/pm_file.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "lod/gltf_read.h"
#include "lod/lod_test_util.h"
#include "support/blpm_bytes.h"
#include "support/cli_run.h"
#include "support/models.h"

namespace boundlod {
namespace {

using Transform = std::array<double, 16>;

// Column-major: scales every axis by 3.
constexpr Transform kScale3{3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1};

// R · diag(3, 0.5, 1.7) plus a translation, R a rotation by 0.7 rad about (1, 2, 2)/3.
Transform rotated_stretched_moved() {
  const double c = std::cos(0.7), s = std::sin(0.7), x = 1.0 / 3, y = 2.0 / 3, z = 2.0 / 3;
  const double r[3][3] = {{c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s},
                          {y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s},
                          {z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)}};
  const double scale[3] = {3, 0.5, 1.7};
  Transform m{};
  for (size_t row = 0; row < 3; ++row)
    for (size_t col = 0; col < 3; ++col) m[4 * col + row] = r[row][col] * scale[col];
  m[12] = 40, m[13] = -25, m[14] = 7, m[15] = 1;
  return m;
}

using test::CliRun;
using test::run_cli;

// The input as the user sees it: the base mesh in scene coordinates.
Mesh in_scene(const Mesh& mesh, const Transform& transform) {
  Scene s;
  s.parts.push_back({"part", "", transform, mesh});
  return merge_parts(s);
}

double measured(const Mesh& written, const Mesh& input) {
  return measure_hausdorff(written, input, {.sampling = {.samples = 200000}}).hausdorff;
}

// A .blpm of the torus with `transform`, written through the library.
std::filesystem::path write_blpm(const std::filesystem::path& dir, const Transform& transform) {
  const auto& t = test::simplified_torus(16);
  PmFile file;
  file.parts.push_back({"torus", "", transform, t.pm});
  write_pm_file(dir / "t.blpm", file);
  return dir / "t.blpm";
}

struct Extracted {
  double bound;
  double measured;
};

Extracted extract(const std::filesystem::path& dir, const std::filesystem::path& blpm, const Transform& transform,
                  const std::string& file, const std::string& option) {
  const auto out = dir / file;
  const CliRun r = run_cli(dir, "extract \"" + blpm.string() + "\" -o \"" + out.string() + "\" " + option + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  if (r.exit_code != 0) return {0, HUGE_VAL};
  const double bound = nlohmann::json::parse(r.out)["bound"].get<double>();
  const Mesh input = in_scene(test::simplified_torus(16).pm.base, transform);
  return {bound, measured(merge_parts(read_scene(out)), input)};
}

void expect_bounds_hold_at_triangle_counts(const Transform& transform) {
  const auto dir = test::temp_dir();
  const auto blpm = write_blpm(dir, transform);
  for (const std::string ext : {".obj", ".ply"})
    for (int n : {400, 150, 60, 20}) {
      const std::string count = std::to_string(n);
      const Extracted e = extract(dir, blpm, transform, "t" + count + ext, "--triangles " + count);
      EXPECT_LE(e.measured, e.bound + 1e-12) << ext << " " << n << " triangles";
    }
}

TEST(ExtractInSceneUnits, BoundHoldsWhenThePartIsScaledByThree) { expect_bounds_hold_at_triangle_counts(kScale3); }

TEST(ExtractInSceneUnits, BoundHoldsWhenThePartIsRotatedStretchedAndMoved) {
  expect_bounds_hold_at_triangle_counts(rotated_stretched_moved());
}

// --error E is in scene units and --error P% a percentage of the part's diagonal in the scene.
TEST(ExtractInSceneUnits, ErrorLimitIsInSceneUnits) {
  for (const Transform& transform : {kScale3, rotated_stretched_moved()}) {
    const auto dir = test::temp_dir();
    const auto blpm = write_blpm(dir, transform);
    const double diagonal = bbox_diagonal(in_scene(test::simplified_torus(16).pm.base, transform));
    for (const char* ext : {".obj", ".ply"}) {
      for (double limit : {0.02, 0.1}) {
        const Extracted e = extract(dir, blpm, transform, std::string("e") + ext, "--error " + std::to_string(limit));
        EXPECT_LE(e.bound, limit) << ext;
        EXPECT_LE(e.measured, e.bound + 1e-12) << ext << " --error " << limit;
      }
      const Extracted p = extract(dir, blpm, transform, std::string("p") + ext, "--error 1%");
      EXPECT_LE(p.bound, 0.01 * diagonal) << ext;
      EXPECT_LE(p.measured, p.bound + 1e-12) << ext << " --error 1%";
    }
  }
}

// write_pm_file refuses a projective transform, and read_pm_file names the file and byte of one.
TEST(ExtractInSceneUnits, ProjectiveTransformIsRefused) {
  const auto dir = test::temp_dir();
  Transform projective = Part{}.transform;
  projective[3] = 0.5;
  PmFile file;
  file.parts.push_back({"torus", "", projective, test::simplified_torus(4).pm});
  EXPECT_THROW(write_pm_file(dir / "p.blpm", file), UsageError);
  // The same bytes with the transform edited in place: the decoder must reject them.
  file.parts[0].transform = Part{}.transform;
  write_pm_file(dir / "p.blpm", file);
  std::ifstream in(dir / "p.blpm", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::string name = "torus";
  const size_t transform_at = bytes.find(name) + name.size() + 4;  // then the material's length
  const double bad = 0.5;
  std::memcpy(&bytes[transform_at + 3 * 8], &bad, 8);
  test::reseal_blpm(bytes);
  std::ofstream(dir / "p.blpm", std::ios::binary) << bytes;
  try {
    read_pm_file(dir / "p.blpm");
    ADD_FAILURE() << "a projective transform was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p.blpm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("byte"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("affine"), std::string::npos) << e.what();
  }
  const CliRun r = run_cli(dir, "extract \"" + (dir / "p.blpm").string() + "\" -o x.obj --triangles 10");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("affine"), std::string::npos) << r.out;
}

// ---- the LOD chain's GLB: the node matrix puts the part in the scene ---------------------------

using test::read_accessor;

// A level node as the viewer shows it: float32 positions, the node's matrix applied.
Mesh node_in_scene(const tinygltf::Model& model, const tinygltf::Node& node) {
  const tinygltf::Primitive& prim = model.meshes[static_cast<size_t>(node.mesh)].primitives[0];
  const auto pos = read_accessor<float>(model, prim.attributes.at("POSITION"), 3);
  std::vector<uint32_t> idx;
  if (model.accessors[static_cast<size_t>(prim.indices)].componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    const auto s = read_accessor<uint16_t>(model, prim.indices, 1);
    idx.assign(s.begin(), s.end());
  } else {
    idx = read_accessor<uint32_t>(model, prim.indices, 1);
  }
  Scene s;
  Part part;
  if (node.matrix.size() == 16) std::copy(node.matrix.begin(), node.matrix.end(), part.transform.begin());
  for (size_t i = 0; i < pos.size(); i += 3) part.mesh.positions.push_back({pos[i], pos[i + 1], pos[i + 2]});
  for (size_t i = 0; i < idx.size(); i += 3) part.mesh.triangles.push_back({idx[i], idx[i + 1], idx[i + 2]});
  s.parts.push_back(std::move(part));
  return merge_parts(s);
}

TEST(LodGlbInSceneUnits, LevelBoundsAndSwitchDistancesAreInSceneUnits) {
  const auto& t = test::simplified_torus(16);
  for (const Transform& transform : {kScale3, rotated_stretched_moved()}) {
    const auto dir = test::temp_dir();
    LodScene scene;
    scene.parts.push_back({"torus", "", transform, build_lod_chain(t.mesh, t.pm, {.min_triangles = 16})});
    write_lod_glb(dir / "t.glb", scene);
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, (dir / "t.glb").string())) << err;
    const Mesh input = in_scene(t.mesh, transform);
    const double stretch = transform_stretch(transform);
    ASSERT_GE(model.nodes.size(), 3u);
    for (const tinygltf::Node& node : model.nodes) {
      const double bound = node.extras.Get("bound").GetNumberAsDouble();
      EXPECT_LE(measured(node_in_scene(model, node), input), bound + 1e-12) << node.name;
      // The distance from which the level's bound projects to ≤ 1 pixel on the scene's sphere.
      const ViewParams view{};
      const double radius = stretch * node.extras.Get("sphere_radius").GetNumberAsDouble();
      if (node.extras.Get("boundlod_level").GetNumberAsInt() == 0) continue;
      const double distance = node.extras.Get("switch_distance").GetNumberAsDouble();
      EXPECT_LE(projected_pixels(bound, distance, radius, view), view.pixels * (1 + 1e-12)) << node.name;
    }
  }
}

}  // namespace
}  // namespace boundlod
