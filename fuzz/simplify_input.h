// The byte layout fuzz_simplify reads a mesh from, shared with the seed generator.
//
//   byte 0        vertex count n = 3 + byte % 62 (3 … 64)
//   byte 1        options: bit 0 complete strategy, bit 1 paper height, bits 2–3 target fraction
//   3n bytes      vertex coordinates, each (byte & 15): a 16³ integer grid, so exact coplanarity,
//                 collinearity and coincident vertices are common
//   3 bytes each  a triangle (each byte % n), at most kMaxTriangles
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "boundlod/mesh.h"

namespace boundlod::fuzz {

constexpr size_t kMaxVertices = 64;
constexpr size_t kMaxTriangles = 160;

struct SimplifyInput {
  Mesh mesh;
  bool complete = false;
  bool paper_height = false;
  int target_quarter = 0;  // target = triangles · target_quarter / 4
};

SimplifyInput decode_simplify_input(const uint8_t* data, size_t size);

// The bytes that decode to `mesh` scaled onto the grid (positions rounded, at most kMaxVertices
// vertices and kMaxTriangles triangles kept).
std::string encode_simplify_input(const Mesh& mesh, uint8_t options);

}  // namespace boundlod::fuzz
