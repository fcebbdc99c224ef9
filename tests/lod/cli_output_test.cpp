// What `boundlod lod` tells its user (issue 25, item 4): every default in --help, a progress bar
// that moves inside a one-part model, lines within 80 columns, every file written named, the
// plot's title, the UV warning and --texture; and --max-bound (item 5) end to end.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "lod/gltf_read.h"
#include "support/cli_run.h"
#include "support/file_bytes.h"
#include "support/models.h"

namespace boundlod {
namespace {

using test::CliRun;
using test::run_cli;

// Quoted for the shell. (Built with append: GCC 12's -Wrestrict misfires on "\"" + string at -O3.)
std::string q(const std::filesystem::path& p) {
  std::string out(1, '"');
  out.append(p.string()).push_back('"');
  return out;
}

// The wrinkled torus (2·n² triangles) as OBJ, with its UVs when `uvs` and no material.
std::filesystem::path write_torus(const std::filesystem::path& dir, int n, bool uvs) {
  Scene s;
  s.parts.push_back({"torus", "", Part{}.transform, make_wrinkled_torus(n)});
  if (!uvs) s.parts[0].mesh.uvs.clear(), s.parts[0].mesh.uv_triangles.clear();
  const auto file = dir / (uvs ? "torus_uv.obj" : "torus.obj");
  write_scene(file, s);
  return file;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::string line;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      out.push_back(line), line.clear();
    } else {
      line += c;
    }
  }
  if (!line.empty()) out.push_back(line);
  return out;
}

// The help line of `option` (CLI11 puts the default in brackets after the type).
std::string help_line(const std::string& help, const std::string& option) {
  for (const std::string& l : lines_of(help))
    if (l.find("  " + option + " ") != std::string::npos) return l;
  return {};
}

TEST(LodCliOutput, HelpShowsEveryDefault) {
  const auto dir = test::temp_dir();
  const CliRun r = run_cli(dir, "lod --help");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // CLI11 2.1 writes the default after the type as "=VALUE".
  const std::pair<const char*, const char*> defaults[] = {{"--pixels", "1"},      {"--fov", "45"},
                                                          {"--height", "1080"},   {"--min-triangles", "64"},
                                                          {"--max-bound", "25%"}, {"--samples", "0"}};
  for (auto [option, value] : defaults) {
    const std::string line = help_line(r.out, option);
    ASSERT_FALSE(line.empty()) << option << " not in\n" << r.out;
    EXPECT_TRUE(std::regex_search(line, std::regex(std::string("=") + value + "( |$)"))) << line;
  }
}

TEST(LodCliOutput, NamesEveryFileWrittenWithin80Columns) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 24, false);
  const CliRun r = run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "t.glb") + " --report " + q(dir / "r.json") +
                                    " --measure --samples 20000");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* f : {"t.glb", "r.json", "r.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
    EXPECT_NE(r.out.find("wrote " + (dir / f).string() + "\n"), std::string::npos) << f << " not named in\n" << r.out;
  }
  size_t rows = 0;
  for (const std::string& l : lines_of(r.out)) {
    if (l.rfind("wrote ", 0) == 0) continue;  // a path is as long as it is
    EXPECT_LE(l.size(), 80u) << l;
    rows += std::regex_search(l, std::regex("^ +[0-9]+ +[0-9]+ "));
  }
  const nlohmann::json j = nlohmann::json::parse(test::file_bytes(dir / "r.json"));
  EXPECT_EQ(rows, j["parts"][0]["levels"].size()) << r.out;  // the table has every level
  EXPECT_GE(rows, 3u);

  // One file per level with --format obj: each named.
  const CliRun o = run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "levels.obj"));
  ASSERT_EQ(o.exit_code, 0) << o.out;
  size_t files = 0;
  for (size_t k = 0; std::filesystem::exists(dir / ("levels_lod" + std::to_string(k) + ".obj")); ++k, ++files)
    EXPECT_NE(o.out.find("wrote " + (dir / ("levels_lod" + std::to_string(k) + ".obj")).string()), std::string::npos);
  EXPECT_GE(files, 3u);
  size_t named = 0;
  for (size_t at = o.out.find("wrote "); at != std::string::npos; at = o.out.find("wrote ", at + 1)) ++named;
  EXPECT_EQ(named, files);
}

TEST(LodCliOutput, PlotTitleSaysMeasuredOnlyWithMeasure) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 12, false);
  ASSERT_EQ(run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "a.glb") + " --report " + q(dir / "a.json")).exit_code,
            0);
  ASSERT_EQ(
      run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "b.glb") + " --report " + q(dir / "b.json") + " --measure")
          .exit_code,
      0);
  const std::string plain = test::file_bytes(dir / "a.svg"), measured = test::file_bytes(dir / "b.svg");
  EXPECT_NE(plain.find(">Guaranteed bound vs triangle count<"), std::string::npos);
  EXPECT_EQ(plain.find("measured"), std::string::npos);
  EXPECT_NE(measured.find(">Guaranteed bound and measured error vs triangle count<"), std::string::npos);
}

// A 1 × 1 RGBA PNG (valid chunks and CRCs).
constexpr unsigned char kPng[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
                                  0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00,
                                  0x00, 0x1f, 0x15, 0xc4, 0x89, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x44, 0x41, 0x54, 0x78,
                                  0xda, 0x63, 0x64, 0x60, 0xf8, 0x5f, 0x0f, 0x00, 0x02, 0x87, 0x01, 0x80, 0xeb, 0x47,
                                  0xba, 0x92, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

TEST(LodCliOutput, UvsWithoutTextureWarnAndTextureIsEmbedded) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 12, true);
  const CliRun warned = run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "plain.glb"));
  ASSERT_EQ(warned.exit_code, 0) << warned.out;
  EXPECT_NE(warned.out.find("warning: " + torus.string() + ": 1 part(s) with UVs but no texture"), std::string::npos)
      << warned.out;
  // No warning for a model without UVs.
  const auto bare = write_torus(dir, 12, false);
  const CliRun quiet = run_cli(dir, "lod " + q(bare) + " -o " + q(dir / "bare.glb"));
  EXPECT_EQ(quiet.out.find("warning"), std::string::npos) << quiet.out;

  std::ofstream(dir / "skin.png", std::ios::binary).write(reinterpret_cast<const char*>(kPng), sizeof kPng);
  const CliRun r = run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "tex.glb") + " --texture " + q(dir / "skin.png"));
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, (dir / "tex.glb").string())) << err;
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].mimeType, "image/png");
  const tinygltf::BufferView& v = m.bufferViews[static_cast<size_t>(m.images[0].bufferView)];
  const std::string embedded(reinterpret_cast<const char*>(m.buffers[0].data.data() + v.byteOffset), v.byteLength);
  EXPECT_EQ(embedded, std::string(reinterpret_cast<const char*>(kPng), sizeof kPng));
  // Every level keeps its UVs (lod carries them), so every level's material draws the texture.
  size_t textured = 0;
  for (const tinygltf::Mesh& mesh : m.meshes) {
    ASSERT_EQ(mesh.primitives.size(), 1u);
    const tinygltf::Primitive& p = mesh.primitives[0];
    ASSERT_TRUE(p.attributes.count("TEXCOORD_0")) << mesh.name;
    textured += m.materials[static_cast<size_t>(p.material)].pbrMetallicRoughness.baseColorTexture.index == 0;
  }
  EXPECT_EQ(textured, m.meshes.size());
  EXPECT_GE(m.meshes.size(), 3u);
}

TEST(LodCliOutput, BadTextureIsAnErrorBeforeAnyWork) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 12, true);
  std::ofstream(dir / "fake.png") << "not an image\n";
  for (const char* name : {"missing.png", "fake.png"}) {
    const CliRun r = run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "t.glb") + " --texture " + q(dir / name));
    EXPECT_EQ(r.exit_code, 1) << r.out;
    EXPECT_NE(r.out.find((dir / name).string()), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("lod: simplify"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "t.glb"));
  }
  std::ofstream(dir / "skin.png", std::ios::binary).write(reinterpret_cast<const char*>(kPng), sizeof kPng);
  EXPECT_EQ(run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "t.obj") + " --texture " + q(dir / "skin.png")).exit_code,
            2);
  const auto bare = write_torus(dir, 12, false);
  const CliRun r = run_cli(dir, "lod " + q(bare) + " -o " + q(dir / "t.glb") + " --texture " + q(dir / "skin.png"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("no texture coordinates"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "t.glb"));
}

// On a pseudo-terminal (script(1)) with the bar's delay off, a one-part model's bar passes through
// intermediate percentages while that part is simplified, every redraw within 80 columns.
TEST(LodCliOutput, ProgressMovesInsideOnePart) {
  if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "script(1) (util-linux) not installed";
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 90, false);  // 16,200 triangles: ~60 progress calls
  const std::string inner = std::string("BOUNDLOD_PROGRESS_DELAY_MS=0 ") + q(BOUNDLOD_CLI_PATH).c_str() + " lod " +
                            q(torus) + " -o " + q(dir / "t.glb");
  std::string escaped;
  for (char c : inner) escaped += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const std::string cmd = "script -qefc '" + escaped + "' /dev/null > " + q(dir / "tty.txt") + " 2>&1 < /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::file_bytes(dir / "tty.txt");
  const std::string tty = test::file_bytes(dir / "tty.txt");
  std::set<int> percents;
  for (const std::string& l : lines_of(tty)) {
    EXPECT_LE(l.size(), 80u) << l;
    std::smatch m;
    if (std::regex_search(l, m, std::regex("^lod: simplify \\[[#.]+\\] ([0-9]+)%"))) percents.insert(std::stoi(m[1]));
  }
  std::set<int> inside;
  for (int p : percents)
    if (p > 0 && p < 100) inside.insert(p);
  EXPECT_GE(inside.size(), 5u) << tty;
  EXPECT_EQ(tty.find("0/1"), std::string::npos);  // no part counts for the user to puzzle over
}

// --max-bound end to end: the default keeps every level within 25 % of the diagonal, and the
// chain without a limit is the same chain continued.
TEST(LodCliOutput, MaxBoundStopsTheChain) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 24, false);
  auto levels = [&](const std::string& extra) {
    // Mapping bounds only: certified, even the torus's last levels stay within 25 %.
    const CliRun r = run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "t.glb") + " --json --no-certify " + extra);
    EXPECT_EQ(r.exit_code, 0) << r.out;
    return nlohmann::json::parse(r.out)["parts"][0]["levels"];
  };
  const auto limited = levels(""), unlimited = levels("--max-bound none"), half = levels("--max-bound 0.5");
  ASSERT_GE(limited.size(), 2u);
  ASSERT_GT(unlimited.size(), limited.size());  // the torus's coarse levels exceed 25 %
  for (size_t i = 0; i < limited.size(); ++i) {
    EXPECT_LE(limited[i]["bound_relative"].get<double>(), 0.25);
    EXPECT_EQ(limited[i]["triangles"], unlimited[i]["triangles"]);
  }
  EXPECT_GT(unlimited[limited.size()]["bound_relative"].get<double>(), 0.25);  // stopped at the first beyond
  for (const auto& l : half) EXPECT_LE(l["bound"].get<double>(), 0.5);
  EXPECT_GT(unlimited[half.size()]["bound"].get<double>(), 0.5);
  EXPECT_EQ(run_cli(dir, "lod " + q(torus) + " -o " + q(dir / "t.glb") + " --max-bound -1%").exit_code, 2);
}

}  // namespace
}  // namespace boundlod
