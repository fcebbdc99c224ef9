// Chunking a large binary PLY on disk (issue 24): `write N FILE` makes a wrinkled torus of about N
// triangles straight to FILE (float32 positions, nothing held in memory); `chunk FILE DIR BUDGET`
// cuts it into chunks for a memory budget (bytes, or with a KiB / MiB / GiB suffix) and prints one
// line: triangles, chunks, largest chunk, border vertices, passes, seconds, peak RSS (getrusage).
// Run it through bench/chunk.sh.
#include <fmt/core.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "chunk/chunker.h"

namespace {

int write_torus(uint64_t triangles, const char* path) {
  const auto n = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(triangles) / 2)));
  std::FILE* out = std::fopen(path, "wb");
  if (!out) return std::perror(path), 1;
  fmt::print(out,
             "ply\nformat binary_little_endian 1.0\nelement vertex {}\nproperty float x\nproperty float y\n"
             "property float z\nelement face {}\nproperty list uchar uint vertex_indices\nend_header\n",
             uint64_t{n} * n, 2 * uint64_t{n} * n);
  const double tau = 2 * std::numbers::pi;
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = 0; j < n; ++j) {
      const double u = tau * i / n, v = tau * j / n;
      const double r = 0.35 + 0.04 * std::sin(8 * u) * std::sin(8 * v);
      const float p[3] = {static_cast<float>((1 + r * std::cos(v)) * std::cos(u)),
                          static_cast<float>((1 + r * std::cos(v)) * std::sin(u)), static_cast<float>(r * std::sin(v))};
      std::fwrite(p, sizeof p, 1, out);
    }
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = 0; j < n; ++j) {
      const uint32_t a = i * n + j, b = (i + 1) % n * n + j, c = (i + 1) % n * n + (j + 1) % n, d = i * n + (j + 1) % n;
      const uint32_t faces[2][3] = {{a, b, c}, {a, c, d}};
      for (const auto& f : faces) {
        const unsigned char three = 3;
        std::fwrite(&three, 1, 1, out);
        std::fwrite(f, sizeof f, 1, out);
      }
    }
  return std::fclose(out) == 0 ? 0 : 1;
}

uint64_t parse_bytes(std::string s) {
  uint64_t scale = 1;
  for (auto [suffix, k] : {std::pair{"KiB", 10}, {"MiB", 20}, {"GiB", 30}})
    if (s.ends_with(suffix)) s.resize(s.size() - 3), scale = uint64_t{1} << k;
  return static_cast<uint64_t>(std::stod(s) * static_cast<double>(scale));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "write") == 0) return write_torus(std::stoull(argv[2]), argv[3]);
  if (argc != 5 || std::strcmp(argv[1], "chunk") != 0) {
    std::fprintf(stderr, "usage: %s write N FILE.ply | chunk FILE.ply DIR BUDGET\n", argv[0]);
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  const boundlod::detail::ChunkReport r = boundlod::detail::chunk_mesh_file(
      argv[2], argv[3], {.memory_budget = parse_bytes(argv[4]), .max_chunk_triangles = 0});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  fmt::print(
      "chunk triangles {} vertices {} grid {}x{}x{} chunks {} largest {} border {} passes {} time {:.2f} s "
      "peak_rss {:.1f} MiB ({:.1f} bytes/triangle)\n",
      r.triangles, r.listed_vertices, r.grid[0], r.grid[1], r.grid[2], r.chunks, r.largest_chunk, r.border_vertices,
      r.passes, seconds, usage.ru_maxrss / 1024.0,
      usage.ru_maxrss * 1024.0 / static_cast<double>(std::max<uint64_t>(r.triangles, 1)));
  return 0;
}
