// The GLB of an LOD chain, read back with tinygltf (structure, MSFT_lod, extras, geometry), and
// checked by Khronos' glTF validator (npm gltf-validator, run by node).
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/lod.h"
#include "boundlod/simplify.h"
#include "lod/gltf_read.h"
#include "lod/lod_test_util.h"
#include "support/models.h"

namespace boundlod {
namespace {

LodScene torus_scene() {
  const auto& t = test::simplified_torus(24);
  LodScene s;
  s.parts.push_back({"torus", "", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, build_lod_chain(t.mesh, t.pm)});
  return s;
}

// Two generated meshes as two parts, one with a named coloured material and a transform.
LodScene two_part_scene() {
  LodScene s = torus_scene();
  const auto& sp = test::simplified_sphere();
  s.parts.push_back({"ball",
                     "red",
                     {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1},
                     build_lod_chain(sp.mesh, sp.pm, {.min_triangles = 16})});
  s.materials.push_back({"red", {0.8, 0.1, 0.1, 1}, ""});
  return s;
}

// A 1 × 1 RGBA PNG (valid chunks and CRCs) for the texture-embedding tests.
constexpr unsigned char kPng[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
                                  0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00,
                                  0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78,
                                  0xda, 0x63, 0x64, 0x60, 0xf8, 0x5f, 0x0f, 0x00, 0x02, 0x87, 0x01, 0x80, 0xeb, 0x47,
                                  0xba, 0x92, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

// The torus with a textured material: level 0 has UVs and the texture, lower levels neither.
LodScene textured_torus_scene(const std::filesystem::path& dir) {
  std::ofstream(dir / "checker.png", std::ios::binary).write(reinterpret_cast<const char*>(kPng), sizeof kPng);
  LodScene s = torus_scene();
  s.parts[0].material = "skin";
  s.materials.push_back({"skin", {1, 1, 1, 1}, "checker.png"});
  s.texture_dir = dir;
  return s;
}

tinygltf::Model load(const std::filesystem::path& p) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, p.string())) << err;
  EXPECT_EQ(err, "");
  return model;
}

using test::read_accessor;

std::vector<uint32_t> read_indices(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors[static_cast<size_t>(index)];
  if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    auto s = read_accessor<uint16_t>(m, index, 1);
    return {s.begin(), s.end()};
  }
  return read_accessor<uint32_t>(m, index, 1);
}

TEST(LodGlb, MsftLodPointsAtLowerLevelNodesOutsideTheScene) {
  const auto dir = test::temp_dir();
  const LodScene scene = two_part_scene();
  write_lod_glb(dir / "s.glb", scene);
  const tinygltf::Model m = load(dir / "s.glb");
  ASSERT_EQ(m.extensionsUsed, std::vector<std::string>{"MSFT_lod"});
  ASSERT_EQ(m.scenes.size(), 1u);
  const std::vector<int>& roots = m.scenes[0].nodes;
  ASSERT_EQ(roots.size(), scene.parts.size());
  for (size_t p = 0; p < scene.parts.size(); ++p) {
    const LodChain& chain = scene.parts[p].chain;
    const tinygltf::Node& top = m.nodes[static_cast<size_t>(roots[p])];
    EXPECT_EQ(top.name, scene.parts[p].name + "_lod0");
    ASSERT_TRUE(top.extensions.count("MSFT_lod"));
    const tinygltf::Value& ids = top.extensions.at("MSFT_lod").Get("ids");
    ASSERT_EQ(ids.ArrayLen(), chain.levels.size() - 1);
    std::vector<int> nodes{roots[p]};
    for (size_t i = 0; i < ids.ArrayLen(); ++i) {
      const int id = ids.Get(static_cast<int>(i)).GetNumberAsInt();
      ASSERT_GE(id, 0);
      ASSERT_LT(id, static_cast<int>(m.nodes.size()));
      EXPECT_EQ(std::count(roots.begin(), roots.end(), id), 0) << "lower level node " << id << " is in the scene";
      nodes.push_back(id);
    }
    // MSFT_screencoverage (the spec's form): one value per level, decreasing, the last 0.
    const tinygltf::Value& cov = top.extras.Get("MSFT_screencoverage");
    ASSERT_EQ(cov.ArrayLen(), chain.levels.size());
    for (size_t i = 0; i + 1 < cov.ArrayLen(); ++i) {
      EXPECT_DOUBLE_EQ(cov.Get(static_cast<int>(i)).GetNumberAsDouble(), chain.levels[i + 1].screen_coverage);
      if (i > 0) {
        EXPECT_LT(cov.Get(static_cast<int>(i)).GetNumberAsDouble(),
                  cov.Get(static_cast<int>(i - 1)).GetNumberAsDouble());
      }
    }
    EXPECT_EQ(cov.Get(static_cast<int>(cov.ArrayLen() - 1)).GetNumberAsDouble(), 0.0);

    for (size_t k = 0; k < nodes.size(); ++k) {
      const LodLevel& level = chain.levels[k];
      const tinygltf::Node& node = m.nodes[static_cast<size_t>(nodes[k])];
      const tinygltf::Value& ex = node.extras;
      ASSERT_TRUE(ex.IsObject());
      for (const char* key : {"bound", "bound_relative", "triangles", "switch_distance", "boundlod_level", "pixels",
                              "fov_degrees", "height_pixels"})
        EXPECT_TRUE(ex.Has(key)) << key;
      EXPECT_DOUBLE_EQ(ex.Get("bound").GetNumberAsDouble(), level.bound);
      EXPECT_DOUBLE_EQ(ex.Get("switch_distance").GetNumberAsDouble(), level.switch_distance);
      EXPECT_EQ(ex.Get("triangles").GetNumberAsInt(), static_cast<int>(level.triangles));
      if (p == 1) {
        EXPECT_EQ(node.matrix.size(), 16u);
      }
      const tinygltf::Mesh& mesh = m.meshes[static_cast<size_t>(node.mesh)];
      ASSERT_EQ(mesh.primitives.size(), 1u);
      const tinygltf::Primitive& prim = mesh.primitives[0];
      const int pos = prim.attributes.at("POSITION");
      EXPECT_EQ(m.accessors[static_cast<size_t>(pos)].minValues.size(), 3u);
      EXPECT_EQ(m.accessors[static_cast<size_t>(pos)].maxValues.size(), 3u);
      EXPECT_TRUE(prim.attributes.count("NORMAL"));
      EXPECT_EQ(prim.attributes.count("TEXCOORD_0"), level.mesh.has_uvs() ? 1u : 0u);
      const std::vector<uint32_t> idx = read_indices(m, prim.indices);
      EXPECT_EQ(idx.size(), 3u * level.triangles);
      // Same surface: the set of written triangles (as float corner triples, rotation-normalised)
      // equals the level's triangles rounded to float.
      const std::vector<float> xyz = read_accessor<float>(m, pos, 3);
      using Corner = std::array<float, 3>;
      auto corner = [&](uint32_t v) { return Corner{xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]}; };
      auto normalise = [](std::array<Corner, 3> t) {
        while (!(t[0] <= t[1] && t[0] <= t[2])) std::rotate(t.begin(), t.begin() + 1, t.end());
        return t;
      };
      std::multiset<std::array<Corner, 3>> written, expected;
      for (size_t t = 0; t < idx.size(); t += 3)
        written.insert(normalise({corner(idx[t]), corner(idx[t + 1]), corner(idx[t + 2])}));
      for (const Tri& t : level.mesh.triangles) {
        std::array<Corner, 3> c;
        for (size_t i = 0; i < 3; ++i) {
          const Vec3& q = level.mesh.positions[t[i]];
          c[i] = {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)};
        }
        expected.insert(normalise(c));
      }
      EXPECT_TRUE(written == expected) << "level " << k;
    }
  }
}

TEST(LodGlb, VerticesAreSharedExceptOnUvSeams) {
  const auto dir = test::temp_dir();
  write_lod_glb(dir / "t.glb", torus_scene());
  const tinygltf::Model m = load(dir / "t.glb");
  const auto& t = test::simplified_torus(24);
  // Level 0 has UVs with seams on two circles: (n+1)² UV vertices; lower levels have none.
  const tinygltf::Primitive& p0 = m.meshes[0].primitives[0];
  EXPECT_EQ(m.accessors[static_cast<size_t>(p0.attributes.at("POSITION"))].count, t.mesh.uvs.size());
  const tinygltf::Primitive& p1 = m.meshes[1].primitives[0];
  EXPECT_EQ(m.accessors[static_cast<size_t>(p1.attributes.at("POSITION"))].count,
            torus_scene().parts[0].chain.levels[1].mesh.positions.size());
}

TEST(LodGlb, TextureIsEmbeddedOnlyForLevelsWithUvs) {
  const auto dir = test::temp_dir();
  write_lod_glb(dir / "t.glb", textured_torus_scene(dir));
  const tinygltf::Model m = load(dir / "t.glb");
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].mimeType, "image/png");
  EXPECT_GE(m.images[0].bufferView, 0);
  EXPECT_TRUE(m.images[0].uri.empty());
  const auto& level0 = m.materials[static_cast<size_t>(m.meshes[0].primitives[0].material)];
  const auto& level1 = m.materials[static_cast<size_t>(m.meshes[1].primitives[0].material)];
  EXPECT_EQ(level0.pbrMetallicRoughness.baseColorTexture.index, 0);
  EXPECT_EQ(level1.pbrMetallicRoughness.baseColorTexture.index, -1);  // no UVs below level 0
}

TEST(LodGlb, PerLevelFilesForObjAndPly) {
  const auto dir = test::temp_dir();
  const LodScene scene = two_part_scene();
  const auto files = write_lod_levels(dir / "out.obj", scene);
  ASSERT_EQ(files.size(), scene.parts[0].chain.levels.size());
  EXPECT_EQ(files[0].filename(), "out_lod0.obj");
  for (size_t k = 0; k < files.size(); ++k) {
    const Scene back = read_scene(files[k], {.weld = false});
    ASSERT_EQ(back.parts.size(), 2u);
    EXPECT_EQ(back.parts[0].mesh.triangles.size(), scene.parts[0].chain.levels[k].triangles);
  }
}

// ---- Khronos glTF validator ------------------------------------------------------------------

struct Validation {
  int exit_code = -1;
  std::vector<nlohmann::json> reports;
  std::string output;
};

Validation validate(const std::vector<std::filesystem::path>& files, const std::filesystem::path& dir) {
  Validation v;
  const std::filesystem::path modules = std::filesystem::path(BOUNDLOD_WEB_DIR) / "node_modules";
  std::string cmd = "node \"" + std::string(BOUNDLOD_VALIDATE_SCRIPT) + "\" \"" + modules.string() + "\"";
  for (const auto& f : files) cmd += " \"" + f.string() + "\"";
  cmd += " > \"" + (dir / "validator.txt").string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  v.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(dir / "validator.txt");
  std::string line;
  while (std::getline(in, line)) {
    v.output += line + "\n";
    if (!line.empty() && line[0] == '{') v.reports.push_back(nlohmann::json::parse(line));
  }
  return v;
}

// Fails (never skips) when node or the npm packages are missing: scripts/setup installs them.
void expect_valid(const std::vector<std::filesystem::path>& files, const std::filesystem::path& dir) {
  ASSERT_EQ(std::system("node --version > /dev/null 2>&1"), 0)
      << "node is not installed: run scripts/setup (the glTF validator runs on node)";
  ASSERT_TRUE(std::filesystem::exists(std::filesystem::path(BOUNDLOD_WEB_DIR) / "node_modules" / "gltf-validator"))
      << "gltf-validator is missing from " << BOUNDLOD_WEB_DIR << "/node_modules: run scripts/setup";
  const Validation v = validate(files, dir);
  ASSERT_EQ(v.reports.size(), files.size()) << v.output;
  for (const nlohmann::json& r : v.reports) {
    EXPECT_EQ(r["errors"], 0) << r.dump(1);
    EXPECT_EQ(r["warnings"], 0) << r.dump(1);
    // Infos are expected: MSFT_lod is unknown to the validator, lower levels look unused.
    for (const auto& msg : r["messages"])
      EXPECT_TRUE(msg["code"] == "UNSUPPORTED_EXTENSION" || msg["code"] == "UNUSED_OBJECT") << msg.dump();
    std::cout << "[validator] " << r["file"] << ": " << r["errors"] << " errors, " << r["warnings"] << " warnings, "
              << r["infos"] << " infos\n";
  }
  EXPECT_EQ(v.exit_code, 0) << v.output;
}

TEST(LodGlbValidator, TorusChainAndTwoPartSceneHaveNoErrorsOrWarnings) {
  const auto dir = test::temp_dir();
  write_lod_glb(dir / "torus.glb", torus_scene());
  write_lod_glb(dir / "two_parts.glb", two_part_scene());
  write_lod_glb(dir / "textured.glb", textured_torus_scene(dir));
  expect_valid({dir / "torus.glb", dir / "two_parts.glb", dir / "textured.glb"}, dir);
}

// Parts that vanish (issue 26): their last level is a node without a mesh, which glTF allows.
TEST(LodGlbValidator, SceneWhosePartsVanishHasNoErrorsOrWarnings) {
  const auto dir = test::temp_dir();
  const Scene scene = make_uneven_scene(8, true);
  std::vector<ProgressiveMesh> pms;
  for (const Part& p : scene.parts) pms.push_back(simplify(p.mesh, {.certify = false}).pm);
  std::vector<LodPartInput> inputs;
  for (size_t p = 0; p < scene.parts.size(); ++p) inputs.push_back({.input = &scene.parts[p].mesh, .pm = &pms[p]});
  std::vector<LodChain> chains = build_scene_lod_chains(inputs, {.certify = false});
  LodScene lod;
  size_t vanished = 0;
  for (size_t p = 0; p < chains.size(); ++p) {
    vanished += chains[p].levels.back().vanished;
    lod.parts.push_back(
        {.name = scene.parts[p].name, .material = "", .transform = Part{}.transform, .chain = std::move(chains[p])});
  }
  ASSERT_GE(vanished, 1u);
  write_lod_glb(dir / "vanish.glb", lod);
  const tinygltf::Model m = load(dir / "vanish.glb");
  size_t without_mesh = 0;
  for (const tinygltf::Node& n : m.nodes) without_mesh += n.mesh < 0;
  EXPECT_EQ(without_mesh, vanished);
  expect_valid({dir / "vanish.glb"}, dir);
}

TEST(LodGlbValidator, BunnyChainHasNoErrorsOrWarnings) {
  BOUNDLOD_REQUIRE_MODEL(bunny, "stanford-bunny.obj");
  const auto dir = test::temp_dir();
  const Scene scene = read_scene(bunny);
  ASSERT_EQ(scene.parts.size(), 1u);
  const Mesh& mesh = scene.parts[0].mesh;
  // Three levels (n, n/2, n/4) keep the test to the simplifier's first three quarters of the work.
  const auto n = static_cast<uint32_t>(mesh.triangles.size());
  const ProgressiveMesh pm = simplify(mesh, {.target_triangles = (n + 3) / 4}).pm;
  LodScene s;
  s.parts.push_back(
      {"bunny", "", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, build_lod_chain(mesh, pm, {.levels = 3})});
  ASSERT_EQ(s.parts[0].chain.levels.size(), 3u);
  write_lod_glb(dir / "bunny.glb", s);
  expect_valid({dir / "bunny.glb"}, dir);
}

// §6 / issue 7: every level of a textured chain keeps its UVs, normals and textured material.
LodScene textured_chain(const Mesh& input, const std::string& material, const std::vector<Material>& materials,
                        const std::filesystem::path& texture_dir, uint32_t levels) {
  Mesh mesh = input;
  SimplifyOptions so{.target_triangles = static_cast<uint32_t>(mesh.triangles.size() >> (levels - 1))};
  keep_all_attributes(mesh, so);
  const ProgressiveMesh pm = simplify(mesh, so).pm;
  LodScene s;
  s.parts.push_back({"part",
                     material,
                     {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1},
                     build_lod_chain(mesh, pm, {.levels = levels})});
  s.materials = materials;
  s.texture_dir = texture_dir;
  return s;
}

void expect_textured_levels(const std::filesystem::path& glb, size_t levels) {
  const tinygltf::Model m = load(glb);
  ASSERT_EQ(m.meshes.size(), levels);
  for (const tinygltf::Mesh& mesh : m.meshes) {
    const tinygltf::Primitive& p = mesh.primitives[0];
    EXPECT_EQ(p.attributes.count("TEXCOORD_0"), 1u) << mesh.name;
    EXPECT_EQ(p.attributes.count("NORMAL"), 1u) << mesh.name;
    EXPECT_EQ(m.materials[static_cast<size_t>(p.material)].pbrMetallicRoughness.baseColorTexture.index, 0) << mesh.name;
  }
}

TEST(LodGlbValidator, TexturedTorusAndSpotChainsKeepTextureOnEveryLevel) {
  const auto dir = test::temp_dir();
  std::ofstream(dir / "checker.png", std::ios::binary).write(reinterpret_cast<const char*>(kPng), sizeof kPng);
  Mesh torus = make_wrinkled_torus(30);
  write_lod_glb(dir / "torus_tex.glb", textured_chain(torus, "skin", {{"skin", {1, 1, 1, 1}, "checker.png"}}, dir, 4));
  expect_textured_levels(dir / "torus_tex.glb", 4);
  const std::vector<std::filesystem::path> files{dir / "torus_tex.glb"};
  if (auto spot = test::model_path("spot/spot_triangulated.obj")) {
    const Scene scene = read_scene(*spot);
    // The OBJ names no material file: its texture sits beside it.
    const std::vector<Material> materials{{"spot", {1, 1, 1, 1}, "spot_texture.png"}};
    write_lod_glb(dir / "spot.glb", textured_chain(scene.parts[0].mesh, "spot", materials, spot->parent_path(), 5));
    expect_textured_levels(dir / "spot.glb", 5);
    // spot_texture.png is embedded byte for byte; its colour-space chunk is the one warning the
    // validator gives ("IMAGE_FEATURES_UNSUPPORTED"), about the image, not the glTF.
    const Validation v = validate({dir / "spot.glb"}, dir);
    ASSERT_EQ(v.reports.size(), 1u) << v.output;
    EXPECT_EQ(v.reports[0]["errors"], 0) << v.reports[0].dump(1);
    for (const auto& msg : v.reports[0]["messages"])
      EXPECT_TRUE(msg["code"] == "UNSUPPORTED_EXTENSION" || msg["code"] == "UNUSED_OBJECT" ||
                  msg["code"] == "IMAGE_FEATURES_UNSUPPORTED")
          << msg.dump();
    std::cout << "[validator] spot.glb: " << v.reports[0]["errors"] << " errors, " << v.reports[0]["warnings"]
              << " warnings\n";
  } else {
    std::cout << "[skipped] spot not found in " << test::models_dir() << "\n";
  }
  expect_valid(files, dir);
}

}  // namespace
}  // namespace boundlod
