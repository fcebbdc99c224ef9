// boundlod — the OBJ reader's own pass over the text (internal): v / vt / vn values parsed with
// std::from_chars, coordinates and face indices validated with line numbers, usemtl names
// collected. read_obj runs it before tinyobjloader; the streaming reader (stream_mesh.h) runs it
// as its first pass.
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "boundlod/mesh.h"

namespace boundlod::detail {

struct ObjScan {
  std::vector<Vec3> positions;
  std::vector<Vec2> uvs;
  std::vector<Vec3> normals;
  std::set<std::string> usemtl_names;
  bool has_mtllib = false;
};

// `text` is the file after any byte order mark; errors name `file`. With `keep_attributes` false
// the vt / vn values are validated and counted but not kept (uvs and normals stay empty).
ObjScan scan_obj(const std::string& file, std::string_view text, bool keep_attributes = true);

}  // namespace boundlod::detail
