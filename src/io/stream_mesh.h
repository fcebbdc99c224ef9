// boundlod — reading a PLY or OBJ file in one streaming pass, without a Mesh of the whole file
// (internal; the chunker and `info --stream` are its users, docs/chunks.md).
//
// The vertex positions are kept (O(vertices)); the triangles are handed on in blocks, in the order
// read_scene gives them for a file of one part (polygons fan-triangulated, PLY strips unrolled, as
// the in-memory readers do). The file is mapped, not read into memory, and the pages behind the
// reader are released as it goes, so the resident size stays O(vertices) too. Errors are the
// in-memory readers' own: InputError naming the file and the line, byte offset or element.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "boundlod/mesh.h"

namespace boundlod::detail {

class TriangleSink {
 public:
  virtual ~TriangleSink() = default;
  // Once, when every position is known and before the first triangle; the sink takes them.
  virtual void vertices(std::vector<Vec3>&& positions) = 0;
  // The triangles in file order, a block at a time (indices into the positions).
  virtual void triangles(std::span<const Tri> block) = 0;
};

struct StreamSummary {
  uint64_t listed_vertices = 0;
  uint64_t triangles = 0;
  // As Mesh::has_uvs() etc. of the in-memory reader: the attribute is present and some triangle
  // exists to carry it.
  bool has_uvs = false, has_normals = false, has_colors = false;
};

// .ply (ascii, binary either byte order) or .obj by extension (case-insensitive); anything else
// is an InputError. OBJ may refer to vertices defined after the face, so an OBJ file is scanned
// twice (values, then faces), both times as a stream.
StreamSummary stream_mesh(const std::filesystem::path& file, TriangleSink& sink);

}  // namespace boundlod::detail
