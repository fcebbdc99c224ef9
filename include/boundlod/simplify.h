// boundlod — simplification with guaranteed error bounds (Cohen, Manocha, Olano: "Successive
// Mappings", §3.1 and §7.1).
//
//   SimplifyResult r = simplify(mesh, {.max_error = 0.01});  // or {.target_triangles = 1000}
//   write_scene("lod.obj", Scene{.parts = {{.name = "lod", .mesh = r.mesh}}});  // r.bound holds for it
//   Mesh other = extract_lod(r.pm, 500);                      // any other level of the continuum
//
// (The examples in the public headers are compiled by tests/package/consumer.cpp.)
//
// Every collapse is verified to give a one-to-one mapping between the surfaces before and after
// it; composing them maps each LOD onto the input, and per-triangle boxes bound how far any point
// of the LOD is from its image on the input. So `bound` is an upper bound of the two-sided
// Hausdorff distance between the LOD and the input (in the mesh's units). Files store float32
// positions: with Precision::Float32 (the default) the bound covers that rounding too, and a
// `max_error` keeps room for it.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vector>

#include "boundlod/mesh.h"

namespace boundlod {

class CertifyTarget;  // certify.h

enum class Strategy {
  Lazy,      // §7.1: affected edges are marked dirty and re-evaluated when they reach the top
  Complete,  // §3.1: every affected edge is re-evaluated right after each collapse
};

// Which edge the greedy loop tries next (docs/speed.md). Either way the edge tried is evaluated in
// full and collapsed only with a guaranteed one-to-one mapping, at the bound that evaluation
// proves; only the order of the tries differs. Bounds stay a running maximum along the continuum.
enum class Order {
  Bound,     // §3.1: the smallest guaranteed bound first (every candidate evaluated, `strategy`)
  Estimate,  // the smallest estimated bound first (the boxes around the edge plus the distance of the
             // quadric's position from their planes): one evaluation per edge tried
  Quadric,   // the smallest Garland–Heckbert quadric error first: one evaluation per edge tried
};

// How the LOD's positions are stored. OBJ, PLY and GLB files hold float32 (every writer of
// io.h): with Float32 a reported bound covers moving each position to its float32 value.
enum class Precision { Float64, Float32 };

// What SimplifyOptions::progress is told: the triangles left and the bound so far.
struct SimplifyProgress {
  uint32_t triangles = 0;
  double bound = 0;
};

struct SimplifyOptions {
  uint32_t target_triangles = 0;  // stop once the mesh has at most this many triangles
  // Never let the bound of the LOD, stored at `precision`, exceed this (model units).
  double max_error = std::numeric_limits<double>::infinity();
  Precision precision = Precision::Float32;
  // Also certify the LOD as stored against the input (certify.h, docs/certify.md): `bound` is
  // then the smaller of the two proofs, and with a finite max_error the result is the coarsest
  // level of the continuum either proof keeps within it (the loop runs past max_error to find
  // it). False: the mapping bound only (faster).
  bool certify = true;
  Strategy strategy = Strategy::Lazy;  // with Order::Bound
  Order order = Order::Bound;
  // §6: carry per-corner attributes through the mapping. Edges where they differ between the two
  // triangles (UV seams, normal creases, colour boundaries) are simplified as shared borders, so
  // the LOD's positions stay welded across them while its attributes stay split. Without them the
  // attributes are dropped and the geometry simplifies freely.
  bool keep_uvs = false;
  bool keep_normals = false;
  bool keep_colors = false;
  // Topology of the whole model kept: no component vanishes. Without it a connected component of
  // the input may be removed whole, as a step of the continuum, once the bound covers the
  // distance from its original surface to the rest (docs/design.md, "Removing components").
  bool keep_components = false;
  // With UVs: never let the texture bound (SimplifyResult::texture_bound, stored at `precision`)
  // exceed this. Edges that would are skipped, so this alone is also a stop criterion.
  double max_texture_error = std::numeric_limits<double>::infinity();
  // When set, another thread may store true to stop the run: simplify() then throws Cancelled
  // and returns nothing half done. Checked after the split into manifold pieces, every 64 edges
  // of the first evaluation pass and between collapses (the Python module's Ctrl-C,
  // python/src/interrupt.h); the setup steps in between are not interrupted.
  const std::atomic<bool>* cancel = nullptr;
  // When set, called on the simplifying thread after the first evaluation pass and every 256
  // collapses (progress bars: `lod` on a one-part model). It must be quick and must not throw.
  std::function<void(const SimplifyProgress&)> progress{};
};

// Thrown by simplify() when SimplifyOptions::cancel was set.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("simplification cancelled") {}
};

// `CollapseRecord::removed` of a step that removes a whole component (is_removal).
constexpr uint32_t kComponentRemoved = 0xffffffffu;

// One step of the continuum. An edge collapse: `removed` merges into `kept`, which moves to
// `position`. A removal (removed == kComponentRemoved): component `kept` (triangle_components)
// vanishes whole, `position` is 0. `bound` is the guaranteed bound of the whole mesh after this
// step (the maximum of all bounds so far: mapping bound plus the removed components' distance),
// and `texture_bound` likewise for the texture deviation (0 without UVs).
struct CollapseRecord {
  uint32_t kept, removed;
  Vec3 position;
  double bound;
  double texture_bound = 0;
  // The largest box bound of the triangles this collapse made (each bounds its points' distance to
  // the input, §4.3); ≤ bound. +infinity when unknown (a version 1–2 .blpm): `bound` stands in.
  double local_bound = std::numeric_limits<double>::infinity();
};
inline bool is_removal(const CollapseRecord& c) { return c.removed == kComponentRemoved; }

// §6: after a collapse, the new attribute values of one corner at the kept vertex. `corner` is
// 3·t + k for corner k of base triangle t (collapses keep triangle slots and corner order);
// channels the base mesh lacks are zero.
struct CornerUpdate {
  uint32_t corner;
  Vec2 uv;
  Vec3 normal;
  Vec4 color;
};

struct ProgressiveMesh {
  Mesh base;                              // the input cut into manifold surfaces (mesh/split.h)
  std::vector<uint32_t> vertex_origin;    // per base vertex: the input vertex it copies; copies are
                                          // locked, so extraction welds them back together
  std::vector<CollapseRecord> collapses;  // the steps in order: edge collapses and removals
  // Triangles after the first k collapses: base.triangles.size() − (triangles removed so far).
  std::vector<uint32_t> triangles_after;  // triangles_after[k] for k = 0 … collapses.size()
  // §6, when base carries attributes: collapse k updates corner_updates[corner_begin[k] …
  // corner_begin[k + 1]) (corner_begin has collapses.size() + 1 entries; empty without attributes).
  std::vector<uint32_t> corner_begin;
  std::vector<CornerUpdate> corner_updates;
};

enum class StopReason { TargetTriangles, ErrorLimit, NothingCollapsible };
const char* stop_reason_name(StopReason r);

struct SimplifyResult {
  ProgressiveMesh pm;  // every collapse made; the LOD is its first `steps`
  // The LOD: extract_steps(pm, steps), normals recomputed from its faces when kept; at
  // Precision::Float32 its positions are rounded to float32, as a file stores them (what `bound` is
  // proven for: the certified distance is that of these positions).
  Mesh mesh;
  size_t steps = 0;
  uint32_t triangles = 0;  // of `mesh`
  // Guaranteed two-sided bound between `mesh`, stored at `precision`, and the input: the mapping
  // bound after `steps` collapses plus the largest float32 rounding of `mesh.positions`.
  double bound = 0;
  double mapping_bound = 0;  // the successive mappings' part of `bound` (bound_after(pm, steps))
  // The certified upper bound of the Hausdorff distance between `mesh` as stored and the input
  // (+infinity when not certified). bound = min(mapping bound + rounding, certified_bound).
  double certified_bound = std::numeric_limits<double>::infinity();
  // With UVs: bound on the texture deviation — see docs/textures.md for exactly what it covers —
  // max over the triangles of (box bound + L·δ), L the original's UV → surface Lipschitz constant;
  // at Float32 it covers the rounding of the positions and (through L) of the UVs.
  double texture_bound = 0;
  double uv_lipschitz = 0;  // L above (0 without UVs)
  StopReason stop = StopReason::NothingCollapsible;
  // Full successive-mapping evaluations: Order::Bound, those of the queue's keys (the collapse's
  // own not counted, about one more per collapse); Estimate and Quadric, every edge tried.
  uint64_t evaluations = 0;
  uint64_t collapses = 0;           // steps made by the greedy loop: pm.collapses.size() (≥ steps)
  uint32_t components_removed = 0;  // removal steps among the first `steps`
};

// The one call: the greedy loop until `target_triangles` or `max_error`, the progressive mesh it
// records, and the LOD it reaches with its bound as stored at `precision` (with Float32 and a
// finite max_error, the LOD steps back along the continuum until the rounding fits too).
SimplifyResult simplify(const Mesh& mesh, const SimplifyOptions& options = {});

// The mesh after the first `steps` collapses (vertices renumbered compactly, unused ones dropped).
Mesh extract_steps(const ProgressiveMesh& pm, size_t steps);
// The first mesh of the continuum with at most `triangles` triangles (or the last one).
Mesh extract_lod(const ProgressiveMesh& pm, uint32_t triangles);
// How many collapses reach at most `triangles`, and the bound there.
size_t steps_for_triangles(const ProgressiveMesh& pm, uint32_t triangles);
double bound_after(const ProgressiveMesh& pm, size_t steps);
// Per triangle of extract_steps(pm, steps), in its order: a bound of the distance from the
// triangle's points to the input (the box bound of the collapse that last changed it,
// CollapseRecord::local_bound, or `bound` when unknown; 0 for a base triangle no collapse touched).
std::vector<double> triangle_bounds(const ProgressiveMesh& pm, size_t steps);
double texture_bound_after(const ProgressiveMesh& pm, size_t steps);
// Per base triangle: its connected component (through shared vertices, junction copies welded
// back by vertex_origin), numbered in order of first triangle. Removal steps name these.
std::vector<uint32_t> triangle_components(const ProgressiveMesh& pm);
// How many removal steps are among the first `steps`.
uint32_t components_removed(const ProgressiveMesh& pm, size_t steps);

// At least the float32 rounding of every mesh of pm's continuum: their positions are base
// positions and collapse positions.
double continuum_rounding(const ProgressiveMesh& pm);
// The most collapses whose bound plus continuum_rounding(pm) (rounded up) is ≤ e: the mesh
// extract_steps gives there keeps within e once stored as float32. `rounding` is that figure,
// when the caller has it already (< 0: computed here).
size_t steps_within_written(const ProgressiveMesh& pm, double e, double rounding = -1);

// Which level of a progressive mesh, stored how.
struct LevelOptions {
  uint32_t target_triangles = 0;                               // the first level with at most this many (0: no target)
  double max_error = std::numeric_limits<double>::infinity();  // the coarsest within this, as stored
  Precision precision = Precision::Float32;
  // OBJ and PLY bake a part's transform into the positions they store (write_scene): with a
  // transform here the level is judged as stored in scene coordinates, so `bound` and `max_error`
  // are in scene units (the mapping bound × transform_stretch, plus the baked rounding).
  // Must be affine (mesh.h is_affine). GLB keeps the transform in the node: leave it at identity.
  std::array<double, 16> bake{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  // With UVs: the Lipschitz constant L of the run that made pm (SimplifyResult::uv_lipschitz; a
  // .blpm does not store it). 0: no texture bound.
  double uv_lipschitz = 0;
  // Certify the level as stored against pm.base (the input less its triangles with a repeated
  // corner, which hold no area): see SimplifyOptions::certify. With a finite max_error, the
  // levels coarser than the one the mapping proves are searched for the coarsest one certified
  // within it (docs/certify.md: a search, not a guarantee of the coarsest). Not with `bake`.
  bool certify = true;
  // With certify: a CertifyTarget of pm.base (certify.h), shared by the levels of one chain or
  // search so that the input's tree is built once. nullptr: one is made per call.
  const CertifyTarget* certify_target = nullptr;
};

struct Level {
  // In the part's coordinates; normals recomputed from its faces when the base has any; at Float32
  // without `bake`, positions rounded to float32 as stored (so `bound` holds for them as they are).
  Mesh mesh;
  size_t steps = 0;
  uint32_t triangles = 0;
  double bound = 0;          // guaranteed, for the level as stored (see LevelOptions)
  double mapping_bound = 0;  // bound_after(pm, steps), in scene units when baked
  double certified_bound = std::numeric_limits<double>::infinity();  // as SimplifyResult's
  double rounding = 0;  // the largest move of a position when stored (0 at Float64)
  // With UVs and options.uv_lipschitz > 0: the texture bound after `steps`, covering at Float32
  // the rounding of the positions and, through L, of the UVs (docs/textures.md); else 0.
  double texture_bound = 0;
};

// The level of `pm` that meets both limits (the finer of the two), with its bound as stored. When
// even the base mesh's own rounding exceeds max_error, the result is the base mesh with its bound
// (> max_error).
Level extract_level(const ProgressiveMesh& pm, const LevelOptions& options = {});
// The level after exactly `steps` collapses, stored as `options` says (its limits are ignored).
Level level_at(const ProgressiveMesh& pm, size_t steps, const LevelOptions& options = {});

// §6, normals. Sets the mesh's per-corner normals from its geometry: around each vertex, the
// corners joined across edges whose dihedral angle is at most `crease_degrees` share one normal
// (area- and angle-weighted average of their faces'); sharper edges become normal seams, which
// simplify() with keep_normals keeps as shared borders.
void set_crease_normals(Mesh& mesh, double crease_degrees = 60);
// Recomputes an LOD's normals from its own faces, keeping its smoothing groups: corners of a
// vertex that carry the same normal index share one (area- and angle-weighted) normal.
void recompute_normals(Mesh& mesh);
// What `lod` and `pm` do with an input's attributes: UVs and colours carried as they are, normals
// replaced by crease normals (set_crease_normals, creases over 60°) and carried. Adjusts `mesh`
// and sets the keep_* flags of `options`.
void keep_all_attributes(Mesh& mesh, SimplifyOptions& options);

}  // namespace boundlod

namespace boundlod {

// Every part of a scene simplified independently (paper §8: the Bronco's 339 parts), in parallel
// across `threads` cores (0 = all). A triangle target is shared among the parts in one bound
// order: every part's continuum is made whole, then each takes its steps within the smallest bound
// at which their triangles sum to at most the target (docs/design.md, "Removing components"); the
// error limit applies to each part. The scene's bound is the maximum of its parts': one file
// holding every part's LOD is within it of the input (a union of parts is within the largest of
// their distances); a whole part may vanish onto the others (parts_removed). Bounds are in each part's
// coordinates (Part::transform is not applied; read_scene applies it by default).
struct SceneSimplifyResult {
  std::vector<SimplifyResult> parts;  // in the scene's order
  Scene scene;               // the input's parts (less those in parts_removed) and materials, each part's mesh its LOD
  double bound = 0;          // the largest of the parts' bounds
  double mapping_bound = 0;  // the largest of the parts' mapping bounds
  double certified_bound = 0;                     // the largest of the parts' certified bounds (inf: one was not)
  uint32_t triangles = 0;                         // in all
  double texture_bound = 0;                       // the largest of the parts' texture bounds
  bool textured = false;                          // some part kept UVs (its texture bound means something)
  StopReason stop = StopReason::TargetTriangles;  // a part's other reason when there is one
  uint64_t evaluations = 0, steps = 0;            // in all (steps: collapses and removals)
  uint64_t components_removed = 0;                // in all
  // Parts that vanished whole onto the rest of the scene (issue 26), in the order removed, and D,
  // a proven bound of the distance from their input to the other parts' input. Their `parts`
  // entry has no triangles and, as `bound` and `mapping_bound`, the scene's: the remaining parts'
  // largest bound plus D, rounded up (docs/design.md, "Removing components"). With a triangle
  // target: when cheaper than collapses to reach it; with an error limit alone: the longest
  // prefix of the removal order whose bound is within it. Only with identity transforms and
  // keep_components false.
  std::vector<uint32_t> parts_removed{};
  double parts_removed_distance = 0;
};
SceneSimplifyResult simplify_scene(const Scene& scene, const SimplifyOptions& options, int threads = 0);

// Merges parts that share at least one exact vertex position into one part (the first part's name
// and material), so that surfaces split across objects simplify as one surface (--weld-parts).
Scene weld_touching_parts(const Scene& scene);

}  // namespace boundlod
