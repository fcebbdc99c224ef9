// Determinism of the command line (issue 9): the same input and options give byte-identical
// .blpm, GLB and OBJ files across runs and across `--threads 1` / `--threads 2`, on a generated
// scene of six parts of different sizes (so TBB hands the parts to threads in varying orders).
// Each file's FNV-1a hash is printed, as evidence for docs/hardening.md.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "io/blpm.h"
#include "support/file_bytes.h"
#include "support/models.h"

namespace boundlod {
namespace {

namespace fs = std::filesystem;

// `"path"` for the shell, and words joined by spaces (appends only: g++ 12's -Wrestrict misfires
// on chains of std::string operator+ here).
std::string quoted(const fs::path& p) {
  std::string s = "\"";
  s += p.string();
  s += '"';
  return s;
}

std::string join(std::initializer_list<std::string> words) {
  std::string s;
  for (const std::string& w : words) {
    if (!s.empty()) s += ' ';
    s += w;
  }
  return s;
}

// Runs `boundlod ARGS`; returns its stdout, fails the test on a non-zero exit.
std::string run_cli(const fs::path& dir, const std::string& args) {
  const fs::path out = dir / "stdout.txt";
  const std::string cmd = join({quoted(BOUNDLOD_CLI_PATH), args, ">", quoted(out), "2>&1"});
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << args << "\n" << test::file_bytes(out);
  return test::file_bytes(out);
}

Part part(const std::string& name, Mesh mesh, Vec3 offset) {
  mesh.uvs.clear(), mesh.uv_triangles.clear();
  for (Vec3& p : mesh.positions) p = p + offset;
  return {name, "", Part{}.transform, std::move(mesh)};
}

// About 3,700 triangles in six parts: a closed torus, a sphere, open grid and terrain, the
// non-manifold fins (locked junction copies) and a small torus.
fs::path write_scene_file(const fs::path& dir) {
  Scene s;
  s.parts.push_back(part("torus", make_wrinkled_torus(24), {0, 0, 0}));
  s.parts.push_back(part("sphere", make_sphere(12, 16), {3, 0, 0}));
  s.parts.push_back(part("grid", make_grid(12), {0, 3, 0}));
  s.parts.push_back(part("terrain", make_terrain(16), {3, 3, 0}));
  s.parts.push_back(part("fins", make_fins(4, 3), {0, 0, 3}));
  s.parts.push_back(part("small_torus", make_wrinkled_torus(10), {3, 0, 3}));
  write_scene(dir / "scene.obj", s);
  return dir / "scene.obj";
}

// Runs `command` with `-o DIR/NAME<i>EXT` for --threads 1, 2, 2 and expects one set of bytes in
// the files it writes: NAME<i>EXT itself, or NAME<i><suffix>EXT for each of `suffixes`.
void expect_same_bytes(const fs::path& dir, const std::string& command, const std::string& name, const std::string& ext,
                       const std::vector<std::string>& suffixes = {""}) {
  std::string first;
  int run = 0;
  for (int threads : {1, 2, 2}) {
    const std::string stem = name + std::to_string(run++);
    run_cli(dir, join({command, "-o", quoted(dir / (stem + ext)), "--threads", std::to_string(threads)}));
    std::string bytes;
    for (const std::string& suffix : suffixes) {
      const fs::path out = dir / (stem + suffix + ext);
      ASSERT_TRUE(fs::exists(out)) << out;
      bytes += test::file_bytes(out);
    }
    if (first.empty()) {
      first = bytes;
      std::printf("%-8s %8zu bytes  fnv1a64 %016llx\n", name.c_str(), bytes.size(),
                  static_cast<unsigned long long>(detail::fnv1a64(bytes)));
    }
    EXPECT_TRUE(bytes == first) << command << ": --threads " << threads << " (run " << run << ") differs";
  }
}

TEST(CliDeterminism, OutputsAreByteIdenticalAcrossRunsAndThreadCounts) {
  const fs::path dir = test::temp_dir();
  const std::string in = quoted(write_scene_file(dir));
  expect_same_bytes(dir, join({"pm", in, "--quiet"}), "pm", ".blpm");
  expect_same_bytes(dir, join({"lod", in, "--quiet"}), "lod", ".glb");
  expect_same_bytes(dir, join({"lod", in, "--quiet --format obj --levels 3"}), "lod_obj", ".obj",
                    {"_lod0", "_lod1", "_lod2"});
  expect_same_bytes(dir, join({"simplify", in, "--ratio 0.25"}), "simplify", ".obj");
  // extract is serial; still the same bytes on every run.
  const std::string blpm = quoted(dir / "pm0.blpm");
  run_cli(dir, join({"extract", blpm, "-o", quoted(dir / "x0.obj"), "--triangles 900"}));
  run_cli(dir, join({"extract", blpm, "-o", quoted(dir / "x1.obj"), "--triangles 900"}));
  EXPECT_TRUE(test::file_bytes(dir / "x0.obj") == test::file_bytes(dir / "x1.obj"));
  // The referee's parallel sampling: the same distances with 1 and 2 threads.
  const std::string lod = quoted(dir / "simplify0.obj");
  EXPECT_EQ(run_cli(dir, join({"measure", in, lod, "--json --samples 20000 --threads 1"})),
            run_cli(dir, join({"measure", in, lod, "--json --samples 20000 --threads 2"})));
}

}  // namespace
}  // namespace boundlod
