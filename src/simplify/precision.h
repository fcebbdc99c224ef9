// The float32 rules in one place (internal): how far storing an LOD as float32 moves it, known
// either exactly (from the positions) or in advance (a reserve, for limits the greedy loop must
// keep room for). The writers (src/io) round with the same primitives (mesh/float32.h), so a
// figure computed here is at least what the written file adds to the bound.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "boundlod/mesh.h"
#include "boundlod/simplify.h"

namespace boundlod::detail {

// The largest float32 rounding of these positions (each rounded up): what write_scene and
// write_lod_glb report as max_rounding for them without a transform.
double positions_rounding(const std::vector<Vec3>& positions);
// The same for positions baked through `transform` (OBJ/PLY of a transformed part): the distance
// from each written float32 to the exact scene position, the evaluation error included.
double baked_positions_rounding(const std::array<double, 16>& transform, const std::vector<Vec3>& positions);
// The largest float32 rounding of these UVs.
double uvs_rounding(const std::vector<Vec2>& uvs);

// At least the rounding of every level of pm's continuum stored through `bake` (identity: no
// transform): their positions are base positions and collapse positions.
double continuum_rounding(const ProgressiveMesh& pm, const std::array<double, 16>& bake);

// An upper bound on how far writing float32 moves a point whose coordinates are at most
// `largest_abs` in absolute value (per axis): 2^-24 of each, plus half the smallest subnormal float.
double float32_reserve(Vec3 largest_abs);
// An upper bound, known before simplifying, on how far storing float32 moves any vertex of an LOD
// within `limit` of `mesh` (0 when `limit` is infinite): such a vertex lies in the bbox grown by
// `limit`. For the texture limit, which skips edges rather than stopping (max_texture_error).
double float32_rounding_reserve(const Mesh& mesh, double limit);
// An upper bound on how far storing float32 moves any corner's UV in an LOD of `mesh`: the LOD's
// UVs are interpolated inside the input's UV triangles (§6), so within the input's UV bbox.
double uv_float32_reserve(const Mesh& mesh);

// ---- certification of stored levels (stored_level.cpp, docs/certify.md) ----

// How far past max_error the greedy loop runs, and how far along the continuum extract_level
// searches, when certifying: the mapping bound was measured 1.0–6× the true distance on the
// bunny (bench/README.md), so levels whose mapping bound is above kCertifySearchFactor·max_error
// are not expected to certify within it.
inline constexpr double kCertifySearchFactor = 8;
// On its way there the loop stops at these multiples of max_error and certifies the level reached
// (stored_level.cpp): one not within max_error ends the run (measured on the bunny at 0.1 %: the
// level at 2·E is 1.2·E away, and the loop's run on to 8·E cost 2.6 G of 17.5 G instructions).
inline constexpr double kCertifyStages[2] = {2, 4};

// The level's positions as a file stores them (float32 at Precision::Float32).
Mesh stored_mesh(const Mesh& level, Precision precision);
// Per triangle of the level after `steps`, as stored with `rounding` (its largest position move):
// triangle_bounds plus the rounding, rounded up. The certifier's seeds for LOD → input.
std::vector<double> stored_triangle_bounds(const ProgressiveMesh& pm, size_t steps, double rounding);
// The certified upper bound (1 % tolerance) of H(stored level, pm.base), seeded with `seeds`.
double certified_upper(const Mesh& stored, const CertifyTarget& input, std::span<const double> seeds);
// The coarsest level in (proved, last] found certified within e (proved when none is), by the
// search described in stored_level.cpp, with its certified upper bound (+∞ for `proved`: the
// mapping proved it, nothing was certified).
struct CertifiedLevel {
  size_t steps = 0;
  double upper = 0;
};
// What a staged run (simplify_greedy) already knows of the range: a level certified within e
// (steps 0: none) and one refuted (the search stays below it).
struct SearchStart {
  CertifiedLevel certified{.steps = 0, .upper = std::numeric_limits<double>::infinity()};
  size_t refuted = std::numeric_limits<size_t>::max();
};
CertifiedLevel search_certified(const ProgressiveMesh& pm, const CertifyTarget& input, size_t proved, size_t last,
                                double e, Precision precision, const SearchStart& start = {});
// extract_level, its search started from what `start` knows.
Level extract_level_from(const ProgressiveMesh& pm, const LevelOptions& options, const SearchStart& start);

}  // namespace boundlod::detail
