// The chunk pipeline from Python (python/, internal; docs/chunks.md "On Dask"): the chunker, one
// task from its file (what a Dask worker runs), and the passes with a Python callable as the
// scheduler of each pass's task files (boundlod/distributed.py).
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>

#include "functions.h"

namespace boundlod::python {

// chunker.h's chunk_mesh_file; its ChunkReport as a dict. The GIL is released.
py::dict chunk_file(const std::string& input, const std::string& output_dir, uint64_t memory_budget,
                    uint64_t max_chunk_triangles);

// chunk_task.h's run_chunk_task of read_task_file(path); the record as JSON. The GIL is released,
// so the threads of one Dask worker run tasks side by side.
std::string run_chunk_task_file(const std::string& path);

struct ChunkedArgs {
  long long triangles = -1;  // < 0: none
  ErrorLimit error;          // a percentage of the manifest's bbox diagonal, as the CLI's
  bool certify = true, keep_components = false;
  int threads = 0;  // local threads when run_task_files is None (0: every core)
  uint64_t memory_budget = uint64_t{1} << 30;
  uint64_t core_triangles = 0;  // PipelineOptions::core_triangles (0: from the budget)
  std::string order = "bound";  // "bound", "estimate" or "quadric" (PipelineOptions::order)
};

// run_pipeline over `chunk_dir`, scratch in `work_dir`, then the final mesh written to `output`
// atomically (OutputBatch: nothing at `output` unless all went well), as `simplify --memory` does.
// `run_task_files`: None (the local threads) or a callable taking a list of task file paths (str)
// that returns once each has run; it is called with the GIL held, its exceptions propagate.
// Returns pipeline_json's report, with the rounding as written.
std::string simplify_chunked(const std::string& chunk_dir, const std::string& work_dir, const std::string& output,
                             const ChunkedArgs& args, py::object run_task_files);

}  // namespace boundlod::python
