// boundlod — LOD chains with guaranteed switching distances (Cohen, Manocha, Olano §7.2).
//
//   ProgressiveMesh pm = simplify(part.mesh).pm;
//   LodChain chain = build_lod_chain(part.mesh, pm);          // halving: n, ⌈n/2⌉, ⌈n/4⌉ …
//   write_lod_glb("out.glb", LodScene{.parts = {{.name = "part", .chain = chain}}});
//
// Every level carries a bound that is true *for the file*: the progressive mesh's guaranteed
// two-sided Hausdorff bound after that many collapses, plus the largest float32 rounding of the
// level's positions (files store float32). From the bound and a view (field of view, viewport
// height, pixel tolerance) each level gets the distance from which it may replace the finer
// levels without moving the silhouette by more than the tolerance (see docs/lod.md).
//
// Units: a chain knows only its mesh, so every LodChain / LodLevel figure is in the part's own
// coordinates. A LodPart's transform can stretch distances by up to transform_stretch (mesh.h);
// write_lod_glb writes the bounds, switching distances and coverages in scene units (below).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "boundlod/io.h"
#include "boundlod/mesh.h"
#include "boundlod/simplify.h"

namespace boundlod {

// How the LODs will be seen: a perspective camera with vertical field of view `fov_degrees` on a
// viewport `height_pixels` tall; an LOD is acceptable while its bound projects to ≤ `pixels`.
struct ViewParams {
  double pixels = 1;
  double fov_degrees = 45;
  double height_pixels = 1080;
};

struct LodOptions {
  // 0: halve until a level has at most `min_triangles` or the mesh cannot get smaller.
  // K > 0: exactly K levels (level 0 included) while each is smaller than the previous.
  uint32_t levels = 0;
  uint32_t min_triangles = 64;
  // Non-empty: instead of halving, one level per bound e: the coarsest mesh of the continuum whose
  // bound (rounding included) is ≤ e. Level 0 (the input) is always first.
  std::vector<double> errors{};
  // Halving and K levels stop before the first level whose bound exceeds max_bound_relative × the
  // input's bbox diagonal or max_bound (model units): such a level only takes over once the whole
  // model is a few pixels tall (docs/lod.md, "No useless levels"). Not applied to `errors`.
  double max_bound_relative = 0.25;
  double max_bound = std::numeric_limits<double>::infinity();
  ViewParams view{};
  // Certify each level as stored against the progressive mesh's base (certify.h): a level's bound
  // is then the smaller of the mapping bound and the certified distance, and with `errors` each e
  // gets the coarsest level either proof keeps within it (a search: docs/certify.md). For the
  // search to reach past the mapping's level, pm must run past max(errors) (simplify_part in
  // cmd_lod.cpp runs it to kLodCertifyReach × the largest). False: mapping bounds only.
  bool certify = true;
  // Scene chains (build_scene_lod_chains): no whole part vanishes onto the others. (A part's own
  // components follow its progressive mesh: SimplifyOptions::keep_components.)
  bool keep_components = false;
};

// How far past the largest requested error a progressive mesh must run for `errors` to find
// coarser certified levels (the mapping bound is at most a few times loose at coarse levels).
inline constexpr double kLodCertifyReach = 8;

struct BoundingSphere {
  Vec3 center;
  double radius = 0;
};

struct LodLevel {
  uint32_t index = 0;  // 0 = the input
  // The first level of the scene this level serves (build_scene_lod_chains; = index in a chain of
  // its own): a part whose level would not change over some scene levels keeps it for them.
  uint32_t scene_level = 0;
  uint32_t triangles = 0;
  size_t steps = 0;  // collapses of the progressive mesh (0 for level 0)
  // Guaranteed for the level as stored (float32): the smaller of mapping_bound and
  // certified_bound, then raised to the finer levels' so that bounds never decrease along the chain.
  double bound = 0;
  double mapping_bound = 0;  // bound_after(steps) + float32 rounding of `mesh.positions`
  double certified_bound = std::numeric_limits<double>::infinity();  // +inf: not certified
  double bound_relative = 0;                                         // bound / the input's bounding-box diagonal
  double switch_distance = 0;  // use this level from this eye-to-sphere-centre distance on
  // Fraction of the viewport height the bounding sphere covers at `switch_distance`: the level is
  // used while the coverage is at most this. +infinity for level 0.
  double screen_coverage = std::numeric_limits<double>::infinity();
  // The part has vanished onto the other parts (build_scene_lod_chains; issue 26): no mesh, no
  // triangles, from scene_level on. Its bound holds whatever levels the other parts show.
  bool vanished = false;
  // Vanished: D, the certified distance from every part gone by scene_level to the input of the
  // parts still there (rounded up); scene_levels adds it to those parts' bounds.
  double vanish_distance = 0;
  Mesh mesh;  // level 0 is the input mesh itself (with its attributes)
};

struct LodChain {
  std::vector<LodLevel> levels;  // finest first; triangle counts strictly decreasing
  BoundingSphere sphere;         // of the input; shared by all levels
  double bbox_diagonal = 0;      // of the input
  uint32_t input_triangles = 0;
  ViewParams view{};
  // The whole continuum, sampled: (triangles, guaranteed bound) after k collapses, for k spread
  // evenly on a log scale of the triangle count (plots; no rounding added).
  std::vector<std::pair<uint32_t, double>> continuum;
};

// Chooses the levels from `pm` (made by simplify(input)). Throws UsageError on bad options.
LodChain build_lod_chain(const Mesh& input, const ProgressiveMesh& pm, const LodOptions& options = {});

// One part of a scene for build_scene_lod_chains: its input and the progressive mesh made of it.
struct LodPartInput {
  const Mesh* input = nullptr;
  const ProgressiveMesh* pm = nullptr;
  // Parts vanish only when every part's is the identity (bounds are in each part's coordinates).
  std::array<double, 16> transform{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

// A scene's chains, one per part, whose halving (or K levels) is of the scene's triangles, shared
// across its parts in one bound order (as simplify_scene): scene level k asks for ⌈N/2^k⌉
// triangles in all, and every part takes its steps within the smallest bound at which the parts'
// triangles sum to at most that (issue 26: the far levels spend triangles where the bound needs
// them, not half of every part). A part's chain skips a scene level where it would not change
// (LodLevel::scene_level), and stops before a level over its own max_bound (relative to its own
// diagonal). Halving stops at a scene level of at most min_triangles. With `errors`, each part's
// chain is build_lod_chain's. Each pm must run far enough (simplify with no triangle target).
//
// Unless options.keep_components, a whole part may vanish onto the others at a scene level where
// that is cheaper than collapses (simplify_scene's rule: a removal costs b + D, part_removals),
// and stays gone at every coarser one. Its chain then ends in a `vanished` level whose bound is
// D + b_last, rounded up: D the certified distance from all vanished parts' input to the input of
// the parts that never vanish, b_last the largest bound those parts reach in their chains. That
// holds for any mix of levels a per-part viewer shows (docs/design.md, "Whole parts in chains").
std::vector<LodChain> build_scene_lod_chains(const std::vector<LodPartInput>& parts, const LodOptions& options = {});

// A scene level's figures from the chains (file k of write_lod_levels): the parts kept (not
// vanished, with triangles), their triangles, and its bound: b, the largest bound of the kept
// parts' levels serving it, plus (once parts have vanished) the largest vanish_distance of those
// gone, rounded up; raised to the finer levels' so that it never decreases.
struct SceneLevelSummary {
  uint32_t level = 0;
  uint32_t parts_kept = 0;
  uint64_t triangles = 0;
  double bound = 0;
};
std::vector<SceneLevelSummary> scene_levels(const std::vector<const LodChain*>& chains);
// The index of `chain`'s level serving scene level k (the last that starts at or before it).
size_t level_serving(const LodChain& chain, size_t k);

// Sum of the triangles of all levels (§7.2: a halving chain stays below 2 × the input).
uint64_t total_triangles(const LodChain& chain);

// The smallest sphere centred on the bounding-box centre holding every used vertex.
BoundingSphere bounding_sphere(const Mesh& mesh);

// §7.2: a deviation `bound` seen at depth d projects to bound·H / (2·d·tan(θ/2)) pixels. The
// closest point of a sphere of radius r whose centre is at distance D is at depth ≥ D − r, so the
// bound is within `view.pixels` from D = bound·H / (2·p·tan(θ/2)) + r on. 0 for a zero bound.
double switch_distance(double bound, double radius, const ViewParams& view);
// Pixels that `bound` may cover when the sphere's centre is at `distance` (> radius).
double projected_pixels(double bound, double distance, double radius, const ViewParams& view);
// Fraction of the viewport height covered by the sphere's diameter at `distance` (small-angle
// projection): 2r / (2·D·tan(θ/2)) = r / (D·tan(θ/2)). +infinity at distance 0.
double screen_coverage(double distance, double radius, const ViewParams& view);

// ---- export ----------------------------------------------------------------------------------

struct LodPart {
  std::string name;
  std::string material;  // Material::name in LodScene::materials, or empty
  std::array<double, 16> transform{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  LodChain chain;
};

struct LodScene {
  std::vector<LodPart> parts;
  std::vector<Material> materials;
  // Relative texture paths (Material::base_color_texture) are looked up from here.
  std::filesystem::path texture_dir;
};

// One GLB: per part a node with level 0 carrying MSFT_lod (ids of the lower levels' nodes, which
// are not in the scene) and extras.MSFT_screencoverage; every level's node has extras with its
// bound, switching distance and the view they assume. Vertex-cache optimised indices, float32
// positions, area-weighted normals, UVs and an embedded base-colour texture when present.
// Atomic (temporary file + rename). max_rounding is the largest rounding actually written (part
// coordinates, before the node matrix), which the levels' bounds already include.
// With a transform, the extras' bound, switch_distance, screen_coverage and MSFT_screencoverage are
// in scene units: the level's bound × transform_stretch (rounded up), and the distance and coverage
// recomputed for the part's sphere grown by the same factor. sphere_center and sphere_radius stay in
// the node's coordinates (a viewer moves them with the node), bound_relative is relative to the
// part's own diagonal. Throws UsageError for a transform that is not affine.
WriteReport write_lod_glb(const std::filesystem::path& file, const LodScene& scene);

// One file per level with write_scene: `out.obj` → out_lod0.obj, out_lod1.obj … (returns the
// paths). File k holds scene level k: every part's level serving it (LodLevel::scene_level; in a
// chain of its own, level k, and a part with fewer levels repeats its last one).
// These formats bake a transform into the positions, so with a non-identity transform a level's
// bound for the file is stretched(transform_stretch, bound_after(pm, steps)) plus the rounding
// write_scene reports, not LodLevel::bound (which holds the part-coordinate rounding).
std::vector<std::filesystem::path> write_lod_levels(const std::filesystem::path& file, const LodScene& scene);
// The same into a batch (io.h), put in place by its commit().
WriteReport write_lod_glb(OutputBatch& batch, const std::filesystem::path& file, const LodScene& scene);
std::vector<std::filesystem::path> write_lod_levels(OutputBatch& batch, const std::filesystem::path& file,
                                                    const LodScene& scene);
// How many files write_lod_levels writes: the scene's levels.
size_t scene_level_count(const LodScene& scene);
// The file write_lod_levels writes level k of `file` to: out.obj → out_lod0.obj, out_lod1.obj, …
std::filesystem::path lod_level_path(const std::filesystem::path& file, size_t k);

// The report plot (the paper's Figures 10–12): guaranteed bound (and `measured`, dashed, when
// given: measured[part][level]) against triangle count on log-log axes, one colour per part, with
// the LOD table below. A standalone SVG document.
std::string lod_report_svg(const LodScene& scene, const std::vector<std::vector<double>>& measured = {});

}  // namespace boundlod
