// simplify(), the one call: the greedy loop, then the LOD it reached with its bound for the
// precision the LOD will be stored at (a file's float32).
#include <algorithm>
#include <cmath>
#include <optional>

#include "boundlod/certify.h"
#include "boundlod/io.h"
#include "boundlod/research.h"
#include "boundlod/simplify.h"
#include "mesh/float32.h"
#include "simplify/greedy.h"
#include "simplify/precision.h"

namespace boundlod::detail {

Mesh stored_mesh(const Mesh& level, Precision precision) {
  Mesh stored;
  stored.triangles = level.triangles;
  if (precision == Precision::Float64) {
    stored.positions = level.positions;
    return stored;
  }
  stored.positions.reserve(level.positions.size());
  for (const Vec3& p : level.positions) stored.positions.push_back(float32_of(p));  // not in place: mesh/float32.h
  return stored;
}

std::vector<double> stored_triangle_bounds(const ProgressiveMesh& pm, size_t steps, double rounding) {
  std::vector<double> seeds = triangle_bounds(pm, steps);
  if (rounding > 0)
    for (double& s : seeds) s = with_rounding(s, rounding);
  return seeds;
}

namespace {

// The work limit of one certification in the one call: splits in proportion to the two meshes
// (one split costs about a nearest-point query of the simplifier's evaluation). A run that reaches
// it still gives a proven, only wider, upper bound; a search probe that reaches it fails. Measured
// on the bunny: levels at 10 % and coarser stay well within it; at 50 % the limit is what keeps
// `simplify` within a small factor of its time without certification (docs/certify.md).
uint64_t split_budget(const Mesh& stored, const Mesh& input) {
  return stored.triangles.size() + input.triangles.size() + 10'000;
}

}  // namespace

double certified_upper(const Mesh& stored, const CertifyTarget& input, std::span<const double> seeds) {
  return certify_hausdorff(stored, input,
                           {.tolerance = 0,
                            .relative_tolerance = 0.01,
                            .max_splits = split_budget(stored, input.mesh()),
                            .a_bounds = seeds})
      .upper;
}

namespace {

// One probe: the level after `steps` as stored, certified to 1 % while that can still decide
// whether it is within e (give_up_above), seeded with its triangles' box bounds.
struct Probe {
  CertifiedDistance distance;
  size_t triangles = 0;  // of the level
};

Probe probe_level(const ProgressiveMesh& pm, const CertifyTarget& input, size_t steps, double e, Precision precision) {
  const Mesh level = extract_steps(pm, steps);
  const double rounding = precision == Precision::Float32 ? positions_rounding(level.positions) : 0;
  const std::vector<double> seeds = stored_triangle_bounds(pm, steps, rounding);
  const Mesh stored = stored_mesh(level, precision);
  return {.distance = certify_hausdorff(stored, input,
                                        {.tolerance = 0,
                                         .relative_tolerance = 0.01,
                                         .max_splits = split_budget(stored, pm.base),
                                         .a_bounds = seeds,
                                         .give_up_above = e}),
          .triangles = stored.triangles.size()};
}

}  // namespace

// The certified distance is not monotone along the continuum (a coarser level can be nearer the
// input than a finer one), so no search short of certifying every level finds the coarsest one
// within e. This one bisects as if it were monotone: it keeps the last level proven within e
// and halves the interval of unknown levels, so it costs at most log2(last − proved)
// certifications; it can miss a coarser certifiable level beyond a failing probe (measured in
// docs/certify.md). A probe measures the level (1 % tolerance) and gives up as soon as a point
// farther than e is found, so the level found comes with its certified bound: it is not
// certified again.
CertifiedLevel search_certified(const ProgressiveMesh& pm, const CertifyTarget& input, size_t proved, size_t last,
                                double e, Precision precision, const SearchStart& start) {
  CertifiedLevel found{.steps = proved, .upper = std::numeric_limits<double>::infinity()};
  if (start.certified.steps > proved && start.certified.steps <= last) found = start.certified;
  size_t hi = start.refuted > found.steps ? std::min(last, start.refuted - 1) : last;
  // found.steps: within e (by the mapping or certified); (found.steps, hi]: unknown
  // Fine levels (e ≈ 0.1 % of the diagonal) fail probe after probe at the work limit, each costing
  // it in full, and the range left after a few failures is small: stop after kMaxFailures in a row.
  // A failure decided by a remembered give-up point alone (no query) costs nothing and counts not.
  constexpr int kMaxFailures = 4;
  // A probe costs a certification; the last few would gain under 1 % of the triangles (a
  // collapse removes about two): stop when the unknown range is that small.
  constexpr double kResolution = 0.01;
  double lo_triangles = static_cast<double>(pm.triangles_after[found.steps]);
  int failures = 0;
  while (found.steps < hi && failures < kMaxFailures &&
         2.0 * static_cast<double>(hi - found.steps) > kResolution * lo_triangles) {
    const size_t mid = found.steps + (hi - found.steps + 1) / 2;
    const Probe p = probe_level(pm, input, mid, e, precision);
    if (p.distance.upper <= e) {
      found = {.steps = mid, .upper = p.distance.upper};
      lo_triangles = static_cast<double>(p.triangles);
      failures = 0;
    } else {
      hi = mid - 1;
      if (p.distance.queries > 0) ++failures;
    }
  }
  return found;
}

}  // namespace boundlod::detail

namespace boundlod {

SimplifyResult simplify_with(const Mesh& mesh, const SimplifyOptions& options, const ResearchOptions& research) {
  return detail::simplify_greedy(mesh, {.user = options, .research = research});
}

}  // namespace boundlod

namespace boundlod::detail {

SimplifyResult simplify_greedy(const Mesh& mesh, GreedyOptions greedy) {
  const SimplifyOptions options = greedy.user;
  const bool f32 = options.precision == Precision::Float32;
  if (f32 && options.keep_uvs && std::isfinite(options.max_texture_error)) {
    // The stored texture bound adds the rounding of the positions and, through L, of the UVs
    // (below): the loop keeps room for both. (The difference rounded down: rounded up, the sum
    // could land an ulp over the limit.)
    const double reserve = float32_rounding_reserve(mesh, options.max_texture_error);
    greedy.user.max_texture_error = std::max(0.0, std::nextafter(options.max_texture_error - reserve, 0.0));
    greedy.uv_rounding = uv_float32_reserve(mesh);
  }
  const bool search = options.certify && std::isfinite(options.max_error);
  // The stages' probes and the search share one target (the input's tree, its memory); its mesh
  // is a copy of the base, which run_greedy makes only at the end.
  Mesh stage_base;
  std::optional<CertifyTarget> target;
  SearchStart start;
  if (search) {
    greedy.user.max_error = kCertifySearchFactor * options.max_error;  // then searched back
    // Staged: the level reached at each stage is probed; one not within E ends the loop there, as
    // a failing first probe would end the search's reach (the coarser levels are not searched).
    greedy.stages = {kCertifyStages[0] * options.max_error, kCertifyStages[1] * options.max_error};
    greedy.go_on = [&](const ProgressiveMesh& pm) {
      if (!target) target.emplace(stage_base = pm.base);
      const size_t steps = pm.collapses.size();
      const Probe p = probe_level(pm, *target, steps, options.max_error, options.precision);
      if (!(p.distance.upper <= options.max_error)) {
        start.refuted = steps;
        return false;
      }
      start.certified = {.steps = steps, .upper = p.distance.upper};
      return true;
    };
  }
  SimplifyResult r = run_greedy(mesh, greedy);
  // The loop stopped at the limit for the mapping bound alone; storing adds the rounding, so
  // the LOD may be a few collapses before the loop's end.
  Level level = extract_level_from(r.pm,
                                   {.max_error = options.max_error,
                                    .precision = options.precision,
                                    .uv_lipschitz = r.uv_lipschitz,
                                    .certify = options.certify,
                                    .certify_target = target ? &*target : nullptr},
                                   start);
  if (level.steps < r.pm.collapses.size()) r.stop = StopReason::ErrorLimit;
  take_level(r, std::move(level));
  return r;
}

void take_level(SimplifyResult& r, Level level) {
  r.steps = level.steps;
  r.components_removed = components_removed(r.pm, level.steps);
  r.triangles = level.triangles;
  r.mapping_bound = level.mapping_bound;
  r.certified_bound = level.certified_bound;
  r.bound = level.bound;
  r.texture_bound = level.texture_bound;
  r.mesh = std::move(level.mesh);
}

}  // namespace boundlod::detail

namespace boundlod {

SimplifyResult simplify(const Mesh& mesh, const SimplifyOptions& options) { return simplify_with(mesh, options, {}); }

}  // namespace boundlod
