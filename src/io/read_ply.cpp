// PLY reader: ascii and binary (either byte order), any property order and types.
//
// One templated walk over the elements serves both encodings; a "source" yields typed values from
// the in-memory file and knows where it is for error messages. Values are read through a switch on
// the declared type — no virtual call or stream per value — so a 2M-triangle file reads in well
// under a second. The streaming reader (stream_mesh.h, stream_ply below) runs the same walk over a
// mapped file and hands the triangles on in blocks, so both accept and refuse the same files.
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "boundlod/error.h"
#include "io/mapped_file.h"
#include "io/ply_header.h"
#include "io/readers.h"
#include "io/stream_mesh.h"
#include "io/text_cursor.h"

namespace boundlod::detail {
namespace {

template <class T>
T load(const char* p, bool swap) {
  using U = std::conditional_t<
      sizeof(T) == 1, uint8_t,
      std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
  U u;
  std::memcpy(&u, p, sizeof(U));
  if (swap) {
    if constexpr (sizeof(U) == 2) u = __builtin_bswap16(u);
    if constexpr (sizeof(U) == 4) u = __builtin_bswap32(u);
    if constexpr (sizeof(U) == 8) u = __builtin_bswap64(u);
  }
  return std::bit_cast<T>(u);
}

class BinarySource {
 public:
  BinarySource(const std::string& file, std::string_view bytes, size_t offset, bool little_endian)
      : file_(file),
        begin_(bytes.data()),
        p_(bytes.data() + offset),
        end_(bytes.data() + bytes.size()),
        swap_(little_endian != (std::endian::native == std::endian::little)) {}

  void start(const PlyElement& e, uint64_t index) {
    element_ = &e;
    index_ = index;
    start_ = p_;
  }

  double read(PlyScalar t) {
    const size_t size = ply_scalar_size(t);
    if (static_cast<size_t>(end_ - p_) < size) truncated();
    const char* p = p_;
    p_ += size;
    switch (t) {
      case PlyScalar::Int8: return load<int8_t>(p, swap_);
      case PlyScalar::UInt8: return load<uint8_t>(p, swap_);
      case PlyScalar::Int16: return load<int16_t>(p, swap_);
      case PlyScalar::UInt16: return load<uint16_t>(p, swap_);
      case PlyScalar::Int32: return load<int32_t>(p, swap_);
      case PlyScalar::UInt32: return load<uint32_t>(p, swap_);
      case PlyScalar::Float32: return load<float>(p, swap_);
      case PlyScalar::Float64: return load<double>(p, swap_);
    }
    return 0;
  }

  void skip(PlyScalar t, uint64_t n) {
    const uint64_t size = ply_scalar_size(t) * n;
    if (static_cast<uint64_t>(end_ - p_) < size) truncated();
    p_ += size;
  }

  // Binary elements without lists have a fixed size, so a whole ignored element is one jump.
  bool skip_fixed(const PlyElement& e) {
    if (e.has_lists()) return false;
    const uint64_t size = e.min_binary_size() * e.count;
    if (static_cast<uint64_t>(end_ - p_) < size) return false;  // the slow walk names the instance
    p_ += size;
    return true;
  }

  const char* position() const { return p_; }
  std::string where() const {
    return "byte " + std::to_string(start_ - begin_) + " (" + element_->name + " " + std::to_string(index_) + ")";
  }
  [[noreturn]] void fail(const std::string& reason) const { throw InputError(file_, where(), reason); }

 private:
  [[noreturn]] void truncated() const {
    fail("truncated: file ends inside the element (header promised " + std::to_string(element_->count) + " " +
         element_->name + " elements)");
  }

  const std::string& file_;
  const char* begin_;
  const char* p_;
  const char* end_;
  bool swap_;
  const char* start_ = nullptr;
  const PlyElement* element_ = nullptr;
  uint64_t index_ = 0;
};

class AsciiSource {
 public:
  AsciiSource(const std::string& file, std::string_view bytes, size_t offset, size_t line)
      : file_(file), cursor_(bytes.data() + offset, bytes.data() + bytes.size(), line) {}

  void start(const PlyElement& e, uint64_t index) {
    element_ = &e;
    index_ = index;
    cursor_.at_end();  // moves to the element's first token, so its line is reported
    line_ = cursor_.line();
  }

  double read(PlyScalar) {
    std::string_view tok = cursor_.token();
    if (tok.empty())
      fail("unexpected end of file (header promised " + std::to_string(element_->count) + " " + element_->name +
           " elements)");
    auto v = parse_double(tok);
    if (!v) fail("bad number '" + std::string(tok) + "'");
    return *v;
  }

  void skip(PlyScalar t, uint64_t n) {
    for (uint64_t i = 0; i < n; ++i) read(t);
  }
  bool skip_fixed(const PlyElement&) { return false; }
  const char* position() const { return cursor_.position(); }

  std::string where() const {
    return "line " + std::to_string(line_) + " (" + element_->name + " " + std::to_string(index_) + ")";
  }
  [[noreturn]] void fail(const std::string& reason) const { throw InputError(file_, where(), reason); }

 private:
  const std::string& file_;
  TextCursor cursor_;
  const PlyElement* element_ = nullptr;
  uint64_t index_ = 0;
  size_t line_ = 0;
};

// What a vertex property means to us.
enum Role : uint8_t { kX, kY, kZ, kNX, kNY, kNZ, kU, kV, kRed, kGreen, kBlue, kAlpha, kIgnored, kRoleCount };

Role role_of(std::string_view n) {
  if (n == "x") return kX;
  if (n == "y") return kY;
  if (n == "z") return kZ;
  if (n == "nx") return kNX;
  if (n == "ny") return kNY;
  if (n == "nz") return kNZ;
  if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") return kU;
  if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") return kV;
  if (n == "red" || n == "r") return kRed;
  if (n == "green" || n == "g") return kGreen;
  if (n == "blue" || n == "b") return kBlue;
  if (n == "alpha" || n == "a") return kAlpha;
  return kIgnored;
}

// Integer colours are fractions of the type's maximum (255 for uchar); float colours are as-is.
double color_scale(PlyScalar t) {
  switch (t) {
    case PlyScalar::Int8: return 1.0 / 127;
    case PlyScalar::UInt8: return 1.0 / 255;
    case PlyScalar::Int16: return 1.0 / 32767;
    case PlyScalar::UInt16: return 1.0 / 65535;
    case PlyScalar::Int32: return 1.0 / 2147483647.0;
    case PlyScalar::UInt32: return 1.0 / 4294967295.0;
    default: return 1.0;
  }
}

struct VertexData {
  Mesh& mesh;
  bool normals = false, uvs = false, colors = false;
  // Streaming: attributes are validated, not kept, and the triangles are not reserved up front.
  bool streaming = false;
};

// A value read as a double, for a message: converting an out-of-range double to an integer type
// is undefined behaviour, and ascii files can hold any number where an integer is due.
std::string number_text(double d) {
  if (d == std::floor(d) && std::fabs(d) < 9e18) return std::to_string(static_cast<long long>(d));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", d);
  return buf;
}

template <class Src>
uint64_t read_list_count(Src& src, const PlyProperty& p) {
  const double n = src.read(p.count_type);
  // The largest count type is uint32; an ascii file can still write any number here.
  if (!(n >= 0 && n <= 4294967295.0) || n != std::floor(n)) src.fail("bad list length " + number_text(n));
  return static_cast<uint64_t>(n);
}

template <class Src>
void skip_property(Src& src, const PlyProperty& p) {
  if (p.is_list)
    src.skip(p.type, read_list_count(src, p));
  else
    src.skip(p.type, 1);
}

template <class Src>
void skip_element(Src& src, const PlyElement& e) {
  if (e.properties.empty() || src.skip_fixed(e)) return;
  for (uint64_t i = 0; i < e.count; ++i) {
    src.start(e, i);
    for (const PlyProperty& p : e.properties) skip_property(src, p);
  }
}

template <class Src>
void read_vertices(Src& src, const std::string& file, const PlyElement& e, VertexData& out) {
  std::vector<Role> roles;
  double scale[kRoleCount];
  std::fill(std::begin(scale), std::end(scale), 1.0);
  bool seen[kRoleCount] = {};
  for (const PlyProperty& p : e.properties) {
    Role r = p.is_list ? kIgnored : role_of(p.name);
    roles.push_back(r);
    seen[r] = true;
    if (r >= kRed && r <= kAlpha) scale[r] = color_scale(p.type);
  }
  if (!seen[kX] || !seen[kY] || !seen[kZ])
    throw InputError(file, "line " + std::to_string(e.header_line), "vertex element lacks x, y or z");
  out.normals = seen[kNX] && seen[kNY] && seen[kNZ];
  out.uvs = seen[kU] && seen[kV];
  out.colors = seen[kRed] && seen[kGreen] && seen[kBlue];
  Mesh& m = out.mesh;
  m.positions.reserve(e.count);
  const bool normals = out.normals && !out.streaming, uvs = out.uvs && !out.streaming,
             colors = out.colors && !out.streaming;
  if (normals) m.normals.reserve(e.count);
  if (uvs) m.uvs.reserve(e.count);
  if (colors) m.colors.reserve(e.count);

  double v[kRoleCount];
  for (uint64_t i = 0; i < e.count; ++i) {
    src.start(e, i);
    v[kAlpha] = 1.0;
    for (size_t k = 0; k < roles.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (roles[k] == kIgnored)
        skip_property(src, p);
      else
        v[roles[k]] = src.read(p.type) * scale[roles[k]];
    }
    for (size_t k = 0; k < roles.size(); ++k)
      if (roles[k] != kIgnored && !std::isfinite(v[roles[k]]))
        src.fail("vertex " + std::to_string(i) + ": non-finite " + e.properties[k].name);
    m.positions.push_back({v[kX], v[kY], v[kZ]});
    if (normals) m.normals.push_back({v[kNX], v[kNY], v[kNZ]});
    if (uvs) m.uvs.push_back({v[kU], v[kV]});
    if (colors) m.colors.push_back({v[kRed], v[kGreen], v[kBlue], v[kAlpha]});
  }
}

// Triangles of a Cyberware-style strip: -1 restarts; every other triangle is listed clockwise, so
// its first two corners are swapped; triangles with a repeated corner only join sub-strips and are
// dropped.
void add_strip(const std::vector<int64_t>& s, std::vector<Tri>& tris) {
  size_t run = 0;  // vertices so far in the current strip
  for (size_t k = 0; k < s.size(); ++k) {
    if (s[k] < 0) {
      run = 0;
      continue;
    }
    if (++run < 3) continue;
    auto a = static_cast<uint32_t>(s[k - 2]), b = static_cast<uint32_t>(s[k - 1]), c = static_cast<uint32_t>(s[k]);
    if ((run - 3) % 2 == 1) std::swap(a, b);
    if (a != b && b != c && a != c) tris.push_back({a, b, c});
  }
}

// A polygon becomes the fan (p0, pi, pi+1); fewer than three corners is no triangle.
void add_fan(const std::vector<int64_t>& p, std::vector<Tri>& tris) {
  for (size_t i = 1; i + 1 < p.size(); ++i)
    tris.push_back({static_cast<uint32_t>(p[0]), static_cast<uint32_t>(p[i]), static_cast<uint32_t>(p[i + 1])});
}

template <class Src>
void read_index_list(Src& src, const PlyProperty& p, uint64_t vertex_count, bool allow_restart,
                     std::vector<int64_t>& out) {
  out.clear();
  const uint64_t n = read_list_count(src, p);
  for (uint64_t j = 0; j < n; ++j) {
    const double d = src.read(p.type);
    if (allow_restart && d == -1) {
      out.push_back(-1);
      continue;
    }
    if (!(d >= 0 && d < static_cast<double>(vertex_count)) || d != std::floor(d))
      src.fail("vertex index " + number_text(d) + " out of range (" + std::to_string(vertex_count) + " vertices)");
    out.push_back(static_cast<int64_t>(d));
  }
}

// `after_instance(src)` runs after each instance: the streaming reader hands on the triangles so far.
template <class Src, class AfterInstance>
void read_polygons(Src& src, const std::string& file, const PlyElement& e, uint64_t vertex_count, bool strips,
                   std::vector<Tri>& triangles, AfterInstance after_instance) {
  int list = e.find("vertex_indices");
  if (list < 0) list = e.find("vertex_index");
  if (list < 0 || !e.properties[static_cast<size_t>(list)].is_list)
    throw InputError(file, "line " + std::to_string(e.header_line), e.name + " element has no vertex_indices list");
  std::vector<int64_t> corners;
  for (uint64_t i = 0; i < e.count; ++i) {
    src.start(e, i);
    for (size_t k = 0; k < e.properties.size(); ++k) {
      const PlyProperty& p = e.properties[k];
      if (static_cast<int>(k) != list) {
        skip_property(src, p);
        continue;
      }
      read_index_list(src, p, vertex_count, strips, corners);
      if (strips)
        add_strip(corners, triangles);
      else
        add_fan(corners, triangles);
    }
    after_instance(src);
  }
}

// A header that promises more than the file can hold is rejected before anything is allocated.
void check_counts(const std::string& file, const PlyHeader& h, size_t data_size) {
  uint64_t needed = 0;
  for (const PlyElement& e : h.elements) {
    const uint64_t per = h.encoding == PlyEncoding::Ascii ? e.properties.size() : e.min_binary_size();
    needed += per * e.count;
    if (needed > data_size)
      throw InputError(file, "line " + std::to_string(e.header_line),
                       "header claims " + std::to_string(e.count) + " " + e.name + " elements, needing at least " +
                           std::to_string(needed) + " bytes, but only " + std::to_string(data_size) +
                           " bytes follow the header");
  }
}

const PlyElement& vertex_element(const std::string& file, const PlyHeader& h) {
  for (const PlyElement& e : h.elements)
    if (e.name == "vertex") return e;
  throw InputError(file, "header", "no vertex element");
}

// The one walk over the elements, for both readers. `vertices_done()` runs after the vertex
// element, `after_instance(src)` after each face or strip instance.
template <class Src, class VerticesDone, class AfterInstance>
void walk_elements(Src& src, const std::string& file, const PlyHeader& h, VertexData& vd, VerticesDone vertices_done,
                   AfterInstance after_instance) {
  const PlyElement& vertex = vertex_element(file, h);
  for (const PlyElement& e : h.elements) {
    if (&e == &vertex) {
      read_vertices(src, file, e, vd);
      vertices_done();
    } else if (e.name == "face" || e.name == "tristrips") {
      if (!vd.streaming) vd.mesh.triangles.reserve(vd.mesh.triangles.size() + e.count);
      read_polygons(src, file, e, vertex.count, e.name == "tristrips", vd.mesh.triangles, after_instance);
    } else {
      skip_element(src, e);
    }
  }
}

template <class Src>
Mesh read_body(Src& src, const std::string& file, const PlyHeader& h) {
  Mesh mesh;
  VertexData vd{mesh};
  walk_elements(
      src, file, h, vd, [] {}, [](const Src&) {});
  // Per-vertex attributes become per-corner ones indexed like the positions.
  if (vd.normals) mesh.normal_triangles = mesh.triangles;
  if (vd.uvs) mesh.uv_triangles = mesh.triangles;
  if (vd.colors) mesh.color_triangles = mesh.triangles;
  return mesh;
}

// Hands the triangles on in blocks once the positions are known (a face element before the vertex
// element, which the format allows, keeps its triangles until then).
template <class Src>
StreamSummary stream_body(Src& src, MappedFile& map, const PlyHeader& h, TriangleSink& sink) {
  constexpr size_t kBlock = 4096;
  Mesh mesh;
  VertexData vd{.mesh = mesh, .normals = false, .uvs = false, .colors = false, .streaming = true};
  bool positions_known = false;
  uint64_t triangles = 0, listed = 0;
  auto flush = [&] {
    triangles += mesh.triangles.size();
    sink.triangles(mesh.triangles);
    mesh.triangles.clear();
  };
  walk_elements(
      src, map.name(), h, vd,
      [&] {
        listed = mesh.positions.size();
        sink.vertices(std::move(mesh.positions));
        positions_known = true;
        if (!mesh.triangles.empty()) flush();
      },
      [&](const Src& s) {
        if (!positions_known || mesh.triangles.size() < kBlock) return;
        flush();
        map.release_before(s.position());
      });
  if (!mesh.triangles.empty()) flush();
  return {.listed_vertices = listed,
          .triangles = triangles,
          .has_uvs = vd.uvs && triangles > 0,
          .has_normals = vd.normals && triangles > 0,
          .has_colors = vd.colors && triangles > 0};
}

}  // namespace

StreamSummary stream_ply(MappedFile& map, TriangleSink& sink) {
  const std::string_view bytes = map.bytes();
  const PlyHeader h = parse_ply_header(map.name(), bytes);
  check_counts(map.name(), h, bytes.size() - h.data_offset);
  if (h.encoding == PlyEncoding::Ascii) {
    AsciiSource src(map.name(), bytes, h.data_offset, h.data_line);
    return stream_body(src, map, h, sink);
  }
  BinarySource src(map.name(), bytes, h.data_offset, h.encoding == PlyEncoding::BinaryLittleEndian);
  return stream_body(src, map, h, sink);
}

Scene read_ply(const SourceFile& file) {
  const std::string_view bytes = file.bytes;
  const PlyHeader h = parse_ply_header(file.name, bytes);
  check_counts(file.name, h, bytes.size() - h.data_offset);
  Part part;
  part.name = file.stem;
  if (h.encoding == PlyEncoding::Ascii) {
    AsciiSource src(file.name, bytes, h.data_offset, h.data_line);
    part.mesh = read_body(src, file.name, h);
  } else {
    BinarySource src(file.name, bytes, h.data_offset, h.encoding == PlyEncoding::BinaryLittleEndian);
    part.mesh = read_body(src, file.name, h);
  }
  Scene scene;
  scene.parts.push_back(std::move(part));
  return scene;
}

}  // namespace boundlod::detail
