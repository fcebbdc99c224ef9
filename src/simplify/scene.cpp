// Scenes: parts are independent surfaces, simplified in parallel (§8).
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <unordered_map>

#include "boundlod/research.h"
#include "boundlod/simplify.h"
#include "geom/round_up.h"
#include "mesh/split.h"
#include "mesh/union_find.h"
#include "mesh/weld.h"
#include "simplify/part_removals.h"
#include "simplify/shared_target.h"

namespace boundlod {

namespace {

// The scene's LOD and its totals from its parts' results.
void summarise(const Scene& scene, SceneSimplifyResult& out) {
  out.scene.materials = scene.materials;
  std::vector<uint8_t> gone(scene.parts.size(), 0);
  for (uint32_t k : out.parts_removed) gone[k] = 1;
  for (size_t k = 0; k < scene.parts.size(); ++k) {
    const SimplifyResult& r = out.parts[k];
    if (!gone[k]) {  // a part that vanished has nothing to write
      Part part = scene.parts[k];
      part.mesh = r.mesh;
      out.scene.parts.push_back(std::move(part));
    }
    out.bound = std::max(out.bound, r.bound);
    out.mapping_bound = std::max(out.mapping_bound, r.mapping_bound);
    out.certified_bound = std::max(out.certified_bound, r.certified_bound);
    out.triangles += r.triangles;
    out.texture_bound = std::max(out.texture_bound, r.texture_bound);
    out.textured = out.textured || r.uv_lipschitz > 0;
    out.evaluations += r.evaluations;
    out.steps += r.steps;
    out.components_removed += r.components_removed;
    if (r.stop != StopReason::TargetTriangles) out.stop = r.stop;
  }
}

}  // namespace

SceneSimplifyResult simplify_scene(const Scene& scene, const SimplifyOptions& options, int threads) {
  return simplify_scene_with(scene, options, {}, threads);
}

namespace {

// What simplify() reports, for part r taken at `steps` of its continuum.
void take_level(SimplifyResult& r, size_t steps, const SimplifyOptions& options, bool reached) {
  Level level = level_at(r.pm, steps,
                         {.target_triangles = 0,
                          .max_error = options.max_error,
                          .precision = options.precision,
                          .uv_lipschitz = r.uv_lipschitz});
  r.steps = level.steps;
  r.triangles = level.triangles;
  r.mapping_bound = level.mapping_bound;
  r.bound = level.bound;
  r.texture_bound = level.texture_bound;
  r.components_removed = components_removed(r.pm, level.steps);
  r.mesh = std::move(level.mesh);
  if (reached) r.stop = StopReason::TargetTriangles;
}

// A part that vanishes onto the rest of the scene: no triangles; its bound is the scene's
// (set by take_shared_levels once the remaining parts' levels are known).
void vanish(SimplifyResult& r) {
  r.mesh = Mesh{};
  r.steps = 0;
  r.triangles = 0;
  r.texture_bound = 0;
  r.certified_bound = std::numeric_limits<double>::infinity();
  r.components_removed = 0;
  r.stop = StopReason::TargetTriangles;
}

// The scene's triangle target in one bound order (shared_target.h): every part's continuum is
// whole, the scene takes the steps within the smallest bound that reaches the target, and whole
// parts may vanish onto the others when that is cheaper (part_removals.h; not with
// keep_components; with an error limit alone, vanish_within_error below).
void take_shared_levels(const Scene& scene, const SimplifyOptions& options, SceneSimplifyResult& out) {
  std::vector<const ProgressiveMesh*> pms;
  std::vector<size_t> caps;  // the error limit, as stored
  for (const SimplifyResult& r : out.parts) {
    pms.push_back(&r.pm);
    caps.push_back(std::isfinite(options.max_error) ? steps_within_written(r.pm, options.max_error)
                                                    : r.pm.collapses.size());
  }
  detail::PartRemovalOrder order;
  if (!options.keep_components && !std::isfinite(options.max_error))
    order = detail::part_removal_order(scene, std::numeric_limits<double>::infinity());
  const detail::SharedSteps chosen = detail::shared_target_with_removals(pms, caps, options.target_triangles, order);
  std::vector<uint8_t> gone(out.parts.size(), 0);
  for (size_t j = 0; j < chosen.parts_removed; ++j) gone[order.parts[j]] = 1;
  uint64_t total = 0;
  for (size_t k = 0; k < out.parts.size(); ++k)
    if (!gone[k]) total += out.parts[k].pm.triangles_after[chosen.steps[k]];
  const bool reached = total <= options.target_triangles;
  tbb::parallel_for(size_t{0}, out.parts.size(), size_t{1}, [&](size_t k) {
    if (gone[k])
      vanish(out.parts[k]);
    else
      take_level(out.parts[k], chosen.steps[k], options, reached);
  });
  if (chosen.parts_removed == 0) return;
  // b + D(P), rounded up: b the largest bound of the parts that stay, as stored (part_removals.h).
  double b = 0;
  for (size_t k = 0; k < out.parts.size(); ++k)
    if (!gone[k]) b = std::max(b, out.parts[k].bound);
  const double d = order.distance[chosen.parts_removed - 1];
  const double bound = geom::add_up(b, d);
  for (size_t j = 0; j < chosen.parts_removed; ++j) {
    SimplifyResult& r = out.parts[order.parts[j]];
    r.bound = r.mapping_bound = bound;
    out.parts_removed.push_back(order.parts[j]);
  }
  out.parts_removed_distance = d;
}

// Under an error limit E (no triangle target), every part at its own level within E: whole parts
// may then vanish onto the others too — the longest prefix of the removal order whose bound b + D
// (b the largest bound of the parts that stay, as stored) is still ≤ E. Removing more parts only
// lowers b, so each prefix is checked with its own b.
void vanish_within_error(const Scene& scene, const SimplifyOptions& options, SceneSimplifyResult& out) {
  const detail::PartRemovalOrder order = detail::part_removal_order(scene, options.max_error);
  // left[j]: the largest bound of the parts that stay when the first j of the order are gone
  // (−1: none with triangles stays): those never in the order, and the order's suffix from j.
  const size_t n = order.parts.size();
  std::vector<uint8_t> in_order(out.parts.size(), 0);
  for (size_t k : order.parts) in_order[k] = 1;
  std::vector<double> left(n + 1, -1);
  for (size_t k = 0; k < out.parts.size(); ++k)
    if (!in_order[k] && !scene.parts[k].mesh.triangles.empty()) left[n] = std::max(left[n], out.parts[k].bound);
  for (size_t j = n; j-- > 0;) {
    const size_t k = order.parts[j];
    left[j] = scene.parts[k].mesh.triangles.empty() ? left[j + 1] : std::max(left[j + 1], out.parts[k].bound);
  }
  size_t take = 0;
  double take_bound = 0;
  for (size_t j = 0; j < n; ++j) {
    if (left[j + 1] < 0) continue;
    const double bound = geom::add_up(left[j + 1], order.distance[j]);
    if (bound <= options.max_error) take = j + 1, take_bound = bound;
  }
  for (size_t j = 0; j < take; ++j) {
    SimplifyResult& r = out.parts[order.parts[j]];
    vanish(r);
    r.bound = r.mapping_bound = take_bound;
    r.stop = StopReason::ErrorLimit;
    out.parts_removed.push_back(order.parts[j]);
  }
  if (take > 0) out.parts_removed_distance = order.distance[take - 1];
}

}  // namespace

SceneSimplifyResult simplify_scene_with(const Scene& scene, const SimplifyOptions& options,
                                        const ResearchOptions& research, int threads) {
  SceneSimplifyResult out;
  out.parts.resize(scene.parts.size());
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  // Largest parts first so that a big part does not start last and run alone.
  std::vector<size_t> order(scene.parts.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&scene](size_t x, size_t y) {
    return scene.parts[x].mesh.triangles.size() > scene.parts[y].mesh.triangles.size();
  });
  // A triangle target is shared in one bound order (a part's removals and collapses beside the
  // others'): every part's continuum is made whole, then the scene takes the steps within the
  // smallest bound that reaches the target. A proportional share would give a part of many
  // cheap steps as few triangles as a part whose every step is dear.
  const bool shared = options.target_triangles > 0 && scene.parts.size() > 1;
  SimplifyOptions part_options = options;
  if (shared) part_options.target_triangles = 0;
  tbb::parallel_for(size_t{0}, order.size(), size_t{1}, [&](size_t i) {
    out.parts[order[i]] = simplify_with(scene.parts[order[i]].mesh, part_options, research);
  });
  if (shared) take_shared_levels(scene, options, out);
  if (!shared && std::isfinite(options.max_error) && !options.keep_components && scene.parts.size() > 1)
    vanish_within_error(scene, options, out);
  summarise(scene, out);
  return out;
}

namespace {

struct PositionHash {
  size_t operator()(const Vec3& p) const {
    auto bits = [](double v) {
      if (v == 0) v = 0;  // −0 and +0 weld
      uint64_t u;
      std::memcpy(&u, &v, sizeof u);
      return u;
    };
    return bits(p.x) * 0x9e3779b97f4a7c15ull ^ bits(p.y) * 0xc2b2ae3d27d4eb4full ^ bits(p.z);
  }
};

void append_mesh(Mesh& dst, const Mesh& src) {
  const auto offset = static_cast<uint32_t>(dst.positions.size());
  dst.positions.insert(dst.positions.end(), src.positions.begin(), src.positions.end());
  for (Tri t : src.triangles) dst.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

}  // namespace

Scene weld_touching_parts(const Scene& scene) {
  const auto n = static_cast<uint32_t>(scene.parts.size());
  detail::DisjointSets groups(n);
  std::unordered_map<Vec3, uint32_t, PositionHash> owner;
  for (uint32_t k = 0; k < n; ++k)
    for (const Vec3& p : scene.parts[k].mesh.positions) {
      auto [it, fresh] = owner.emplace(p, k);
      if (!fresh) groups.unite(k, it->second);
    }
  Scene out;
  out.materials = scene.materials;
  std::unordered_map<uint32_t, size_t> group_part;
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t root = groups.find(k);
    auto [it, fresh] = group_part.emplace(root, out.parts.size());
    if (fresh) {
      out.parts.push_back(scene.parts[k]);
    } else {
      // Attributes do not survive a merge of differently attributed parts: keep positions only.
      Part& dst = out.parts[it->second];
      dst.mesh.uvs.clear(), dst.mesh.uv_triangles.clear();
      dst.mesh.normals.clear(), dst.mesh.normal_triangles.clear();
      dst.mesh.colors.clear(), dst.mesh.color_triangles.clear();
      append_mesh(dst.mesh, scene.parts[k].mesh);
    }
  }
  for (Part& p : out.parts) detail::weld_exact(p.mesh);  // the shared positions become shared vertices
  return out;
}

}  // namespace boundlod
