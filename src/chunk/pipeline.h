// boundlod — the chunk pipeline (internal; docs/chunks.md, "The pipeline"):
//
//   pass 0:  every chunk of chunker.h simplified alone, its border with other chunks locked
//   pass k:  the outputs of pass k − 1 joined in 2 × 2 × 2 blocks of grid cells (cell >> k), the
//            borders now inside a block unlocked, simplified again
//   …        until one chunk is left (or a triangle target is reached), then the final mesh.
//
// Every task is a pure function of files (chunk_task.h), planned from the manifest alone, so any
// scheduler can run them; run_pipeline runs them on local threads, or hands each pass's task
// files to PipelineOptions::run_task_files (Dask: python/boundlod/distributed.py). Same files in
// → byte-identical files out, whatever the thread count or scheduler.
//
// The bound, against the ORIGINAL input (proof in docs/chunks.md): within one pass the chunks
// partition the mesh, so H(∪ A_c, ∪ B_c) ≤ max_c H(A_c, B_c); across passes the Hausdorff
// distance is a metric, so H(original, final) ≤ Σ_passes max_c bound_c. Each task's bound is
// already the smaller of its mapping bound and its certified distance to its own input; the final
// mesh is then certified against the original in core when that fits the memory budget.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "boundlod/mesh.h"
#include "chunk/chunk_task.h"

namespace boundlod::detail {

struct PipelineOptions {
  uint32_t target_triangles = 0;  // of the final mesh (0: none)
  // Of the final mesh, as written (float32), against the original; shared among the passes.
  double max_error = std::numeric_limits<double>::infinity();
  bool certify = true;           // each task's own, and the final mesh in core when it fits
  bool keep_components = false;  // in the last pass (one chunk); earlier passes always keep them
  int threads = 1;               // tasks run at once, at most (and within memory_budget, below)
  Order order = Order::Bound;    // every task's greedy order (simplify.h)
  // The most triangles one task may hold in core (0: memory_budget / kTaskBytesPerTriangle /
  // concurrent_tasks). A pass before the last reduces only as far as the next merge needs to fit it.
  uint64_t core_triangles = 0;
  // The whole process's budget (bytes): the local threads start a task only while the running
  // tasks' inputs × kTaskBytesPerTriangle stay within it (or none runs: a task larger than
  // the budget runs alone). The final certification loads the original whole: only when its
  // triangles × 284 bytes fit it.
  uint64_t memory_budget = uint64_t{1} << 30;
  // How many tasks the plan lets share memory_budget (the CLI: --threads): each task is planned
  // within memory_budget / concurrent_tasks. A plan, so the files depend on it and not on `threads`.
  uint32_t concurrent_tasks = 1;
  // Another scheduler (Dask, python/boundlod/distributed.py): when set, a pass's tasks are not
  // run on `threads` but handed over as their task files (task_N.json, chunk_task.h's
  // read_task_file), all of the pass at once; it returns once every task has written its record,
  // which run_pipeline then reads back (read_record_file). Exceptions propagate.
  std::function<void(const std::vector<std::filesystem::path>& task_files)> run_task_files{};
  // A triangle target's tasks after the probes: simplify again to the threshold instead of
  // cutting the probe's continuum there (chunk_task.h `continuum`). The same files in bound
  // order, twice the time: kept for the test that says so.
  bool rerun_probes = false;
};

struct GroupReport {
  uint32_t cell[3] = {0, 0, 0};    // in the pass's grid (the chunker's cells >> level)
  std::vector<uint32_t> chunks{};  // the chunker's chunks it covers
  uint32_t target_triangles = 0;
  double max_error = 0;
  ChunkTaskRecord record{};
};

struct PassReport {
  uint32_t level = 0;
  uint64_t triangles_in = 0, triangles_out = 0;
  double bound = 0;  // the largest of its groups' bounds
  // With a triangle target before the last pass: the one mapping-bound threshold its groups
  // stopped at (picked from probes, pipeline.cpp); +inf otherwise.
  double threshold = std::numeric_limits<double>::infinity();
  // The largest sum of the running tasks' estimated memory (input triangles × 284 bytes) seen
  // when a task started on the local threads (probes included): within memory_budget unless one
  // task alone exceeds it. 0 with run_task_files.
  uint64_t peak_task_bytes = 0;
  std::vector<GroupReport> groups{};
};

struct PipelineReport {
  uint64_t input_triangles = 0;
  std::vector<PassReport> passes{};
  double composed_bound = 0;  // Σ of the passes' bounds, rounded up
  double rounding = 0;        // the largest float32 rounding of the final positions
  // Of the final mesh as written against the original, certified in core (+inf when not done).
  double certified_bound = std::numeric_limits<double>::infinity();
  double bound = 0;      // min(composed_bound + rounding, certified_bound)
  std::string source{};  // "composed" or "certified"
  Mesh mesh{};           // the final mesh (float64 positions; written as float32)
};

// The local threads' admission rule (run_pipeline): a task of `bytes` may start while the running
// tasks' bytes plus its own stay within the budget, or when nothing runs. Not thread-safe itself.
class MemoryGate {
 public:
  explicit MemoryGate(uint64_t budget) : budget_(budget) {}
  bool try_start(uint64_t bytes);  // true: started (counted until finish)
  void finish(uint64_t bytes);
  uint64_t running() const { return running_; }
  uint64_t peak() const { return peak_; }  // the largest `running` after a start

 private:
  uint64_t budget_, running_ = 0, peak_ = 0;
  uint32_t tasks_ = 0;
};

// Runs the passes over the chunks of `chunk_dir` (chunker.h's manifest), writing each pass to
// `work_dir`/pass_K/ (task_N.json, group_N.bin, group_N.json).
PipelineReport run_pipeline(const std::filesystem::path& chunk_dir, const std::filesystem::path& work_dir,
                            const PipelineOptions& options);

// The report as JSON: per pass and per group where its bound comes from, and the final bound's.
std::string pipeline_json(const PipelineReport& report);

}  // namespace boundlod::detail
