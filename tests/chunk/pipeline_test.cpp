// The chunk pipeline: one task with its border locked, then the whole pipeline, each bound checked
// against the independent referee (measure.h, dense sampling) on every level it reports, and the
// work asserted beside it (collapses, triangles reached, passes).
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "boundlod/error.h"
#include "boundlod/generate.h"
#include "boundlod/measure.h"
#include "boundlod/stats.h"
#include "chunk/chunk_file.h"
#include "chunk/chunk_task.h"
#include "chunk/chunker.h"
#include "chunk/pipeline.h"
#include "chunk_test_util.h"
#include "geom/round_up.h"
#include "support/file_bytes.h"

namespace boundlod::test {
namespace {

Mesh mesh_of(const detail::Chunk& c) {
  Mesh m;
  m.positions = c.positions;
  m.triangles = c.triangles;
  return m;
}

// The referee with enough samples for meshes of a few thousand triangles, less its own rounding
// (it measures about 1e-16 between a mesh and itself): 1e-12 of the bbox diagonal.
double referee(const Mesh& a, const Mesh& b) {
  const HausdorffResult h = measure_hausdorff(a, b, {.sampling = {.samples = 200'000, .seed = 7}});
  return std::max(0.0, h.hausdorff - 1e-12 * h.bbox_diagonal);
}

// A torus (2·n² triangles) written as binary PLY and cut into chunks of at most `cap` triangles.
std::filesystem::path chunked_torus(const std::filesystem::path& dir, int n, uint64_t cap, Mesh* mesh = nullptr) {
  const Mesh m = make_wrinkled_torus(n);
  const auto input = write_variant(dir, "torus", m.positions, faces_of(m), Variant::PlyLittle);
  detail::chunk_mesh_file(input, dir / "chunks", {.memory_budget = 0, .max_chunk_triangles = cap});
  if (mesh) *mesh = m;
  return dir / "chunks";
}

// All chunk files of a folder's pass joined (the mesh that pass produced).
Mesh pass_mesh(const std::filesystem::path& pass_dir) {
  std::vector<detail::Chunk> parts;
  for (int g = 0;; ++g) {
    char name[32];
    std::snprintf(name, sizeof name, "group_%06d.bin", g);
    if (!std::filesystem::exists(pass_dir / name)) break;
    parts.push_back(detail::read_chunk_file(pass_dir / name));
  }
  return mesh_of(detail::join_chunks(parts));
}

TEST(ChunkTask, LockedBorderStaysAndTheBoundHolds) {
  const std::filesystem::path dir = temp_dir();
  const auto chunks = chunked_torus(dir, 40, 800);
  const detail::Chunk in = detail::read_chunk_file(chunks / "chunk_000000.bin");
  // Lock every third vertex of the chunk (an external set, as the pipeline's border).
  std::vector<uint32_t> locked;
  for (size_t i = 0; i < in.global_ids.size(); i += 10) locked.push_back(in.global_ids[i]);
  const detail::ChunkTaskRecord rec = detail::run_chunk_task({.inputs = {chunks / "chunk_000000.bin"},
                                                              .locked = locked,
                                                              .output = dir / "out.bin",
                                                              .record = dir / "out.json",
                                                              .target_triangles = 0,
                                                              .max_error = 0.01,
                                                              .certify = true,
                                                              .keep_components = true});
  const detail::Chunk out = detail::read_chunk_file(dir / "out.bin");
  EXPECT_GT(rec.collapses, 20u);
  EXPECT_LT(out.triangles.size(), in.triangles.size());
  EXPECT_EQ(rec.locked_vertices, locked.size());
  EXPECT_EQ(rec.triangles, out.triangles.size());
  // Every locked vertex survives, with its global id and its position bit for bit.
  for (uint32_t g : locked) {
    const auto it = std::lower_bound(out.global_ids.begin(), out.global_ids.end(), g);
    ASSERT_TRUE(it != out.global_ids.end() && *it == g) << g;
    const auto at = std::lower_bound(in.global_ids.begin(), in.global_ids.end(), g) - in.global_ids.begin();
    EXPECT_EQ(out.positions[it - out.global_ids.begin()], in.positions[at]);
  }
  EXPECT_TRUE(std::is_sorted(out.global_ids.begin(), out.global_ids.end()));
  EXPECT_LE(rec.bound, 0.01);
  EXPECT_LE(referee(mesh_of(in), mesh_of(out)), rec.bound);
  // The record file says the same.
  const detail::ChunkTaskRecord again = detail::read_record_file(dir / "out.json");
  EXPECT_EQ(again.bound, rec.bound);
  EXPECT_EQ(again.collapses, rec.collapses);
}

TEST(ChunkTask, TaskFileRoundTrips) {
  const detail::ChunkTask t{.inputs = {"a.bin", "b.bin"},
                            .locked = {1, 5, 9},
                            .output = "o.bin",
                            .record = "o.json",
                            .target_triangles = 12,
                            .max_error = 0.25,
                            .certify = false,
                            .keep_components = true,
                            .order = Order::Quadric,
                            .probe = true,
                            .continuum = "o.probe.blpm"};
  const std::filesystem::path dir = temp_dir();
  const auto file = write_file(dir, "task.json", detail::task_json(t));
  const detail::ChunkTask u = detail::read_task_file(file);
  EXPECT_EQ(detail::task_json(u), detail::task_json(t));
  EXPECT_EQ(u.locked, t.locked);
  EXPECT_EQ(u.max_error, 0.25);
  EXPECT_EQ(u.order, Order::Quadric);
  EXPECT_EQ(u.continuum, "o.probe.blpm");
  auto j = nlohmann::json::parse(detail::task_json(t));
  j["order"] = "fastest";
  EXPECT_THROW(detail::read_task_file(write_file(dir, "bad.json", j.dump())), InputError);
}

// The bound at every level: each pass against its own input, the running sum against the original.
void expect_bounds_hold(const std::filesystem::path& work, const detail::PipelineReport& r, const Mesh& original) {
  Mesh before = original;
  double sum = 0;
  for (const auto& pass : r.passes) {
    char name[16];
    std::snprintf(name, sizeof name, "pass_%02u", pass.level);
    const Mesh after = pass_mesh(work / name);
    EXPECT_EQ(after.triangles.size(), pass.triangles_out);
    // The torus is closed: the chunks still join along their locked borders, with no crack.
    EXPECT_EQ(compute_stats(after).border_edges, 0u) << "pass " << pass.level;
    EXPECT_LE(referee(before, after), pass.bound) << "pass " << pass.level;
    sum += pass.bound;
    EXPECT_LE(referee(original, after), sum * (1 + 1e-12)) << "after pass " << pass.level;
    before = after;
  }
  EXPECT_LE(referee(original, r.mesh), r.bound);
}

TEST(ChunkPipeline, TriangleTargetReachedAndTheBoundHoldsOnEveryPass) {
  const std::filesystem::path dir = temp_dir();
  Mesh original;
  const auto chunks = chunked_torus(dir, 50, 600, &original);  // 5,000 triangles, ≥ 9 chunks
  const uint32_t target = 500;
  const detail::PipelineReport r =
      detail::run_pipeline(chunks, dir / "work", {.target_triangles = target, .threads = 2, .core_triangles = 1500});
  ASSERT_GT(r.passes.size(), 1u);
  EXPECT_GT(r.passes.front().groups.size(), 4u);
  EXPECT_EQ(r.passes.back().groups.size(), 1u);
  EXPECT_LE(r.mesh.triangles.size(), target);
  EXPECT_GE(r.mesh.triangles.size(), target - 4);
  // Collapses with locked borders before the last pass (the cap of 1,500 per task forces them),
  // and in the last pass, all borders free.
  uint64_t locked_collapses = 0;
  for (size_t p = 0; p + 1 < r.passes.size(); ++p)
    for (const auto& g : r.passes[p].groups) locked_collapses += g.record.locked_vertices > 0 ? g.record.collapses : 0;
  EXPECT_GT(locked_collapses, 1000u);
  EXPECT_GT(r.passes.back().groups.front().record.collapses, 0u);
  EXPECT_TRUE(std::isfinite(r.passes[r.passes.size() - 2].threshold));
  // Pass 0 locked its borders: some locked vertices in every group, none in the last pass.
  for (const auto& g : r.passes.front().groups) EXPECT_GT(g.record.locked_vertices, 0u);
  EXPECT_EQ(r.passes.back().groups.front().record.locked_vertices, 0u);
  EXPECT_GT(r.composed_bound, 0);
  EXPECT_LE(r.bound, geom::add_up(r.composed_bound, r.rounding));
  expect_bounds_hold(dir / "work", r, original);
}

TEST(ChunkPipeline, ErrorLimitSharedAmongPassesAndKept) {
  const std::filesystem::path dir = temp_dir();
  Mesh original;
  const auto chunks = chunked_torus(dir, 50, 600, &original);
  const double limit = 0.03;
  const detail::PipelineReport r =
      detail::run_pipeline(chunks, dir / "work", {.max_error = limit, .threads = 2, .core_triangles = 1500});
  ASSERT_GT(r.passes.size(), 1u);
  EXPECT_LE(r.bound, limit);
  EXPECT_LT(r.mesh.triangles.size(), original.triangles.size() * 7 / 10);  // work was done
  double spent = 0;
  for (const auto& pass : r.passes) {
    for (const auto& g : pass.groups) EXPECT_LE(g.record.bound, g.max_error);
    spent += pass.bound;
  }
  EXPECT_LE(spent, limit);
  expect_bounds_hold(dir / "work", r, original);
}

TEST(ChunkPipeline, SameFilesWhateverTheThreadCount) {
  const std::filesystem::path dir = temp_dir();
  const auto chunks = chunked_torus(dir, 40, 500);
  const detail::PipelineReport one =
      detail::run_pipeline(chunks, dir / "one", {.target_triangles = 300, .threads = 1, .core_triangles = 800});
  const detail::PipelineReport two =
      detail::run_pipeline(chunks, dir / "two", {.target_triangles = 300, .threads = 2, .core_triangles = 800});
  ASSERT_GT(one.passes.size(), 1u);
  EXPECT_EQ(detail::pipeline_json(one), detail::pipeline_json(two));
  EXPECT_EQ(one.mesh.positions, two.mesh.positions);
  EXPECT_EQ(one.mesh.triangles, two.mesh.triangles);
  size_t files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir / "one")) {
    if (!e.is_regular_file()) continue;
    const auto rel = std::filesystem::relative(e.path(), dir / "one");
    if (rel.extension() == ".bin") {
      EXPECT_EQ(test::file_bytes(e.path()), test::file_bytes(dir / "two" / rel)) << rel;
      ++files;
    }
  }
  EXPECT_GT(files, 4u);
}

// Another scheduler's hook: the task files handed over pass by pass, run here in reverse order
// from the files alone (as a Dask worker would), give the same bytes as the local threads.
TEST(ChunkPipeline, TaskFilesRunByAnotherSchedulerGiveTheSameFiles) {
  const std::filesystem::path dir = temp_dir();
  const auto chunks = chunked_torus(dir, 40, 500);
  const detail::PipelineReport threaded =
      detail::run_pipeline(chunks, dir / "threads", {.target_triangles = 300, .threads = 2, .core_triangles = 800});
  size_t calls = 0, tasks = 0;
  const detail::PipelineReport other =
      detail::run_pipeline(chunks, dir / "other",
                           {.target_triangles = 300,
                            .threads = 1,
                            .core_triangles = 800,
                            .run_task_files = [&](const std::vector<std::filesystem::path>& files) {
                              ++calls;
                              for (auto f = files.rbegin(); f != files.rend(); ++f) {
                                ASSERT_TRUE(std::filesystem::exists(*f)) << *f;
                                detail::run_chunk_task(detail::read_task_file(*f));
                                ++tasks;
                              }
                            }});
  ASSERT_GT(other.passes.size(), 1u);
  EXPECT_GE(calls, other.passes.size());
  size_t groups = 0;
  for (const auto& p : other.passes) groups += p.groups.size();
  EXPECT_GE(tasks, groups);
  EXPECT_LE(other.mesh.triangles.size(), 300u);
  EXPECT_EQ(detail::pipeline_json(threaded), detail::pipeline_json(other));
  EXPECT_EQ(threaded.mesh.positions, other.mesh.positions);
  EXPECT_EQ(threaded.mesh.triangles, other.mesh.triangles);
  size_t files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir / "threads")) {
    if (!e.is_regular_file()) continue;
    const auto rel = std::filesystem::relative(e.path(), dir / "threads");
    if (rel.filename().string().rfind("task_", 0) == 0) continue;  // they name their folder
    EXPECT_EQ(test::file_bytes(e.path()), test::file_bytes(dir / "other" / rel)) << rel;
    files += rel.extension() == ".bin";
  }
  EXPECT_GT(files, 4u);
}

// A scheduler that returns without running the tasks: no record, an error naming it (never a
// record of an earlier run read in its place).
TEST(ChunkPipeline, TaskFilesNotRunIsAnError) {
  const std::filesystem::path dir = temp_dir();
  const auto chunks = chunked_torus(dir, 30, 500);
  detail::run_pipeline(chunks, dir / "work", {.target_triangles = 300, .threads = 1, .core_triangles = 800});
  EXPECT_THROW(detail::run_pipeline(chunks, dir / "work",
                                    {.target_triangles = 300,
                                     .threads = 1,
                                     .core_triangles = 800,
                                     .run_task_files = [](const std::vector<std::filesystem::path>&) {}}),
               InputError);
}

// The memory gate of the local threads: a task starts while the running ones and it fit the
// budget, or alone.
TEST(ChunkPipeline, MemoryGateAdmitsWithinTheBudget) {
  detail::MemoryGate gate(100);
  EXPECT_TRUE(gate.try_start(60));
  EXPECT_FALSE(gate.try_start(41));
  EXPECT_TRUE(gate.try_start(40));
  EXPECT_EQ(gate.running(), 100u);
  EXPECT_FALSE(gate.try_start(1));
  gate.finish(60);
  gate.finish(40);
  EXPECT_TRUE(gate.try_start(250));  // alone: a chunk larger than the budget still runs
  EXPECT_FALSE(gate.try_start(1));
  gate.finish(250);
  EXPECT_EQ(gate.running(), 0u);
  EXPECT_EQ(gate.peak(), 250u);
}

// --memory bounds the process: with 2 threads each task is planned within half the budget, and
// no two tasks ran at once beyond it (the gate's peak, seen on every pass).
TEST(ChunkPipeline, MemoryBudgetSharedByTheTasksRunningAtOnce) {
  const std::filesystem::path dir = temp_dir();
  Mesh original;
  const auto chunks = chunked_torus(dir, 50, 600, &original);  // 5,000 triangles
  const uint64_t budget = 2 * 1500 * detail::kTaskBytesPerTriangle;
  const detail::PipelineReport r = detail::run_pipeline(
      chunks, dir / "work", {.target_triangles = 500, .threads = 2, .memory_budget = budget, .concurrent_tasks = 2});
  ASSERT_GT(r.passes.size(), 1u);
  EXPECT_LE(r.mesh.triangles.size(), 500u);
  for (size_t p = 0; p < r.passes.size(); ++p) {
    const auto& pass = r.passes[p];
    EXPECT_GT(pass.peak_task_bytes, 0u);
    EXPECT_LE(pass.peak_task_bytes, budget) << "pass " << p;
    // The plan: what a pass keeps fits the next pass's groups at 1,500 triangles (budget / 2) each.
    if (p + 1 < r.passes.size()) {
      EXPECT_LE(pass.triangles_out, 1500u * r.passes[p + 1].groups.size()) << "pass " << p;
    }
    // Every task after the first pass holds at most its share, so two at once fit the budget.
    if (p > 0) {
      for (const auto& g : pass.groups) EXPECT_LE(g.record.input_triangles, 1500u) << "pass " << p;
    }
  }
  expect_bounds_hold(dir / "work", r, original);
}

// Cutting each probe's continuum at the pass's threshold gives the very files simplifying again
// to it gave (bound order: the rerun is a prefix of the probe's run), with the collapses done.
TEST(ChunkPipeline, ProbeContinuumCutEqualsTheRerun) {
  const std::filesystem::path dir = temp_dir();
  const auto chunks = chunked_torus(dir, 50, 600);
  const detail::PipelineOptions cut{.target_triangles = 500, .threads = 2, .core_triangles = 1500};
  detail::PipelineOptions rerun = cut;
  rerun.rerun_probes = true;
  const detail::PipelineReport a = detail::run_pipeline(chunks, dir / "cut", cut);
  const detail::PipelineReport b = detail::run_pipeline(chunks, dir / "rerun", rerun);
  ASSERT_GT(a.passes.size(), 1u);
  ASSERT_TRUE(std::isfinite(a.passes.front().threshold));
  uint64_t collapses = 0;
  for (size_t p = 0; p + 1 < a.passes.size(); ++p)
    for (const auto& g : a.passes[p].groups) collapses += g.record.collapses;
  EXPECT_GT(collapses, 1000u);
  EXPECT_EQ(detail::pipeline_json(a), detail::pipeline_json(b));
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
  size_t files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir / "cut")) {
    if (!e.is_regular_file()) continue;
    const auto rel = std::filesystem::relative(e.path(), dir / "cut");
    EXPECT_NE(rel.extension(), ".blpm") << rel << ": a continuum left behind";
    if (rel.filename().string().rfind("task_", 0) == 0) continue;  // they name their folder
    EXPECT_EQ(test::file_bytes(e.path()), test::file_bytes(dir / "rerun" / rel)) << rel;
    files += rel.extension() == ".bin";
  }
  EXPECT_GT(files, 4u);
}

// The quadric order through the chunks: every task ran it (the task files say so), the target is
// reached and the bound holds on every pass (every collapse is still fully evaluated).
TEST(ChunkPipeline, QuadricOrderThroughTheChunks) {
  const std::filesystem::path dir = temp_dir();
  Mesh original;
  const auto chunks = chunked_torus(dir, 50, 600, &original);
  const detail::PipelineReport r = detail::run_pipeline(
      chunks, dir / "work", {.target_triangles = 500, .threads = 2, .order = Order::Quadric, .core_triangles = 1500});
  ASSERT_GT(r.passes.size(), 1u);
  EXPECT_LE(r.mesh.triangles.size(), 500u);
  EXPECT_GE(r.mesh.triangles.size(), 496u);
  size_t tasks = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir / "work"))
    if (e.path().filename().string().rfind("task_", 0) == 0) {
      EXPECT_EQ(detail::read_task_file(e.path()).order, Order::Quadric) << e.path();
      ++tasks;
    }
  EXPECT_GT(tasks, 8u);
  expect_bounds_hold(dir / "work", r, original);
}

}  // namespace
}  // namespace boundlod::test
