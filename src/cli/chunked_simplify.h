// `simplify --memory B` and `--chunk-triangles N`: the chunk pipeline (src/chunk/pipeline.h) for
// inputs that do not fit the budget in core (docs/chunks.md).
#pragma once

#include <cstdint>
#include <string>

#include "boundlod/simplify.h"

namespace boundlod::cli {

// "4GiB", "512MiB", "1.5GB", "300000000" (bytes): KiB/MiB/GiB/TiB are powers of 1024, kB/MB/GB/TB
// of 1000. UsageError naming `option` otherwise.
uint64_t parse_memory(const std::string& text, const char* option);

// The triangles a PLY header or an OBJ's `f` lines list (a polygon counts once: a lower bound);
// 0 for other formats, which have no streaming reader and are always simplified in core.
uint64_t listed_faces(const std::string& input);

struct ChunkedArgs {
  std::string input, output, error;
  uint32_t triangles = 0;
  double ratio = 0;
  bool json = false, keep_components = false, no_certify = false;
  int threads = 0;
  Order order = Order::Bound;
  uint64_t memory = 0;           // the budget of the whole process (bytes)
  uint64_t chunk_triangles = 0;  // 0: memory / 284
};

// Chunks the input beside the output, runs the passes, writes the final mesh atomically and
// prints the report; the scratch folder is removed at the end, failed or not.
void run_chunked(const ChunkedArgs& args);

}  // namespace boundlod::cli
