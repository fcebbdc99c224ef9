// run_pipeline: plan a pass from the manifest → run its tasks on threads → next pass → final mesh.
#include "chunk/pipeline.h"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "boundlod/error.h"
#include "boundlod/io.h"
#include "chunk/chunker.h"
#include "geom/round_up.h"
#include "io/readers.h"
#include "simplify/precision.h"

namespace boundlod::detail {
namespace {

using Cell = std::array<uint32_t, 3>;

// What run_pipeline needs of the manifest.
struct Manifest {
  std::vector<std::filesystem::path> files;
  std::vector<Cell> cells;
  std::vector<uint64_t> triangles;
  std::vector<std::pair<uint32_t, std::vector<uint32_t>>> border;  // vertex, chunks using it
  Cell grid{1, 1, 1};
  Vec3 lo, hi;
  uint64_t total = 0;
  uint64_t cap = 0;  // triangles one chunk may hold in core
};

Manifest read_manifest(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "manifest.json";
  try {
    const nlohmann::json j = nlohmann::json::parse(load_source(file).bytes);
    if (j.at("format") != "boundlod-chunks") throw InputError(file.string(), "format", "not a chunk manifest");
    Manifest m;
    m.grid = j.at("grid").get<Cell>();
    m.total = j.at("triangles").get<uint64_t>();
    m.cap = j.at("max_chunk_triangles").get<uint64_t>();
    const auto lo = j.at("bbox_min").get<std::array<double, 3>>(), hi = j.at("bbox_max").get<std::array<double, 3>>();
    m.lo = {lo[0], lo[1], lo[2]}, m.hi = {hi[0], hi[1], hi[2]};
    for (const auto& c : j.at("chunks")) {
      m.files.push_back(dir / c.at("file").get<std::string>());
      m.cells.push_back(c.at("cell").get<Cell>());
      m.triangles.push_back(c.at("triangles").get<uint64_t>());
    }
    for (const auto& b : j.at("border"))
      m.border.emplace_back(b.at("vertex").get<uint32_t>(), b.at("chunks").get<std::vector<uint32_t>>());
    std::sort(m.border.begin(), m.border.end());
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", std::string("not a chunk manifest: ") + e.what());
  }
}

// The last level: the first at which the whole grid is one cell.
uint32_t last_level(const Cell& grid) {
  uint32_t k = 0;
  while ((grid[0] - 1) >> k || (grid[1] - 1) >> k || (grid[2] - 1) >> k) ++k;
  return k;
}

struct Group {
  Cell cell;
  std::vector<uint32_t> chunks;  // chunker's chunks, ascending
  std::vector<uint32_t> locked;  // global ids, ascending
};

// Level k's groups: the chunks by cell >> k, in cell order (x fastest); each locks the border
// vertices it shares with another group.
std::vector<Group> plan_groups(const Manifest& m, uint32_t k) {
  std::map<std::array<uint32_t, 3>, uint32_t> index;  // (z, y, x) → group: x fastest
  std::vector<uint32_t> group_of(m.cells.size());
  for (uint32_t c = 0; c < m.cells.size(); ++c)
    index.emplace(Cell{m.cells[c][2] >> k, m.cells[c][1] >> k, m.cells[c][0] >> k}, 0);
  std::vector<Group> groups;
  for (auto& [key, g] : index) {
    g = static_cast<uint32_t>(groups.size());
    groups.push_back({.cell = {key[2], key[1], key[0]}, .chunks = {}, .locked = {}});
  }
  for (uint32_t c = 0; c < m.cells.size(); ++c) {
    group_of[c] = index.at(Cell{m.cells[c][2] >> k, m.cells[c][1] >> k, m.cells[c][0] >> k});
    groups[group_of[c]].chunks.push_back(c);
  }
  std::vector<uint32_t> seen;
  for (const auto& [v, chunks] : m.border) {
    seen.clear();
    for (uint32_t c : chunks) seen.push_back(group_of[c]);
    std::sort(seen.begin(), seen.end());
    seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
    if (seen.size() > 1)
      for (uint32_t g : seen) groups[g].locked.push_back(v);
  }
  return groups;
}

std::filesystem::path pass_dir(const std::filesystem::path& work, uint32_t k) {
  return work / fmt::format("pass_{:02}", k);
}
std::string group_name(uint32_t g, const char* ext) { return fmt::format("group_{:06}{}", g, ext); }

// Runs tasks[i] for every i on up to `threads` threads; the first failure (in task order) is rethrown.
std::vector<ChunkTaskRecord> run_tasks(const std::vector<ChunkTask>& tasks, int threads) {
  std::vector<ChunkTaskRecord> records(tasks.size());
  std::vector<std::exception_ptr> errors(tasks.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < tasks.size();) {
      try {
        records[i] = run_chunk_task(tasks[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const size_t n = std::min<size_t>(std::max(threads, 1), tasks.size());
  for (size_t t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return records;
}

// The error limit of pass k of passes: the limit net of the final rounding, given out evenly, and
// what earlier passes left unused carried on (their bounds are summed).
double pass_limit(double net, uint32_t k, uint32_t passes, double spent) {
  if (!std::isfinite(net)) return net;
  const double share = net * static_cast<double>(k + 1) / static_cast<double>(passes);
  return std::max(0.0, std::nextafter(share - spent, 0.0));  // rounded down: the sum stays within
}

}  // namespace

namespace {

// What a pass starts from: the previous pass's groups (for pass 0, the chunks themselves).
struct Previous {
  std::vector<std::filesystem::path> files;
  std::vector<std::vector<uint32_t>> chunks;  // the chunker's chunks each covers, ascending
  std::vector<uint64_t> triangles;
};

struct PassContext {
  const Manifest& manifest;
  const std::filesystem::path& work;
  const PipelineOptions& options;
  uint32_t last;     // the last level
  double error_net;  // max_error less the final rounding's reserve
  double spent;      // Σ of the earlier passes' bounds
};

// A group's triangle target. Before the last pass, only as far as the next merge needs to fit in
// core (the cap shared by the `siblings` it joins), never below its share of the final target:
// the rest is left to later passes, whose groups are larger and whose borders are freer, so more
// of the choice is made in one bound order, as in core (docs/chunks.md, measured). The last pass:
// the final target. 0: no target (an error limit alone).
uint32_t group_target(const PassContext& cx, uint32_t k, uint64_t held, uint64_t total, uint32_t siblings) {
  const uint64_t target = cx.options.target_triangles;
  double share = 0;
  if (target > 0 && total > 0)
    share =
        std::max(1.0, std::floor(static_cast<double>(target) * static_cast<double>(held) / static_cast<double>(total)));
  if (k == cx.last || siblings == 0) return static_cast<uint32_t>(share);
  const double fits = std::max<double>(1, static_cast<double>(cx.manifest.cap / siblings));
  return static_cast<uint32_t>(std::min<double>(std::max(share, fits), std::numeric_limits<uint32_t>::max()));
}

// Pass k's tasks, in group order: inputs, locks, limits (a triangle target shared by the
// triangles each group holds). Each is written as task_N.json too, for other schedulers.
std::vector<ChunkTask> plan_tasks(const PassContext& cx, uint32_t k, const std::vector<Group>& groups,
                                  const Previous& prev) {
  const std::filesystem::path dir = pass_dir(cx.work, k);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "", "cannot create the folder: " + ec.message());
  uint64_t total = 0;
  for (uint64_t t : prev.triangles) total += t;
  // Per group: how many groups of this pass join it in the next (cell >> 1).
  std::map<Cell, uint32_t> parents;
  for (const Group& g : groups) ++parents[Cell{g.cell[0] >> 1, g.cell[1] >> 1, g.cell[2] >> 1}];
  std::vector<uint32_t> siblings;
  for (const Group& g : groups) siblings.push_back(parents[Cell{g.cell[0] >> 1, g.cell[1] >> 1, g.cell[2] >> 1}]);
  std::vector<ChunkTask> tasks;
  for (uint32_t g = 0; g < groups.size(); ++g) {
    ChunkTask t{.inputs = {},
                .locked = groups[g].locked,
                .output = dir / group_name(g, ".bin"),
                .record = dir / group_name(g, ".json"),
                .target_triangles = 0,
                .max_error = pass_limit(cx.error_net, k, cx.last + 1, cx.spent),
                .certify = cx.options.certify,
                .keep_components = groups.size() > 1 || cx.options.keep_components};
    uint64_t held = 0;
    // The previous groups nest in this one (cell >> 1): those whose chunks it covers.
    for (size_t p = 0; p < prev.files.size(); ++p)
      if (std::includes(groups[g].chunks.begin(), groups[g].chunks.end(), prev.chunks[p].begin(), prev.chunks[p].end()))
        t.inputs.push_back(prev.files[p]), held += prev.triangles[p];
    t.target_triangles = group_target(cx, k, held, total, k < cx.last ? siblings[g] : 0);
    write_file_atomically(dir / fmt::format("task_{:06}.json", g), task_json(t));
    tasks.push_back(std::move(t));
  }
  return tasks;
}

// One pass: planned, run on threads, gathered; `prev` becomes this pass's output.
PassReport run_pass(const PassContext& cx, uint32_t k, Previous& prev) {
  const std::vector<Group> groups = plan_groups(cx.manifest, k);
  const std::vector<ChunkTask> tasks = plan_tasks(cx, k, groups, prev);
  const std::vector<ChunkTaskRecord> records = run_tasks(tasks, cx.options.threads);
  PassReport pass{.level = k, .triangles_in = 0, .triangles_out = 0, .bound = 0, .groups = {}};
  for (uint64_t t : prev.triangles) pass.triangles_in += t;
  prev = {};
  for (size_t g = 0; g < groups.size(); ++g) {
    pass.groups.push_back({.cell = {groups[g].cell[0], groups[g].cell[1], groups[g].cell[2]},
                           .chunks = groups[g].chunks,
                           .target_triangles = tasks[g].target_triangles,
                           .max_error = tasks[g].max_error,
                           .record = records[g]});
    pass.bound = std::max(pass.bound, records[g].bound);
    pass.triangles_out += records[g].triangles;
    prev.files.push_back(tasks[g].output);
    prev.chunks.push_back(groups[g].chunks);
    prev.triangles.push_back(records[g].triangles);
  }
  return pass;
}

// The final mesh, and its bound against the original: composed, then certified in core when the
// original fits the budget.
void finish(const Manifest& m, const Previous& last, const PipelineOptions& options, PipelineReport& report) {
  std::vector<Chunk> parts;
  for (const auto& f : last.files) parts.push_back(read_chunk_file(f));
  Chunk joined = join_chunks(parts);
  parts.clear();
  report.mesh.positions = std::move(joined.positions);
  report.mesh.triangles = std::move(joined.triangles);
  report.rounding = positions_rounding(report.mesh.positions);
  report.bound = geom::add_up(report.composed_bound, report.rounding);
  report.source = "composed";
  if (!options.certify || m.total * kSimplifyBytesPerTriangle > options.memory_budget) return;
  std::vector<Chunk> original;
  for (const auto& f : m.files) original.push_back(read_chunk_file(f));
  const Chunk whole = join_chunks(original);
  original.clear();
  Mesh input;
  input.positions = whole.positions;
  input.triangles = whole.triangles;
  report.certified_bound = certified_upper(stored_mesh(report.mesh, Precision::Float32), input, {});
  if (report.certified_bound < report.bound) report.bound = report.certified_bound, report.source = "certified";
}

}  // namespace

PipelineReport run_pipeline(const std::filesystem::path& chunk_dir, const std::filesystem::path& work_dir,
                            const PipelineOptions& options) {
  const Manifest m = read_manifest(chunk_dir);
  PipelineReport report{.input_triangles = m.total};
  // The final float32 rounding is known only at the end: room is kept for the largest it can be
  // (any final vertex lies within max_error of the original, so inside the bbox grown by it).
  double net = options.max_error;
  if (std::isfinite(net)) {
    Vec3 largest;
    for (int a = 0; a < 3; ++a) largest[a] = std::max(std::abs(m.lo[a]), std::abs(m.hi[a])) + net;
    net = std::max(0.0, std::nextafter(net - float32_reserve(largest), 0.0));
  }
  Previous prev;
  for (uint32_t c = 0; c < m.files.size(); ++c)
    prev.files.push_back(m.files[c]), prev.chunks.push_back({c}), prev.triangles.push_back(m.triangles[c]);
  const uint32_t last = last_level(m.grid);
  for (uint32_t k = 0; k <= last; ++k) {
    const PassContext cx{.manifest = m,
                         .work = work_dir,
                         .options = options,
                         .last = last,
                         .error_net = net,
                         .spent = report.composed_bound};
    report.passes.push_back(run_pass(cx, k, prev));
    report.composed_bound = geom::add_up(report.composed_bound, report.passes.back().bound);
    if (options.target_triangles > 0 && report.passes.back().triangles_out <= options.target_triangles) break;
  }
  finish(m, prev, options, report);
  return report;
}

std::string pipeline_json(const PipelineReport& r) {
  nlohmann::ordered_json passes = nlohmann::ordered_json::array();
  for (const PassReport& p : r.passes) {
    nlohmann::ordered_json groups = nlohmann::ordered_json::array();
    for (const GroupReport& g : p.groups)
      groups.push_back({{"cell", g.cell},
                        {"chunks", g.chunks},
                        {"target_triangles", g.target_triangles},
                        {"max_error", g.max_error},
                        {"task", nlohmann::ordered_json::parse(record_json(g.record))}});
    passes.push_back({{"level", p.level},
                      {"groups", p.groups.size()},
                      {"triangles_in", p.triangles_in},
                      {"triangles_out", p.triangles_out},
                      {"bound", p.bound},
                      {"bound_source", "the largest of its groups' bounds (the groups partition the mesh)"},
                      {"chunks", std::move(groups)}});
  }
  const nlohmann::ordered_json j{
      {"input_triangles", r.input_triangles},
      {"triangles", r.mesh.triangles.size()},
      {"passes", std::move(passes)},
      {"composed_bound", r.composed_bound},
      {"rounding", r.rounding},
      {"certified_bound", r.certified_bound},
      {"bound", r.bound},
      {"bound_source", r.source == "certified" ? "certified: the final mesh as written against the original, in core"
                                               : "composed: the sum of the passes' bounds plus the float32 rounding"},
  };
  return j.dump(1) + "\n";
}

}  // namespace boundlod::detail
