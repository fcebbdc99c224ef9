// run_chunk_task: join → simplify with locks → extract with global ids → write.
#include "chunk/chunk_task.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "boundlod/certify.h"
#include "boundlod/error.h"
#include "boundlod/io.h"
#include "boundlod/pm_file.h"
#include "boundlod/simplify.h"
#include "io/readers.h"
#include "mesh/index.h"
#include "simplify/greedy.h"
#include "simplify/precision.h"

namespace boundlod::detail {
namespace {

// The LOD after `steps` collapses, resolved as extract_steps does (progressive.cpp: collapse
// chains, junction copies welded back by vertex_origin, removed components dropped, vertices in
// order of first use), with each vertex's global id: the input vertex it still is. A kept vertex
// that moved keeps its id; it was never locked, so no neighbour holds that id.
Chunk extract_chunk(const ProgressiveMesh& pm, size_t steps, const std::vector<uint32_t>& global_of_input) {
  steps = std::min(steps, pm.collapses.size());
  std::vector<uint32_t> parent(pm.base.positions.size());
  std::vector<Vec3> pos = pm.base.positions;
  for (uint32_t v = 0; v < parent.size(); ++v) parent[v] = v;
  std::vector<uint8_t> gone;
  std::vector<uint32_t> component;
  for (size_t k = 0; k < steps; ++k) {
    const CollapseRecord& c = pm.collapses[k];
    if (is_removal(c)) {
      if (gone.empty()) {
        component = triangle_components(pm);
        gone.resize(*std::max_element(component.begin(), component.end()) + 1, 0);
      }
      if (c.kept < gone.size()) gone[c.kept] = 1;
      continue;
    }
    parent[c.removed] = c.kept;
    pos[c.kept] = c.position;
  }
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return pm.vertex_origin.empty() ? v : pm.vertex_origin[v];
  };
  Chunk out;
  std::vector<uint32_t> remap(pm.base.positions.size(), kNone);
  for (size_t ti = 0; ti < pm.base.triangles.size(); ++ti) {
    if (!gone.empty() && gone[component[ti]]) continue;
    const Tri& t = pm.base.triangles[ti];
    Tri r{find(t[0]), find(t[1]), find(t[2])};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    for (uint32_t& v : r) {
      if (remap[v] == kNone) {
        remap[v] = static_cast<uint32_t>(out.positions.size());
        out.positions.push_back(pos[v]);
        out.global_ids.push_back(global_of_input[v]);
      }
      v = remap[v];
    }
    out.triangles.push_back(r);
  }
  return out;
}

// (triangles, mapping bound) after every stride-th step and the last: a pass's error threshold is
// picked from these (pipeline.cpp).
std::vector<std::pair<uint64_t, double>> curve_of(const ProgressiveMesh& pm, size_t steps) {
  std::vector<std::pair<uint64_t, double>> curve{{pm.triangles_after[0], 0.0}};
  const size_t stride = std::max<size_t>(1, steps / 2048);
  for (size_t k = stride; k < steps + stride; k += stride) {
    const size_t at = std::min(k, steps);
    curve.emplace_back(pm.triangles_after[at], bound_after(pm, at));
  }
  return curve;
}

// Renumbers a chunk so that local order is global order (the chunk file's rule).
Chunk in_global_order(Chunk c) {
  std::vector<uint32_t> order(c.positions.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return c.global_ids[a] < c.global_ids[b]; });
  std::vector<uint32_t> local(order.size());
  Chunk out;
  for (uint32_t i = 0; i < order.size(); ++i) {
    local[order[i]] = i;
    out.positions.push_back(c.positions[order[i]]);
    out.global_ids.push_back(c.global_ids[order[i]]);
  }
  for (const Tri& t : c.triangles) out.triangles.push_back({local[t[0]], local[t[1]], local[t[2]]});
  return out;
}

// The chunk's positions and triangles moved into a mesh; its global ids stay.
Mesh mesh_taking_geometry(Chunk& c) {
  Mesh m;
  m.positions = std::move(c.positions);
  m.triangles = std::move(c.triangles);
  return m;
}

// nlohmann writes infinity as null.
double bound_of(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

std::string slurp(const std::filesystem::path& file) { return load_source(file).bytes; }

const char* order_name(Order o) {
  return o == Order::Quadric ? "quadric" : o == Order::Estimate ? "estimate" : "bound";
}
Order order_of(const std::string& name, const std::filesystem::path& file) {
  for (Order o : {Order::Bound, Order::Estimate, Order::Quadric})
    if (name == order_name(o)) return o;
  throw InputError(file.string(), "order", "'" + name + "' is not bound, estimate or quadric");
}

// A probe's continuum as a .blpm of one part, named by the run's stop reason (which the cut
// reports when the threshold lies past the run's end).
void write_continuum(const std::filesystem::path& file, ProgressiveMesh pm, const std::string& stop) {
  PmFile f;
  f.parts.resize(1);
  f.parts[0].name = stop;
  f.parts[0].pm = std::move(pm);
  write_pm_file(file, f);
}

// What simplify_greedy would return for the task, cut from its probe's continuum: the level
// extract_level picks within max_error (stored at float64, not certified: the task certifies it
// below). In bound order the rerun is this prefix: its loop stops at the first collapse over the
// limit, and the bounds are a running maximum, so the steps within it are the probe's first ones.
SimplifyResult cut_continuum(const ChunkTask& task, std::string& stop) {
  PmFile f = read_pm_file(task.continuum);
  if (f.parts.size() != 1) throw InputError(task.continuum.string(), "", "not a probe's continuum (one part)");
  SimplifyResult r;
  r.pm = std::move(f.parts[0].pm);
  Level level = extract_level(r.pm, {.target_triangles = 0,
                                     .max_error = task.max_error,
                                     .precision = Precision::Float64,
                                     .bake = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1},
                                     .uv_lipschitz = 0,
                                     .certify = false,
                                     .certify_target = nullptr});
  stop = level.steps < r.pm.collapses.size() ? stop_reason_name(StopReason::ErrorLimit) : f.parts[0].name;
  take_level(r, std::move(level));
  return r;
}

}  // namespace

Chunk join_chunks(const std::vector<Chunk>& parts) {
  std::vector<uint32_t> ids;
  for (const Chunk& c : parts) ids.insert(ids.end(), c.global_ids.begin(), c.global_ids.end());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  Chunk out;
  out.global_ids = ids;
  out.positions.resize(ids.size());
  for (const Chunk& c : parts) {
    std::vector<uint32_t> local(c.global_ids.size());
    for (size_t i = 0; i < c.global_ids.size(); ++i) {
      local[i] = static_cast<uint32_t>(std::lower_bound(ids.begin(), ids.end(), c.global_ids[i]) - ids.begin());
      out.positions[local[i]] = c.positions[i];  // a shared (locked) vertex has one position everywhere
    }
    for (const Tri& t : c.triangles) out.triangles.push_back({local[t[0]], local[t[1]], local[t[2]]});
  }
  return out;
}

ChunkTaskRecord run_chunk_task(const ChunkTask& task) {
  std::vector<Chunk> parts;
  for (const auto& file : task.inputs) parts.push_back(read_chunk_file(file));
  Chunk joined = join_chunks(parts);
  parts = {};
  GreedyOptions greedy{.user = {.target_triangles = task.target_triangles,
                                .max_error = task.max_error,
                                .precision = Precision::Float64,  // chunk files keep float64
                                .certify = task.certify && task.search && !task.probe,
                                .order = task.order,
                                .keep_components = task.keep_components},
                       .research = {}};
  greedy.locked.assign(joined.positions.size(), 0);
  ChunkTaskRecord rec{.input_triangles = joined.triangles.size(), .input_vertices = joined.positions.size()};
  for (uint32_t g : task.locked) {
    const auto it = std::lower_bound(joined.global_ids.begin(), joined.global_ids.end(), g);
    if (it != joined.global_ids.end() && *it == g)
      greedy.locked[it - joined.global_ids.begin()] = 1, ++rec.locked_vertices;
  }
  const bool cut = !task.probe && !task.continuum.empty();
  if (cut) joined.positions = {}, joined.triangles = {};  // the continuum holds its own base
  // The joined positions and triangles move into the mesh simplified (only the ids are used
  // after): one copy less of the input in memory (docs/chunks.md, memory model).
  SimplifyResult r = cut ? cut_continuum(task, rec.stop) : simplify_greedy(mesh_taking_geometry(joined), greedy);
  if (!cut) rec.stop = stop_reason_name(r.stop);
  if (task.probe) {
    rec.curve = curve_of(r.pm, r.steps);
    rec.triangles = r.triangles, rec.collapses = r.steps, rec.bound = rec.mapping_bound = r.mapping_bound;
    rec.source = "probe";
    if (!task.continuum.empty()) write_continuum(task.continuum, std::move(r.pm), rec.stop);
    write_file_atomically(task.record, record_json(rec));
    return rec;
  }
  if (task.certify && !greedy.user.certify && r.steps > 0) {  // the level reached, certified as it is
    r.certified_bound = certified_upper(r.mesh, CertifyTarget(r.pm.base), stored_triangle_bounds(r.pm, r.steps, 0));
    r.bound = std::min(r.bound, r.certified_bound);
  }
  Chunk out = extract_chunk(r.pm, r.steps, joined.global_ids);
  // The level simplify_greedy bounded (and certified) is this very geometry: checked, not assumed.
  if (out.positions != r.mesh.positions || out.triangles != r.mesh.triangles)
    throw std::logic_error("chunk task: the extracted chunk differs from the bounded level");
  out = in_global_order(std::move(out));
  rec.triangles = out.triangles.size();
  rec.vertices = out.positions.size();
  rec.collapses = r.steps;
  rec.bound = r.bound;
  rec.mapping_bound = r.mapping_bound;
  rec.certified_bound = r.certified_bound;
  rec.source = r.steps == 0 ? "none" : r.certified_bound <= r.mapping_bound ? "certified" : "mapping";
  write_file_atomically(task.output, encode_chunk(out));
  write_file_atomically(task.record, record_json(rec));
  return rec;
}

std::string record_json(const ChunkTaskRecord& r) {
  const nlohmann::ordered_json j{
      {"input_triangles", r.input_triangles},
      {"input_vertices", r.input_vertices},
      {"locked_vertices", r.locked_vertices},
      {"triangles", r.triangles},
      {"vertices", r.vertices},
      {"collapses", r.collapses},
      {"bound", r.bound},
      {"mapping_bound", r.mapping_bound},
      {"certified_bound", r.certified_bound},
      {"source", r.source},
      {"stop", r.stop},
  };
  if (r.curve.empty()) return j.dump(1) + "\n";
  nlohmann::ordered_json with_curve = j;
  with_curve["curve"] = r.curve;
  return with_curve.dump(1) + "\n";
}

ChunkTaskRecord read_record_file(const std::filesystem::path& file) {
  try {
    const nlohmann::json j = nlohmann::json::parse(slurp(file));
    return {.input_triangles = j.at("input_triangles").get<uint64_t>(),
            .input_vertices = j.at("input_vertices").get<uint64_t>(),
            .locked_vertices = j.at("locked_vertices").get<uint64_t>(),
            .triangles = j.at("triangles").get<uint64_t>(),
            .vertices = j.at("vertices").get<uint64_t>(),
            .collapses = j.at("collapses").get<uint64_t>(),
            .bound = bound_of(j.at("bound")),
            .mapping_bound = bound_of(j.at("mapping_bound")),
            .certified_bound = bound_of(j.at("certified_bound")),
            .source = j.at("source").get<std::string>(),
            .stop = j.at("stop").get<std::string>(),
            .curve = j.contains("curve") ? j.at("curve").get<std::vector<std::pair<uint64_t, double>>>()
                                         : std::vector<std::pair<uint64_t, double>>{}};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", std::string("not a chunk task record: ") + e.what());
  }
}

std::string task_json(const ChunkTask& t) {
  nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
  for (const auto& p : t.inputs) inputs.push_back(p.string());
  const nlohmann::ordered_json j{
      {"inputs", inputs},
      {"locked", t.locked},
      {"output", t.output.string()},
      {"record", t.record.string()},
      {"target_triangles", t.target_triangles},
      {"max_error", t.max_error},
      {"certify", t.certify},
      {"search", t.search},
      {"keep_components", t.keep_components},
      {"order", order_name(t.order)},
      {"probe", t.probe},
      {"continuum", t.continuum.string()},
  };
  return j.dump(1) + "\n";
}

ChunkTask read_task_file(const std::filesystem::path& file) {
  try {
    const nlohmann::json j = nlohmann::json::parse(slurp(file));
    ChunkTask t;
    for (const auto& p : j.at("inputs")) t.inputs.emplace_back(p.get<std::string>());
    t.locked = j.at("locked").get<std::vector<uint32_t>>();
    if (!std::is_sorted(t.locked.begin(), t.locked.end()))
      throw InputError(file.string(), "locked", "the locked ids are not ascending");
    t.output = j.at("output").get<std::string>();
    t.record = j.at("record").get<std::string>();
    t.target_triangles = j.at("target_triangles").get<uint32_t>();
    t.max_error = bound_of(j.at("max_error"));
    t.certify = j.at("certify").get<bool>();
    t.search = j.at("search").get<bool>();
    t.keep_components = j.at("keep_components").get<bool>();
    t.order = order_of(j.at("order").get<std::string>(), file);
    t.probe = j.at("probe").get<bool>();
    t.continuum = j.at("continuum").get<std::string>();
    return t;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), "", std::string("not a chunk task: ") + e.what());
  }
}

}  // namespace boundlod::detail
