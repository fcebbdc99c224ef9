// stream_mesh: PLY through the PLY reader's own element walk (read_ply.cpp: stream_ply), OBJ as the
// OBJ reader's validating pass (obj_scan.h) followed by a pass over the f lines.
#include "io/stream_mesh.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>

#include "boundlod/error.h"
#include "io/mapped_file.h"
#include "io/obj_scan.h"
#include "io/text_cursor.h"

namespace boundlod::detail {

StreamSummary stream_ply(MappedFile& map, TriangleSink& sink);  // read_ply.cpp

namespace {

constexpr size_t kBlock = 4096;

// The vertex index of one face corner ("v", "v/vt", "v//vn", "v/vt/vn"), resolved as read_obj
// does: 1-based, negative counting back from the vertices so far. scan_obj validated every field
// that is there; a corner without a vertex index ("/1") read_obj refuses through tinyobjloader.
uint32_t corner_vertex(const MappedFile& map, const TextCursor& in, std::string_view corner, long long vertices_so_far,
                       bool& has_uv, bool& has_normal) {
  const size_t slash = corner.find('/');
  const std::optional<long long> index = parse_integer(corner.substr(0, slash));
  if (!index) throw InputError(map.name(), in.where(), "face corner '" + std::string(corner) + "' has no vertex index");
  const long long i = *index;
  if (slash != std::string_view::npos) {
    const std::string_view rest = corner.substr(slash + 1);
    const size_t second = rest.find('/');
    if (!rest.substr(0, second).empty()) has_uv = true;
    if (second != std::string_view::npos && !rest.substr(second + 1).empty()) has_normal = true;
  }
  return static_cast<uint32_t>(i > 0 ? i - 1 : vertices_so_far + i);
}

StreamSummary stream_obj(MappedFile& map, TriangleSink& sink) {
  const std::string_view text = map.bytes().substr(utf8_bom_length(map.bytes()));
  ObjScan scan = scan_obj(map.name(), text, false);
  StreamSummary summary{.listed_vertices = scan.positions.size(),
                        .triangles = 0,
                        .has_uvs = false,
                        .has_normals = false,
                        .has_colors = false};
  sink.vertices(std::move(scan.positions));

  TextCursor in(text.data(), text.data() + text.size());
  in.set_comment_char('#');
  long long vertices = 0;
  std::vector<Tri> block;
  std::vector<uint32_t> corners;
  bool face_uv = false, face_normal = false;
  while (!in.at_end()) {
    const std::string_view key = in.token();
    if (key == "v") ++vertices;
    if (key == "f") {
      corners.clear();
      bool uv = false, normal = false;
      for (std::string_view c = in.token_on_line(); !c.empty(); c = in.token_on_line())
        corners.push_back(corner_vertex(map, in, c, vertices, uv, normal));
      // Fewer than three corners make no triangle (read_obj drops them too); a polygon is a fan.
      if (corners.size() >= 3) face_uv |= uv, face_normal |= normal;
      for (size_t i = 1; i + 1 < corners.size(); ++i) block.push_back({corners[0], corners[i], corners[i + 1]});
      if (block.size() >= kBlock) {
        summary.triangles += block.size();
        sink.triangles(block);
        block.clear();
        map.release_before(in.position());
      }
    }
    in.skip_line();
  }
  summary.triangles += block.size();
  if (!block.empty()) sink.triangles(block);
  summary.has_uvs = face_uv;
  summary.has_normals = face_normal;
  return summary;
}

}  // namespace

StreamSummary stream_mesh(const std::filesystem::path& file, TriangleSink& sink) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".ply" && ext != ".obj")
    throw InputError(file.string(), "", "streaming reads .ply and .obj only, not '" + ext + "'");
  MappedFile map(file);
  return ext == ".ply" ? stream_ply(map, sink) : stream_obj(map, sink);
}

}  // namespace boundlod::detail
