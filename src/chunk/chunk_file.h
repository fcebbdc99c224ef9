// boundlod — one spatial chunk on disk (internal; docs/chunks.md).
//
// A chunk is a small mesh of its own: its vertex positions (float64, exactly as read), its
// triangles in local indices (in input order), and for every local vertex its index in the input
// file (the global id), so neighbouring chunks can be joined again along their shared border.
// Layout, all little-endian:
//   "blchunk1"                       8 bytes
//   vertex count V, triangle count T uint64 each
//   positions                        V × 3 float64
//   global ids                       V uint32 (ascending: local order is global order)
//   triangles                        T × 3 uint32, local indices
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "boundlod/mesh.h"

namespace boundlod::detail {

struct Chunk {
  std::vector<Vec3> positions;
  std::vector<uint32_t> global_ids;
  std::vector<Tri> triangles;
};

std::string encode_chunk(const Chunk& chunk);
// InputError naming the file and the byte offset for a file that is not a whole chunk.
Chunk decode_chunk(const std::string& file, std::string_view bytes);
Chunk read_chunk_file(const std::filesystem::path& file);

}  // namespace boundlod::detail
