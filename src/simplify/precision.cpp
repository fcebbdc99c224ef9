#include "simplify/precision.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "boundlod/certify.h"
#include "boundlod/io.h"
#include "geom/round_up.h"
#include "mesh/float32.h"

namespace boundlod::detail {

double positions_rounding(const std::vector<Vec3>& positions) {
  double worst = 0;
  for (const Vec3& p : positions) worst = std::max(worst, float32_rounding(p));
  return worst;
}

// As the writers' bake_to_float: the rounding of the computed scene position, plus how far that
// computation can be from the exact image, the sum rounded up.
double baked_positions_rounding(const std::array<double, 16>& transform, const std::vector<Vec3>& positions) {
  double worst = 0;
  for (const Vec3& p : positions) {
    const double d = geom::add_up(float32_rounding(to_scene(transform, p)), to_scene_error(transform, p));
    worst = std::max(worst, d);
  }
  return worst;
}

double uvs_rounding(const std::vector<Vec2>& uvs) {
  double worst = 0;
  for (const Vec2& u : uvs)
    worst = std::max(worst, rounding_length(Vec3{u.x - static_cast<float>(u.x), u.y - static_cast<float>(u.y), 0}));
  return worst;
}

double continuum_rounding(const ProgressiveMesh& pm, const std::array<double, 16>& bake) {
  std::vector<Vec3> positions = pm.base.positions;
  for (const CollapseRecord& c : pm.collapses) positions.push_back(c.position);
  return is_identity(bake) ? positions_rounding(positions) : baked_positions_rounding(bake, positions);
}

// Rounding a coordinate x to float32 moves it by at most 2^-24·|x| (plus half the smallest
// subnormal float, for tiny coordinates).
double float32_reserve(Vec3 largest_abs) {
  double sum = 0;
  for (int i = 0; i < 3; ++i) {
    const double axis = std::ldexp(largest_abs[i], -24) + 1e-45;
    sum += axis * axis;
  }
  return (1 + 1e-12) * std::sqrt(sum);
}

double float32_rounding_reserve(const Mesh& mesh, double limit) {
  if (!std::isfinite(limit) || mesh.positions.empty()) return 0;
  Vec3 largest;
  for (int i = 0; i < 3; ++i) {
    double m = 0;
    for (const Vec3& p : mesh.positions) m = std::max(m, std::fabs(p[i]));
    largest[i] = m + limit;
  }
  return float32_reserve(largest);
}

double uv_float32_reserve(const Mesh& mesh) {
  double mu = 0, mv = 0;
  for (const Vec2& uv : mesh.uvs) mu = std::max(mu, std::fabs(uv.x)), mv = std::max(mv, std::fabs(uv.y));
  return float32_reserve({mu, mv, 0});
}

}  // namespace boundlod::detail

namespace boundlod {
namespace {

// The second proof (docs/certify.md): the certified distance between the level as stored and
// pm.base; the reported bound is the smaller. A baked level is stored in scene coordinates,
// which the certifier is not given: it keeps the mapping bound.
void certify_level(const ProgressiveMesh& pm, Level& level, const LevelOptions& options) {
  if (!options.certify || !detail::is_identity(options.bake)) return;
  const std::vector<double> seeds = detail::stored_triangle_bounds(pm, level.steps, level.rounding);
  const Mesh stored = detail::stored_mesh(level.mesh, options.precision);
  std::optional<CertifyTarget> own;
  const CertifyTarget& input = options.certify_target ? *options.certify_target : own.emplace(pm.base);
  level.certified_bound = detail::certified_upper(stored, input, seeds);
  level.bound = std::min(level.bound, level.certified_bound);
}

}  // namespace

Level level_at(const ProgressiveMesh& pm, size_t steps, const LevelOptions& options) {
  const bool baked = !detail::is_identity(options.bake);
  const double stretch = baked ? transform_stretch(options.bake) : 1;  // throws unless affine
  Level level;
  level.steps = std::min(steps, pm.collapses.size());
  level.mesh = extract_steps(pm, level.steps);
  if (pm.base.has_normals()) recompute_normals(level.mesh);  // §6: from the level's own faces
  level.triangles = static_cast<uint32_t>(level.mesh.triangles.size());
  level.mapping_bound = stretched(stretch, bound_after(pm, level.steps));
  if (options.precision == Precision::Float64) {
    level.bound = level.mapping_bound;
    certify_level(pm, level, options);
    if (options.uv_lipschitz > 0 && level.mesh.has_uvs()) level.texture_bound = texture_bound_after(pm, level.steps);
    return level;
  }
  level.rounding = baked ? detail::baked_positions_rounding(options.bake, level.mesh.positions)
                         : detail::positions_rounding(level.mesh.positions);
  level.bound = with_rounding(level.mapping_bound, level.rounding);
  // Unbaked, the mesh handed back is the one a file stores, float32 positions: the certified
  // distance is proven for those, not for the doubles they round (which can be up to the rounding
  // farther), and the mapping bound plus the rounding covers them too. Baked, the file holds the
  // transformed positions rounded, which the part's coordinates cannot: the doubles stay.
  if (!baked) level.mesh.positions = detail::stored_mesh(level.mesh, Precision::Float32).positions;
  certify_level(pm, level, options);
  if (options.uv_lipschitz > 0 && level.mesh.has_uvs())
    level.texture_bound =
        with_rounding(texture_bound_after(pm, level.steps),
                      level.rounding + options.uv_lipschitz * detail::uvs_rounding(level.mesh.uvs) * (1 + 1e-9));
  return level;
}

double continuum_rounding(const ProgressiveMesh& pm) {
  return detail::continuum_rounding(pm, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
}

// Bounds never decrease along the continuum, and with_rounding is monotone, so the levels within
// e are a prefix: a binary search. One rounding for the whole continuum rather than each level's
// own: stepping back one extraction at a time cost thousands of extractions far from the origin,
// where the rounding is a sizeable part of e (an 80 k torus at 3e4: 3.4 s after a 2.7 s run).
size_t steps_within_written(const ProgressiveMesh& pm, double e, double rounding) {
  if (rounding < 0) rounding = continuum_rounding(pm);
  auto it = std::partition_point(pm.collapses.begin(), pm.collapses.end(),
                                 [=](const CollapseRecord& c) { return with_rounding(c.bound, rounding) <= e; });
  return static_cast<size_t>(it - pm.collapses.begin());
}

// Comparing the stretched sum with e, rather than dividing e by the stretch or subtracting the
// rounding from it (either can round up), keeps the limit exact in scene units.
Level extract_level(const ProgressiveMesh& pm, const LevelOptions& options) {
  return detail::extract_level_from(pm, options, {});
}

}  // namespace boundlod

namespace boundlod::detail {

Level extract_level_from(const ProgressiveMesh& pm, const LevelOptions& options, const SearchStart& start) {
  const bool baked = !detail::is_identity(options.bake);
  const double stretch = baked ? transform_stretch(options.bake) : 1;
  size_t steps = options.target_triangles ? steps_for_triangles(pm, options.target_triangles) : pm.collapses.size();
  if (std::isfinite(options.max_error)) {
    const bool f32 = options.precision == Precision::Float32;
    const double rounding = f32 ? detail::continuum_rounding(pm, options.bake) : 0;
    auto within = [&](const CollapseRecord& c) {
      const double b = stretched(stretch, c.bound);
      return (f32 ? with_rounding(b, rounding) : b) <= options.max_error;
    };
    auto it = std::partition_point(pm.collapses.begin(), pm.collapses.end(), within);
    const size_t proved = static_cast<size_t>(it - pm.collapses.begin());
    if (options.certify && baked == false && proved < steps) {
      // Coarser levels may certify within max_error: search those whose mapping bound is within
      // kCertifySearchFactor of it (detail::search_certified says how).
      const double reach = detail::kCertifySearchFactor * options.max_error;
      auto far = std::partition_point(pm.collapses.begin() + proved, pm.collapses.end(),
                                      [&](const CollapseRecord& c) { return c.bound <= reach; });
      const size_t last = std::min(steps, static_cast<size_t>(far - pm.collapses.begin()));
      std::optional<CertifyTarget> own;
      const CertifyTarget& input = options.certify_target ? *options.certify_target : own.emplace(pm.base);
      const detail::CertifiedLevel found =
          detail::search_certified(pm, input, proved, last, options.max_error, options.precision, start);
      if (found.steps == proved) {
        LevelOptions shared = options;
        shared.certify_target = &input;
        return level_at(pm, proved, shared);
      }
      // The search certified this level as it is stored (the same extraction and rounding).
      LevelOptions uncertified = options;
      uncertified.certify = false;
      Level level = level_at(pm, found.steps, uncertified);
      level.certified_bound = found.upper;
      level.bound = std::min(level.bound, found.upper);
      return level;
    }
    steps = std::min(steps, proved);
  }
  return level_at(pm, steps, options);
}

}  // namespace boundlod::detail
