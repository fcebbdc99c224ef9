// Issue 27 (red team), writes that were not safe:
//  - the temporary beside an output was OUT.tmp.<pid>, opened with fopen("wb"): a symlink or hard
//    link planted at that predictable name was followed and its target overwritten;
//  - an output could be the input (`pm m.obj -o m.obj` replaced the mesh by .blpm bytes);
//  - `lod --format obj` renamed each level as it was written, so a failure left new and old
//    levels mixed.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "boundlod/error.h"
#include "boundlod/generate.h"
#include "boundlod/io.h"
#include "boundlod/lod.h"
#include "boundlod/pm_file.h"
#include "boundlod/simplify.h"
#include "io/batch_write.h"
#include "io/temp_output.h"
#include "support/cli_run.h"
#include "support/file_bytes.h"
#include "support/models.h"

namespace boundlod {
namespace {

namespace fs = std::filesystem;

void write_bytes(const fs::path& p, const std::string& bytes) { std::ofstream(p, std::ios::binary) << bytes; }

Scene tetra_scene() {
  Scene s;
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  s.parts.push_back({"tetra", "", Part{}.transform, m});
  return s;
}

// Each writer, on a small input, writing `target`.
void write_with(const std::string& writer, const fs::path& target) {
  const Scene scene = tetra_scene();
  if (writer == "obj" || writer == "ply") {
    write_scene(target, scene);
  } else if (writer == "blpm") {
    write_pm_file(target, PmFile{{PmPart{"tetra", "", Part{}.transform, simplify(scene.parts[0].mesh).pm}}});
  } else if (writer == "glb") {
    LodScene lod;
    const Mesh& m = scene.parts[0].mesh;
    lod.parts.push_back({"tetra", "", Part{}.transform, build_lod_chain(m, simplify(m).pm, {})});
    write_lod_glb(target, lod);
  } else {  // the report's JSON and SVG
    write_file_atomically(target, "{}\n");
  }
}

// The old temporary's name was predictable: plant a symlink and a hard link there, both to a
// file that must survive. Run in this process, so getpid() is the writer's pid.
TEST(OutputSafety, LinksPlantedAtTheOldTemporaryNameAreNotFollowed) {
  for (const std::string writer : {"obj", "ply", "blpm", "glb", "json"}) {
    for (const bool hard : {false, true}) {
      const fs::path dir = test::temp_dir();
      const fs::path victim = dir / "victim.txt", target = dir / ("out." + writer);
      write_bytes(victim, "precious\n");
      const fs::path planted = target.string() + ".tmp." + std::to_string(::getpid());
      if (hard)
        fs::create_hard_link(victim, planted);
      else
        fs::create_symlink(victim, planted);
      write_with(writer, target);
      const std::string what = writer + (hard ? " (hard link)" : " (symlink)");
      EXPECT_EQ(test::file_bytes(victim), "precious\n") << what;
      EXPECT_FALSE(fs::is_symlink(target)) << what;
      EXPECT_TRUE(fs::is_regular_file(target)) << what;
      EXPECT_FALSE(fs::equivalent(target, victim)) << what;
      if (writer == "obj" || writer == "ply") {
        EXPECT_EQ(read_scene(target).parts.at(0).mesh.triangles.size(), 4u) << what;
      }
      // Only the target, the victim and the planted link (left alone) remain.
      EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 3) << what;
    }
  }
}

// The temporary is new, beside the target, named after it with 12 random characters: not the
// pid, different every time.
TEST(OutputSafety, TemporaryNamesAreFreshAndUnpredictable) {
  const fs::path dir = test::temp_dir();
  std::set<std::string> names;
  for (int i = 0; i < 20; ++i) {
    detail::TempOutput temp(dir / "out.obj");
    const std::string name = temp.path().filename().string();
    EXPECT_EQ(temp.path().parent_path(), dir);
    ASSERT_TRUE(name.starts_with("out.obj.tmp.")) << name;
    EXPECT_EQ(name.size(), std::string("out.obj.tmp.").size() + 12) << name;
    EXPECT_EQ(name.find(std::to_string(::getpid())), std::string::npos) << name;
    EXPECT_TRUE(fs::is_regular_file(temp.path()));
    names.insert(name);
  }
  EXPECT_EQ(names.size(), 20u);
  EXPECT_TRUE(fs::is_empty(dir));  // none committed: all removed
}

// A batch renames nothing until every file is complete, and leaves nothing when a target is a
// directory (checked before the first rename).
TEST(OutputSafety, BatchPutsNothingInPlaceWhenOneTargetCannotBeReplaced) {
  const fs::path dir = test::temp_dir();
  write_bytes(dir / "a.txt", "old a\n");
  fs::create_directory(dir / "b.txt");
  {
    detail::OutputBatch batch;
    detail::write_bytes_to(batch, dir / "a.txt", "new a\n");
    detail::write_bytes_to(batch, dir / "b.txt", "new b\n");
    EXPECT_THROW(batch.commit(), InputError);
  }
  EXPECT_EQ(test::file_bytes(dir / "a.txt"), "old a\n");
  EXPECT_TRUE(fs::is_directory(dir / "b.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

using test::CliRun;
using test::run_cli;

std::string q(const fs::path& p) { return "\"" + p.string() + "\""; }

fs::path write_tetra_obj(const fs::path& dir, const std::string& name) {
  write_scene(dir / name, tetra_scene());
  return dir / name;
}

// `pm m.obj -o m.obj` wrote .blpm bytes over the mesh (then `info m.obj`: 0 parts, exit 0).
TEST(CliOutputs, AnOutputThatIsTheInputIsRefusedByEveryCommand) {
  const fs::path dir = test::temp_dir();
  const fs::path in = write_tetra_obj(dir, "m.obj");
  const std::string original = test::file_bytes(in);
  fs::create_directory(dir / "sub");
  fs::create_symlink(in, dir / "link.obj");
  fs::create_hard_link(in, dir / "hard.obj");
  fs::create_symlink(in, dir / "link.blpm");
  const std::vector<std::string> same = {q(in), q(dir / "sub" / ".." / "m.obj"), q(dir / "link.obj"),
                                         q(dir / "hard.obj")};
  for (const std::string& out : same) {
    CliRun r = run_cli(dir, "simplify " + q(in) + " -o " + out + " --ratio 0.5");
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.out;
    EXPECT_NE(r.out.find("is the input"), std::string::npos) << r.out;
  }
  CliRun r = run_cli(dir, "pm " + q(in) + " -o " + q(in));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("expected .blpm"), std::string::npos) << r.out;
  r = run_cli(dir, "pm " + q(in) + " -o " + q(dir / "link.blpm"));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("is the input"), std::string::npos) << r.out;
  // lod: the GLB, a level file, the report or its plot.
  const fs::path lod0 = write_tetra_obj(dir, "t_lod0.obj");
  const std::string lod0_bytes = test::file_bytes(lod0);
  for (const std::string& args :
       {"lod " + q(in) + " -o " + q(dir / "link.glb"), "lod " + q(lod0) + " -o " + q(dir / "t.obj") + " --levels 2",
        "lod " + q(lod0) + " -o " + q(dir / "t") + " --format obj --levels 2",
        "lod " + q(in) + " -o " + q(dir / "x.glb") + " --report " + q(in),
        "lod " + q(in) + " -o " + q(dir / "x.glb") + " --report " + q(dir / "m.svg"),
        "lod " + q(in) + " -o " + q(dir / "x.glb") + " --report " + q(dir / "x.glb")}) {
    if (args.find("link.glb") != std::string::npos) fs::create_symlink(in, dir / "link.glb");
    if (args.find("m.svg") != std::string::npos) fs::create_symlink(in, dir / "m.svg");
    r = run_cli(dir, args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
    EXPECT_TRUE(r.out.find("is the input") != std::string::npos || r.out.find("are the same file") != std::string::npos)
        << args << ": " << r.out;
  }
  // extract: the .blpm it reads.
  ASSERT_EQ(run_cli(dir, "pm " + q(in) + " -o " + q(dir / "m.blpm")).exit_code, 0);
  const std::string blpm = test::file_bytes(dir / "m.blpm");
  fs::create_symlink(dir / "m.blpm", dir / "pm_link.obj");
  r = run_cli(dir, "extract " + q(dir / "m.blpm") + " -o " + q(dir / "pm_link.obj") + " --triangles 2");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("is the input"), std::string::npos) << r.out;
  EXPECT_EQ(test::file_bytes(dir / "m.blpm"), blpm);
  EXPECT_EQ(test::file_bytes(in), original);
  EXPECT_EQ(test::file_bytes(lod0), lod0_bytes);
}

// `--format` and the extension agree; an output extension no command writes is a usage error
// before any work (lod -o x.txt wrote a GLB named x.txt; simplify -o x.stl failed after
// simplifying, exit 1).
TEST(CliOutputs, FormatAndExtensionMustAgree) {
  const fs::path dir = test::temp_dir();
  const fs::path in = write_tetra_obj(dir, "m.obj");
  for (const std::string& args :
       {"lod " + q(in) + " -o " + q(dir / "x.glb") + " --format obj",
        "lod " + q(in) + " -o " + q(dir / "x.obj") + " --format ply",
        "lod " + q(in) + " -o " + q(dir / "x.ply") + " --format glb", "lod " + q(in) + " -o " + q(dir / "x.txt"),
        "simplify " + q(in) + " -o " + q(dir / "x.stl") + " --ratio 0.5",
        "simplify " + q(in) + " -o " + q(dir / "x") + " --ratio 0.5", "pm " + q(in) + " -o " + q(dir / "x.glb"),
        "extract " + q(dir / "none.blpm") + " -o " + q(dir / "x.glb") + " --triangles 2"}) {
    const CliRun r = run_cli(dir, args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.out;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);  // m.obj, stdout.txt
  // A directory in the output's place: refused before any work (the batch would refuse it too,
  // but only after the results were printed).
  fs::create_directory(dir / "d.obj");
  CliRun r = run_cli(dir, "simplify " + q(in) + " -o " + q(dir / "d.obj") + " --ratio 0.5");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("is a directory"), std::string::npos) << r.out;
  fs::remove(dir / "d.obj");
  // Agreeing, or without an extension for obj/ply: written.
  EXPECT_EQ(run_cli(dir, "lod " + q(in) + " -o " + q(dir / "y.OBJ") + " --format obj --levels 2").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "y_lod0.obj"));
  EXPECT_EQ(run_cli(dir, "lod " + q(in) + " -o " + q(dir / "z") + " --format ply --levels 2").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "z_lod0.ply"));
}

// `lod --format obj` renamed each level as it was written, so a failure at level 1 (here its name
// is taken by a directory) left the new level 0 beside the old level 2. Now such a target is
// refused before any work, and a failure while writing replaces no level at all
// (OutputSafety.BatchPutsNothingInPlaceWhenOneTargetCannotBeReplaced; for a signal,
// Interrupt.EveryTerminatingSignalRemovesTheTemporaries).
TEST(CliOutputs, LodLevelsAreReplacedAllOrNone) {
  const fs::path dir = test::temp_dir();
  Scene s;
  s.parts.push_back({"torus", "", Part{}.transform, make_wrinkled_torus(12)});
  write_scene(dir / "torus.obj", s);
  write_bytes(dir / "t_lod0.obj", "old level 0\n");
  fs::create_directory(dir / "t_lod1.obj");
  write_bytes(dir / "t_lod2.obj", "old level 2\n");
  const CliRun r = run_cli(dir, "lod " + q(dir / "torus.obj") + " -o " + q(dir / "t.obj") + " --levels 3");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("t_lod1.obj is a directory"), std::string::npos) << r.out;
  EXPECT_EQ(test::file_bytes(dir / "t_lod0.obj"), "old level 0\n");
  EXPECT_EQ(test::file_bytes(dir / "t_lod2.obj"), "old level 2\n");
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

}  // namespace
}  // namespace boundlod
