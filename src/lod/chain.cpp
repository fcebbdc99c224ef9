// LOD chains sampled from a progressive mesh (§7.2): halving triangle counts, K levels, or chosen
// bounds; each level's bound covers the float32 rounding of the file it will be written to.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

#include "boundlod/certify.h"
#include "boundlod/error.h"
#include "boundlod/io.h"
#include "boundlod/lod.h"
#include "boundlod/simplify.h"
#include "boundlod/stats.h"
#include "geom/round_up.h"
#include "mesh/float32.h"
#include "simplify/part_removals.h"
#include "simplify/precision.h"
#include "simplify/shared_target.h"

namespace boundlod {
namespace {

void check_options(const LodOptions& o) {
  const ViewParams& v = o.view;
  if (!(v.pixels > 0) || !std::isfinite(v.pixels)) throw UsageError("the pixel tolerance must be > 0");
  if (!(v.fov_degrees > 0 && v.fov_degrees < 180)) throw UsageError("the field of view must be in (0, 180) degrees");
  if (!(v.height_pixels > 0) || !std::isfinite(v.height_pixels)) throw UsageError("the viewport height must be > 0");
  if (o.levels && !o.errors.empty()) throw UsageError("choose either a number of levels or a list of errors");
  for (double e : o.errors)
    if (!(e >= 0) || !std::isfinite(e)) throw UsageError("LOD errors must be finite and ≥ 0");
  if (!(o.max_bound_relative > 0) || !(o.max_bound > 0))
    throw UsageError("the largest bound of a level must be > 0 (infinity: no limit)");
}

LodLevel make_level(const ProgressiveMesh& pm, size_t steps, const CertifyTarget* target) {
  // Float32, as every writer stores it. Certified bounds are not monotone along the chain; the
  // chain raises each to the finer levels' below, which the switching distances need.
  Level stored = level_at(pm, steps, {.certify = target != nullptr, .certify_target = target});
  LodLevel level;
  level.steps = stored.steps;
  level.triangles = stored.triangles;
  level.bound = stored.bound;
  level.mapping_bound = with_rounding(stored.mapping_bound, stored.rounding);
  level.certified_bound = stored.certified_bound;
  level.mesh = std::move(stored.mesh);
  return level;
}

// Step counts of the halving chain: targets ⌈n/2⌉, ⌈n/4⌉ … (each the ceiling of half the
// previous target), until `levels` levels or, when levels = 0, past `min_triangles`.
std::vector<size_t> halving_steps(const ProgressiveMesh& pm, uint32_t n, const LodOptions& o) {
  std::vector<size_t> steps;
  uint32_t target = n, previous = n;
  while (true) {
    const size_t count = steps.size() + 1;  // levels so far, level 0 included
    if (o.levels ? count >= o.levels : previous <= o.min_triangles) break;
    if (target <= 1) break;
    target = (target + 1) / 2;
    const size_t k = steps_for_triangles(pm, target);
    const uint32_t reached = pm.triangles_after[k];
    if (reached >= previous) break;  // the progressive mesh cannot go further
    steps.push_back(k);
    previous = reached;
  }
  return steps;
}

// For each e (ascending): the coarsest level either proof keeps within e as stored (extract_level
// with a max_error; the mapping's alone without certification).
std::vector<size_t> error_steps(const ProgressiveMesh& pm, std::vector<double> errors, const CertifyTarget* target) {
  std::sort(errors.begin(), errors.end());
  std::vector<size_t> steps;
  const double rounding = continuum_rounding(pm);
  for (double e : errors) {
    const size_t k = target ? extract_level(pm, {.max_error = e, .certify = true, .certify_target = target}).steps
                            : steps_within_written(pm, e, rounding);
    if (k == 0) continue;
    if (!steps.empty() && pm.triangles_after[k] >= pm.triangles_after[steps.back()]) continue;
    steps.push_back(k);
  }
  return steps;
}

// ~64 points per decade of the triangle count, both ends included.
std::vector<std::pair<uint32_t, double>> sample_continuum(const ProgressiveMesh& pm) {
  std::vector<std::pair<uint32_t, double>> out;
  const size_t total = pm.collapses.size();
  double last_log = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k <= total; ++k) {
    const uint32_t t = pm.triangles_after[k];
    const double lg = std::log10(std::max<uint32_t>(t, 1));
    if (k == total || last_log - lg >= 1.0 / 64) {
      out.emplace_back(t, bound_after(pm, k));
      last_log = lg;
    }
  }
  return out;
}

}  // namespace

BoundingSphere bounding_sphere(const Mesh& mesh) {
  BoundingSphere s;
  if (mesh.positions.empty()) return s;
  std::vector<char> used(mesh.positions.size(), 0);
  for (const Tri& t : mesh.triangles)
    for (uint32_t v : t) used[v] = 1;
  Vec3 lo{}, hi{};
  bool any = false;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    if (!used[i]) continue;
    const Vec3& p = mesh.positions[i];
    if (!any) lo = hi = p, any = true;
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  s.center = 0.5 * (lo + hi);
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    if (used[i]) s.radius = std::max(s.radius, length(mesh.positions[i] - s.center));
  return s;
}

double switch_distance(double bound, double radius, const ViewParams& view) {
  if (bound <= 0) return 0;
  const double half = std::tan(view.fov_degrees * std::numbers::pi / 360);
  return bound * view.height_pixels / (2 * view.pixels * half) + radius;
}

double projected_pixels(double bound, double distance, double radius, const ViewParams& view) {
  const double half = std::tan(view.fov_degrees * std::numbers::pi / 360);
  const double depth = distance - radius;
  if (depth <= 0) return std::numeric_limits<double>::infinity();
  return bound * view.height_pixels / (2 * depth * half);
}

double screen_coverage(double distance, double radius, const ViewParams& view) {
  const double half = std::tan(view.fov_degrees * std::numbers::pi / 360);
  if (distance <= 0) return std::numeric_limits<double>::infinity();
  return radius / (distance * half);
}

uint64_t total_triangles(const LodChain& chain) {
  uint64_t sum = 0;
  for (const LodLevel& l : chain.levels) sum += l.triangles;
  return sum;
}

namespace {

void check_pm(const ProgressiveMesh& pm) {
  if (pm.triangles_after.size() != pm.collapses.size() + 1)
    throw UsageError("progressive mesh: triangles_after must have one entry per collapse plus one");
}

// The largest bound a halving or K-level chain of `input` may carry (no limit with `errors`).
double largest_bound(const LodOptions& o, double diagonal) {
  return o.errors.empty() ? std::min(o.max_bound, o.max_bound_relative * diagonal)
                          : std::numeric_limits<double>::infinity();
}

// The chain of levels after `steps[i]` collapses, level i + 1 serving from scene level
// scene_levels[i]; it stops at a level that is not smaller or whose bound is over the limit.
LodChain chain_at(const Mesh& input, const ProgressiveMesh& pm, const std::vector<size_t>& steps,
                  const std::vector<uint32_t>& scene_levels, const LodOptions& options,
                  const CertifyTarget* target = nullptr) {
  std::optional<CertifyTarget> own;  // one tree of the input for every level's certification
  if (options.certify && !target) target = &own.emplace(pm.base);
  LodChain chain;
  chain.view = options.view;
  chain.sphere = bounding_sphere(input);
  chain.bbox_diagonal = bbox_diagonal(input);
  chain.input_triangles = static_cast<uint32_t>(input.triangles.size());

  LodLevel first;
  first.mesh = input;
  first.triangles = chain.input_triangles;
  first.bound = first.mapping_bound = detail::positions_rounding(input.positions);
  chain.levels.push_back(std::move(first));

  const double largest = largest_bound(options, chain.bbox_diagonal);
  for (size_t i = 0; i < steps.size(); ++i) {
    LodLevel level = make_level(pm, steps[i], options.certify ? target : nullptr);
    if (level.triangles >= chain.levels.back().triangles) break;
    if (std::max(level.bound, chain.levels.back().bound) > largest) break;  // the bound it will carry
    level.scene_level = scene_levels[i];
    chain.levels.push_back(std::move(level));
  }
  for (size_t i = 0; i < chain.levels.size(); ++i) {
    LodLevel& l = chain.levels[i];
    l.index = static_cast<uint32_t>(i);
    // Rounding differs per level, so a coarser level could end a hair below a finer one; a larger
    // upper bound is still a bound, and monotone bounds give monotone switching distances.
    if (i > 0) l.bound = std::max(l.bound, chain.levels[i - 1].bound);
    l.bound_relative = chain.bbox_diagonal > 0 ? l.bound / chain.bbox_diagonal : 0;
    if (i == 0) continue;  // the input is used from distance 0, at any coverage
    l.switch_distance = switch_distance(l.bound, chain.sphere.radius, chain.view);
    l.screen_coverage = screen_coverage(l.switch_distance, chain.sphere.radius, chain.view);
  }
  chain.continuum = sample_continuum(pm);
  return chain;
}

// One scene level of a shared chain: per part its steps (0 for a part gone), and how many parts of
// the removal order are gone (a prefix: a part that vanishes stays gone at every coarser level).
struct SceneStep {
  std::vector<size_t> steps;
  size_t removed = 0;
};

// Per scene level (after level 0): scene targets ⌈N/2⌉, ⌈N/4⌉ … of the scene's N triangles, each
// met in one bound order (shared_target.h), whole parts of `order` vanishing where that is cheaper,
// with every part capped at the steps within its own largest bound; as halving_steps, until
// `levels` or past min_triangles. A target below what the scene can reach at all (every part at
// its cap, every part of `order` gone) asks for that floor instead, so the last level gets there
// the cheapest way: collapses alone cannot, and removals are chosen only for a reachable target.
std::vector<SceneStep> scene_halving_steps(const std::vector<LodPartInput>& parts, const LodOptions& o,
                                           const detail::PartRemovalOrder& order) {
  std::vector<const ProgressiveMesh*> pms;
  std::vector<size_t> caps;
  uint64_t n = 0;
  for (const LodPartInput& p : parts) {
    pms.push_back(p.pm);
    caps.push_back(detail::steps_within(*p.pm, largest_bound(o, bbox_diagonal(*p.input))));
    n += p.input->triangles.size();
  }
  std::vector<uint8_t> removable(parts.size(), 0);
  for (uint32_t p : order.parts) removable[p] = 1;
  uint64_t floor = 0;
  for (size_t p = 0; p < parts.size(); ++p)
    if (!removable[p]) floor += pms[p]->triangles_after[caps[p]];
  std::vector<SceneStep> levels;
  uint64_t target = n, previous = n;
  while (true) {
    const size_t count = levels.size() + 1;  // levels so far, level 0 included
    if (o.levels ? count >= o.levels : previous <= o.min_triangles) break;
    if (target <= 1) break;
    target = (target + 1) / 2;
    const size_t before = levels.empty() ? 0 : levels.back().removed;
    detail::SharedSteps chosen = detail::shared_target_with_removals(pms, caps, std::max(target, floor), order, before);
    std::vector<uint8_t> gone(parts.size(), 0);
    for (size_t j = 0; j < chosen.parts_removed; ++j) gone[order.parts[j]] = 1;
    uint64_t reached = 0;
    for (size_t p = 0; p < parts.size(); ++p)
      if (!gone[p]) reached += pms[p]->triangles_after[chosen.steps[p]];
    if (reached >= previous) break;  // the continua cannot go further
    levels.push_back({.steps = std::move(chosen.steps), .removed = chosen.parts_removed});
    previous = reached;
  }
  return levels;
}

// The largest bound any part's chain may carry: the limit for a vanished part's level, whose bound
// is set by the other parts (its own diagonal says nothing about it).
double scene_largest_bound(const std::vector<LodPartInput>& parts, const LodOptions& o) {
  double largest = 0;
  for (const LodPartInput& p : parts) largest = std::max(largest, largest_bound(o, bbox_diagonal(*p.input)));
  return largest;
}

// The order in which whole parts may vanish (part_removals.h); empty when none may.
detail::PartRemovalOrder removal_order(const std::vector<LodPartInput>& parts, const LodOptions& o) {
  if (o.keep_components) return {};
  std::vector<const Mesh*> meshes;
  for (const LodPartInput& p : parts) {
    if (!detail::is_identity(p.transform)) return {};
    meshes.push_back(p.input);
  }
  return detail::part_removal_order(meshes, scene_largest_bound(parts, o));
}

// Part p's chain over the first `count` scene levels: its levels at those where it gets smaller.
LodChain part_chain(const LodPartInput& part, size_t p, const std::vector<SceneStep>& levels, size_t count,
                    const LodOptions& options) {
  std::vector<size_t> steps;
  std::vector<uint32_t> scene_levels;
  uint32_t last = static_cast<uint32_t>(part.input->triangles.size());
  for (size_t j = 0; j < count; ++j) {
    const uint32_t t = part.pm->triangles_after[levels[j].steps[p]];
    if (t >= last) continue;
    steps.push_back(levels[j].steps[p]), scene_levels.push_back(static_cast<uint32_t>(j + 1)), last = t;
  }
  return chain_at(*part.input, *part.pm, steps, scene_levels, options);
}

// The part's last level: gone from scene level `scene_level` on, within `bound` of the scene's input
// (raised to the finer levels'). No max_bound: the level costs nothing to keep in the file, and its
// bound (the others' coarsest plus D) is over that limit whenever the others reach it.
void add_vanished_level(LodChain& chain, double bound, double distance, uint32_t scene_level) {
  LodLevel level;
  level.vanish_distance = distance;
  level.bound = std::max(bound, chain.levels.back().bound);
  level.index = static_cast<uint32_t>(chain.levels.size());
  level.scene_level = scene_level;
  level.vanished = true;
  level.mapping_bound = level.bound;
  level.bound_relative = chain.bbox_diagonal > 0 ? level.bound / chain.bbox_diagonal : 0;
  level.switch_distance = switch_distance(level.bound, chain.sphere.radius, chain.view);
  level.screen_coverage = screen_coverage(level.switch_distance, chain.sphere.radius, chain.view);
  chain.levels.push_back(std::move(level));
}

}  // namespace

LodChain build_lod_chain(const Mesh& input, const ProgressiveMesh& pm, const LodOptions& options) {
  check_options(options);
  check_pm(pm);
  std::optional<CertifyTarget> target;
  if (options.certify) target.emplace(pm.base);
  const CertifyTarget* shared = target ? &*target : nullptr;
  const std::vector<size_t> steps = options.errors.empty()
                                        ? halving_steps(pm, static_cast<uint32_t>(input.triangles.size()), options)
                                        : error_steps(pm, options.errors, shared);
  std::vector<uint32_t> scene_levels(steps.size());
  std::iota(scene_levels.begin(), scene_levels.end(), 1u);
  return chain_at(input, pm, steps, scene_levels, options, shared);
}

std::vector<LodChain> build_scene_lod_chains(const std::vector<LodPartInput>& parts, const LodOptions& options) {
  check_options(options);
  for (const LodPartInput& p : parts) {
    if (!p.input || !p.pm) throw UsageError("build_scene_lod_chains: a part without its input or progressive mesh");
    check_pm(*p.pm);
  }
  std::vector<LodChain> chains;
  if (!options.errors.empty()) {
    for (const LodPartInput& p : parts) chains.push_back(build_lod_chain(*p.input, *p.pm, options));
    return chains;
  }
  const detail::PartRemovalOrder order = removal_order(parts, options);
  const std::vector<SceneStep> levels = scene_halving_steps(parts, options, order);
  const size_t removed = levels.empty() ? 0 : levels.back().removed;
  std::vector<uint32_t> vanishes_at(parts.size(), 0);  // the scene level a part vanishes at (0: never)
  for (size_t j = 0, i = 0; j < levels.size(); ++j)
    for (; i < levels[j].removed; ++i) vanishes_at[order.parts[i]] = static_cast<uint32_t>(j + 1);
  chains.resize(parts.size());
  // The parts that stay first: a vanished part's bound is D + the largest bound they reach.
  double staying = 0;
  for (size_t p = 0; p < parts.size(); ++p) {
    if (vanishes_at[p]) continue;
    chains[p] = part_chain(parts[p], p, levels, levels.size(), options);
    staying = std::max(staying, chains[p].levels.back().bound);
  }
  if (removed == 0) return chains;
  const double bound = geom::add_up(staying, order.distance[removed - 1]);
  for (size_t p = 0; p < parts.size(); ++p) {
    if (!vanishes_at[p]) continue;
    chains[p] = part_chain(parts[p], p, levels, vanishes_at[p] - 1, options);
    add_vanished_level(chains[p], bound, order.distance[levels[vanishes_at[p] - 1].removed - 1], vanishes_at[p]);
  }
  return chains;
}

size_t level_serving(const LodChain& chain, size_t k) {
  size_t i = 0;
  while (i + 1 < chain.levels.size() && chain.levels[i + 1].scene_level <= k) ++i;
  return i;
}

std::vector<SceneLevelSummary> scene_levels(const std::vector<const LodChain*>& chains) {
  size_t count = 0;
  for (const LodChain* c : chains)
    if (!c->levels.empty()) count = std::max<size_t>(count, c->levels.back().scene_level + 1);
  std::vector<SceneLevelSummary> out;
  for (size_t k = 0; k < count; ++k) {
    SceneLevelSummary s{.level = static_cast<uint32_t>(k), .parts_kept = 0, .triangles = 0, .bound = 0};
    double distance = -1;  // the vanished parts' D (none: −1)
    for (const LodChain* c : chains) {
      if (c->levels.empty()) continue;
      const LodLevel& l = c->levels[level_serving(*c, k)];
      if (l.vanished) {
        distance = std::max(distance, l.vanish_distance);
        continue;
      }
      s.bound = std::max(s.bound, l.bound);
      s.triangles += l.triangles;
      if (l.triangles > 0) ++s.parts_kept;
    }
    // Every kept part is within b of its input both ways, and a vanished part's input within D of
    // the kept parts' input (docs/design.md, "Whole parts in chains").
    if (distance >= 0) s.bound = geom::add_up(s.bound, distance);
    if (!out.empty()) s.bound = std::max(s.bound, out.back().bound);
    out.push_back(s);
  }
  return out;
}

}  // namespace boundlod
