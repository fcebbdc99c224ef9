// `boundlod lod`, `pm` and `extract` end to end: the report's keys, measured ≤ bound on every
// level, the plot, and extraction from a .blpm equal to simplify + extract_lod.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/pm_file.h"
#include "boundlod/simplify.h"
#include "support/cli_run.h"
#include "support/file_bytes.h"
#include "support/models.h"

namespace boundlod {
namespace {

using test::CliRun;
using test::run_cli;

// A torus as PLY (binary float32, so the CLI reads back exactly what the test simplifies).
std::filesystem::path write_torus(const std::filesystem::path& dir, int n) {
  Scene s;
  s.parts.push_back({"torus", "", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, make_wrinkled_torus(n)});
  s.parts[0].mesh.uvs.clear(), s.parts[0].mesh.uv_triangles.clear();
  write_scene(dir / "torus.ply", s);
  return dir / "torus.ply";
}

// A sphere with 12 small closed spheres beside it (13 components), as PLY.
std::filesystem::path write_bumpy(const std::filesystem::path& dir) {
  Mesh m = make_sphere(16, 32);
  const Mesh bump = make_sphere(4, 6);
  for (int k = 0; k < 12; ++k) {
    const auto base = static_cast<uint32_t>(m.positions.size());
    const double a = k * 0.52;
    for (const Vec3& p : bump.positions) m.positions.push_back(0.04 * p + Vec3{std::cos(a), std::sin(a), 0});
    for (const Tri& t : bump.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  Scene s;
  s.parts.push_back({"bumpy", "", Part{}.transform, m});
  write_scene(dir / "bumpy.ply", s);
  return dir / "bumpy.ply";
}

TEST(LodCli, InfoReportsTheComponentsKeptPerLevel) {
  const auto dir = test::temp_dir();
  const auto in = write_bumpy(dir);
  for (const bool keep : {false, true}) {
    const auto glb = dir / (keep ? "kept.glb" : "free.glb");
    const CliRun r = run_cli(
        dir, "lod \"" + in.string() + "\" -o \"" + glb.string() + "\" --quiet" + (keep ? " --keep-components" : ""));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const CliRun info = run_cli(dir, "info --json \"" + glb.string() + "\"");
    ASSERT_EQ(info.exit_code, 0) << info.out;
    const nlohmann::json levels = nlohmann::json::parse(info.out)["lod_levels"];
    ASSERT_GE(levels.size(), 3u) << info.out;
    EXPECT_EQ(levels[0]["components"], 13);
    for (size_t k = 1; k < levels.size(); ++k) {
      EXPECT_LT(levels[k]["triangles"], levels[k - 1]["triangles"]);
      EXPECT_LE(levels[k]["components"], levels[k - 1]["components"]);
    }
    if (keep)
      EXPECT_EQ(levels.back()["components"], 13) << info.out;
    else
      EXPECT_LT(levels.back()["components"], 13) << info.out;
  }
}

// A scene whose small parts vanish at the far levels (every bump a part of its own, issue 26):
// report.json's scene levels, the vanished levels, one file per scene level without the parts
// gone, and `info` on the GLB counting the parts of each level; --keep-components keeps them all.
TEST(LodCli, PartsVanishFromTheFarLevelsOfAScene) {
  const auto dir = test::temp_dir();
  const Scene scene = make_uneven_scene(8, true);  // 8 spheres and 12 bumps
  ASSERT_EQ(scene.parts.size(), 20u);
  write_scene(dir / "scene.obj", scene);
  ASSERT_EQ(read_scene(dir / "scene.obj").parts.size(), 20u);
  for (const bool keep : {false, true}) {
    const std::string name = keep ? "kept" : "free", flags = keep ? " --keep-components" : "";
    const CliRun r = run_cli(
        dir, "lod \"" + (dir / "scene.obj").string() + "\" -o \"" + (dir / (name + ".glb")).string() +
                 "\" --quiet --measure --samples 20000 --report \"" + (dir / (name + ".json")).string() + "\"" + flags);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(test::file_bytes(dir / (name + ".json")));
    const auto& levels = j["scene_levels"];
    ASSERT_GE(levels.size(), 3u);
    EXPECT_EQ(levels[0]["parts_kept"], 20);
    for (size_t k = 1; k < levels.size(); ++k) {
      EXPECT_LT(levels[k]["triangles"], levels[k - 1]["triangles"]);
      EXPECT_GE(levels[k]["bound"].get<double>(), levels[k - 1]["bound"].get<double>());
    }
    size_t vanished = 0;
    for (const auto& part : j["parts"])
      for (const auto& l : part["levels"]) {
        if (!l.value("vanished", false)) {
          EXPECT_LE(l["measured"].get<double>(), l["bound"].get<double>() + 1e-12) << l.dump();
          continue;
        }
        ++vanished;
        EXPECT_EQ(l["triangles"], 0);
        EXPECT_TRUE(l["measured"].is_null()) << "nothing of the part to measure";
        EXPECT_NE(part["name"].get<std::string>().find("_bump"), std::string::npos) << part["name"];
      }
    const CliRun info = run_cli(dir, "info --json \"" + (dir / (name + ".glb")).string() + "\"");
    ASSERT_EQ(info.exit_code, 0) << info.out;
    const nlohmann::json lod_levels = nlohmann::json::parse(info.out)["lod_levels"];
    ASSERT_GE(lod_levels.size(), 2u) << info.out;
    EXPECT_EQ(lod_levels[0]["parts"], 20);
    if (keep) {
      EXPECT_EQ(vanished, 0u);
      EXPECT_EQ(levels.back()["parts_kept"], 20);
      EXPECT_EQ(lod_levels.back()["parts"], 20) << info.out;
      continue;
    }
    std::printf("%zu parts vanish; last scene level: %d parts, %d triangles, bound %.5g\n", vanished,
                levels.back()["parts_kept"].get<int>(), levels.back()["triangles"].get<int>(),
                levels.back()["bound"].get<double>());
    EXPECT_GE(vanished, 1u);
    EXPECT_EQ(levels.back()["parts_kept"].get<size_t>(), 20 - vanished);
    EXPECT_EQ(lod_levels.back()["parts"].get<size_t>(), 20 - vanished) << info.out;
    // One file per scene level: a part that has vanished is not in it.
    const CliRun objs = run_cli(dir, "lod \"" + (dir / "scene.obj").string() + "\" -o \"" + (dir / "lv.obj").string() +
                                         "\" --quiet --no-certify --json");
    ASSERT_EQ(objs.exit_code, 0) << objs.out;
    const nlohmann::json obj_levels =
        nlohmann::json::parse(objs.out)["scene_levels"];  // a copy: the parsed document is a temporary
    for (size_t k = 0; k < obj_levels.size(); ++k) {
      const Scene level = read_scene(dir / ("lv_lod" + std::to_string(k) + ".obj"));
      EXPECT_EQ(level.parts.size(), obj_levels[k]["parts_kept"].get<size_t>()) << "file " << k;
    }
  }
}

// `pm` stores the scene's part removal order (version 5) and `extract --triangles` lets parts
// vanish by it; with --keep-components neither.
TEST(LodCli, PmAndExtractLetPartsVanish) {
  const auto dir = test::temp_dir();
  const Scene scene = make_uneven_scene(8, true);
  write_scene(dir / "scene.obj", scene);
  for (const bool keep : {false, true}) {
    const std::string name = keep ? "kept" : "free";
    const CliRun pm =
        run_cli(dir, "pm \"" + (dir / "scene.obj").string() + "\" -o \"" + (dir / (name + ".blpm")).string() +
                         "\" --json" + (keep ? " --keep-components" : ""));
    ASSERT_EQ(pm.exit_code, 0) << pm.out;
    EXPECT_EQ(nlohmann::json::parse(pm.out)["part_removals"].get<size_t>() > 0, !keep) << pm.out;
    EXPECT_EQ(test::file_bytes(dir / (name + ".blpm"))[4], keep ? 3 : 5);
    const auto out = dir / (name + ".obj");
    const CliRun ex = run_cli(dir, "extract \"" + (dir / (name + ".blpm")).string() + "\" -o \"" + out.string() +
                                       "\" --triangles 300 --json");
    ASSERT_EQ(ex.exit_code, 0) << ex.out;
    const nlohmann::json j = nlohmann::json::parse(ex.out);
    const size_t removed = j["parts_removed"];
    EXPECT_EQ(removed > 0, !keep) << ex.out;
    EXPECT_EQ(read_scene(out).parts.size(), 20 - removed);
    const CliRun m = run_cli(
        dir, "measure \"" + out.string() + "\" \"" + (dir / "scene.obj").string() + "\" --json --samples 200000");
    ASSERT_EQ(m.exit_code, 0) << m.out;
    EXPECT_LE(nlohmann::json::parse(m.out)["hausdorff"].get<double>(), j["bound"].get<double>()) << ex.out;
  }
}

TEST(LodCli, ReportHasEveryLevelWithMeasuredWithinTheBound) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 20);
  const CliRun r = run_cli(dir, "lod \"" + torus.string() + "\" -o \"" + (dir / "t.glb").string() + "\" --report \"" +
                                    (dir / "r.json").string() + "\" --measure --pixels 2");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("switch dist"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "t.glb"));
  const nlohmann::json j = nlohmann::json::parse(test::file_bytes(dir / "r.json"));
  ASSERT_EQ(j["parts"].size(), 1u);
  EXPECT_EQ(j["parts"][0]["name"], "torus");
  const auto& levels = j["parts"][0]["levels"];
  ASSERT_GE(levels.size(), 3u);
  EXPECT_EQ(j["view"]["pixels"], 2.0);
  for (const auto& l : levels) {
    for (const char* key : {"triangles", "bound", "bound_relative", "switch_distance", "screen_coverage", "measured"})
      EXPECT_TRUE(l.contains(key)) << key;
    // The referee's own floating-point noise (~1e-16 of the size) on a level that is exact.
    EXPECT_LE(l["measured"].get<double>(), l["bound"].get<double>() + 1e-12) << l.dump();
  }
  EXPECT_EQ(levels[0]["switch_distance"], 0.0);
  EXPECT_TRUE(levels[0]["screen_coverage"].is_null());
  EXPECT_LE(j["total_triangles"].get<double>(), 2 * j["input_triangles"].get<double>());
  const std::string svg = test::file_bytes(dir / "r.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);  // the measured curve
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(LodCli, ObjFormatWritesOneFilePerLevel) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 12);
  const CliRun r =
      run_cli(dir, "lod \"" + torus.string() + "\" -o \"" + (dir / "t.obj").string() + "\" --levels 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["parts"][0]["levels"].size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const auto f = dir / ("t_lod" + std::to_string(k) + ".obj");
    ASSERT_TRUE(std::filesystem::exists(f));
    EXPECT_EQ(read_scene(f).parts[0].mesh.triangles.size(), j["parts"][0]["levels"][k]["triangles"]);
  }
}

TEST(LodCli, BadArgumentsAndInputsGiveTheirExitCodes) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 8);
  EXPECT_EQ(run_cli(dir, "lod \"" + torus.string() + "\" -o x.glb --errors 0.1,abc").exit_code, 2);
  EXPECT_EQ(run_cli(dir, "lod \"" + torus.string() + "\" -o x.glb --levels 2 --errors 0.1").exit_code, 2);
  EXPECT_EQ(run_cli(dir, "lod \"" + (dir / "missing.obj").string() + "\" -o x.glb").exit_code, 1);
  std::ofstream(dir / "bad.blpm") << "BLPM but not really";
  EXPECT_EQ(run_cli(dir, "extract \"" + (dir / "bad.blpm").string() + "\" -o x.ply --triangles 10").exit_code, 1);
  EXPECT_EQ(run_cli(dir, "extract \"" + (dir / "bad.blpm").string() + "\" -o x.ply").exit_code, 2);
}

// `pm` then `extract --triangles N` writes exactly the file that simplify + extract_lod would.
// Issue 27: CLI11's PositiveNumber and Range let NaN through (every comparison with it is false).
TEST(LodCli, NanAndInfiniteViewOptionsAreUsageErrors) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 6);
  for (const std::string opt : {"--pixels nan", "--pixels inf", "--pixels 0", "--fov nan", "--fov inf", "--height nan",
                                "--height inf", "--height -1"}) {
    const CliRun r = run_cli(dir, "lod \"" + torus.string() + "\" -o \"" + (dir / "t.glb").string() + "\" " + opt);
    EXPECT_EQ(r.exit_code, 2) << opt << ": " << r.out;
    EXPECT_NE(r.out.find(opt.substr(0, opt.find(' ')) + ": expected a number"), std::string::npos)
        << opt << ": " << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "t.glb"));
}

TEST(LodCli, ExtractFromBlpmEqualsSimplifyAndExtractLod) {
  const auto dir = test::temp_dir();
  const auto torus = write_torus(dir, 16);
  const auto blpm = dir / "t.blpm";
  ASSERT_EQ(run_cli(dir, "pm \"" + torus.string() + "\" -o \"" + blpm.string() + "\" --quiet").exit_code, 0);

  const Scene input = read_scene(torus);
  const ProgressiveMesh pm = simplify(input.parts[0].mesh).pm;
  const PmFile file = read_pm_file(blpm);
  ASSERT_EQ(file.parts.size(), 1u);
  EXPECT_EQ(file.parts[0].pm.triangles_after, pm.triangles_after);
  for (uint32_t n : {400u, 100u, 20u}) {
    const auto out = dir / ("cli_" + std::to_string(n) + ".ply");
    const CliRun r =
        run_cli(dir, "extract \"" + blpm.string() + "\" -o \"" + out.string() + "\" --triangles " + std::to_string(n));
    ASSERT_EQ(r.exit_code, 0) << r.out;
    Scene direct;
    direct.parts.push_back({"torus", "", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, extract_lod(pm, n)});
    const auto expected = dir / ("lib_" + std::to_string(n) + ".ply");
    write_scene(expected, direct);
    EXPECT_EQ(test::file_bytes(out), test::file_bytes(expected)) << n << " triangles";
  }
  const CliRun e =
      run_cli(dir, "extract \"" + blpm.string() + "\" -o \"" + (dir / "e.obj").string() + "\" --error 1% --json");
  ASSERT_EQ(e.exit_code, 0) << e.out;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  EXPECT_LE(j["bound"].get<double>(), 0.01 * 4.1);  // the torus's diagonal is < 4.1
  EXPECT_TRUE(j["certified_bound"].is_number());
  // --no-certify: the mapping's proof alone, and with --error the level it proves (finer).
  const CliRun m = run_cli(
      dir, "extract \"" + blpm.string() + "\" -o \"" + (dir / "m.obj").string() + "\" --error 1% --json --no-certify");
  ASSERT_EQ(m.exit_code, 0) << m.out;
  const nlohmann::json k = nlohmann::json::parse(m.out);
  EXPECT_TRUE(k["certified_bound"].is_null());
  EXPECT_EQ(k["bound"].get<double>(), k["mapping_bound"].get<double>());
  EXPECT_LE(k["bound"].get<double>(), 0.01 * 4.1);
  EXPECT_GE(k["triangles"].get<uint64_t>(), j["triangles"].get<uint64_t>());
}

}  // namespace
}  // namespace boundlod
