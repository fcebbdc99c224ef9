// OBJ reader: tinyobjloader parses; a pre-scan of our own checks what it accepts silently.
//
// tinyobjloader reads "nan" as 0, drops faces with bad indices with only a warning, forgets
// usemtl names that no .mtl defines, and its number parser is not correctly rounded (a float
// written in shortest form does not read back exactly). So one pass of our own over the text
// parses the v / vt / vn values with std::from_chars (correctly rounded), validates coordinates
// and face indices with line numbers and collects the usemtl names; tinyobjloader supplies the
// groups and materials.
//
// Nothing tinyobjloader returns is trusted: after it has run, a second pass of our own walks the
// f lines beside its faces and refuses any face whose corners differ, with the line
// (verify_faces). Its corner count is one byte (num_face_vertices is unsigned char), so an n-gon
// of 256 corners or more came back with n mod 256 and every later face was read from the wrong
// indices; the counts used to split the faces are therefore this pass's own.
#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "boundlod/error.h"
#include "io/obj_scan.h"
#include "io/readers.h"
#include "io/text_cursor.h"

namespace boundlod::detail {
namespace {

constexpr const char* kPlaceholderMtl = "boundlod-placeholder.mtl";

// Highest positive index of one kind (v, vt, vn) and where it was, checked once the counts are known.
struct IndexCheck {
  long long count = 0;
  long long max_index = 0;
  size_t max_line = 0;
};

std::string line_at(size_t line) { return "line " + std::to_string(line); }

// Reads `n` numbers of a v / vt / vn line (missing trailing ones allowed for vt only).
void read_values(const std::string& file, TextCursor& in, const char* what, size_t number, int n, int required,
                 double* out) {
  for (int k = 0; k < n; ++k) {
    const std::string_view tok = in.token_on_line();
    if (tok.empty() && k >= required) return;
    auto v = parse_double(tok);
    const std::string name = std::string(what) + " " + std::to_string(number);
    if (!v) throw InputError(file, in.where(), name + ": expected " + std::to_string(required) + " numbers");
    if (!std::isfinite(*v)) throw InputError(file, in.where(), name + ": non-finite coordinate");
    out[k] = *v;
  }
}

// One "a/b/c" field of a face corner; negative indices count back from the current end.
void check_index(const std::string& file, size_t line, std::string_view field, IndexCheck& c, const char* kind) {
  if (field.empty()) return;
  auto i = parse_integer(field);
  if (!i) throw InputError(file, line_at(line), std::string("bad ") + kind + " index '" + std::string(field) + "'");
  if (*i == 0 || *i < -c.count)
    throw InputError(
        file, line_at(line),
        std::string(kind) + " index " + std::to_string(*i) + " out of range (" + std::to_string(c.count) + " so far)");
  if (*i > c.max_index) {
    c.max_index = *i;
    c.max_line = line;
  }
}

void check_face_line(const std::string& file, TextCursor& in, IndexCheck (&checks)[3]) {
  static constexpr const char* kKinds[3] = {"vertex", "texture coordinate", "normal"};
  for (std::string_view corner = in.token_on_line(); !corner.empty(); corner = in.token_on_line()) {
    // "1/" (a slash and nothing after it): tinyobjloader reads past the token's end and takes the
    // next corner's number as the texture coordinate, so the two parsers would disagree.
    if (corner.back() == '/' && corner.find("//") == std::string_view::npos)
      throw InputError(file, line_at(in.line()), "malformed face corner '" + std::string(corner) + "'");
    for (int k = 0; k < 3; ++k) {
      const size_t slash = corner.find('/');
      check_index(file, in.line(), corner.substr(0, slash), checks[k], kKinds[k]);
      if (slash == std::string_view::npos) break;
      corner.remove_prefix(slash + 1);
    }
  }
}

// The text after a UTF-8 byte order mark, if any: both parsers read the same bytes.
std::string_view obj_text(const SourceFile& file) {
  const std::string_view text = file.bytes;
  return text.substr(utf8_bom_length(text));
}

// The two parsers must split the text into the same lines and words. tinyobjloader ends a line at
// a lone CR as well as at LF, and separates words by spaces and tabs only; TextCursor takes CR,
// VT and FF for spaces. A lone CR, VT or FF would make them disagree (a "v" line that only one of
// them counts shifts every index), so it is refused where it is.
void check_separators(const std::string& file, std::string_view text) {
  size_t line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (static_cast<unsigned char>(c) > '\r') continue;  // most bytes: one comparison
    if (c == '\n')
      ++line;
    else if (c == '\v' || c == '\f' || (c == '\r' && i + 1 < text.size() && text[i + 1] != '\n'))
      throw InputError(file, line_at(line),
                       std::string(c == '\r'   ? "carriage return without a line feed"
                                   : c == '\v' ? "vertical tab"
                                               : "form feed") +
                           " (OBJ separates words by spaces and tabs, lines by LF or CR LF)");
  }
}

}  // namespace

ObjScan scan_obj(const std::string& name, std::string_view text, bool keep_attributes) {
  ObjScan scan;
  IndexCheck checks[3];  // v, vt, vn
  check_separators(name, text);
  TextCursor in(text.data(), text.data() + text.size());
  in.set_comment_char('#');
  while (!in.at_end()) {
    const std::string_view key = in.token();
    if (key == "v") {
      Vec3& p = scan.positions.emplace_back();
      read_values(name, in, "vertex", static_cast<size_t>(checks[0].count++), 3, 3, &p.x);
    } else if (key == "vt") {
      Vec2 t;
      read_values(name, in, "texture coordinate", static_cast<size_t>(checks[1].count++), 2, 1, &t.x);
      if (keep_attributes) scan.uvs.push_back(t);
    } else if (key == "vn") {
      Vec3 n;
      read_values(name, in, "normal", static_cast<size_t>(checks[2].count++), 3, 3, &n.x);
      if (keep_attributes) scan.normals.push_back(n);
    } else if (key == "f")
      check_face_line(name, in, checks);
    else if (key == "usemtl")
      scan.usemtl_names.insert(std::string(in.token_on_line()));
    else if (key == "mtllib")
      scan.has_mtllib = true;
    in.skip_line();
  }
  static constexpr const char* kKinds[3] = {"vertex", "texture coordinate", "normal"};
  for (int k = 0; k < 3; ++k)
    if (checks[k].max_index > checks[k].count)
      throw InputError(name, line_at(checks[k].max_line),
                       std::string(kKinds[k]) + " index " + std::to_string(checks[k].max_index) + " out of range (" +
                           std::to_string(checks[k].count) + " in the file)");
  return scan;
}

namespace {

// One corner as the f line writes it, resolved as OBJ does (1-based, negative counting back from
// the values so far; -1 when absent), in tinyobjloader's terms for comparison.
tinyobj::index_t resolve_corner(std::string_view corner, const long long (&counts)[3]) {
  int resolved[3] = {-1, -1, -1};
  for (int k = 0; k < 3; ++k) {
    const size_t slash = corner.find('/');
    const std::string_view field = corner.substr(0, slash);
    if (!field.empty()) {
      const long long i = parse_integer(field).value_or(0);  // the pre-scan validated every field
      resolved[k] = static_cast<int>(i > 0 ? i - 1 : counts[k] + i);
    }
    if (slash == std::string_view::npos) break;
    corner.remove_prefix(slash + 1);
  }
  return {resolved[0], resolved[2], resolved[1]};  // index_t is {vertex, normal, texcoord}
}

std::string corner_text(const tinyobj::index_t& c) {
  return std::to_string(c.vertex_index + 1) + "/" + std::to_string(c.texcoord_index + 1) + "/" +
         std::to_string(c.normal_index + 1);
}

// tinyobjloader's faces in file order: shape by shape, each face's corners at a running offset.
class LibraryFaces {
 public:
  explicit LibraryFaces(const std::vector<tinyobj::shape_t>& shapes) : shapes_(shapes) {}

  // Moves to the next face; false when there is none. A shape must be used up exactly.
  bool next(const std::function<void(const std::string&)>& refuse) {
    if (started_) offset_ += n_, ++face_;
    started_ = true;
    while (shape_ < shapes_.size() && face_ == mesh().num_face_vertices.size()) {
      if (offset_ != mesh().indices.size()) refuse("it has corners the OBJ parser gave no face");
      ++shape_, face_ = 0, offset_ = 0;
    }
    return shape_ < shapes_.size();
  }
  size_t shape() const { return shape_; }
  const tinyobj::mesh_t& mesh() const { return shapes_[shape_].mesh; }
  size_t offset() const { return offset_; }
  unsigned library_count() const { return mesh().num_face_vertices[face_]; }
  void set_count(size_t n) { n_ = n; }

 private:
  const std::vector<tinyobj::shape_t>& shapes_;
  size_t shape_ = 0, face_ = 0, offset_ = 0, n_ = 0;
  bool started_ = false;
};

// The second pass: every f line of three or more corners (tinyobjloader drops shorter ones, which
// make no triangle) must be tinyobjloader's next face, corner for corner. Returns each shape's
// corner counts. The count tinyobjloader stores is the true one modulo 256; anything else that
// differs is refused with the line.
std::vector<std::vector<uint32_t>> verify_faces(const SourceFile& file, const std::vector<tinyobj::shape_t>& shapes) {
  std::vector<std::vector<uint32_t>> counts_of(shapes.size());
  const std::string_view text = obj_text(file);
  TextCursor in(text.data(), text.data() + text.size());
  in.set_comment_char('#');
  long long counts[3] = {0, 0, 0};  // v, vt, vn so far
  LibraryFaces library(shapes);
  std::vector<tinyobj::index_t> corners;
  auto refuse = [&](const std::string& why) {
    throw InputError(
        file.name, line_at(in.line()),
        "the OBJ parser (tinyobjloader) reads this face differently: " + why + " (unsupported OBJ syntax)");
  };
  while (!in.at_end()) {
    const std::string_view key = in.token();
    if (key == "v")
      ++counts[0];
    else if (key == "vt")
      ++counts[1];
    else if (key == "vn")
      ++counts[2];
    if (key != "f") {
      in.skip_line();
      continue;
    }
    corners.clear();
    for (std::string_view c = in.token_on_line(); !c.empty(); c = in.token_on_line())
      corners.push_back(resolve_corner(c, counts));
    if (corners.size() >= 3) {
      if (!library.next(refuse)) refuse("it has no face here");
      const size_t n = corners.size();
      if (library.library_count() != n % 256 || library.offset() + n > library.mesh().indices.size())
        refuse(std::to_string(n) + " corners read as " + std::to_string(library.library_count()));
      for (size_t k = 0; k < n; ++k) {
        const tinyobj::index_t& got = library.mesh().indices[library.offset() + k];
        const tinyobj::index_t& want = corners[k];
        if (got.vertex_index != want.vertex_index || got.texcoord_index != want.texcoord_index ||
            got.normal_index != want.normal_index)
          refuse("corner " + std::to_string(k + 1) + " is " + corner_text(want) + ", read as " + corner_text(got));
      }
      library.set_count(n);
      counts_of[library.shape()].push_back(static_cast<uint32_t>(n));
    }
    in.skip_line();
  }
  if (library.next(refuse)) refuse("it returned faces after the last f line");
  return counts_of;
}

// Loads .mtl files beside the .obj; a missing one is a warning. Names used by usemtl but defined
// nowhere are registered too, so tinyobjloader keeps them as the parts' material names.
class MtlLoader : public tinyobj::MaterialReader {
 public:
  MtlLoader(std::filesystem::path dir, const ObjScan& scan, std::vector<std::string>& warnings)
      : dir_(std::move(dir)), scan_(scan), warnings_(warnings) {}

  bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials, std::map<std::string, int>* map,
                  std::string* warn, std::string* err) override {
    if (name != kPlaceholderMtl) {
      // Read like any input (load_source): `mtllib /dev/zero` grew without limit and a FIFO or
      // /dev/stdin hung. A library that cannot be read is a warning, as a missing one always was.
      try {
        std::istringstream in(load_source(dir_ / name).bytes);
        tinyobj::LoadMtl(map, materials, &in, warn, err);
      } catch (const InputError& e) {
        const bool missing = e.reason() == "no such file";
        warnings_.push_back("material library '" + name + "' " +
                            (missing ? "not found" : "not read (" + e.reason() + ")") +
                            "; materials keep only their names");
      }
    }
    for (const std::string& used : scan_.usemtl_names) {
      if (map->count(used)) continue;
      // Through LoadMtl so that tinyobjloader initialises every field (a bare material_t leaves
      // its texture options uninitialised).
      std::istringstream definition("newmtl " + used + "\n");
      std::string ignored;
      tinyobj::LoadMtl(map, materials, &definition, &ignored, &ignored);
      placeholders_.insert(used);
    }
    return true;
  }

  bool is_placeholder(const std::string& name) const { return placeholders_.count(name) > 0; }

 private:
  std::filesystem::path dir_;
  const ObjScan& scan_;
  std::vector<std::string>& warnings_;
  std::set<std::string> placeholders_;
};

Material convert_material(const tinyobj::material_t& m) {
  Material out;
  out.name = m.name;
  out.base_color = {m.diffuse[0], m.diffuse[1], m.diffuse[2], m.dissolve};
  out.base_color_texture = m.diffuse_texname;
  return out;
}

// The triangles of one part as tinyobjloader corners (three per triangle).
struct PartCorners {
  std::string name;
  int material = -1;
  std::vector<tinyobj::index_t> corners;
};

// One part per (group, material), in order of first appearance; polygons become fans. The corner
// counts are verify_faces's (tinyobjloader's own are modulo 256).
std::vector<PartCorners> split_parts(const std::vector<tinyobj::shape_t>& shapes,
                                     const std::vector<std::vector<uint32_t>>& face_counts, const std::string& stem) {
  std::vector<PartCorners> parts;
  for (size_t s = 0; s < shapes.size(); ++s) {
    const tinyobj::shape_t& shape = shapes[s];
    std::map<int, size_t> by_material;
    const tinyobj::mesh_t& m = shape.mesh;
    size_t offset = 0;
    for (size_t f = 0; f < face_counts[s].size(); ++f) {
      const size_t n = face_counts[s][f];
      const int mat = f < m.material_ids.size() ? m.material_ids[f] : -1;
      auto [it, added] = by_material.try_emplace(mat, parts.size());
      if (added) parts.push_back({shape.name.empty() ? stem : shape.name, mat, {}});
      auto& corners = parts[it->second].corners;
      for (size_t i = 1; i + 1 < n; ++i) {
        corners.push_back(m.indices[offset]);
        corners.push_back(m.indices[offset + i]);
        corners.push_back(m.indices[offset + i + 1]);
      }
      offset += n;
    }
  }
  return parts;
}

// New indices for the entries of an attribute array that `index(corner)` uses, in their original
// order, so a part carries only its own values. A corner without the attribute (-1) gets one extra
// default value at the end. Returns the source index of each kept value (or -1 for the default).
template <class IndexOf>
std::vector<long long> compact(const std::vector<tinyobj::index_t>& corners, size_t count, IndexOf index,
                               std::vector<uint32_t>& remap) {
  std::vector<char> used(count + 1, 0);
  for (const auto& c : corners) used[index(c) < 0 ? count : static_cast<size_t>(index(c))] = 1;
  std::vector<long long> source;
  remap.assign(count + 1, 0);
  for (size_t i = 0; i <= count; ++i)
    if (used[i]) {
      remap[i] = static_cast<uint32_t>(source.size());
      source.push_back(i == count ? -1 : static_cast<long long>(i));
    }
  return source;
}

template <class IndexOf>
std::vector<Tri> corner_triangles(const std::vector<tinyobj::index_t>& corners, size_t count, IndexOf index,
                                  const std::vector<uint32_t>& remap) {
  std::vector<Tri> tris(corners.size() / 3);
  for (size_t c = 0; c < corners.size(); ++c) {
    const int i = index(corners[c]);
    tris[c / 3][c % 3] = remap[i < 0 ? count : static_cast<size_t>(i)];
  }
  return tris;
}

Mesh build_mesh(const ObjScan& a, const std::vector<tinyobj::index_t>& corners) {
  Mesh mesh;
  std::vector<uint32_t> remap;
  const size_t nv = a.positions.size(), nt = a.uvs.size(), nn = a.normals.size();
  auto v_of = [](const tinyobj::index_t& c) { return c.vertex_index; };
  auto t_of = [](const tinyobj::index_t& c) { return c.texcoord_index; };
  auto n_of = [](const tinyobj::index_t& c) { return c.normal_index; };

  for (long long i : compact(corners, nv, v_of, remap)) {
    const auto k = static_cast<size_t>(i);
    mesh.positions.push_back(a.positions[k]);
  }
  mesh.triangles = corner_triangles(corners, nv, v_of, remap);

  const bool any_uv = std::any_of(corners.begin(), corners.end(), [](const auto& c) { return c.texcoord_index >= 0; });
  if (any_uv) {
    for (long long i : compact(corners, nt, t_of, remap)) {
      const auto k = static_cast<size_t>(i);
      mesh.uvs.push_back(i < 0 ? Vec2{} : a.uvs[k]);
    }
    mesh.uv_triangles = corner_triangles(corners, nt, t_of, remap);
  }
  const bool any_normal =
      std::any_of(corners.begin(), corners.end(), [](const auto& c) { return c.normal_index >= 0; });
  if (any_normal) {
    for (long long i : compact(corners, nn, n_of, remap)) {
      const auto k = static_cast<size_t>(i);
      mesh.normals.push_back(i < 0 ? Vec3{} : a.normals[k]);
    }
    mesh.normal_triangles = corner_triangles(corners, nn, n_of, remap);
  }
  return mesh;
}

}  // namespace

Scene read_obj(const SourceFile& file, std::vector<std::string>& warnings) {
  const ObjScan scan = scan_obj(file.name, obj_text(file));
  // Without any mtllib line the loader is never asked for materials; a placeholder library makes
  // it register the usemtl names (prepending a line is harmless: the pre-scan reported the lines).
  const std::string_view body = obj_text(file);
  std::istringstream text(!scan.has_mtllib && !scan.usemtl_names.empty()
                              ? std::string("mtllib ") + kPlaceholderMtl + "\n" + std::string(body)
                              : std::string(body));
  MtlLoader loader(file.path.parent_path(), scan, warnings);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &text, &loader, false, false))
    throw InputError(file.name, "", "tinyobjloader: " + err);
  // Both passes must agree on the value arrays, or the face indices would mean different things.
  if (attrib.vertices.size() != 3 * scan.positions.size() || attrib.texcoords.size() != 2 * scan.uvs.size() ||
      attrib.normals.size() != 3 * scan.normals.size())
    throw InputError(file.name, "",
                     "unsupported OBJ syntax: the OBJ parser (tinyobjloader) reads " +
                         std::to_string(attrib.vertices.size() / 3) + " vertices, the pre-scan " +
                         std::to_string(scan.positions.size()) + " (or the vt / vn counts differ)");
  // Every corner tinyobjloader returns is the pre-scan's, whose indices are in range: no other
  // disagreement between the parsers can reach the pre-scan's arrays.
  const std::vector<std::vector<uint32_t>> face_counts = verify_faces(file, shapes);

  Scene scene;
  for (const tinyobj::material_t& m : materials)
    if (!loader.is_placeholder(m.name)) scene.materials.push_back(convert_material(m));
  for (PartCorners& pc : split_parts(shapes, face_counts, file.stem)) {
    Part part;
    part.name = pc.name;
    if (pc.material >= 0 && static_cast<size_t>(pc.material) < materials.size())
      part.material = materials[static_cast<size_t>(pc.material)].name;
    part.mesh = build_mesh(scan, pc.corners);
    scene.parts.push_back(std::move(part));
  }
  return scene;
}

}  // namespace boundlod::detail
