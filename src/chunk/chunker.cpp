// chunk_mesh_file: stream → spill → size the grid → distribute in batches → manifest.
//
//   1. stream_mesh reads the file once; the positions stay in memory (O(vertices)), the triangles
//      are spilled to a scratch file beside the output as they come (12 bytes each, global ids).
//   2. The grid: as many cells as the budget asks for, shaped like the bbox; each pass over the
//      spill counts the triangles per cell, and while a cell holds more than the cap the grid is
//      refined (a surface fills few cells of a volume grid, so one guess is rarely enough).
//   3. The non-empty cells, in cell order, are the chunks; consecutive chunks are gathered in
//      batches that fit the budget (kBatchBytesPerTriangle), one pass over the spill per batch.
//   4. The manifest, last.
#include "chunk/chunker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "chunk/chunk_file.h"
#include "io/blpm.h"
#include "io/stream_mesh.h"
#include "io/temp_output.h"

namespace boundlod::detail {
namespace {

constexpr uint32_t kNone = 0xffffffffu;
// Beyond 2^22 cells the per-cell tables (4 bytes each) would outgrow a small budget; a region
// denser than that grid allows stays one (large) chunk, and largest_chunk reports it.
constexpr uint64_t kMaxCells = uint64_t{1} << 22;
constexpr int kMaxRefinements = 12;

// Positions kept; triangles appended to the spill file in the input's order.
class SpillSink : public TriangleSink {
 public:
  explicit SpillSink(TempOutput& spill) : spill_(spill) {}
  void vertices(std::vector<Vec3>&& positions) override { positions_ = std::move(positions); }
  void triangles(std::span<const Tri> block) override {
    if (std::fwrite(block.data(), sizeof(Tri), block.size(), spill_.stream()) != block.size())
      throw InputError(spill_.path().string(), "", std::string("cannot write: ") + std::strerror(errno));
  }
  std::vector<Vec3>& positions() { return positions_; }

 private:
  TempOutput& spill_;
  std::vector<Vec3> positions_;
};

// Calls fn(triangle) for every spilled triangle, in order.
template <class Fn>
void for_each_spilled(const std::filesystem::path& spill, Fn fn) {
  std::FILE* in = std::fopen(spill.c_str(), "rb");
  if (!in) throw InputError(spill.string(), "", std::string("cannot read: ") + std::strerror(errno));
  struct Closer {
    std::FILE* f;
    ~Closer() { std::fclose(f); }
  } closer{in};
  std::vector<Tri> block(size_t{1} << 16);
  for (size_t n; (n = std::fread(block.data(), sizeof(Tri), block.size(), in)) > 0;)
    for (size_t i = 0; i < n; ++i) fn(block[i]);
  if (std::ferror(in)) throw InputError(spill.string(), "", "read failed");
}

struct Grid {
  Vec3 lo, hi;
  uint32_t n[3] = {1, 1, 1};

  uint64_t cells() const { return uint64_t{n[0]} * n[1] * n[2]; }
  // The cell of a triangle: by its centroid, clamped into the grid (the centroid of positions in
  // the bbox is in it, up to rounding).
  uint32_t cell_of(const std::vector<Vec3>& p, const Tri& t) const {
    uint32_t index = 0;
    for (int k = 2; k >= 0; --k) {
      const double c = (p[t[0]][k] + p[t[1]][k] + p[t[2]][k]) / 3;
      const double extent = hi[k] - lo[k];
      const double f = extent > 0 ? std::floor((c - lo[k]) / extent * n[k]) : 0;
      const auto i = static_cast<uint32_t>(std::clamp(f, 0.0, static_cast<double>(n[k] - 1)));
      index = index * n[k] + i;
    }
    return index;
  }
};

// About `wanted` cells of equal sides over the bbox; flat axes get one cell.
Grid initial_grid(Vec3 lo, Vec3 hi, uint64_t wanted) {
  Grid g{.lo = lo, .hi = hi, .n = {1, 1, 1}};
  double volume = 1;
  int axes = 0;
  for (int k = 0; k < 3; ++k)
    if (hi[k] > lo[k]) volume *= hi[k] - lo[k], ++axes;
  if (axes == 0 || wanted <= 1) return g;
  const double side = std::pow(volume / static_cast<double>(wanted), 1.0 / axes);
  for (int k = 0; k < 3; ++k)
    if (hi[k] > lo[k]) g.n[k] = static_cast<uint32_t>(std::clamp(std::ceil((hi[k] - lo[k]) / side), 1.0, 1024.0));
  return g;
}

// Twice as fine along every axis with an extent, unless that passes kMaxCells.
bool refine(Grid& g) {
  Grid finer = g;
  for (int k = 0; k < 3; ++k)
    if (g.hi[k] > g.lo[k]) finer.n[k] = std::min<uint32_t>(2 * g.n[k], 1024);
  if (finer.cells() > kMaxCells || finer.cells() == g.cells()) return false;
  g = finer;
  return true;
}

nlohmann::ordered_json vec_json(Vec3 v) { return nlohmann::ordered_json::array({v.x, v.y, v.z}); }

std::string chunk_name(uint64_t id) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "chunk_%06llu.bin", static_cast<unsigned long long>(id));
  return buf;
}

// One chunk from its triangles in global ids: local vertices in ascending global order.
Chunk make_chunk(const std::vector<Vec3>& positions, const std::vector<Tri>& global, std::vector<uint32_t>& local_of) {
  Chunk c;
  for (const Tri& t : global) c.global_ids.insert(c.global_ids.end(), t.begin(), t.end());
  std::sort(c.global_ids.begin(), c.global_ids.end());
  c.global_ids.erase(std::unique(c.global_ids.begin(), c.global_ids.end()), c.global_ids.end());
  c.positions.reserve(c.global_ids.size());
  for (size_t i = 0; i < c.global_ids.size(); ++i) {
    local_of[c.global_ids[i]] = static_cast<uint32_t>(i);
    c.positions.push_back(positions[c.global_ids[i]]);
  }
  c.triangles.reserve(global.size());
  for (const Tri& t : global) c.triangles.push_back({local_of[t[0]], local_of[t[1]], local_of[t[2]]});
  return c;
}

struct Layout {
  Grid grid;
  std::vector<uint32_t> chunk_of_cell;  // kNone for empty cells
  std::vector<uint32_t> cell_of_chunk;
  std::vector<uint64_t> triangles;  // per chunk
  uint64_t passes = 0;
};

Layout plan_chunks(const std::filesystem::path& spill, const std::vector<Vec3>& p, Vec3 lo, Vec3 hi, uint64_t total,
                   uint64_t cap) {
  Layout l{.grid = initial_grid(lo, hi, (total + cap - 1) / cap),
           .chunk_of_cell = {},
           .cell_of_chunk = {},
           .triangles = {},
           .passes = 0};
  std::vector<uint64_t> count;
  for (int round = 0;; ++round) {
    count.assign(l.grid.cells(), 0);
    for_each_spilled(spill, [&](const Tri& t) { ++count[l.grid.cell_of(p, t)]; });
    ++l.passes;
    const uint64_t largest = count.empty() ? 0 : *std::max_element(count.begin(), count.end());
    if (largest <= cap || round == kMaxRefinements || !refine(l.grid)) break;
  }
  l.chunk_of_cell.assign(count.size(), kNone);
  for (size_t cell = 0; cell < count.size(); ++cell)
    if (count[cell] > 0) {
      l.chunk_of_cell[cell] = static_cast<uint32_t>(l.cell_of_chunk.size());
      l.cell_of_chunk.push_back(static_cast<uint32_t>(cell));
      l.triangles.push_back(count[cell]);
    }
  return l;
}

// The vertices used by more than one chunk, each with its chunks in ascending order.
class BorderTable {
 public:
  explicit BorderTable(size_t vertices) : first_(vertices, kNone) {}
  void add(const Chunk& c, uint32_t id) {
    for (uint32_t v : c.global_ids) {
      if (first_[v] == kNone) {
        first_[v] = id;
        continue;
      }
      std::vector<uint32_t>& chunks = shared_[v];
      if (chunks.empty()) chunks.push_back(first_[v]);
      chunks.push_back(id);
    }
  }
  const std::map<uint32_t, std::vector<uint32_t>>& shared() const { return shared_; }

 private:
  std::vector<uint32_t> first_;
  std::map<uint32_t, std::vector<uint32_t>> shared_;
};

nlohmann::ordered_json write_chunk(const std::filesystem::path& dir, uint64_t id, uint32_t cell, const Grid& g,
                                   const Chunk& c) {
  const std::string bytes = encode_chunk(c);
  TempOutput out(dir / chunk_name(id));
  if (std::fwrite(bytes.data(), 1, bytes.size(), out.stream()) != bytes.size())
    throw InputError(out.target().string(), "", std::string("cannot write: ") + std::strerror(errno));
  out.commit();
  Vec3 lo = c.positions.front(), hi = lo;
  for (const Vec3& p : c.positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  const uint32_t i = cell % g.n[0], j = cell / g.n[0] % g.n[1], k = cell / g.n[0] / g.n[1];
  return {{"file", chunk_name(id)},         {"cell", {i, j, k}},        {"triangles", c.triangles.size()},
          {"vertices", c.positions.size()}, {"bbox_min", vec_json(lo)}, {"bbox_max", vec_json(hi)},
          {"bytes", bytes.size()},          {"fnv1a64", hash}};
}

// What the chunks written so far add up to.
struct Written {
  nlohmann::ordered_json chunks = nlohmann::ordered_json::array();  // the manifest's entries
  BorderTable border;
  std::vector<uint32_t> local_of;  // scratch: global id -> local index of the chunk being made
  uint64_t largest = 0;
};

// Step 3 for chunks [first, last): one pass over the spill gathers their triangles, then each is
// made, written and forgotten in turn.
void write_batch(const std::filesystem::path& spill, const std::vector<Vec3>& positions, const Layout& layout,
                 size_t first, size_t last, const std::filesystem::path& dir, Written& out) {
  std::vector<std::vector<Tri>> members(last - first);
  for (size_t c = first; c < last; ++c) members[c - first].reserve(layout.triangles[c]);
  for_each_spilled(spill, [&](const Tri& t) {
    const uint32_t c = layout.chunk_of_cell[layout.grid.cell_of(positions, t)];
    if (c >= first && c < last) members[c - first].push_back(t);
  });
  for (size_t c = first; c < last; ++c) {
    const Chunk chunk = make_chunk(positions, members[c - first], out.local_of);
    std::vector<Tri>().swap(members[c - first]);
    out.border.add(chunk, static_cast<uint32_t>(c));
    out.chunks.push_back(write_chunk(dir, c, layout.cell_of_chunk[c], layout.grid, chunk));
    out.largest = std::max<uint64_t>(out.largest, chunk.triangles.size());
  }
}

std::string manifest_text(const std::filesystem::path& input, const StreamSummary& summary, const ChunkOptions& options,
                          uint64_t cap, const Grid& grid, Written& written) {
  nlohmann::ordered_json border = nlohmann::ordered_json::array();
  for (const auto& [v, ids] : written.border.shared()) border.push_back({{"vertex", v}, {"chunks", ids}});
  const nlohmann::ordered_json manifest{
      {"format", "boundlod-chunks"},
      {"version", 1},
      {"input", input.string()},
      {"listed_vertices", summary.listed_vertices},
      {"triangles", summary.triangles},
      {"memory_budget", options.memory_budget},
      {"bytes_per_triangle", kSimplifyBytesPerTriangle},
      {"max_chunk_triangles", cap},
      {"bbox_min", vec_json(grid.lo)},
      {"bbox_max", vec_json(grid.hi)},
      {"grid", {grid.n[0], grid.n[1], grid.n[2]}},
      {"chunks", std::move(written.chunks)},
      {"border", std::move(border)},
  };
  return manifest.dump(1) + "\n";
}

}  // namespace

ChunkReport chunk_mesh_file(const std::filesystem::path& input, const std::filesystem::path& output_dir,
                            const ChunkOptions& options) {
  const uint64_t cap = std::max<uint64_t>(
      1, options.max_chunk_triangles ? options.max_chunk_triangles : options.memory_budget / kSimplifyBytesPerTriangle);
  std::error_code ec;
  std::filesystem::create_directories(output_dir, ec);
  if (ec) throw InputError(output_dir.string(), "", "cannot create the output folder: " + ec.message());

  // Step 1: one pass over the input.
  TempOutput spill(output_dir / "triangles.spill");  // never committed: removed when done
  SpillSink sink(spill);
  const StreamSummary summary = stream_mesh(input, sink);
  spill.finish();
  const std::vector<Vec3>& positions = sink.positions();
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const Vec3& p : positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  if (positions.empty()) lo = hi = {};

  // Steps 2 and 3.
  Layout layout = plan_chunks(spill.path(), positions, lo, hi, summary.triangles, cap);
  ChunkReport report{.listed_vertices = summary.listed_vertices,
                     .triangles = summary.triangles,
                     .grid = {layout.grid.n[0], layout.grid.n[1], layout.grid.n[2]},
                     .chunks = layout.cell_of_chunk.size(),
                     .largest_chunk = 0,
                     .border_vertices = 0,
                     .passes = 0};
  Written written{.chunks = nlohmann::ordered_json::array(),
                  .border = BorderTable(positions.size()),
                  .local_of = std::vector<uint32_t>(positions.size()),
                  .largest = 0};
  // A batch holds as many chunks as the budget allows the chunker itself, at least one.
  const uint64_t batch_cap = std::max(cap, options.memory_budget / kBatchBytesPerTriangle);
  for (size_t first = 0; first < layout.triangles.size();) {
    size_t last = first;
    uint64_t batch = 0;
    while (last < layout.triangles.size() && (last == first || batch + layout.triangles[last] <= batch_cap))
      batch += layout.triangles[last++];
    write_batch(spill.path(), positions, layout, first, last, output_dir, written);
    ++layout.passes;
    first = last;
  }
  report.passes = layout.passes;
  report.largest_chunk = written.largest;
  report.border_vertices = written.border.shared().size();

  // Step 4.
  write_file_atomically(output_dir / "manifest.json",
                        manifest_text(input, summary, options, cap, layout.grid, written));
  return report;
}

}  // namespace boundlod::detail
