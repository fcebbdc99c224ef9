// boundlod — simplification with guaranteed error bounds (Cohen, Manocha, Olano: "Successive
// Mappings", §3.1 and §7.1).
//
//   ProgressiveMesh pm = simplify(mesh, {.target_triangles = 1000}).pm;
//   Mesh lod = extract_lod(pm, 1000);           // any level of the continuum
//
// Every collapse is verified to give a one-to-one mapping between the surfaces before and after
// it; composing them maps each LOD onto the input, and per-triangle boxes bound how far any point
// of the LOD is from its image on the input. So `bound` is an upper bound of the two-sided
// Hausdorff distance between the LOD and the input (in the mesh's units).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "boundlod/mesh.h"

namespace boundlod {

enum class Strategy {
  Lazy,      // §7.1: affected edges are marked dirty and re-evaluated when they reach the top
  Complete,  // §3.1: every affected edge is re-evaluated right after each collapse
};

struct SimplifyOptions {
  uint32_t target_triangles = 0;  // stop once the mesh has at most this many triangles
  double max_error = std::numeric_limits<double>::infinity();  // never let the bound exceed this
  Strategy strategy = Strategy::Lazy;
  // §5.2's height rule (the generated vertex's height minimises the incremental deviation). False:
  // the height that minimises the resulting box bound (§5.3), a golden-section search that costs
  // ~20 box evaluations per collapse and measured no better on the bunny (docs/design.md).
  bool paper_height = true;
  bool heavy_checks = false;  // validate the connectivity around every collapse (tests)
  // §6: carry texture coordinates through the mapping. Vertices on a UV seam are then locked
  // (seams are not yet simplified as shared borders), which limits how far a textured mesh can
  // go; without it the UVs are dropped and the geometry simplifies freely.
  bool keep_uvs = false;
};

// One edge collapse: `removed` merges into `kept`, which moves to `position`. `bound` is the
// guaranteed bound of the whole mesh after this collapse (the maximum of all bounds so far).
struct CollapseRecord {
  uint32_t kept, removed;
  Vec3 position;
  double bound;
  Vec2 uv;  // §6: the kept vertex's new texture coordinates, when the mesh has UVs
};

struct ProgressiveMesh {
  Mesh base;                              // the input cut into manifold surfaces (mesh/split.h)
  std::vector<uint32_t> vertex_origin;    // per base vertex: the input vertex it copies; copies are
                                          // locked, so extraction welds them back together
  std::vector<CollapseRecord> collapses;  // in order
  // Triangles after the first k collapses: base.triangles.size() − (triangles removed so far).
  std::vector<uint32_t> triangles_after;  // triangles_after[k] for k = 0 … collapses.size()
};

enum class StopReason { TargetTriangles, ErrorLimit, NothingCollapsible };
const char* stop_reason_name(StopReason r);

struct SimplifyResult {
  ProgressiveMesh pm;
  uint32_t triangles = 0;  // reached
  double bound = 0;        // guaranteed two-sided bound of the reached mesh
  StopReason stop = StopReason::NothingCollapsible;
  uint64_t evaluations = 0, collapses = 0;
};

SimplifyResult simplify(const Mesh& mesh, const SimplifyOptions& options = {});

// The mesh after the first `steps` collapses (vertices renumbered compactly, unused ones dropped).
Mesh extract_steps(const ProgressiveMesh& pm, size_t steps);
// The first mesh of the continuum with at most `triangles` triangles (or the last one).
Mesh extract_lod(const ProgressiveMesh& pm, uint32_t triangles);
// How many collapses reach at most `triangles`, and the bound there.
size_t steps_for_triangles(const ProgressiveMesh& pm, uint32_t triangles);
double bound_after(const ProgressiveMesh& pm, size_t steps);

}  // namespace boundlod

namespace boundlod {

// Every part of a scene simplified independently (paper §8: the Bronco's 339 parts), in parallel
// across `threads` cores (0 = all). A triangle target is shared among the parts in proportion to
// their size; the error limit applies to each part. The scene's bound is the maximum of its parts'.
struct SceneSimplifyResult {
  std::vector<SimplifyResult> parts;  // in the scene's order
  double bound = 0;
};
SceneSimplifyResult simplify_scene(const Scene& scene, const SimplifyOptions& options, int threads = 0);

// Merges parts that share at least one exact vertex position into one part (the first part's name
// and material), so that surfaces split across objects simplify as one surface (--weld-parts).
Scene weld_touching_parts(const Scene& scene);

}  // namespace boundlod
