// The .blpm progressive-mesh file (docs/blpm.md): a 32-byte header, then per part the base mesh
// and every collapse. Little-endian regardless of the host; float64 as IEEE-754 bit patterns.
#include "io/blpm.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "boundlod/error.h"
#include "io/batch_write.h"
#include "io/readers.h"
#include "mesh/float32.h"
#include "simplify/components.h"

namespace boundlod::detail {
namespace {

constexpr char kMagic[4] = {'B', 'L', 'P', 'M'};
constexpr uint32_t kVersion =
    detail::kBlpmVersion;  // 2 adds the attribute block, 3 the local bounds, 4 removal records
constexpr size_t kHeaderBytes = 32;
// name length + material length + transform + the four counts + triangles_after[0]
constexpr uint64_t kMinPartBytes = 4 + 4 + 16 * 8 + 4 * 4 + 4;
constexpr uint64_t kCollapseBytes = 4 + 4 + 3 * 8 + 8;

class Writer {
 public:
  void u32(uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void u64(uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void text(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    out_ += s;
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view bytes, size_t offset, const std::string& name) : b_(bytes), at_(offset), name_(name) {}

  [[noreturn]] void fail(size_t offset, const std::string& reason) const {
    throw InputError(name_, "byte " + std::to_string(offset), reason);
  }
  // Throws unless `count` items of `size` bytes remain: checked before anything is allocated.
  void need(uint64_t count, uint64_t size, const char* what) const {
    const uint64_t left = b_.size() - at_;
    if (size != 0 && count > left / size)
      fail(at_, std::string("truncated: ") + std::to_string(count) + " " + what + " need " +
                    std::to_string(count * size) + " bytes, " + std::to_string(left) + " left");
  }
  uint32_t u32() {
    need(1, 4, "bytes");
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(static_cast<unsigned char>(b_[at_ + i])) << (8 * i);
    at_ += 4;
    return v;
  }
  uint64_t u64() {
    need(1, 8, "bytes");
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(static_cast<unsigned char>(b_[at_ + i])) << (8 * i);
    at_ += 8;
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  double finite() {
    const size_t where = at_;
    const double v = f64();
    if (!std::isfinite(v)) fail(where, "not a finite number");
    return v;
  }
  std::string text(const char* what) {
    const uint32_t n = u32();
    need(n, 1, what);
    std::string s(b_.substr(at_, n));
    at_ += n;
    return s;
  }
  size_t offset() const { return at_; }
  size_t left() const { return b_.size() - at_; }

 private:
  std::string_view b_;
  size_t at_;
  const std::string& name_;
};

// Version 2's attribute block (§6): which channels, the base mesh's per-corner attributes, every
// collapse's texture bound, and the corner updates.
enum : uint32_t { kHasUv = 1, kHasNormal = 2, kHasColor = 4 };

uint32_t channel_flags(const Mesh& m) {
  return (m.has_uvs() ? uint32_t{kHasUv} : 0u) | (m.has_normals() ? uint32_t{kHasNormal} : 0u) |
         (m.has_colors() ? uint32_t{kHasColor} : 0u);
}

template <class V>
void encode_channel(Writer& w, const std::vector<V>& values, const std::vector<Tri>& tris, int dim) {
  w.u32(static_cast<uint32_t>(values.size()));
  for (const V& v : values)
    for (int i = 0; i < dim; ++i) w.f64(reinterpret_cast<const double*>(&v)[i]);
  for (const Tri& t : tris) w.u32(t[0]), w.u32(t[1]), w.u32(t[2]);
}

void encode_attributes(Writer& w, const ProgressiveMesh& pm) {
  const uint32_t flags = channel_flags(pm.base);
  w.u32(flags);
  if (flags & kHasUv) encode_channel(w, pm.base.uvs, pm.base.uv_triangles, 2);
  if (flags & kHasNormal) encode_channel(w, pm.base.normals, pm.base.normal_triangles, 3);
  if (flags & kHasColor) encode_channel(w, pm.base.colors, pm.base.color_triangles, 4);
  for (const CollapseRecord& c : pm.collapses) w.f64(c.texture_bound);
  const bool updates = flags != 0 && pm.corner_begin.size() == pm.collapses.size() + 1;
  w.u32(updates ? static_cast<uint32_t>(pm.corner_updates.size()) : 0);
  if (!updates) return;
  for (uint32_t b : pm.corner_begin) w.u32(b);
  for (const CornerUpdate& u : pm.corner_updates) {
    w.u32(u.corner);
    if (flags & kHasUv) w.f64(u.uv.x), w.f64(u.uv.y);
    if (flags & kHasNormal) w.f64(u.normal.x), w.f64(u.normal.y), w.f64(u.normal.z);
    if (flags & kHasColor) w.f64(u.color.x), w.f64(u.color.y), w.f64(u.color.z), w.f64(u.color.w);
  }
}

void encode_part(Writer& w, const PmPart& part) {
  const ProgressiveMesh& pm = part.pm;
  w.text(part.name);
  w.text(part.material);
  for (double v : part.transform) w.f64(v);
  w.u32(static_cast<uint32_t>(pm.base.positions.size()));
  w.u32(static_cast<uint32_t>(pm.base.triangles.size()));
  w.u32(static_cast<uint32_t>(pm.vertex_origin.size()));
  w.u32(static_cast<uint32_t>(pm.collapses.size()));
  for (const Vec3& p : pm.base.positions) w.f64(p.x), w.f64(p.y), w.f64(p.z);
  for (const Tri& t : pm.base.triangles) w.u32(t[0]), w.u32(t[1]), w.u32(t[2]);
  for (uint32_t o : pm.vertex_origin) w.u32(o);
  for (const CollapseRecord& c : pm.collapses) {
    w.u32(c.kept), w.u32(c.removed);
    w.f64(c.position.x), w.f64(c.position.y), w.f64(c.position.z);
    w.f64(c.bound);
  }
  for (uint32_t t : pm.triangles_after) w.u32(t);
  encode_attributes(w, pm);
  // Version 3: each collapse's local bound (unknown ones as the collapse's bound, which covers them).
  for (const CollapseRecord& c : pm.collapses) w.f64(std::min(c.local_bound, c.bound));
}

template <class V>
void decode_channel(Reader& r, std::vector<V>& values, std::vector<Tri>& tris, int dim, size_t triangles,
                    const std::string& label) {
  const uint32_t n = r.u32();
  r.need(n, 8 * static_cast<uint64_t>(dim), "attribute values");
  values.resize(n);
  for (V& v : values)
    for (int i = 0; i < dim; ++i) reinterpret_cast<double*>(&v)[i] = r.finite();
  r.need(triangles, 12, "attribute triangles");
  tris.resize(triangles);
  for (Tri& t : tris)
    for (uint32_t& i : t) {
      const size_t at = r.offset();
      i = r.u32();
      if (i >= n) r.fail(at, label + ": attribute index " + std::to_string(i) + " of " + std::to_string(n));
    }
}

void decode_attributes(Reader& r, ProgressiveMesh& pm, const std::string& label) {
  const size_t flags_at = r.offset();
  const uint32_t flags = r.u32();
  if (flags & ~uint32_t{7}) r.fail(flags_at, label + ": unknown attribute flags " + std::to_string(flags));
  const size_t triangles = pm.base.triangles.size();
  // The encoder flags a channel only when the base has triangles carrying it (Mesh::has_uvs and
  // the others): a flag on a part without triangles would decode to a mesh that re-encodes
  // differently (docs/hardening.md, finding 9).
  if (flags != 0 && triangles == 0) r.fail(flags_at, label + ": attribute channels on a part without triangles");
  if (flags & kHasUv) decode_channel(r, pm.base.uvs, pm.base.uv_triangles, 2, triangles, label);
  if (flags & kHasNormal) decode_channel(r, pm.base.normals, pm.base.normal_triangles, 3, triangles, label);
  if (flags & kHasColor) decode_channel(r, pm.base.colors, pm.base.color_triangles, 4, triangles, label);
  r.need(pm.collapses.size(), 8, "texture bounds");
  double previous = 0;
  for (CollapseRecord& c : pm.collapses) {
    const size_t at = r.offset();
    c.texture_bound = r.finite();
    if (c.texture_bound < previous) r.fail(at, label + ": texture bounds never decrease");
    previous = c.texture_bound;
  }
  const uint32_t updates = r.u32();
  if (updates == 0) return;
  if (flags == 0) r.fail(r.offset() - 4, label + ": corner updates without attributes");
  const int dim = ((flags & kHasUv) ? 2 : 0) + ((flags & kHasNormal) ? 3 : 0) + ((flags & kHasColor) ? 4 : 0);
  r.need(pm.collapses.size() + 1, 4, "corner update offsets");
  pm.corner_begin.resize(pm.collapses.size() + 1);
  for (size_t k = 0; k < pm.corner_begin.size(); ++k) {
    const size_t at = r.offset();
    pm.corner_begin[k] = r.u32();
    const uint32_t lo = k == 0 ? 0 : pm.corner_begin[k - 1];
    if (pm.corner_begin[k] < lo || pm.corner_begin[k] > updates || (k == 0 && lo != pm.corner_begin[0]) ||
        (k + 1 == pm.corner_begin.size() && pm.corner_begin[k] != updates))
      r.fail(at, label + ": corner update offsets out of order");
  }
  r.need(updates, 4 + 8 * static_cast<uint64_t>(dim), "corner updates");
  pm.corner_updates.resize(updates);
  for (CornerUpdate& u : pm.corner_updates) {
    const size_t at = r.offset();
    u = {r.u32(), {}, {}, {}};
    if (u.corner >= 3 * triangles) r.fail(at, label + ": corner " + std::to_string(u.corner) + " out of range");
    if (flags & kHasUv) u.uv = {r.finite(), r.finite()};
    if (flags & kHasNormal) u.normal = {r.finite(), r.finite(), r.finite()};
    if (flags & kHasColor) u.color = {r.finite(), r.finite(), r.finite(), r.finite()};
  }
}

// The bound of step k: finite and never below the previous one.
double check_bound(Reader& r, CollapseRecord& c, uint32_t k, double previous, const std::string& label) {
  const size_t bound_at = r.offset();
  c.bound = r.finite();
  if (c.bound < previous)
    r.fail(bound_at, label + ": collapse " + std::to_string(k) + " bound " + std::to_string(c.bound) +
                         " is below the previous one (bounds never decrease)");
  return c.bound;
}

// Version 4: a removal record names a component of the base (triangle_components) not removed
// before, and has a zero position.
void decode_removal(Reader& r, const ProgressiveMesh& pm, CollapseRecord& c, uint32_t k, size_t at,
                    std::vector<uint8_t>& gone, const std::string& label) {
  if (gone.empty()) gone.assign(component_count(triangle_components(pm)), 0);
  if (c.kept >= gone.size() || gone[c.kept])
    r.fail(at, label + ": step " + std::to_string(k) + " removes component " + std::to_string(c.kept) + " of " +
                   std::to_string(gone.size()) + (c.kept < gone.size() ? ", removed before" : ""));
  gone[c.kept] = 1;
  const size_t position_at = r.offset();
  c.position = {r.finite(), r.finite(), r.finite()};
  if (!(c.position == Vec3{}))
    r.fail(position_at, label + ": step " + std::to_string(k) + " removes a component but has a position");
}

PmPart decode_part(Reader& r, size_t index, uint32_t version) {
  PmPart part;
  const std::string label = "part " + std::to_string(index);
  part.name = r.text("name bytes");
  part.material = r.text("material bytes");
  const size_t transform_at = r.offset();
  for (double& v : part.transform) v = r.finite();
  // Bounds are carried to the scene by the transform's stretch, which only an affine one has.
  if (!is_affine(part.transform))
    r.fail(transform_at + 3 * 8, label + ": transform is not affine (its bottom row must be 0 0 0 1)");
  ProgressiveMesh& pm = part.pm;
  const size_t counts_at = r.offset();
  const uint32_t vertices = r.u32(), triangles = r.u32(), origins = r.u32(), collapses = r.u32();
  if (origins != 0 && origins != vertices)
    r.fail(counts_at + 8, label + ": vertex_origin has " + std::to_string(origins) + " entries for " +
                              std::to_string(vertices) + " vertices");
  // All sizes against what is left before allocating anything (64-bit arithmetic: no overflow).
  const uint64_t body = uint64_t{vertices} * 24 + uint64_t{triangles} * 12 + uint64_t{origins} * 4 +
                        uint64_t{collapses} * kCollapseBytes + (uint64_t{collapses} + 1) * 4;
  r.need(body, 1, "bytes of mesh and collapses");

  pm.base.positions.resize(vertices);
  for (Vec3& p : pm.base.positions) p.x = r.finite(), p.y = r.finite(), p.z = r.finite();
  pm.base.triangles.resize(triangles);
  for (uint32_t t = 0; t < triangles; ++t)
    for (uint32_t& v : pm.base.triangles[t]) {
      const size_t at = r.offset();
      v = r.u32();
      if (v >= vertices)
        r.fail(at, label + ": triangle " + std::to_string(t) + " uses vertex " + std::to_string(v) + " of " +
                       std::to_string(vertices));
    }
  pm.vertex_origin.resize(origins);
  for (uint32_t& o : pm.vertex_origin) {
    const size_t at = r.offset();
    o = r.u32();
    if (o >= vertices) r.fail(at, label + ": vertex origin " + std::to_string(o) + " out of range");
  }
  pm.collapses.resize(collapses);
  // A collapse removes a vertex for good: one that joins an already removed vertex would make
  // extraction's union-find a cycle (kept 0 / removed 1, then kept 1 / removed 0: an endless loop).
  std::vector<uint8_t> removed(vertices, 0);
  std::vector<uint8_t> gone;  // per component, once a removal record is met
  double previous = 0;
  for (uint32_t k = 0; k < collapses; ++k) {
    CollapseRecord& c = pm.collapses[k];
    const size_t at = r.offset();
    c.kept = r.u32();
    c.removed = r.u32();
    if (version >= kBlpmRemovalVersion && is_removal(c)) {
      decode_removal(r, pm, c, k, at, gone, label);
      previous = check_bound(r, c, k, previous, label);
      continue;
    }
    if (c.kept >= vertices || c.removed >= vertices || c.kept == c.removed)
      r.fail(at, label + ": collapse " + std::to_string(k) + " joins vertices " + std::to_string(c.kept) + " and " +
                     std::to_string(c.removed) + " of " + std::to_string(vertices));
    if (removed[c.kept] || removed[c.removed])
      r.fail(at, label + ": collapse " + std::to_string(k) + " uses vertex " +
                     std::to_string(removed[c.kept] ? c.kept : c.removed) + ", removed by an earlier collapse");
    removed[c.removed] = 1;
    c.position = {r.finite(), r.finite(), r.finite()};
    previous = check_bound(r, c, k, previous, label);
  }
  pm.triangles_after.resize(uint64_t{collapses} + 1);
  for (size_t k = 0; k < pm.triangles_after.size(); ++k) {
    const size_t at = r.offset();
    const uint32_t t = r.u32();
    const uint32_t limit = k == 0 ? triangles : pm.triangles_after[k - 1];
    if (k == 0 ? t != triangles : t > limit)
      r.fail(at, label + ": triangles_after[" + std::to_string(k) + "] = " + std::to_string(t) +
                     (k == 0 ? " differs from the base's " : " exceeds the previous ") + std::to_string(limit));
    pm.triangles_after[k] = t;
  }
  if (version >= 2) decode_attributes(r, pm, label);
  if (version >= 3) {
    r.need(pm.collapses.size(), 8, "local bounds");
    for (size_t k = 0; k < pm.collapses.size(); ++k) {
      const size_t at = r.offset();
      CollapseRecord& c = pm.collapses[k];
      c.local_bound = r.finite();
      if (!(c.local_bound >= 0 && c.local_bound <= c.bound))
        r.fail(at, label + ": collapse " + std::to_string(k) + " local bound " + std::to_string(c.local_bound) +
                       " is not within [0, its bound]");
    }
  }
  return part;
}

}  // namespace

uint64_t fnv1a64(std::string_view bytes) {
  uint64_t h = 0xcbf29ce484222325ull;  // FNV offset basis
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;  // FNV prime
  }
  return h;
}

// Version 5's trailer: the parts that may vanish onto the others, in order, each with D after it.
void encode_part_removals(Writer& w, const std::vector<PmPartRemoval>& removals) {
  w.u32(static_cast<uint32_t>(removals.size()));
  for (const PmPartRemoval& r : removals) w.u32(r.part), w.f64(r.distance);
}

// Each part of the file at most once, D finite, ≥ 0 and never decreasing, and every transform the
// identity (D is measured in the parts' own frame, which must be the scene's).
std::vector<PmPartRemoval> decode_part_removals(Reader& r, const PmFile& file) {
  const size_t count_at = r.offset();
  const uint32_t count = r.u32();
  if (count > file.parts.size())
    r.fail(count_at, std::to_string(count) + " part removals for " + std::to_string(file.parts.size()) + " parts");
  r.need(count, 12, "part removals");
  for (size_t p = 0; p < file.parts.size() && count > 0; ++p)
    if (!is_identity(file.parts[p].transform))
      r.fail(count_at, "part removals with part " + std::to_string(p) + "'s transform not the identity");
  std::vector<PmPartRemoval> out;
  std::vector<uint8_t> seen(file.parts.size(), 0);
  for (uint32_t k = 0; k < count; ++k) {
    const size_t at = r.offset();
    PmPartRemoval removal{.part = r.u32(), .distance = r.finite()};
    if (removal.part >= file.parts.size() || seen[removal.part])
      r.fail(at, "part removal " + std::to_string(k) + " names part " + std::to_string(removal.part) +
                     (removal.part >= file.parts.size() ? " of " + std::to_string(file.parts.size()) : " again"));
    if (removal.distance < 0 || (!out.empty() && removal.distance < out.back().distance))
      r.fail(at + 4, "part removal " + std::to_string(k) + ": distances are ≥ 0 and never decrease");
    seen[removal.part] = 1;
    out.push_back(removal);
  }
  return out;
}

// What encode_part writes for `part`, give or take the attributes' and names' few bytes: the
// payload is reserved once from it (a doubling string held the file up to twice over, and a
// second string held it again with the header: the end of `boundlod pm`'s peak, docs/memory.md).
// A reserve that is too large costs address space only; one that is too small only regrows.
size_t part_bytes_estimate(const PmPart& part) {
  const ProgressiveMesh& pm = part.pm;
  const Mesh& m = pm.base;
  const size_t corner_update = 4 + 8 * (2 + 3 + 4);
  return kMinPartBytes + part.name.size() + part.material.size() + 24 * m.positions.size() + 12 * m.triangles.size() +
         4 * pm.vertex_origin.size() + (kCollapseBytes + 4 + 8 + 8) * pm.collapses.size() + 16 * m.uvs.size() +
         24 * m.normals.size() + 32 * m.colors.size() +
         12 * (m.uv_triangles.size() + m.normal_triangles.size() + m.color_triangles.size()) +
         4 * pm.corner_begin.size() + corner_update * pm.corner_updates.size() + 64;
}

std::string encode_blpm(const PmFile& file) {
  Writer out;  // the header's 32 bytes, filled in last, then the payload
  size_t estimate = kHeaderBytes + 16 * file.part_removals.size() + 64;
  for (const PmPart& part : file.parts) estimate += part_bytes_estimate(part);
  out.bytes().reserve(estimate);
  out.bytes().resize(kHeaderBytes);
  for (const PmPart& part : file.parts) encode_part(out, part);
  if (!file.part_removals.empty()) encode_part_removals(out, file.part_removals);
  const std::string_view payload = std::string_view(out.bytes()).substr(kHeaderBytes);
  Writer header;
  header.bytes().append(kMagic, 4);
  bool removals = false;
  for (const PmPart& part : file.parts)
    for (const CollapseRecord& c : part.pm.collapses) removals |= is_removal(c);
  header.u32(!file.part_removals.empty() ? kBlpmPartRemovalVersion : removals ? kBlpmRemovalVersion : kVersion);
  header.u32(static_cast<uint32_t>(file.parts.size()));
  header.u32(0);  // reserved flags
  header.u64(payload.size());
  header.u64(fnv1a64(payload));
  out.bytes().replace(0, kHeaderBytes, header.bytes());
  return std::move(out.bytes());
}

PmFile decode_blpm(std::string_view bytes, const std::string& name) {
  auto fail = [&name](size_t at, const std::string& reason) {
    throw InputError(name, "byte " + std::to_string(at), reason);
  };
  if (bytes.size() < kHeaderBytes)
    fail(bytes.size(), "truncated header: " + std::to_string(bytes.size()) + " of 32 bytes");
  if (std::memcmp(bytes.data(), kMagic, 4) != 0) fail(0, "not a .blpm file (magic is not \"BLPM\")");
  Reader header(bytes, 4, name);
  const uint32_t version = header.u32();
  if (version < 1 || version > kBlpmPartRemovalVersion)
    fail(4, "unsupported .blpm version " + std::to_string(version) + " (this reads 1 to 5)");
  const uint32_t parts = header.u32();
  if (header.u32() != 0) fail(12, "reserved flags are not 0");
  const uint64_t payload = header.u64();
  const uint64_t checksum = header.u64();
  const uint64_t present = bytes.size() - kHeaderBytes;
  if (payload != present)
    fail(16, "payload of " + std::to_string(payload) + " bytes declared, " + std::to_string(present) +
                 (payload > present ? " present (truncated file)" : " present (trailing bytes)"));
  if (fnv1a64(bytes.substr(kHeaderBytes)) != checksum) fail(24, "checksum mismatch (the file is corrupted)");
  if (parts > present / kMinPartBytes)
    fail(8, std::to_string(parts) + " parts cannot fit in " + std::to_string(present) + " bytes");

  PmFile file;
  file.parts.reserve(parts);
  Reader r(bytes, kHeaderBytes, name);
  for (uint32_t i = 0; i < parts; ++i) file.parts.push_back(decode_part(r, i, version));
  if (version >= kBlpmPartRemovalVersion) file.part_removals = decode_part_removals(r, file);
  if (r.left() != 0) fail(r.offset(), std::to_string(r.left()) + " bytes after the last part");
  return file;
}

void write_bytes_to(OutputBatch& batch, const std::filesystem::path& file, std::string_view bytes) {
  TempOutput& temp = batch.add(file);
  if (std::fwrite(bytes.data(), 1, bytes.size(), temp.stream()) != bytes.size())
    throw InputError(file.string(), "", std::string("write failed: ") + std::strerror(errno));
  temp.finish();
}

}  // namespace boundlod::detail

namespace boundlod {

void write_file_atomically(const std::filesystem::path& file, std::string_view bytes) {
  detail::OutputBatch batch;
  detail::write_bytes_to(batch, file, bytes);
  batch.commit();
}

}  // namespace boundlod

namespace boundlod {

void write_pm_file(const std::filesystem::path& file, const PmFile& pm) {
  for (size_t i = 0; i < pm.parts.size(); ++i)
    if (!is_affine(pm.parts[i].transform))
      throw UsageError(file.string() + ": part " + std::to_string(i) +
                       ": transform is not affine with finite entries (bottom row 0 0 0 1)");
  for (size_t i = 0; i < pm.parts.size() && !pm.part_removals.empty(); ++i)
    if (!detail::is_identity(pm.parts[i].transform))
      throw UsageError(file.string() + ": part removals need every transform the identity (part " + std::to_string(i) +
                       " has another)");
  write_file_atomically(file, detail::encode_blpm(pm));
}

PmFile read_pm_file(const std::filesystem::path& file) {
  const detail::SourceFile source = detail::load_source(file);
  return detail::decode_blpm(source.bytes, source.name);
}

}  // namespace boundlod
