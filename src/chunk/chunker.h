// boundlod — a mesh file cut into spatial chunks on disk, in one streaming pass over the file
// (internal; the chunk pipeline of issue 24 reads the result; docs/chunks.md).
//
// Triangles go to the cells of a grid over the bounding box by their centroid; the grid is sized so
// that no chunk holds more triangles than the memory budget lets one in-core simplification hold
// (kSimplifyBytesPerTriangle). Every chunk is a file (chunk_file.h) and `manifest.json` lists them
// with their cells, bounding boxes, counts and checksums, and the shared border: every input vertex
// used by more than one chunk, with those chunks. The result is a pure function of (input file,
// budget, output directory): the same input gives byte-identical files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace boundlod::detail {

// The peak memory growth of one in-core simplification per input triangle, measured on 2 M
// triangles (docs/design.md, "Morton renumbering": 284 bytes per triangle).
constexpr uint64_t kSimplifyBytesPerTriangle = 284;
// What one task of the chunk pipeline (chunk_task.h) holds at its peak per input triangle, the
// whole process's growth measured (peak RSS): the chunk files read and joined, the simplification,
// the probe's continuum encoded, or the continuum read back, its level extracted and certified.
// 547 on the 2 M torus (one thread, largest task 487 k triangles) and 595 on the 10 M torus (two
// tasks of 756 k at once), so 600; simplify's own 284 is the loop's growth alone.
constexpr uint64_t kTaskBytesPerTriangle = 600;
// The chunker's own memory per triangle of the batch it gathers: 12 bytes (the triangles in global
// ids) plus about 45 for the one chunk being encoded (its local triangles, vertex list and bytes),
// measured at 10 M triangles (bench/chunk.sh, docs/chunks.md); 64 bounds the two together.
constexpr uint64_t kBatchBytesPerTriangle = 64;

struct ChunkOptions {
  uint64_t memory_budget = uint64_t{1} << 30;  // bytes one chunk's simplification may use
  // Cap per chunk; 0: memory_budget / kSimplifyBytesPerTriangle. Tests force small chunks with it.
  uint64_t max_chunk_triangles = 0;
};

struct ChunkReport {
  uint64_t listed_vertices = 0, triangles = 0;
  uint32_t grid[3] = {1, 1, 1};
  uint64_t chunks = 0;
  uint64_t largest_chunk = 0;  // triangles
  uint64_t border_vertices = 0;
  uint64_t passes = 0;  // passes over the triangle spill file
};

// Writes `output_dir`/chunk_NNNNNN.bin and `output_dir`/manifest.json (each file atomically; the
// manifest last, so a run that fails leaves the previous manifest, whose checksums then name any
// chunk file overwritten since). Errors: InputError naming the file and the place.
ChunkReport chunk_mesh_file(const std::filesystem::path& input, const std::filesystem::path& output_dir,
                            const ChunkOptions& options);

}  // namespace boundlod::detail
