#include "chunk/chunk_file.h"

#include <bit>
#include <cstring>

#include "boundlod/error.h"
#include "io/readers.h"

namespace boundlod::detail {
namespace {

constexpr std::string_view kMagic = "blchunk1";

template <class T>
void put(std::string& out, T value) {
  auto u = std::bit_cast<std::conditional_t<sizeof(T) == 8, uint64_t, uint32_t>>(value);
  if constexpr (std::endian::native == std::endian::big)
    u = sizeof(T) == 8 ? __builtin_bswap64(u) : __builtin_bswap32(u);
  char b[sizeof(T)];
  std::memcpy(b, &u, sizeof(T));
  out.append(b, sizeof(T));
}

class Reader {
 public:
  Reader(const std::string& file, std::string_view bytes) : file_(file), bytes_(bytes) {}
  template <class T>
  T get() {
    using U = std::conditional_t<sizeof(T) == 8, uint64_t, uint32_t>;
    if (bytes_.size() - pos_ < sizeof(T)) fail("truncated");
    U u;
    std::memcpy(&u, bytes_.data() + pos_, sizeof(T));
    if constexpr (std::endian::native == std::endian::big)
      u = sizeof(T) == 8 ? __builtin_bswap64(u) : __builtin_bswap32(u);
    pos_ += sizeof(T);
    return std::bit_cast<T>(u);
  }
  size_t left() const { return bytes_.size() - pos_; }
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(file_, "byte " + std::to_string(pos_), reason);
  }

 private:
  const std::string& file_;
  std::string_view bytes_;
  size_t pos_ = 0;
};

}  // namespace

std::string encode_chunk(const Chunk& c) {
  std::string out(kMagic);
  out.reserve(8 + 16 + c.positions.size() * 28 + c.triangles.size() * 12);
  put<uint64_t>(out, c.positions.size());
  put<uint64_t>(out, c.triangles.size());
  for (const Vec3& p : c.positions) put(out, p.x), put(out, p.y), put(out, p.z);
  for (uint32_t g : c.global_ids) put(out, g);
  for (const Tri& t : c.triangles) put(out, t[0]), put(out, t[1]), put(out, t[2]);
  return out;
}

Chunk decode_chunk(const std::string& file, std::string_view bytes) {
  if (!bytes.starts_with(kMagic)) throw InputError(file, "byte 0", "not a boundlod chunk file (bad magic)");
  Reader in(file, bytes.substr(kMagic.size()));
  const auto nv = in.get<uint64_t>(), nt = in.get<uint64_t>();
  // Checked before anything is allocated: the counts must fit the bytes that follow exactly.
  if (nv > in.left() / 28 || nt > in.left() / 12 || nv * 28 + nt * 12 != in.left())
    in.fail("counts (" + std::to_string(nv) + " vertices, " + std::to_string(nt) +
            " triangles) do not match the file size");
  Chunk c;
  c.positions.resize(nv);
  c.global_ids.resize(nv);
  c.triangles.resize(nt);
  for (Vec3& p : c.positions) p = {in.get<double>(), in.get<double>(), in.get<double>()};
  for (uint32_t& g : c.global_ids) g = in.get<uint32_t>();
  for (Tri& t : c.triangles) {
    t = {in.get<uint32_t>(), in.get<uint32_t>(), in.get<uint32_t>()};
    for (uint32_t v : t)
      if (v >= nv) in.fail("local index " + std::to_string(v) + " out of range (" + std::to_string(nv) + " vertices)");
  }
  return c;
}

Chunk read_chunk_file(const std::filesystem::path& file) {
  const SourceFile source = load_source(file);
  return decode_chunk(source.name, source.bytes);
}

}  // namespace boundlod::detail
