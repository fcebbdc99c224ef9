// run_pipeline: plan a pass from the manifest → run its tasks on threads → next pass → final mesh.
#include "chunk/pipeline.h"

#include <fmt/core.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "boundlod/certify.h"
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

// Runs tasks[i] for every i on up to `threads` threads, started in order, each once the memory
// gate admits its bytes[i]; the first failure (in task order) is rethrown. Returns the gate's peak.
uint64_t run_tasks(const std::vector<ChunkTask>& tasks, const std::vector<uint64_t>& bytes, int threads,
                   uint64_t budget, std::vector<ChunkTaskRecord>& records) {
  records.assign(tasks.size(), {});
  std::vector<std::exception_ptr> errors(tasks.size());
  std::mutex mutex;
  std::condition_variable changed;
  MemoryGate gate(budget);
  size_t next = 0;
  auto work = [&] {
    while (true) {
      size_t i = 0;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return next >= tasks.size() || gate.try_start(bytes[next]); });
        if (next >= tasks.size()) return;
        i = next++;
      }
      try {
        records[i] = run_chunk_task(tasks[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
#ifdef __GLIBC__
      // The task's memory back to the system: glibc keeps freed pages in each thread's arena, so
      // two threads' high-water marks would add up in RSS beyond what the gate admits at once.
      malloc_trim(0);
#endif
      {
        const std::lock_guard lock(mutex);
        gate.finish(bytes[i]);
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  const size_t n = std::min<size_t>(std::max(threads, 1), tasks.size());
  for (size_t t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return gate.peak();
}

// The task file plan_tasks wrote for a task: task_N.json beside group_N.json (probes: .probe.json).
std::filesystem::path task_file_of(const ChunkTask& t) {
  return t.record.parent_path() / ("task_" + t.record.filename().string().substr(6));
}

// On the local threads, or by the options' scheduler from the task files and then the records.
// `peak`: raised to the memory gate's peak (local threads only).
std::vector<ChunkTaskRecord> run_pass_tasks(const std::vector<ChunkTask>& tasks, const std::vector<uint64_t>& bytes,
                                            const PipelineOptions& options, uint64_t& peak) {
  if (!options.run_task_files) {
    std::vector<ChunkTaskRecord> records;
    peak = std::max(peak, run_tasks(tasks, bytes, options.threads, options.memory_budget, records));
    return records;
  }
  std::vector<std::filesystem::path> files;
  for (const ChunkTask& t : tasks) {
    std::error_code ec;  // a record left by an earlier run must not stand in for a task not run
    std::filesystem::remove(t.record, ec);
    files.push_back(task_file_of(t));
  }
  options.run_task_files(files);
  std::vector<ChunkTaskRecord> records;
  records.reserve(tasks.size());
  for (const ChunkTask& t : tasks) records.push_back(read_record_file(t.record));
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

// What one group of the pass may keep at most: what the next merge can hold in core, shared by
// the `siblings` that join there (the memory budget's share, kTaskBytesPerTriangle each).
uint64_t core_cap(const PipelineOptions& o) {
  const uint64_t shares = std::max<uint32_t>(o.concurrent_tasks, 1);
  return std::max<uint64_t>(1, o.core_triangles ? o.core_triangles : o.memory_budget / kTaskBytesPerTriangle / shares);
}
uint32_t fits_in_core(const PassContext& cx, uint32_t siblings) {
  const uint64_t cap = core_cap(cx.options);
  return static_cast<uint32_t>(std::clamp<uint64_t>(cap / std::max<uint32_t>(siblings, 1), 1, UINT32_MAX));
}

// Per group: how many of the pass's groups join it in the next pass (cell >> 1).
std::vector<uint32_t> siblings_of(const std::vector<Group>& groups) {
  std::map<Cell, uint32_t> parents;
  for (const Group& g : groups) ++parents[Cell{g.cell[0] >> 1, g.cell[1] >> 1, g.cell[2] >> 1}];
  std::vector<uint32_t> out;
  out.reserve(groups.size());
  for (const Group& g : groups) out.push_back(parents[Cell{g.cell[0] >> 1, g.cell[1] >> 1, g.cell[2] >> 1}]);
  return out;
}

// Pass k's tasks, in group order: inputs, locks, limits. The last pass: the final target and the
// error left. Before it: the error limit's share and the memory cap; `probe` marks the first of
// the two rounds of a triangle target (pick_threshold). Each is written as task_N.json too.
std::vector<ChunkTask> plan_tasks(const PassContext& cx, uint32_t k, const std::vector<Group>& groups,
                                  const Previous& prev, bool probe) {
  const std::filesystem::path dir = pass_dir(cx.work, k);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "", "cannot create the folder: " + ec.message());
  const std::vector<uint32_t> siblings = siblings_of(groups);
  const bool last = k == cx.last;
  std::vector<ChunkTask> tasks;
  for (uint32_t g = 0; g < groups.size(); ++g) {
    ChunkTask t{
        .inputs = {},
        .locked = groups[g].locked,
        .output = dir / group_name(g, ".bin"),
        .record = dir / group_name(g, probe ? ".probe.json" : ".json"),
        // A triangle target's earlier passes stop at a threshold instead (run_pass).
        .target_triangles = last                               ? cx.options.target_triangles
                            : cx.options.target_triangles == 0 ? fits_in_core(cx, siblings[g])
                                                               : 0,
        .max_error = pass_limit(cx.error_net, k, cx.last + 1, cx.spent),
        .certify = cx.options.certify,
        .search = last || cx.options.target_triangles == 0,
        .keep_components = groups.size() > 1 || cx.options.keep_components,
        .order = cx.options.order,
        .probe = probe,
        .continuum = probe && !cx.options.rerun_probes ? dir / group_name(g, ".probe.blpm") : std::filesystem::path()};
    // The previous groups nest in this one (cell >> 1): those whose chunks it covers.
    for (size_t p = 0; p < prev.files.size(); ++p)
      if (std::includes(groups[g].chunks.begin(), groups[g].chunks.end(), prev.chunks[p].begin(), prev.chunks[p].end()))
        t.inputs.push_back(prev.files[p]);
    write_file_atomically(dir / fmt::format("task_{:06}{}.json", g, probe ? ".probe" : ""), task_json(t));
    tasks.push_back(std::move(t));
  }
  return tasks;
}

// The triangles a probe's run has after its last sampled step with a bound ≤ e.
uint64_t triangles_at(const std::vector<std::pair<uint64_t, double>>& curve, double e) {
  uint64_t t = curve.front().first;
  for (const auto& [triangles, bound] : curve)
    if (bound <= e) t = triangles;
  return t;
}

// A triangle target before the last pass: one error threshold for every group, the smallest at
// which their probes' triangles sum to at most `keep` and every group of the next pass (the
// groups with one `parent`) holds at most `alone` (one task's share: the groups are uneven at the
// grid's edges, and a task over its share would have the memory gate run it alone, or beyond the
// budget when over the whole). So the pass removes collapses in one bound order across its groups, as in
// core, instead of the same fraction of each (which measured 2.9× the in-core distance on the
// bunny at 1 %: a detailed group was forced as far as a flat one). +inf when even the probes'
// ends keep more.
double pick_threshold(const std::vector<ChunkTaskRecord>& probes, const std::vector<uint32_t>& parent, double keep,
                      double alone) {
  std::vector<double> bounds;
  for (const auto& p : probes)
    for (const auto& point : p.curve) bounds.push_back(point.second);
  std::sort(bounds.begin(), bounds.end());
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
  std::vector<double> per_parent;
  auto too_many = [&](double e) {
    double sum = 0;
    per_parent.assign(probes.size(), 0.0);
    for (size_t g = 0; g < probes.size(); ++g) {
      const auto t = static_cast<double>(triangles_at(probes[g].curve, e));
      sum += t, per_parent[parent[g]] += t;
    }
    return sum > keep || *std::max_element(per_parent.begin(), per_parent.end()) > alone;
  };
  const auto it = std::partition_point(bounds.begin(), bounds.end(), too_many);
  return it == bounds.end() ? std::numeric_limits<double>::infinity() : *it;
}

// Per group: its group in the next pass (cell >> 1), numbered in order of first appearance.
std::vector<uint32_t> parents_of(const std::vector<Group>& groups) {
  std::map<Cell, uint32_t> index;
  std::vector<uint32_t> out;
  out.reserve(groups.size());
  for (const Group& g : groups)
    out.push_back(index.emplace(Cell{g.cell[0] >> 1, g.cell[1] >> 1, g.cell[2] >> 1}, index.size()).first->second);
  return out;
}

// Per task, the memory its input needs in core (kTaskBytesPerTriangle per triangle): what the
// local threads' memory gate admits.
std::vector<uint64_t> task_bytes(const std::vector<ChunkTask>& tasks, const Previous& prev) {
  std::map<std::filesystem::path, uint64_t> triangles;
  for (size_t p = 0; p < prev.files.size(); ++p) triangles[prev.files[p]] = prev.triangles[p];
  std::vector<uint64_t> bytes;
  bytes.reserve(tasks.size());
  for (const ChunkTask& t : tasks) {
    uint64_t sum = 0;
    for (const auto& f : t.inputs) sum += triangles.at(f);
    bytes.push_back(sum * kTaskBytesPerTriangle);
  }
  return bytes;
}

// One pass: planned, run on threads, gathered; `prev` becomes this pass's output. With a
// triangle target before the last pass: only as far as the next merge needs to fit in core
// (the cap per group of the next pass, never below the target), in one bound order across the
// groups: probes first, then every task stopped at the threshold picked from their curves.
PassReport run_pass(const PassContext& cx, uint32_t k, Previous& prev) {
  const std::vector<Group> groups = plan_groups(cx.manifest, k);
  PassReport pass{.level = k, .triangles_in = 0, .triangles_out = 0, .bound = 0, .peak_task_bytes = 0, .groups = {}};
  for (uint64_t t : prev.triangles) pass.triangles_in += t;
  std::vector<ChunkTask> tasks = plan_tasks(cx, k, groups, prev, false);
  const std::vector<uint64_t> bytes = task_bytes(tasks, prev);
  const double target = cx.options.target_triangles;
  if (k < cx.last && target > 0) {
    const double total = static_cast<double>(pass.triangles_in);
    const double next_groups = static_cast<double>(plan_groups(cx.manifest, k + 1).size());
    const double keep = std::max(target, static_cast<double>(core_cap(cx.options)) * next_groups);
    std::vector<ChunkTaskRecord> probes;
    if (keep >= total) {
      pass.threshold = 0;  // nothing to remove yet: collapses of a zero bound only
    } else {
      const std::vector<ChunkTask> probe_tasks = plan_tasks(cx, k, groups, prev, true);
      probes = run_pass_tasks(probe_tasks, bytes, cx.options, pass.peak_task_bytes);
      // Each group of the next pass within one task's share too (not only their sum): the plan
      // then keeps any `concurrent_tasks` tasks within the budget together.
      const double alone = static_cast<double>(core_cap(cx.options));
      pass.threshold = pick_threshold(probes, parents_of(groups), keep, std::max(alone, keep / next_groups));
      for (size_t g = 0; g < tasks.size(); ++g) tasks[g].continuum = probe_tasks[g].continuum;  // cut, not rerun
    }
    for (ChunkTask& t : tasks) {
      t.max_error = std::min(t.max_error, pass.threshold);
      write_file_atomically(t.record.parent_path() / ("task_" + t.record.stem().string().substr(6) + ".json"),
                            task_json(t));
    }
  }
  const std::vector<ChunkTaskRecord> records = run_pass_tasks(tasks, bytes, cx.options, pass.peak_task_bytes);
  for (const ChunkTask& t : tasks) {  // the probes' continua, cut: 52 bytes per input triangle on disk
    std::error_code ec;
    if (!t.continuum.empty()) std::filesystem::remove(t.continuum, ec);
  }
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
  report.certified_bound = certified_upper(stored_mesh(report.mesh, Precision::Float32), CertifyTarget(input), {});
  if (report.certified_bound < report.bound) report.bound = report.certified_bound, report.source = "certified";
}

}  // namespace

bool MemoryGate::try_start(uint64_t bytes) {
  if (tasks_ > 0 && (bytes > budget_ || running_ > budget_ - bytes)) return false;
  ++tasks_, running_ += bytes, peak_ = std::max(peak_, running_);
  return true;
}

void MemoryGate::finish(uint64_t bytes) { --tasks_, running_ -= bytes; }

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
                      {"error_threshold", p.threshold},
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
