// boundlod — one task of the chunk pipeline, a pure function of files (internal; docs/chunks.md):
//
//   chunk files + locked global ids  →  one simplified chunk file + a JSON record of its bound
//
// The input chunks are joined by global id into one mesh (neighbours share their border vertices
// by id), simplified in core with every locked vertex kept where it is, and written as a chunk
// again: the surviving vertices keep their global ids, so the output still joins its neighbours
// along the locked border. Same files in → byte-identical files out, whatever runs it (the local
// threads of pipeline.h, or any other scheduler).
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "boundlod/simplify.h"
#include "chunk/chunk_file.h"

namespace boundlod::detail {

struct ChunkTask {
  std::vector<std::filesystem::path> inputs{};  // chunk files, joined in this order
  std::vector<uint32_t> locked{};               // global ids never collapsed (ascending)
  std::filesystem::path output{};               // the simplified chunk file
  std::filesystem::path record{};               // its ChunkTaskRecord as JSON
  uint32_t target_triangles = 0;
  double max_error = std::numeric_limits<double>::infinity();  // of this task's own bound
  bool certify = true;  // bound = min(mapping bound, certified distance to the joined input)
  // With certify and a finite max_error: the coarsest level certified within it (the one call's
  // --error search, past where the mapping bound stops). False: the level the mapping bound
  // reaches, certified as it is (a pass that picks its error threshold from the probes' curves).
  bool search = true;
  bool keep_components = true;  // a component cut by a chunk border is no component of the model
  Order order = Order::Bound;   // the greedy order (simplify.h, docs/speed.md)
  // Only the curve: the run's mapping bound against its triangles (the record's `curve`), no
  // chunk file and no certification. The pipeline picks one error threshold for a pass from them.
  bool probe = false;
  // A probe: where its whole continuum is written (.blpm; empty: not kept). Any other task: the
  // probe's continuum to cut at max_error instead of simplifying again (the same inputs, locks and
  // order; empty: simplify). Same files as the rerun in bound order (tests/chunk/pipeline_test.cpp);
  // in the cheap orders the rerun would skip past edges over the limit, the cut stops at the first.
  std::filesystem::path continuum{};
};

// What the record file holds. `bound` is a proven upper bound of the two-sided Hausdorff distance
// between the output chunk and the joined input chunks (float64 positions, no rounding: chunk
// files store float64).
struct ChunkTaskRecord {
  uint64_t input_triangles = 0, input_vertices = 0, locked_vertices = 0;
  uint64_t triangles = 0, vertices = 0, collapses = 0;
  double bound = 0, mapping_bound = 0;
  double certified_bound = std::numeric_limits<double>::infinity();
  std::string source{};  // "mapping" or "certified": which proof gave `bound` ("none": no collapse)
  std::string stop{};    // simplify.h stop_reason_name
  // A probe's: (triangles, mapping bound) after sampled steps of the run, both monotone, from
  // (input_triangles, 0) to the run's end (at most ~2,000 points).
  std::vector<std::pair<uint64_t, double>> curve{};
};

// The chunks joined: vertices by global id (ascending, each once), triangles in input order.
Chunk join_chunks(const std::vector<Chunk>& parts);
// Runs the task; writes `output` then `record`, each atomically.
ChunkTaskRecord run_chunk_task(const ChunkTask& task);

std::string record_json(const ChunkTaskRecord& r);
ChunkTaskRecord read_record_file(const std::filesystem::path& file);  // InputError naming the file
// A task as JSON and back (for schedulers that pass work as files).
std::string task_json(const ChunkTask& task);
ChunkTask read_task_file(const std::filesystem::path& file);

}  // namespace boundlod::detail
