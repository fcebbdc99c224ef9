// boundlod — the statistics of `boundlod info` that one streaming pass over a file gives, in
// O(vertices) memory (internal; `info --stream`). The definitions are stats.h's: used vertices,
// degenerate triangles (a repeated index or an exactly zero cross product), components connected
// by shared vertices, the bbox of the used vertices. Edge figures (borders, manifoldness, genus)
// and duplicate triangles need a table of all edges or faces, O(triangles), so they are left out.
#pragma once

#include <cstdint>
#include <filesystem>

#include "boundlod/mesh.h"

namespace boundlod::detail {

struct StreamStats {
  uint64_t vertices = 0;  // used by some triangle
  uint64_t listed_vertices = 0;
  uint64_t triangles = 0;
  uint64_t degenerate_triangles = 0;
  uint64_t components = 0;
  Vec3 bbox_min, bbox_max;  // zero when no vertex is used
  double bbox_diagonal = 0;
  bool has_uvs = false, has_normals = false, has_colors = false;
};

StreamStats stream_stats(const std::filesystem::path& file);

}  // namespace boundlod::detail
